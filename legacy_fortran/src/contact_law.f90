! The contact law F(h, v, history) of MODEL.md section 3: branches A (virgin loading),
! B (unloading / elastic reloading), C (detachment tail), free flight, and Tsuji damping D.
! advance_history moves the history for a new overlap (branch A); contact_force then
! evaluates the force for that overlap from the advanced history without changing it.
module contact_law
  use mi_kinds, only: dp
  use material, only: material_t
  use case_input, only: ADH_TOMAS
  implicit none
  private
  public :: history_t, initial_history, advance_history, contact_force
  public :: BRANCH_FREE, BRANCH_A, BRANCH_B, BRANCH_C, branch_name

  integer, parameter :: BRANCH_FREE = 0, BRANCH_A = 1, BRANCH_B = 2, BRANCH_C = 3

  type history_t
    real(dp) :: h_U      ! largest overlap reached so far
    real(dp) :: F_U      ! repulsion at h_U
    real(dp) :: F_HA     ! current pull-off force
    real(dp) :: h_A      ! overlap where the unloading curve reaches -F_HA
    logical :: yielded   ! h_U > h_Y ever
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
  end function initial_history

  ! Branch A moves the history: a new largest overlap, its repulsion and the pull-off after it.
  subroutine advance_history(mat, h, hist)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: h
    type(history_t), intent(inout) :: hist
    real(dp) :: F_rep, kappa_A, kappa

    if (.not. (h >= hist%h_U)) return
    hist%h_U = h
    if (h <= mat%h_Y) then
      F_rep = mat%k_H * (h*sqrt(h))
    else
      F_rep = mat%k_P * (h - mat%h_Y/3.0_dp)
      hist%yielded = .true.
    end if
    hist%F_U = F_rep
    if (.not. hist%yielded) then
      hist%F_HA = mat%F_H0
      hist%h_A = 0.0_dp
      return
    end if
    if (mat%adhesion_law == ADH_TOMAS) then
      kappa_A = 1.0_dp - mat%h_Y/(3.0_dp*hist%h_U)
      kappa = mat%kappa_p / (kappa_A - mat%kappa_p)
      hist%F_HA = mat%F_H0 + kappa*hist%F_U
    else
      hist%F_HA = mat%F_H0 + (mat%kappa_p/(1.0_dp - mat%kappa_p)) * (hist%F_U - mat%F_Y)
    end if
    ! May be negative just above yield: the unloading curve reaches -F_HA in the gap.
    hist%h_A = hist%h_U - (((hist%F_U - mat%F_H0) + hist%F_HA)/mat%k_H)**(2.0_dp/3.0_dp)
  end subroutine advance_history

  ! Force on the particle at overlap H with velocity VSTAR for the (advanced) history:
  ! F = F_c + F_d, positive = repulsive. BRANCH tells which branch applied.
  subroutine contact_force(mat, h, vstar, hist, F, F_d, branch)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: h, vstar
    type(history_t), intent(in) :: hist
    real(dp), intent(out) :: F, F_d
    integer, intent(out) :: branch
    real(dp) :: F_c, d, s, q

    d = 0.0_dp
    if (h >= hist%h_U) then
      branch = BRANCH_A
      F_c = hist%F_U - mat%F_H0
      d = h
    else if (h > hist%h_A) then
      branch = BRANCH_B
      d = h - hist%h_A
      F_c = mat%k_H*(d*sqrt(d)) - hist%F_HA
    else
      s = hist%h_A - h
      if (s < mat%s_c) then
        branch = BRANCH_C
        q = mat%a0/(mat%a0 + s)
        F_c = -hist%F_HA*(q*q)
      else
        branch = BRANCH_FREE
        F_c = 0.0_dp
      end if
    end if
    if (branch == BRANCH_A .or. branch == BRANCH_B) then
      F_d = mat%damp_coef*sqrt(sqrt(d))*vstar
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
