! The material keys of a case and the constants derived from them (docs/model.md section 1),
! computed once per case. Kernel layer: no input, no output.
module material
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_positive_inf
  use mi_kinds, only: dp, pi
  use parameter_error, only: param_error_t, fail_real, RULE_POSITIVE, RULE_NON_NEGATIVE, &
                             RULE_POISSON_RATIO, RULE_MICRO_RADIUS, RULE_TAIL_EPS_RANGE, &
                             RULE_KAPPA_TOMAS, RULE_KAPPA_PLASTIC_CORE, RULE_OVERLAP_TOO_LARGE
  implicit none
  private
  public :: material_params_t, material_t, validate_material, derive_material, &
            overlap_estimate, check_velocity, ADH_TOMAS, ADH_PLASTIC_CORE

  ! The adhesion laws of docs/model.md section 3.1.
  integer, parameter :: ADH_TOMAS = 1, ADH_PLASTIC_CORE = 2
  ! The model is for micro-particles (docs/model.md section 1.4).
  real(dp), parameter :: MAX_RADIUS = 1.0e-3_dp

  ! The material keys of a case file, SI units (docs/model.md section 1.1).
  type material_params_t
    real(dp) :: radius, mass, young, poisson, substrate_young, substrate_poisson
    real(dp) :: a0, adhesion_force, hamaker
    logical :: elastic             ! no yield_strength: never yields
    real(dp) :: yield_strength     ! valid unless elastic
    real(dp) :: damping
    integer :: adhesion_law
    real(dp) :: tail_eps
  end type material_params_t

  type material_t
    real(dp) :: R, m, a0, F_H0, p_f, alpha_d, tail_eps
    logical :: elastic
    integer :: adhesion_law
    real(dp) :: E_star        ! Tomas's effective modulus (twice Johnson's)
    real(dp) :: E_j           ! Johnson's modulus E_star / 2, used by the Hertz contact time
    real(dp) :: k_H           ! Hertz coefficient, F = k_H h^1.5
    real(dp) :: h_Y, F_Y      ! yield point; +inf for an elastic case
    real(dp) :: k_P           ! plastic stiffness pi R p_f (0 for an elastic case)
    real(dp) :: p_vdW, kappa_p, gamma
    real(dp) :: s_c           ! tail cut-off gap
    real(dp) :: damp_coef     ! alpha_d sqrt(m k_H)
  end type material_t

