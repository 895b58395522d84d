! One impact with the reference scheme (MODEL.md sections 4 and 5): fixed-step velocity
! Verlet, the outcome tests after every step, and the report with its energy budget.
module impact
  use mi_kinds, only: dp, i8
  use material, only: material_t
  use contact_law, only: history_t, initial_history, advance_history, contact_force
  implicit none
  private
  public :: report_t, time_step, simulate_impact, trace_sink
  public :: OUTCOME_REBOUND, OUTCOME_STICK, OUTCOME_UNFINISHED, outcome_name

  integer, parameter :: OUTCOME_REBOUND = 1, OUTCOME_STICK = 2, OUTCOME_UNFINISHED = 3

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

  ! dt = min(t_H / n_hertz, a0 / (n_gap v0)), t_H the Hertz contact duration (Johnson modulus).
  real(dp) function time_step(mat, v0)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v0
    real(dp) :: t_H
    t_H = 2.868_dp * ((mat%m*mat%m)/(mat%R*mat%E_j*mat%E_j*v0))**0.2_dp
    time_step = min(t_H/real(mat%n_hertz, dp), mat%a0/(real(mat%n_gap, dp)*v0))
  end function time_step

  subroutine simulate_impact(mat, v0, rep, sink)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v0
    type(report_t), intent(out) :: rep
    procedure(trace_sink), optional :: sink

    type(history_t) :: hist
    real(dp) :: dt, h, v, a, F, F_d, h_new, v_new, a_new, vstar, F_new, F_d_new, t
    real(dp) :: W_damping
    integer(i8) :: n
    integer :: branch
    logical :: moved_out

    dt = time_step(mat, v0)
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
      if (v < 0.0_dp .and. hist%h_A - h >= mat%s_c) then
        rep%outcome = OUTCOME_REBOUND
        exit
      end if
      if (n == mat%max_steps) exit
    end do

    rep%v0 = v0
    rep%dt = dt
    rep%hist = hist
    rep%steps = n
    rep%E_in = 0.5_dp*mat%m*v0*v0
    rep%W_damping = W_damping
    rep%E_out = 0.0_dp
    rep%W_contact = 0.0_dp
    rep%W_contact_closed_form = 0.0_dp
    rep%W_plastic = 0.0_dp
    rep%W_adhesion = 0.0_dp
    select case (rep%outcome)
    case (OUTCOME_REBOUND)
      rep%cor = -v/v0
      rep%E_out = 0.5_dp*mat%m*v*v
      rep%W_contact = (rep%E_in - rep%E_out) - W_damping
      call closed_form_work(mat, hist, rep%W_plastic, rep%W_adhesion)
      rep%W_contact_closed_form = rep%W_plastic + rep%W_adhesion
    case (OUTCOME_STICK)
      rep%cor = 0.0_dp
    case default
      rep%cor = 0.0_dp
    end select
  end subroutine simulate_impact

  ! Loop area of branches A, B and C for the reached history (MODEL.md section 4):
  ! W_plastic, the repulsion hysteresis, and W_adhesion, grown pull-off plus tail.
  subroutine closed_form_work(mat, hist, W_plastic, W_adhesion)
    type(material_t), intent(in) :: mat
    type(history_t), intent(in) :: hist
    real(dp), intent(out) :: W_plastic, W_adhesion
    real(dp) :: W_tail, W_rep, dh

    W_tail = hist%F_HA*mat%a0*mat%a0*(1.0_dp/mat%a0 - 1.0_dp/(mat%a0 + mat%s_c))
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
