! The material keys of a case and the constants derived from them (docs/model.md section 1),
! computed once per case. Kernel layer: no input, no output.
module material
  use mi_kinds, only: dp, pi, i8
  use restitution, only: hertz_tsuji_cor, damping_for_restitution
  use material_params, only: material_params_t, ADH_TOMAS, ADH_PLASTIC_CORE, DEFAULT_MASS, PULL_NONE, &
                             PULL_DMT, PULL_JKR, PULL_TOMAS, refuse_if_replaced, tomas_modulus, &
                             surface_energy_of, hamaker_of_surface_energy, pull_off_force
  use parameter_error, only: param_error_t, fail_real, fail_detail, RULE_POSITIVE, &
                             RULE_NON_NEGATIVE, RULE_POISSON_RATIO, RULE_MICRO_RADIUS, &
                             RULE_TAIL_EPS_RANGE, RULE_KAPPA_TOMAS, RULE_KAPPA_PLASTIC_CORE, &
                             RULE_OVERLAP_TOO_LARGE, RULE_BOUND, RULE_IMPLIED_DENSITY, &
                             RULE_BOTH_GIVEN, RULE_NEEDS_KEY, RULE_ADHESION_OVERLAP, RULE_AT_LEAST
  implicit none
  private
  public :: material_params_t, material_t, validate_material, derive_material, &
            particle_mass, sphere_volume, overlap_estimate, check_velocity, &
            ADH_TOMAS, ADH_PLASTIC_CORE, DEFAULT_MASS, PULL_NONE, PULL_DMT, PULL_JKR, &
            PULL_TOMAS, refuse_if_replaced

  ! The valid ranges of docs/model.md section 1.4 beyond "finite and > 0"; the words are the
  ! C++'s too (cpp/kernels/src/material.cpp).
  real(dp), parameter :: MAX_RADIUS = 1.0e-3_dp, MIN_RADIUS = 1.0e-9_dp, MAX_RADIUS2 = 1.0_dp
  real(dp), parameter :: MIN_DENSITY = 1.0_dp, MAX_DENSITY = 1.0e5_dp
  real(dp), parameter :: MIN_YOUNG = 1.0e3_dp, MAX_YOUNG = 1.0e13_dp
  real(dp), parameter :: MIN_A0 = 1.0e-11_dp, MAX_A0 = 1.0e-8_dp, MAX_HAMAKER = 1.0e-17_dp
  real(dp), parameter :: MAX_YIELD = 1.0e12_dp, MAX_DAMPING = 2.0_dp, MIN_TAIL_EPS = 1.0e-4_dp
  real(dp), parameter :: MAX_SURFACE_ENERGY = 10.0_dp, MAX_WORK_OF_ADHESION = 20.0_dp
  character(len=*), parameter :: &
    TEXT_RADIUS_MIN = 'must be >= 1e-9 m: below a nanometre the continuum contact model does not hold', &
    TEXT_RADIUS2_MAX = 'must be <= 1 m: for a larger body give no radius2 (a plane)', &
    TEXT_DENSITY_MIN = 'must be >= 1 kg/m^3: lighter than any solid', &
    TEXT_DENSITY_MAX = 'must be <= 1e5 kg/m^3: denser than any solid', &
    TEXT_YOUNG_MIN = 'must be >= 1e3 Pa: softer than any solid', &
    TEXT_YOUNG_MAX = 'must be <= 1e13 Pa: stiffer than any solid (diamond: 1.2e12 Pa)', &
    TEXT_A0_MIN = 'must be >= 1e-11 m: a0 is an atomic distance (about 0.2 to 0.4 nm)', &
    TEXT_A0_MAX = 'must be <= 1e-8 m: a0 is an atomic distance (about 0.2 to 0.4 nm)', &
    TEXT_HAMAKER_MAX = 'must be <= 1e-17 J: Hamaker constants of solids are 1e-21 to 1e-18 J', &
    TEXT_YIELD_MAX = 'must be <= 1e12 Pa: stronger than any solid', &
    TEXT_DAMPING_MAX = 'must be <= 2: with stronger Tsuji damping the contact does not end '// &
                       '(docs/model.md section 3.4)', &
    TEXT_SURFACE_ENERGY_MAX = 'must be <= 10 J/m^2: surface energies of solids are 0.01 to 5 J/m^2', &
    TEXT_WORK_OF_ADHESION_MAX = 'must be <= 20 J/m^2: twice the surface energy of a solid (0.01 to 5 J/m^2)', &
    TEXT_RESTITUTION_MIN = 'the COR of damping = 2: a smaller one needs a damping beyond its valid '// &
                           'range (docs/model.md section 3.4)', &
    TEXT_IMPLIED_HAMAKER = 'implies hamaker = 24 pi a0^2 gamma > 1e-17 J, beyond the Hamaker constants '// &
                           'of solids (give hamaker)', &
    TEXT_TAIL_EPS_MIN = 'must be >= 1e-4: a tail reaching beyond 99 a0 has no physical basis '// &
                        'and costs n_gap steps per a0'


  type material_t
    real(dp) :: R, m          ! effective radius and mass of the contact (docs/model.md section 7)
    real(dp) :: a0, F_H0, p_f, alpha_d, tail_eps
    logical :: elastic        ! never yields (h_Y, F_Y, k_P, kappa_p unused)
    integer :: adhesion_law
    real(dp) :: E_star        ! Tomas's effective modulus (twice Johnson's)
    real(dp) :: E_j           ! Johnson's modulus E_star / 2, used by the Hertz contact time
    real(dp) :: k_H           ! Hertz coefficient, F = k_H h^1.5
    real(dp) :: h_Y, F_Y      ! yield point; 0 for an elastic case, which tests elastic
    real(dp) :: k_P           ! plastic stiffness pi R p_f (0 for an elastic case)
    real(dp) :: p_vdW, kappa_p, gamma
    real(dp) :: s_c           ! tail cut-off gap
    real(dp) :: damp_coef     ! alpha_d sqrt(m k_H)
    real(dp) :: h_eq          ! overlap where adhesion and Hertz balance, (F_H0/k_H)^(2/3)
    real(dp) :: v_adh         ! the speed adhesion alone gives: sqrt(1.2 F_H0 h_eq / m)
  end type material_t

