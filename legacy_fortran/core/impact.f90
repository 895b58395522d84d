! One impact with the reference scheme (docs/model.md sections 4 and 5): fixed-step velocity
! Verlet, the outcome tests after every step, and the report with its energy budget.
module impact
  use mi_kinds, only: dp, i8
  use material, only: material_t
  use contact_law, only: history_t, initial_history, advance_history, contact_force, &
                         is_free, tail_work
  use parameter_error, only: param_error_t, fail_count, RULE_INTEGER_AT_LEAST, &
                             RULE_STEPS_PER_CONTACT
  implicit none
  private
  public :: reference_options_t, validate_reference_options, report_t, time_step, &
            simulate_impact, trace_sink
  public :: OUTCOME_REBOUND, OUTCOME_STICK, OUTCOME_UNFINISHED, outcome_name

  integer, parameter :: OUTCOME_REBOUND = 1, OUTCOME_STICK = 2, OUTCOME_UNFINISHED = 3
  ! Fewer steps per Hertz contact time cannot resolve the contact (docs/model.md section 1.4).
  integer(i8), parameter :: MIN_N_HERTZ = 50_i8

  ! The step-size rule and the step budget (case keys n_hertz, n_gap, max_steps).
  type reference_options_t
    integer(i8) :: n_hertz = 2000_i8          ! steps per Hertz contact time, at least
    integer(i8) :: n_gap = 20_i8              ! steps per a0 of travel at v0, at least
    integer(i8) :: max_steps = 100000000_i8   ! budget of one impact: beyond it, unfinished
  end type reference_options_t

  type report_t
    real(dp) :: v0
    integer :: outcome
    real(dp) :: cor                  ! valid unless unfinished
    type(history_t) :: hist          ! h_U, F_U, F_HA, h_A, yielded at the stop
    logical :: has_contact_time
    real(dp) :: contact_time
    integer(i8) :: steps
    real(dp) :: dt
    real(dp) :: E_in, W_damping
    ! Valid for rebound only:
    real(dp) :: E_out, W_contact, W_contact_closed_form, W_plastic, W_adhesion
  end type report_t

  abstract interface
    ! Receives every step (n = 0 is the initial state) for a trajectory dump.
    subroutine trace_sink(n, t, h, v, F, F_d, branch)
      import :: dp, i8
      integer(i8), intent(in) :: n
      real(dp), intent(in) :: t, h, v, F, F_d
      integer, intent(in) :: branch
    end subroutine trace_sink
  end interface

