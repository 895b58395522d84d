! The contact law F(h, v, history) of docs/model.md sections 2 and 3: branches A (virgin
! loading), B (unloading / elastic reloading), C (detachment tail), free flight, and Tsuji
! damping D. advance_history moves the history for a new overlap (branch A); contact_force
! then evaluates the force for that overlap from the advanced history without changing it.
! The small pure functions of the law (hertz_force, plastic_force, pull_off_force,
! unloading_end, tail_force, tsuji_damping) are the C++ kernels' of the same names.
module contact_law
  use mi_kinds, only: dp
  use material, only: material_t, ADH_TOMAS
  implicit none
  private
  public :: history_t, initial_history, advance_history, settle_pull_off, contact_force, is_free
  public :: hertz_force, plastic_force, pull_off_force, unloading_end, tail_force, tail_work, &
            tsuji_damping
  public :: BRANCH_FREE, BRANCH_A, BRANCH_B, BRANCH_C, branch_name

  integer, parameter :: BRANCH_FREE = 0, BRANCH_A = 1, BRANCH_B = 2, BRANCH_C = 3

  type history_t
    real(dp) :: h_U      ! largest overlap reached so far
    real(dp) :: F_U      ! repulsion at h_U
    real(dp) :: F_HA     ! current pull-off force
    real(dp) :: h_A      ! overlap where the unloading curve reaches -F_HA
    logical :: yielded   ! h_U > h_Y ever
    ! F_HA and h_A of a yielded load are computed when unloading starts, not at every loading
    ! step (branch A needs neither): true while they are not yet those of h_U.
    logical :: pull_off_pending = .false.
  end type history_t

