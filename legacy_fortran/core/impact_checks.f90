! Before an impact runs (docs/model.md section 5.2): what the reference scheme cannot do is
! refused, what is legal but suspicious is warned about. The same rules, in the same order, as
! cpp/core/src/impact_checks.cpp.
module impact_checks
  use mi_kinds, only: dp, i8
  use material, only: material_t, overlap_estimate
  use impact, only: reference_options_t, reference_speed, hertz_contact_time, time_step
  use parameter_error, only: param_error_t, fail_real, fail_count, RULE_TIME_STEP, &
                             RULE_DAMPING_STABILITY, RULE_STEP_BUDGET
  implicit none
  private
  public :: impact_estimate_t, estimate_impact, check_impact, check_sweep, warning_t, &
            impact_warnings, sweep_warnings, WARNING_LARGE_OVERLAP, WARNING_MANY_STEPS

  ! The scheme's limit on the damping's share of a step; the warnings' limits.
  real(dp), parameter :: DAMPING_STABILITY_LIMIT = 0.5_dp
  real(dp), parameter :: HERTZ_OVERLAP_LIMIT = 0.05_dp, MANY_STEPS = 1.0e7_dp
  integer, parameter :: WARNING_LARGE_OVERLAP = 1, WARNING_MANY_STEPS = 2

  ! The scales of one impact at v0 that the checks use.
  type impact_estimate_t
    real(dp) :: v_ref       ! max(v0, v_adh)
    real(dp) :: t_H         ! Hertz contact time at v_ref
    real(dp) :: dt          ! the time step
    real(dp) :: h_max       ! largest overlap: max(overlap estimate at v_ref, h_eq)
    real(dp) :: sigma       ! alpha_d sqrt(k_H/m) h_max^0.25 dt: the damping's share of a step
    real(dp) :: steps_min   ! 0.5 t_H / dt: no contact ends sooner (measured >= 1.0 t_H)
    real(dp) :: steps       ! 2 t_H / dt: the usual length of an impact
  end type impact_estimate_t

  ! A legal but suspicious impact: KIND at V0, VALUE (overlap [m] or steps) above LIMIT;
  ! a summary of several impacts: COUNT of them, the worst at V0 (COUNT 0: one impact).
  type warning_t
    integer :: kind = 0
    real(dp) :: v0 = 0.0_dp, value = 0.0_dp, limit = 0.0_dp
    integer(i8) :: count = 0_i8
  end type warning_t

contains

  type(impact_estimate_t) function estimate_impact(mat, v0, opts) result(e)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v0
    type(reference_options_t), intent(in) :: opts
    e%v_ref = reference_speed(mat, v0)
    e%t_H = hertz_contact_time(mat, e%v_ref)
    e%dt = time_step(mat, v0, opts)
    e%h_max = max(overlap_estimate(mat, e%v_ref), mat%h_eq)
    e%sigma = mat%damp_coef*sqrt(sqrt(e%h_max))*e%dt/mat%m
    e%steps_min = 0.5_dp*e%t_H/e%dt
    e%steps = 2.0_dp*e%t_H/e%dt
  end function estimate_impact

  ! ERR is set (key n_hertz, damping or max_steps) when the scheme cannot do an impact at V0:
  ! a time step that underflows, a damping it cannot integrate stably, a budget that cannot
  ! reach the end of the contact.
  subroutine check_impact(mat, v0, opts, err)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v0
    type(reference_options_t), intent(in) :: opts
    type(param_error_t), intent(inout) :: err
    type(impact_estimate_t) :: e
    real(dp) :: needed
    if (err%failed) return
    e = estimate_impact(mat, v0, opts)
    if (.not. (e%dt >= tiny(e%dt) .and. e%dt <= huge(e%dt))) then
      call fail_real(err, 'n_hertz', RULE_TIME_STEP, v0, 0.0_dp, e%dt)
      return
    end if
    if (.not. (e%sigma <= DAMPING_STABILITY_LIMIT)) then
      call fail_real(err, 'damping', RULE_DAMPING_STABILITY, v0, DAMPING_STABILITY_LIMIT, e%sigma)
      return
    end if
    needed = real(ceiling(e%steps_min, i8), dp)
    if (.not. (real(opts%max_steps, dp) >= needed)) then
      call fail_count(err, 'max_steps', RULE_STEP_BUDGET, opts%max_steps, int(needed, i8))
      err%value = v0
    end if
  end subroutine check_impact

  ! Legal but suspicious: a largest overlap above 5 % of R, more than 1e7 steps. N of the two
  ! entries of W are set.
  subroutine impact_warnings(mat, v0, opts, w, n)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v0
    type(reference_options_t), intent(in) :: opts
    type(warning_t), intent(out) :: w(2)
    integer, intent(out) :: n
    type(impact_estimate_t) :: e
    real(dp) :: h
    e = estimate_impact(mat, v0, opts)
    h = max(overlap_estimate(mat, v0), mat%h_eq)
    n = 0
    if (h > HERTZ_OVERLAP_LIMIT*mat%R) then
      n = n + 1
      w(n) = warning_t(WARNING_LARGE_OVERLAP, v0, h, HERTZ_OVERLAP_LIMIT*mat%R)
    end if
    if (e%steps > MANY_STEPS) then
      n = n + 1
      w(n) = warning_t(WARNING_MANY_STEPS, v0, e%steps, MANY_STEPS)
    end if
  end subroutine impact_warnings

  ! The same over a sweep's velocities: the first refusal.
  subroutine check_sweep(mat, v, opts, err)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v(:)
    type(reference_options_t), intent(in) :: opts
    type(param_error_t), intent(inout) :: err
    integer :: i
    do i = 1, size(v)
      call check_impact(mat, v(i), opts, err)
      if (err%failed) return
    end do
  end subroutine check_sweep

  ! Each kind of warning once, a summary: how many impacts, the worst of them (WORST(k) of
  ! kind k; kind 0 = none).
  subroutine sweep_warnings(mat, v, opts, worst)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v(:)
    type(reference_options_t), intent(in) :: opts
    type(warning_t), intent(out) :: worst(2)
    type(warning_t) :: w(2)
    integer :: i, j, n, k
    do i = 1, size(v)
      call impact_warnings(mat, v(i), opts, w, n)
      do j = 1, n
        k = w(j)%kind
        w(j)%count = worst(k)%count + 1_i8
        if (worst(k)%kind == 0) then
          worst(k) = w(j)
        else if (w(j)%value/w(j)%limit > worst(k)%value/worst(k)%limit) then
          worst(k) = w(j)
        else
          worst(k)%count = w(j)%count
        end if
      end do
    end do
  end subroutine sweep_warnings

end module impact_checks