contains

  ! The rules of docs/model.md section 1.4 for the options, in their order.
  subroutine validate_reference_options(o, err)
    type(reference_options_t), intent(in) :: o
    type(param_error_t), intent(inout) :: err
    if (err%failed) return
    if (.not. (o%n_hertz >= MIN_N_HERTZ)) then
      call fail_count(err, 'n_hertz', RULE_STEPS_PER_CONTACT, o%n_hertz, MIN_N_HERTZ)
    else if (.not. (o%n_gap >= 1_i8)) then
      call fail_count(err, 'n_gap', RULE_INTEGER_AT_LEAST, o%n_gap, 1_i8)
    else if (.not. (o%max_steps >= 1_i8)) then
      call fail_count(err, 'max_steps', RULE_INTEGER_AT_LEAST, o%max_steps, 1_i8)
    end if
  end subroutine validate_reference_options

  ! dt = min(t_H / n_hertz, a0 / (n_gap v0)), t_H the Hertz contact duration (Johnson modulus).
  real(dp) function time_step(mat, v0, opts)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v0
    type(reference_options_t), intent(in) :: opts
    real(dp) :: t_H
    t_H = 2.868_dp * ((mat%m*mat%m)/(mat%R*mat%E_j*mat%E_j*v0))**0.2_dp
    time_step = min(t_H/real(opts%n_hertz, dp), mat%a0/(real(opts%n_gap, dp)*v0))
  end function time_step

  ! Velocity Verlet step for step as simulate_impact in cpp/core/src/reference_integrator.cpp
  ! (docs/model.md section 5); the outcome tests of section 4.1 after every step.
  ! Long function: the scheme is kept in one piece, as in the C++, so that the two can be read
  ! side by side line for line; Fortran's declarations make it the longer of the two.
  subroutine simulate_impact(mat, v0, opts, rep, sink)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v0
    type(reference_options_t), intent(in) :: opts
    type(report_t), intent(out) :: rep
    procedure(trace_sink), optional :: sink

    type(history_t) :: hist
    real(dp) :: dt, h, v, a, F, F_d, h_new, v_new, a_new, vstar, F_new, F_d_new, t
    real(dp) :: W_damping
    integer(i8) :: n
    integer :: branch
    logical :: moved_out

    dt = time_step(mat, v0, opts)
    hist = initial_history(mat)
    h = 0.0_dp
    v = v0
    ! Jump in: the adhesion acts from h = 0 on.
    call advance_history(mat, h, hist)
    call contact_force(mat, h, v, hist, F, F_d, branch)
    a = -F/mat%m
    if (present(sink)) call sink(0_i8, 0.0_dp, h, v, F, F_d, branch)

    W_damping = 0.0_dp
    moved_out = .false.
    rep%has_contact_time = .false.
    rep%contact_time = 0.0_dp
    rep%outcome = OUTCOME_UNFINISHED
    n = 0_i8
    do
      h_new = h + v*dt + 0.5_dp*a*dt*dt
      vstar = v + a*dt
      call advance_history(mat, h_new, hist)
      call contact_force(mat, h_new, vstar, hist, F_new, F_d_new, branch)
      a_new = -F_new/mat%m
      v_new = v + 0.5_dp*(a + a_new)*dt
      ! Trapezoidal work of the damping force over the step (each term >= 0).
      W_damping = W_damping + (0.5_dp*(F_d + F_d_new))*(0.5_dp*(v + v_new))*dt
      n = n + 1_i8
      t = real(n, dp)*dt
      h = h_new
      v = v_new
      a = a_new
      F_d = F_d_new
      if (present(sink)) call sink(n, t, h, v, F_new, F_d, branch)

      if (v < 0.0_dp) moved_out = .true.
      if (moved_out .and. .not. rep%has_contact_time .and. h <= hist%h_A) then
        rep%has_contact_time = .true.
        rep%contact_time = t
      end if
      if (moved_out .and. v > 0.0_dp) then
        rep%outcome = OUTCOME_STICK
        exit
      end if
      if (v < 0.0_dp .and. is_free(mat, h, hist)) then
        rep%outcome = OUTCOME_REBOUND
        exit
      end if
      if (n == opts%max_steps) exit
    end do

    rep%v0 = v0
    rep%dt = dt
    rep%hist = hist
    rep%steps = n
    rep%W_damping = W_damping
    call finish_report(mat, v, rep)
  end subroutine simulate_impact

  ! The report's outcome-dependent fields (COR, E_out, W_contact and its closed form) from the
  ! final velocity V_FINAL (docs/model.md section 4.2).
  subroutine finish_report(mat, v_final, rep)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v_final
    type(report_t), intent(inout) :: rep
    rep%E_in = 0.5_dp*mat%m*rep%v0*rep%v0
    rep%E_out = 0.0_dp
    rep%W_contact = 0.0_dp
    rep%W_contact_closed_form = 0.0_dp
    rep%W_plastic = 0.0_dp
    rep%W_adhesion = 0.0_dp
    rep%cor = 0.0_dp
    if (rep%outcome == OUTCOME_REBOUND) then
      rep%cor = -v_final/rep%v0
      rep%E_out = 0.5_dp*mat%m*v_final*v_final
      rep%W_contact = (rep%E_in - rep%E_out) - rep%W_damping
      call closed_form_work(mat, rep%hist, rep%W_plastic, rep%W_adhesion)
      rep%W_contact_closed_form = rep%W_plastic + rep%W_adhesion
    end if
  end subroutine finish_report

  ! Loop area of branches A, B and C for the reached history (docs/model.md section 4.2):
  ! W_plastic, the repulsion hysteresis, and W_adhesion, grown pull-off plus tail.
  subroutine closed_form_work(mat, hist, W_plastic, W_adhesion)
    type(material_t), intent(in) :: mat
    type(history_t), intent(in) :: hist
    real(dp), intent(out) :: W_plastic, W_adhesion
    real(dp) :: W_tail, W_rep, dh

    W_tail = tail_work(mat, hist%F_HA)
    if (hist%yielded) then
      ! Integral of F_rep from 0 to h_U: Hertz up to h_Y, then the linear plastic branch.
      W_rep = 0.4_dp*mat%k_H*(mat%h_Y*mat%h_Y*sqrt(mat%h_Y)) &
              + mat%k_P*((hist%h_U - mat%h_Y)*(0.5_dp*(hist%h_U + mat%h_Y) - mat%h_Y/3.0_dp))
      dh = hist%h_U - hist%h_A
      W_plastic = W_rep - 0.4_dp*mat%k_H*(dh*dh*sqrt(dh))
    else
      W_plastic = 0.0_dp
    end if
    W_adhesion = hist%F_HA*(hist%h_U - hist%h_A) - mat%F_H0*hist%h_U + W_tail
  end subroutine closed_form_work

  function outcome_name(outcome) result(s)
    integer, intent(in) :: outcome
    character(len=10) :: s
    select case (outcome)
    case (OUTCOME_REBOUND)
      s = 'rebound'
    case (OUTCOME_STICK)
      s = 'stick'
    case default
      s = 'unfinished'
    end select
  end function outcome_name

end module impact