contains

  function initial_history(mat) result(hist)
    type(material_t), intent(in) :: mat
    type(history_t) :: hist
    hist%h_U = 0.0_dp
    hist%F_U = 0.0_dp
    hist%F_HA = mat%F_H0
    hist%h_A = 0.0_dp
    hist%yielded = .false.
    hist%pull_off_pending = .false.
  end function initial_history

  ! Hertz: F = k_H d^1.5 for an elastic deformation d >= 0.
  pure real(dp) function hertz_force(k_H, d)
    real(dp), intent(in) :: k_H, d
    hertz_force = k_H*(d*sqrt(d))
  end function hertz_force

  ! Above yield, h > h_Y: F = pi R p_f (h - h_Y/3), continuous with Hertz at Y.
  pure real(dp) function plastic_force(mat, h)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: h
    plastic_force = mat%k_P*(h - mat%h_Y/3.0_dp)
  end function plastic_force

  ! F_HA after a yielded load up to (h_U, F_U): Tomas's linear law or the plastic-core law.
  pure real(dp) function pull_off_force(mat, h_U, F_U)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: h_U, F_U
    real(dp) :: kappa_A, kappa
    if (mat%adhesion_law == ADH_TOMAS) then
      kappa_A = 1.0_dp - mat%h_Y/(3.0_dp*h_U)
      kappa = mat%kappa_p / (kappa_A - mat%kappa_p)
      pull_off_force = mat%F_H0 + kappa*F_U
    else
      pull_off_force = mat%F_H0 + (mat%kappa_p/(1.0_dp - mat%kappa_p)) * (F_U - mat%F_Y)
    end if
  end function pull_off_force

  ! h_A, where the unloading curve through (h_U, F_U - F_H0) reaches -F_HA. May be negative
  ! just above yield (the curve reaches -F_HA in the gap): never clamped.
  pure real(dp) function unloading_end(mat, h_U, F_U, F_HA)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: h_U, F_U, F_HA
    unloading_end = h_U - (((F_U - mat%F_H0) + F_HA)/mat%k_H)**(2.0_dp/3.0_dp)
  end function unloading_end

  ! Branch C: F_c = -F_HA (a0 / (a0 + s))^2 for a gap s = h_A - h below the cut-off s_c.
  pure real(dp) function tail_force(mat, F_HA, s)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: F_HA, s
    real(dp) :: q
    q = mat%a0/(mat%a0 + s)
    tail_force = -F_HA*(q*q)
  end function tail_force

  ! Energy the tail takes from a particle leaving A: F_HA a0^2 (1/a0 - 1/(a0 + s_c)).
  pure real(dp) function tail_work(mat, F_HA)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: F_HA
    tail_work = F_HA*mat%a0*mat%a0*(1.0_dp/mat%a0 - 1.0_dp/(mat%a0 + mat%s_c))
  end function tail_work

  ! Branch D: F_d = alpha_d sqrt(m k_H) d^0.25 v*, with the sign of v*.
  pure real(dp) function tsuji_damping(mat, d, vstar)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: d, vstar
    tsuji_damping = mat%damp_coef*sqrt(sqrt(d))*vstar
  end function tsuji_damping

  ! True once the gap has passed the tail cut-off: s = h_A - h >= s_c (no force acts).
  pure logical function is_free(mat, h, hist)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: h
    type(history_t), intent(in) :: hist
    is_free = (hist%h_A - h >= mat%s_c)
  end function is_free

  ! Branch A moves the history: a new largest overlap and its repulsion; the pull-off after it
  ! is computed once, when unloading starts (it depends on h_U and F_U only).
  subroutine advance_history(mat, h, hist)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: h
    type(history_t), intent(inout) :: hist

    if (.not. (h >= hist%h_U)) then
      call settle_pull_off(mat, hist)
      return
    end if
    hist%h_U = h
    if (mat%elastic .or. h <= mat%h_Y) then
      hist%F_U = hertz_force(mat%k_H, h)
    else
      hist%F_U = plastic_force(mat, h)
      hist%yielded = .true.
    end if
    if (.not. hist%yielded) then
      hist%F_HA = mat%F_H0
      hist%h_A = 0.0_dp
      return
    end if
    hist%pull_off_pending = .true.
  end subroutine advance_history

  ! F_HA and h_A of the load, if still pending: for unloading, a report or a copy.
  subroutine settle_pull_off(mat, hist)
    type(material_t), intent(in) :: mat
    type(history_t), intent(inout) :: hist
    if (.not. hist%pull_off_pending) return
    hist%F_HA = pull_off_force(mat, hist%h_U, hist%F_U)
    hist%h_A = unloading_end(mat, hist%h_U, hist%F_U, hist%F_HA)
    hist%pull_off_pending = .false.
  end subroutine settle_pull_off

  ! Force on the particle at overlap H with velocity VSTAR for the (advanced) history:
  ! F = F_c + F_d, positive = repulsive, branches in the order A, B, C, free. BRANCH tells
  ! which branch applied.
  subroutine contact_force(mat, h, vstar, hist, F, F_d, branch)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: h, vstar
    type(history_t), intent(in) :: hist
    real(dp), intent(out) :: F, F_d
    integer, intent(out) :: branch
    real(dp) :: F_c, d, s

    d = 0.0_dp
    if (h >= hist%h_U) then
      branch = BRANCH_A
      F_c = hist%F_U - mat%F_H0
      d = h
    else if (h > hist%h_A) then
      branch = BRANCH_B
      d = h - hist%h_A
      F_c = hertz_force(mat%k_H, d) - hist%F_HA
    else
      s = hist%h_A - h
      if (s < mat%s_c) then
        branch = BRANCH_C
        F_c = tail_force(mat, hist%F_HA, s)
      else
        branch = BRANCH_FREE
        F_c = 0.0_dp
      end if
    end if
    if (branch == BRANCH_A .or. branch == BRANCH_B) then
      F_d = tsuji_damping(mat, d, vstar)
    else
      F_d = 0.0_dp
    end if
    F = F_c + F_d
  end subroutine contact_force

  function branch_name(branch) result(s)
    integer, intent(in) :: branch
    character(len=4) :: s
    select case (branch)
    case (BRANCH_A)
      s = 'A'
    case (BRANCH_B)
      s = 'B'
    case (BRANCH_C)
      s = 'C'
    case default
      s = 'free'
    end select
  end function branch_name

end module contact_law