contains

  ! The rules of docs/model.md section 1.4 for the material keys, in their order; ERR holds
  ! the first one broken.
  subroutine validate_material(p, err)
    type(material_params_t), intent(in) :: p
    type(param_error_t), intent(inout) :: err
    call positive('radius', p%radius)
    if (.not. err%failed .and. .not. (p%radius <= MAX_RADIUS)) &
      call fail_real(err, 'radius', RULE_MICRO_RADIUS, p%radius)
    call positive('mass', p%mass)
    call positive('young', p%young)
    call poisson_ratio('poisson', p%poisson)
    call positive('substrate_young', p%substrate_young)
    call poisson_ratio('substrate_poisson', p%substrate_poisson)
    call positive('a0', p%a0)
    call non_negative('adhesion_force', p%adhesion_force)
    call non_negative('hamaker', p%hamaker)
    if (.not. p%elastic) call positive('yield_strength', p%yield_strength)
    call non_negative('damping', p%damping)
    if (.not. err%failed .and. .not. (p%tail_eps > 0.0_dp .and. p%tail_eps <= 1.0_dp)) &
      call fail_real(err, 'tail_eps', RULE_TAIL_EPS_RANGE, p%tail_eps)
  contains
    ! NaN fails every comparison, so every rule refuses it. Only the first failure counts.
    subroutine positive(key, x)
      character(len=*), intent(in) :: key
      real(dp), intent(in) :: x
      if (.not. err%failed .and. .not. (x > 0.0_dp .and. x <= huge(x))) &
        call fail_real(err, key, RULE_POSITIVE, x)
    end subroutine positive
    subroutine non_negative(key, x)
      character(len=*), intent(in) :: key
      real(dp), intent(in) :: x
      if (.not. err%failed .and. .not. (x >= 0.0_dp .and. x <= huge(x))) &
        call fail_real(err, key, RULE_NON_NEGATIVE, x)
    end subroutine non_negative
    subroutine poisson_ratio(key, x)
      character(len=*), intent(in) :: key
      real(dp), intent(in) :: x
      if (.not. err%failed .and. .not. (x > -1.0_dp .and. x < 0.5_dp)) &
        call fail_real(err, key, RULE_POISSON_RATIO, x)
    end subroutine poisson_ratio
  end subroutine validate_material

  ! The derived constants of docs/model.md section 1.2 for validated parameters P. ERR is set
  ! (key yield_strength) when the adhesion law is undefined for kappa_p.
  subroutine derive_material(p, mat, err)
    type(material_params_t), intent(in) :: p
    type(material_t), intent(out) :: mat
    type(param_error_t), intent(inout) :: err
    real(dp) :: x

    mat%R = p%radius
    mat%m = p%mass
    mat%a0 = p%a0
    mat%F_H0 = p%adhesion_force
    mat%alpha_d = p%damping
    mat%tail_eps = p%tail_eps
    mat%elastic = p%elastic
    mat%adhesion_law = p%adhesion_law

    mat%E_star = 2.0_dp / ((1.0_dp - p%poisson*p%poisson)/p%young &
                           + (1.0_dp - p%substrate_poisson*p%substrate_poisson)/p%substrate_young)
    mat%E_j = mat%E_star / 2.0_dp
    mat%k_H = (2.0_dp/3.0_dp) * mat%E_star * sqrt(mat%R)
    mat%p_vdW = p%hamaker / (6.0_dp*pi*mat%a0*mat%a0*mat%a0)
    mat%gamma = p%hamaker / (24.0_dp*pi*mat%a0*mat%a0)
    mat%s_c = mat%a0 * (1.0_dp/sqrt(mat%tail_eps) - 1.0_dp)
    mat%damp_coef = mat%alpha_d * sqrt(mat%m*mat%k_H)

    if (mat%elastic) then
      mat%p_f = 0.0_dp
      mat%h_Y = ieee_value(mat%h_Y, ieee_positive_inf)
      mat%F_Y = ieee_value(mat%F_Y, ieee_positive_inf)
      mat%k_P = 0.0_dp
      mat%kappa_p = 0.0_dp
      return
    end if
    mat%p_f = p%yield_strength
    x = pi*mat%p_f/mat%E_star
    mat%h_Y = mat%R * (x*x)
    mat%F_Y = mat%k_H * (mat%h_Y*sqrt(mat%h_Y))
    mat%k_P = pi*mat%R*mat%p_f
    mat%kappa_p = mat%p_vdW / mat%p_f

    ! The pull-off laws divide by kappa_A - kappa_p (kappa_A >= 2/3) or by 1 - kappa_p.
    if (mat%adhesion_law == ADH_TOMAS .and. .not. (mat%kappa_p < 2.0_dp/3.0_dp)) &
      call fail_real(err, 'yield_strength', RULE_KAPPA_TOMAS, mat%kappa_p)
    if (mat%adhesion_law == ADH_PLASTIC_CORE .and. .not. (mat%kappa_p < 1.0_dp)) &
      call fail_real(err, 'yield_strength', RULE_KAPPA_PLASTIC_CORE, mat%kappa_p)
  end subroutine derive_material

  ! Largest overlap an impact at V0 reaches, estimated without adhesion and damping: Hertz,
  ! and for a yielding case also the plastic branch (0.5 m v0^2 = 0.5 k_P h^2).
  real(dp) function overlap_estimate(mat, v0)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v0
    overlap_estimate = (5.0_dp*mat%m*v0*v0/(4.0_dp*mat%k_H))**0.4_dp
    if (.not. mat%elastic) overlap_estimate = max(overlap_estimate, v0*sqrt(mat%m/mat%k_P))
  end function overlap_estimate

  ! The contact model needs small overlaps, h << R: ERR is set when the estimated overlap of
  ! an impact at V0 exceeds R/2. KEY is the key or argument that set V0.
  subroutine check_velocity(mat, key, v0, err)
    type(material_t), intent(in) :: mat
    character(len=*), intent(in) :: key
    real(dp), intent(in) :: v0
    type(param_error_t), intent(inout) :: err
    real(dp) :: h
    h = overlap_estimate(mat, v0)
    if (.not. (h <= 0.5_dp*mat%R)) &
      call fail_real(err, key, RULE_OVERLAP_TOO_LARGE, v0, 0.5_dp*mat%R, h)
  end subroutine check_velocity

end module material
