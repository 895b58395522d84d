! The material keys of a case file (docs/model.md section 1.1) and the conversions of the
! literature's keys (section 1.5): what the material module derives its constants from.
module material_params
  use mi_kinds, only: dp, pi
  use parameter_error, only: param_error_t, fail_detail, RULE_BOTH_GIVEN
  implicit none
  private
  public :: material_params_t, ADH_TOMAS, ADH_PLASTIC_CORE, DEFAULT_MASS, PULL_NONE, PULL_DMT, &
            PULL_JKR, PULL_TOMAS, refuse_if_replaced, tomas_modulus, surface_energy_of, &
            hamaker_of_surface_energy, pull_off_force

  ! The adhesion laws of docs/model.md section 3.1.
  integer, parameter :: ADH_TOMAS = 1, ADH_PLASTIC_CORE = 2
  ! How a surface energy gives F_H0 (docs/model.md section 1.5); NONE: adhesion_force is the input.
  integer, parameter :: PULL_NONE = 0, PULL_DMT = 1, PULL_JKR = 2, PULL_TOMAS = 3
  ! The particle's mass when neither mass nor density is given [kg].
  real(dp), parameter :: DEFAULT_MASS = 1.8e-15_dp

  ! The material keys of a case file, SI units (docs/model.md section 1.1). Body 1 is the
  ! particle; body 2 a plane (no radius2) or a sphere, fixed (no mass2, no density2) or free.
  type material_params_t
    real(dp) :: radius
    logical :: has_mass, has_density, has_radius2, has_mass2, has_density2
    real(dp) :: mass, density, radius2, mass2, density2   ! valid where has_* is true
    real(dp) :: young, poisson, substrate_young, substrate_poisson
    real(dp) :: a0, adhesion_force, hamaker
    logical :: elastic             ! no yield_strength: never yields
    real(dp) :: yield_strength     ! valid unless elastic
    real(dp) :: damping
    integer :: adhesion_law
    real(dp) :: tail_eps
    ! The literature's alternatives (docs/model.md section 1.5), each excluding the keys it sets.
    logical :: has_effective_modulus, has_surface_energy, has_work_of_adhesion
    real(dp) :: effective_modulus, surface_energy, work_of_adhesion   ! valid where has_* is true
    integer :: pull_off            ! PULL_NONE: no surface energy
    logical :: has_restitution
    real(dp) :: restitution        ! e in (0, 1]: sets alpha_d; valid if has_restitution
    logical :: hamaker_given       ! false: a surface energy sets hamaker
  end type material_params_t

contains

  ! ERR is set (the replacing key, RULE_BOTH_GIVEN) when KEY, given, is replaced by one of the
  ! literature's alternatives: effective_modulus replaces young, poisson, substrate_young and
  ! substrate_poisson; a surface energy replaces adhesion_force; restitution replaces damping.
  subroutine refuse_if_replaced(p, key, err)
    type(material_params_t), intent(in) :: p
    character(len=*), intent(in) :: key
    type(param_error_t), intent(inout) :: err
    if (err%failed) return
    select case (key)
    case ('young', 'poisson', 'substrate_young', 'substrate_poisson')
      if (p%has_effective_modulus) call fail_detail(err, 'effective_modulus', RULE_BOTH_GIVEN, key// &
        ': E_star = 2 effective_modulus replaces young, poisson, substrate_young and substrate_poisson', 0.0_dp)
    case ('adhesion_force')
      if (p%has_surface_energy) then
        call fail_detail(err, 'surface_energy', RULE_BOTH_GIVEN, &
                         key//': the pull_off rule sets adhesion_force from it', 0.0_dp)
      else if (p%has_work_of_adhesion) then
        call fail_detail(err, 'work_of_adhesion', RULE_BOTH_GIVEN, &
                         key//': the pull_off rule sets adhesion_force from it', 0.0_dp)
      end if
    case ('damping')
      if (p%has_restitution) call fail_detail(err, 'restitution', RULE_BOTH_GIVEN, &
                                              key//': it sets damping to the alpha_d of that COR', 0.0_dp)
    end select
  end subroutine refuse_if_replaced

  ! E_star (Tomas's, twice Johnson's): from effective_modulus or the moduli. Operation order
  ! as tomas_modulus in cpp/kernels/src/material.cpp, and so are the functions below.
  pure real(dp) function tomas_modulus(p)
    type(material_params_t), intent(in) :: p
    if (p%has_effective_modulus) then
      tomas_modulus = 2.0_dp*p%effective_modulus
    else
      tomas_modulus = 2.0_dp / ((1.0_dp - p%poisson*p%poisson)/p%young &
                                + (1.0_dp - p%substrate_poisson*p%substrate_poisson)/p%substrate_young)
    end if
  end function tomas_modulus

  ! gamma of a case giving surface_energy or work_of_adhesion (w / 2).
  pure real(dp) function surface_energy_of(p)
    type(material_params_t), intent(in) :: p
    if (p%has_surface_energy) then
      surface_energy_of = p%surface_energy
    else
      surface_energy_of = p%work_of_adhesion/2.0_dp
    end if
  end function surface_energy_of

  ! The Hamaker constant 24 pi a0^2 gamma that a surface energy implies.
  pure real(dp) function hamaker_of_surface_energy(gamma, a0)
    real(dp), intent(in) :: gamma, a0
    hamaker_of_surface_energy = 24.0_dp*pi*a0*a0*gamma
  end function hamaker_of_surface_energy

  ! F_H0 by the rule p%pull_off for the effective radius R; adhesion_force without one.
  pure real(dp) function pull_off_force(p, R)
    type(material_params_t), intent(in) :: p
    real(dp), intent(in) :: R
    real(dp) :: gamma, w
    pull_off_force = p%adhesion_force
    if (p%pull_off == PULL_NONE) return
    gamma = surface_energy_of(p)
    w = 2.0_dp*gamma
    if (p%has_work_of_adhesion) w = p%work_of_adhesion
    select case (p%pull_off)
    case (PULL_DMT)
      pull_off_force = 2.0_dp*pi*R*w
    case (PULL_JKR)
      pull_off_force = 1.5_dp*pi*R*w
    case (PULL_TOMAS)
      pull_off_force = hamaker_of_surface_energy(gamma, p%a0)*R/(6.0_dp*p%a0*p%a0)
    end select
  end function pull_off_force

end module material_params