contains

  ! (4/3) pi R^3.
  pure real(dp) function sphere_volume(R)
    real(dp), intent(in) :: R
    sphere_volume = (4.0_dp/3.0_dp)*pi*(R*R*R)
  end function sphere_volume

  ! m1: mass, else density times the particle's volume, else the default mass.
  pure real(dp) function particle_mass(p)
    type(material_params_t), intent(in) :: p
    if (p%has_mass) then
      particle_mass = p%mass
    else if (p%has_density) then
      particle_mass = p%density*sphere_volume(p%radius)
    else
      particle_mass = DEFAULT_MASS
    end if
  end function particle_mass

  ! The rules of docs/model.md section 1.4 for the material keys, in their order (the same as
  ! validate_material in cpp/kernels/src/material.cpp); ERR holds the first one broken.
  subroutine validate_material(p, err)
    type(material_params_t), intent(in) :: p
    type(param_error_t), intent(inout) :: err
    call validate_bodies(p, err)
    call validate_modulus('young', p%young)
    call poisson_ratio('poisson', p%poisson)
    call validate_modulus('substrate_young', p%substrate_young)
    call poisson_ratio('substrate_poisson', p%substrate_poisson)
    call positive(err, 'a0', p%a0)
    call at_least(err, 'a0', p%a0, MIN_A0, TEXT_A0_MIN)
    call at_most(err, 'a0', p%a0, MAX_A0, TEXT_A0_MAX)
    call non_negative('adhesion_force', p%adhesion_force)
    call non_negative('hamaker', p%hamaker)
    call at_most(err, 'hamaker', p%hamaker, MAX_HAMAKER, TEXT_HAMAKER_MAX)
    if (.not. p%elastic) then
      call positive(err, 'yield_strength', p%yield_strength)
      call at_most(err, 'yield_strength', p%yield_strength, MAX_YIELD, TEXT_YIELD_MAX)
    end if
    call non_negative('damping', p%damping)
    call at_most(err, 'damping', p%damping, MAX_DAMPING, TEXT_DAMPING_MAX)
    if (.not. err%failed .and. .not. (p%tail_eps > 0.0_dp .and. p%tail_eps <= 1.0_dp)) &
      call fail_real(err, 'tail_eps', RULE_TAIL_EPS_RANGE, p%tail_eps)
    call at_least(err, 'tail_eps', p%tail_eps, MIN_TAIL_EPS, TEXT_TAIL_EPS_MIN)
    call validate_literature_keys(p, err)
    if (p%has_restitution) then
      ! e in (0, 1] (the words of tail_eps's range), not below the COR of the largest damping.
      if (.not. err%failed .and. .not. (p%restitution > 0.0_dp .and. p%restitution <= 1.0_dp)) &
        call fail_real(err, 'restitution', RULE_TAIL_EPS_RANGE, p%restitution)
      if (.not. err%failed .and. .not. (p%restitution >= hertz_tsuji_cor(MAX_DAMPING))) &
        call fail_detail(err, 'restitution', RULE_AT_LEAST, TEXT_RESTITUTION_MIN, p%restitution, &
                         limit=hertz_tsuji_cor(MAX_DAMPING))
    end if
  contains
    subroutine validate_modulus(key, E)
      character(len=*), intent(in) :: key
      real(dp), intent(in) :: E
      call positive(err, key, E)
      call at_least(err, key, E, MIN_YOUNG, TEXT_YOUNG_MIN)
      call at_most(err, key, E, MAX_YOUNG, TEXT_YOUNG_MAX)
    end subroutine validate_modulus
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

  ! The literature's alternatives (docs/model.md section 1.5), after the keys they set; the
  ! same rules in the same order as validate_literature_keys in cpp/kernels/src/material.cpp.
  subroutine validate_literature_keys(p, err)
    type(material_params_t), intent(in) :: p
    type(param_error_t), intent(inout) :: err
    character(len=:), allocatable :: energy_key
    real(dp) :: value
    if (p%has_effective_modulus) then
      call positive(err, 'effective_modulus', p%effective_modulus)
      call at_least(err, 'effective_modulus', p%effective_modulus, MIN_YOUNG, TEXT_YOUNG_MIN)
      call at_most(err, 'effective_modulus', p%effective_modulus, MAX_YOUNG, TEXT_YOUNG_MAX)
    end if
    if (p%has_surface_energy) then
      call non_negative(err, 'surface_energy', p%surface_energy)
      call at_most(err, 'surface_energy', p%surface_energy, MAX_SURFACE_ENERGY, TEXT_SURFACE_ENERGY_MAX)
    end if
    if (p%has_work_of_adhesion) then
      if (p%has_surface_energy .and. .not. err%failed) &
        call fail_detail(err, 'work_of_adhesion', RULE_BOTH_GIVEN, 'surface_energy: w = 2 gamma', &
                         p%work_of_adhesion)
      call non_negative(err, 'work_of_adhesion', p%work_of_adhesion)
      call at_most(err, 'work_of_adhesion', p%work_of_adhesion, MAX_WORK_OF_ADHESION, &
                   TEXT_WORK_OF_ADHESION_MAX)
    end if
    if (err%failed) return
    if (p%pull_off /= PULL_NONE .and. .not. (p%has_surface_energy .or. p%has_work_of_adhesion)) &
      call fail_detail(err, 'pull_off', RULE_NEEDS_KEY, 'surface_energy or work_of_adhesion', 0.0_dp)
    if (err%failed .or. .not. (p%has_surface_energy .or. p%has_work_of_adhesion)) return
    energy_key = 'work_of_adhesion'
    value = p%work_of_adhesion
    if (p%has_surface_energy) then
      energy_key = 'surface_energy'
      value = p%surface_energy
    end if
    if (p%pull_off == PULL_NONE) then
      call fail_detail(err, energy_key, RULE_NEEDS_KEY, 'pull_off ("dmt", "jkr" or "tomas")', value)
    else if (.not. p%hamaker_given .and. &
             .not. (hamaker_of_surface_energy(surface_energy_of(p), p%a0) <= MAX_HAMAKER)) then
      call fail_detail(err, energy_key, RULE_BOUND, TEXT_IMPLIED_HAMAKER, value)
    end if
  end subroutine validate_literature_keys


  ! Finite and >= 0.
  subroutine non_negative(err, key, x)
    type(param_error_t), intent(inout) :: err
    character(len=*), intent(in) :: key
    real(dp), intent(in) :: x
    if (.not. err%failed .and. .not. (x >= 0.0_dp .and. x <= huge(x))) &
      call fail_real(err, key, RULE_NON_NEGATIVE, x)
  end subroutine non_negative


  ! The two bodies: radii, masses or densities (not both), a density only with a radius.
  subroutine validate_bodies(p, err)
    type(material_params_t), intent(in) :: p
    type(param_error_t), intent(inout) :: err
    call positive(err, 'radius', p%radius)
    call at_least(err, 'radius', p%radius, MIN_RADIUS, TEXT_RADIUS_MIN)
    if (.not. err%failed .and. .not. (p%radius <= MAX_RADIUS)) &
      call fail_real(err, 'radius', RULE_MICRO_RADIUS, p%radius)
    call validate_body_mass('mass', p%has_mass, p%mass, 'density', p%has_density, p%density, &
                            .true., p%radius, err)
    if (.not. p%has_mass .and. .not. p%has_density) &
      call solid_density(err, 'mass', DEFAULT_MASS, p%radius)
    if (p%has_radius2) then
      call positive(err, 'radius2', p%radius2)
      call at_least(err, 'radius2', p%radius2, MIN_RADIUS, TEXT_RADIUS_MIN)
      call at_most(err, 'radius2', p%radius2, MAX_RADIUS2, TEXT_RADIUS2_MAX)
    end if
    call validate_body_mass('mass2', p%has_mass2, p%mass2, 'density2', p%has_density2, &
                            p%density2, p%has_radius2, p%radius2, err)
  end subroutine validate_bodies

  ! mass or density (not both) of a sphere of RADIUS (HAS_RADIUS false: a plane).
  subroutine validate_body_mass(mass_key, has_mass, mass, density_key, has_density, density, &
                                has_radius, radius, err)
    character(len=*), intent(in) :: mass_key, density_key
    logical, intent(in) :: has_mass, has_density, has_radius
    real(dp), intent(in) :: mass, density, radius
    type(param_error_t), intent(inout) :: err
    if (has_mass) call positive(err, mass_key, mass)
    if (.not. has_density) then
      if (has_mass .and. has_radius) call solid_density(err, mass_key, mass, radius)
      return
    end if
    call positive(err, density_key, density)
    if (err%failed) return
    if (has_mass) then
      call fail_detail(err, density_key, RULE_BOTH_GIVEN, mass_key, density)
    else if (.not. has_radius) then
      call fail_detail(err, density_key, RULE_NEEDS_KEY, 'radius2', density)
    end if
    call at_least(err, density_key, density, MIN_DENSITY, TEXT_DENSITY_MIN)
    call at_most(err, density_key, density, MAX_DENSITY, TEXT_DENSITY_MAX)
  end subroutine validate_body_mass

  ! A mass must be that of a solid sphere of the given radius.
  subroutine solid_density(err, key, mass, radius)
    type(param_error_t), intent(inout) :: err
    character(len=*), intent(in) :: key
    real(dp), intent(in) :: mass, radius
    real(dp) :: density
    if (err%failed) return
    density = mass/sphere_volume(radius)
    if (.not. (density >= MIN_DENSITY .and. density <= MAX_DENSITY)) &
      call fail_real(err, key, RULE_IMPLIED_DENSITY, mass, radius, density)
  end subroutine solid_density

  ! Finite and > 0 (NaN fails every comparison, so it is caught too). Only the first failure
  ! counts, here and below.
  subroutine positive(err, key, x)
    type(param_error_t), intent(inout) :: err
    character(len=*), intent(in) :: key
    real(dp), intent(in) :: x
    if (.not. err%failed .and. .not. (x > 0.0_dp .and. x <= huge(x))) &
      call fail_real(err, key, RULE_POSITIVE, x)
  end subroutine positive

  subroutine at_least(err, key, x, lowest, text)
    type(param_error_t), intent(inout) :: err
    character(len=*), intent(in) :: key, text
    real(dp), intent(in) :: x, lowest
    if (.not. err%failed .and. .not. (x >= lowest)) call fail_detail(err, key, RULE_BOUND, text, x)
  end subroutine at_least

  subroutine at_most(err, key, x, highest, text)
    type(param_error_t), intent(inout) :: err
    character(len=*), intent(in) :: key, text
    real(dp), intent(in) :: x, highest
    if (.not. err%failed .and. .not. (x <= highest)) call fail_detail(err, key, RULE_BOUND, text, x)
  end subroutine at_most

  ! The derived constants of docs/model.md section 1.2 for validated parameters P. ERR is set
  ! when the adhesion law is undefined for kappa_p (key yield_strength) or adhesion alone would
  ! press the contact in beyond R/2 (key adhesion_force). A plane and a fixed body are branches,
  ! not the formulas with infinities, so that the paper's numbers keep their bits.
  subroutine derive_material(p, mat, err)
    type(material_params_t), intent(in) :: p
    type(material_t), intent(out) :: mat
    type(param_error_t), intent(inout) :: err
    real(dp) :: m1, m2, hamaker

    m1 = particle_mass(p)
    mat%R = p%radius
    if (p%has_radius2) mat%R = (p%radius*p%radius2)/(p%radius + p%radius2)
    mat%m = m1
    if (p%has_mass2 .or. (p%has_density2 .and. p%has_radius2)) then
      m2 = p%mass2
      if (.not. p%has_mass2) m2 = p%density2*sphere_volume(p%radius2)
      mat%m = (m1*m2)/(m1 + m2)
    end if
    mat%a0 = p%a0
    mat%F_H0 = pull_off_force(p, mat%R)
    mat%alpha_d = p%damping
    if (p%has_restitution) mat%alpha_d = damping_for_restitution(p%restitution)
    mat%tail_eps = p%tail_eps
    mat%elastic = p%elastic
    mat%adhesion_law = p%adhesion_law

    mat%E_star = tomas_modulus(p)
    mat%E_j = mat%E_star / 2.0_dp
    mat%k_H = (2.0_dp/3.0_dp) * mat%E_star * sqrt(mat%R)
    hamaker = p%hamaker
    if ((p%has_surface_energy .or. p%has_work_of_adhesion) .and. .not. p%hamaker_given) &
      hamaker = hamaker_of_surface_energy(surface_energy_of(p), p%a0)
    mat%p_vdW = hamaker / (6.0_dp*pi*mat%a0*mat%a0*mat%a0)
    mat%gamma = hamaker / (24.0_dp*pi*mat%a0*mat%a0)
    mat%s_c = mat%a0 * (1.0_dp/sqrt(mat%tail_eps) - 1.0_dp)
    mat%damp_coef = mat%alpha_d * sqrt(mat%m*mat%k_H)
    mat%h_eq = (mat%F_H0/mat%k_H)**(2.0_dp/3.0_dp)
    mat%v_adh = 0.0_dp
    if (mat%F_H0 > 0.0_dp) mat%v_adh = sqrt(1.2_dp*mat%F_H0*mat%h_eq/mat%m)
    if (.not. (mat%h_eq <= 0.5_dp*mat%R)) &
      call fail_real(err, 'adhesion_force', RULE_ADHESION_OVERLAP, mat%F_H0, 0.5_dp*mat%R, mat%h_eq)
    call derive_plastic(p, mat, err)
  end subroutine derive_material

  ! The yield point and Tomas's constants; nothing for an elastic case (they stay 0, unused).
  subroutine derive_plastic(p, mat, err)
    type(material_params_t), intent(in) :: p
    type(material_t), intent(inout) :: mat
    type(param_error_t), intent(inout) :: err
    real(dp) :: x
    mat%p_f = 0.0_dp
    mat%h_Y = 0.0_dp
    mat%F_Y = 0.0_dp
    mat%k_P = 0.0_dp
    mat%kappa_p = 0.0_dp
    if (mat%elastic .or. err%failed) return
    mat%p_f = p%yield_strength
    x = pi*mat%p_f/mat%E_star
    mat%h_Y = mat%R * (x*x)
    mat%F_Y = mat%k_H * (mat%h_Y*sqrt(mat%h_Y))
    mat%k_P = pi*mat%R*mat%p_f
    mat%kappa_p = mat%p_vdW / mat%p_f
    ! The pull-off laws divide by kappa_A - kappa_p (kappa_A >= 2/3) or by 1 - kappa_p.
    if (mat%adhesion_law == ADH_TOMAS .and. .not. (mat%kappa_p < 2.0_dp/3.0_dp)) &
      call refuse_kappa(p, mat, RULE_KAPPA_TOMAS, 2.0_dp/3.0_dp, err)
    if (mat%adhesion_law == ADH_PLASTIC_CORE .and. .not. (mat%kappa_p < 1.0_dp)) &
      call refuse_kappa(p, mat, RULE_KAPPA_PLASTIC_CORE, 1.0_dp, err)
  end subroutine derive_plastic

  ! Tomas's law is undefined at this kappa_p: ERR says what would define it, each change alone
  ! (docs/model.md section 1.4), as refuse_kappa in cpp/kernels/src/material.cpp: yield_strength
  ! above p_vdW / KAPPA_MAX (if in its range), C_H below KAPPA_MAX p_f 6 pi a0^3 as hamaker or
  ! as the surface energy that set it, or "plastic-core" where kappa_p < 1.
  subroutine refuse_kappa(p, mat, rule, kappa_max, err)
    type(material_params_t), intent(in) :: p
    type(material_t), intent(in) :: mat
    integer, intent(in) :: rule
    real(dp), intent(in) :: kappa_max
    type(param_error_t), intent(inout) :: err
    real(dp) :: p_f_min, below
    p_f_min = mat%p_vdW / kappa_max
    if (.not. (p_f_min <= MAX_YIELD)) p_f_min = 0.0_dp
    below = kappa_max * mat%p_f * (6.0_dp*pi*mat%a0*mat%a0*mat%a0)
    call fail_real(err, 'yield_strength', rule, mat%kappa_p, p_f_min, below)
    err%detail = 'hamaker'
    if ((p%has_surface_energy .or. p%has_work_of_adhesion) .and. .not. p%hamaker_given) then
      err%estimate = below / (24.0_dp*pi*mat%a0*mat%a0)
      err%detail = merge('surface_energy  ', 'work_of_adhesion', p%has_surface_energy)
      if (p%has_work_of_adhesion) err%estimate = 2.0_dp*err%estimate
    end if
    err%count = merge(1_i8, 0_i8, rule == RULE_KAPPA_TOMAS .and. mat%kappa_p < 1.0_dp)
  end subroutine refuse_kappa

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
