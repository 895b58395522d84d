! The COR of the adhesion-free, non-yielding Hertz contact with Tsuji damping, and the damping
! factor of a given COR (the key restitution, docs/model.md section 1.5). The same steps as
! cpp/kernels/src/restitution.cpp, operation for operation, so that both give the same bits.
module restitution
  use mi_kinds, only: dp
  implicit none
  private
  public :: hertz_tsuji_cor, damping_for_restitution

  integer, parameter :: S_STEPS = 4000              ! RK4 steps in s = x^0.25, in and out
  real(dp), parameter :: DT = 2.5e-4_dp             ! RK4 time step in between
  real(dp), parameter :: S_SWITCH = 0.5_dp          ! x = 0.0625, reached for alpha_d <= 2
  integer, parameter :: MAX_TIME_STEPS = 1000000    ! alpha_d = 2 takes 24000

contains

  ! The COR of x'' = -x^1.5 - alpha_d x^0.25 x', x(0) = 0, x'(0) = 1 (the motion in units of
  ! the impact, the same for every v0, R, m and E): near x = 0 in s = x^0.25, elsewhere in time.
  real(dp) function hertz_tsuji_cor(alpha_d) result(e)
    real(dp), intent(in) :: alpha_d
    real(dp) :: v, x, x_switch, s, k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v
    integer :: n
    v = rk4_in_s(alpha_d, 0.0_dp, S_SWITCH/real(S_STEPS, dp), 1.0_dp)
    x_switch = S_SWITCH*S_SWITCH*S_SWITCH*S_SWITCH
    x = x_switch
    e = 0.0_dp
    n = 0
    do while (.not. (v < 0.0_dp .and. x < x_switch))
      if (n == MAX_TIME_STEPS) return
      k1x = v
      k1v = dv_dt(alpha_d, x, v)
      k2x = v + (0.5_dp*DT)*k1v
      k2v = dv_dt(alpha_d, x + (0.5_dp*DT)*k1x, v + (0.5_dp*DT)*k1v)
      k3x = v + (0.5_dp*DT)*k2v
      k3v = dv_dt(alpha_d, x + (0.5_dp*DT)*k2x, v + (0.5_dp*DT)*k2v)
      k4x = v + DT*k3v
      k4v = dv_dt(alpha_d, x + DT*k3x, v + DT*k3v)
      x = x + (DT/6.0_dp)*(((k1x + 2.0_dp*k2x) + 2.0_dp*k3x) + k4x)
      v = v + (DT/6.0_dp)*(((k1v + 2.0_dp*k2v) + 2.0_dp*k3v) + k4v)
      n = n + 1
    end do
    s = sqrt(sqrt(x))
    e = -rk4_in_s(alpha_d, s, -s/real(S_STEPS, dp), v)
  end function hertz_tsuji_cor

  ! The alpha_d in [0, 2] whose COR is E, by bisection to 1e-12 relative; 0 for E = 1.
  real(dp) function damping_for_restitution(e) result(alpha_d)
    real(dp), intent(in) :: e
    real(dp) :: lo, hi, mid
    alpha_d = 0.0_dp
    if (e >= 1.0_dp) return
    lo = 0.0_dp
    hi = 2.0_dp
    do while (hi - lo > 1.0e-12_dp*hi)
      mid = 0.5_dp*(lo + hi)
      if (hertz_tsuji_cor(mid) > e) then
        lo = mid
      else
        hi = mid
      end if
    end do
    alpha_d = 0.5_dp*(lo + hi)
  end function damping_for_restitution

  ! V at S0 + S_STEPS H from V at S0, RK4 in s (H < 0 on the way out).
  real(dp) function rk4_in_s(alpha_d, s0, h, v_start) result(v)
    real(dp), intent(in) :: alpha_d, s0, h, v_start
    real(dp) :: s, k1, k2, k3, k4
    integer :: i
    v = v_start
    do i = 0, S_STEPS - 1
      s = s0 + real(i, dp)*h
      k1 = dv_ds(alpha_d, s, v)
      k2 = dv_ds(alpha_d, s + 0.5_dp*h, v + (0.5_dp*h)*k1)
      k3 = dv_ds(alpha_d, s + 0.5_dp*h, v + (0.5_dp*h)*k2)
      k4 = dv_ds(alpha_d, s + h, v + h*k3)
      v = v + (h/6.0_dp)*(((k1 + 2.0_dp*k2) + 2.0_dp*k3) + k4)
    end do
  end function rk4_in_s

  ! dv/ds with s = x^0.25: dx/dt = v, ds/dt = v / (4 s^3).
  pure real(dp) function dv_ds(alpha_d, s, v)
    real(dp), intent(in) :: alpha_d, s, v
    dv_ds = ((-4.0_dp*(s*s*s))*((s*s*s*s*s*s) + (alpha_d*s)*v))/v
  end function dv_ds

  pure real(dp) function dv_dt(alpha_d, x, v)
    real(dp), intent(in) :: alpha_d, x, v
    dv_dt = -(x*sqrt(x)) - (alpha_d*sqrt(sqrt(x)))*v
  end function dv_dt

end module restitution
