! Kinds and constants shared by every module of the legacy reference.
module mi_kinds
  use, intrinsic :: iso_fortran_env, only: real64, int64
  implicit none
  private
  public :: dp, i8, pi

  integer, parameter :: dp = real64
  integer, parameter :: i8 = int64
  ! The same double as C++ std::numbers::pi.
  real(dp), parameter :: pi = 3.14159265358979323846264338327950288_dp
end module mi_kinds
