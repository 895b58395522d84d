! Configure-time probe of the Fortran compiler with the model's flags (cmake/fp_check.cmake):
! exits 0 when infinities and NaNs behave as IEEE says and a*b + c is rounded after the
! product, otherwise with a bit mask of what the flags assumed away or changed. The inputs
! come from internal READs, which no compiler folds (flang 19 folds through VOLATILE locals).
program fp_probe
  use, intrinsic :: iso_c_binding, only: c_int
  use, intrinsic :: ieee_arithmetic, only: ieee_is_nan
  implicit none
  interface
    subroutine c_exit(status) bind(c, name='exit')
      import :: c_int
      integer(c_int), value :: status
    end subroutine c_exit
  end interface
  real(kind(1.0d0)) :: inf, nan, a, c
  integer(c_int) :: bad
  character(len=40) :: text
  text = 'Inf'
  read(text, *) inf
  text = 'NaN'
  read(text, *) nan
  text = '1.000000000931322574615478515625'   ! 1 + 2**-30
  read(text, *) a
  text = '-1.00000000186264514923095703125'   ! -(1 + 2**-29)
  read(text, *) c
  bad = 0
  if (.not. (inf > huge(inf))) bad = bad + 1   ! finite-math: an infinity compares as finite
  if (nan == nan) bad = bad + 2                ! no-NaNs: x == x folded to true
  if (.not. ieee_is_nan(nan)) bad = bad + 4    ! no-NaNs: isnan folded to false
  if (a*a + c /= 0.0d0) bad = bad + 8          ! a*a + c = 2**-60; rounded product first: 0
  call c_exit(bad)
end program fp_probe
