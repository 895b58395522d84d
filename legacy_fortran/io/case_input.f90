! Case input: the namelist deck &case (docs/model.md section 1.1), made from a case file by
! `microimpact deck` (section 1.3), read into a case_t and checked by the core's rules
! (validate_case). The namelist's names are module variables, so that the defaults, the read
! and the copy into the case are three short steps.
module case_input
  use mi_kinds, only: dp, i8
  use material, only: ADH_TOMAS, ADH_PLASTIC_CORE
  use case_data, only: case_t, validate_case
  use parameter_error, only: param_error_t
  use messages, only: error_text
  implicit none
  private
  public :: read_case

  ! Marks a name the deck did not set (for the defaults that depend on other names).
  real(dp), parameter :: ABSENT = -huge(1.0_dp)

  real(dp) :: radius, mass, density, radius2, mass2, density2
  real(dp) :: young, poisson, substrate_young, substrate_poisson
  real(dp) :: a0, adhesion_force, hamaker, yield_strength, damping, tail_eps
  real(dp) :: v_min, v_max, v0
  integer(i8) :: n_hertz, n_gap, max_steps, n_points
  character(len=64) :: adhesion_law
  namelist /case/ radius, mass, density, radius2, mass2, density2, young, poisson, &
                  substrate_young, substrate_poisson, a0, adhesion_force, hamaker, &
                  yield_strength, damping, adhesion_law, tail_eps, n_hertz, n_gap, max_steps, &
                  v_min, v_max, n_points, v0

contains

  ! Read and validate the deck PATH. On failure OK is false and MSG holds a one-line reason
  ! naming the parameter.
  subroutine read_case(path, c, ok, msg)
    character(len=*), intent(in) :: path
    type(case_t), intent(out) :: c
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    type(param_error_t) :: err

    call set_defaults()
    call read_deck(path, ok, msg)
    if (.not. ok) return
    ok = .false.
    call to_case(c)
    select case (trim(adhesion_law))
    case ('tomas')
      c%material%adhesion_law = ADH_TOMAS
    case ('plastic-core')
      c%material%adhesion_law = ADH_PLASTIC_CORE
    case default
      msg = trim(path)//': adhesion_law: unknown value "'//trim(adhesion_law)// &
            '" (expected "tomas" or "plastic-core")'
      return
    end select
    call validate_case(c, err)
    if (err%failed) then
      msg = error_text(path, err)
      return
    end if
    ok = .true.
    msg = ''
  end subroutine read_case

  subroutine set_defaults()
    radius = 0.6e-6_dp
    mass = ABSENT
    density = ABSENT
    radius2 = ABSENT
    mass2 = ABSENT
    density2 = ABSENT
    young = 75.0e9_dp
    poisson = 0.17_dp
    substrate_young = ABSENT
    substrate_poisson = ABSENT
    a0 = 0.336e-9_dp
    adhesion_force = 5.0e-9_dp
    hamaker = 3.216e-20_dp
    yield_strength = ABSENT
    damping = 0.0_dp
    adhesion_law = 'tomas'
    tail_eps = 0.01_dp
    n_hertz = 2000_i8
    n_gap = 20_i8
    max_steps = 100000000_i8
    v_min = 0.01_dp
    v_max = 50.0_dp
    n_points = 120_i8
    v0 = ABSENT
  end subroutine set_defaults

  subroutine read_deck(path, ok, msg)
    character(len=*), intent(in) :: path
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    integer :: u, ios
    character(len=256) :: iom
    ok = .false.
    iom = ''
    open(newunit=u, file=path, status='old', action='read', iostat=ios, iomsg=iom)
    if (ios /= 0) then
      msg = trim(path)//': cannot open: '//trim(iom)
      return
    end if
    read(u, nml=case, iostat=ios, iomsg=iom)
    close(u)
    if (ios /= 0) then
      msg = trim(path)//': cannot read namelist &case: '//trim(iom)
      return
    end if
    ok = .true.
    msg = ''
  end subroutine read_deck

  ! The namelist's values into C. The substrate defaults to the particle, also when the
  ! particle's values are overridden.
  subroutine to_case(c)
    type(case_t), intent(out) :: c
    c%material%radius = radius
    call optional_value(mass, c%material%has_mass, c%material%mass)
    call optional_value(density, c%material%has_density, c%material%density)
    call optional_value(radius2, c%material%has_radius2, c%material%radius2)
    call optional_value(mass2, c%material%has_mass2, c%material%mass2)
    call optional_value(density2, c%material%has_density2, c%material%density2)
    c%material%young = young
    c%material%poisson = poisson
    c%material%substrate_young = merge(young, substrate_young, substrate_young == ABSENT)
    c%material%substrate_poisson = merge(poisson, substrate_poisson, substrate_poisson == ABSENT)
    c%material%a0 = a0
    c%material%adhesion_force = adhesion_force
    c%material%hamaker = hamaker
    c%material%elastic = (yield_strength == ABSENT)
    c%material%yield_strength = yield_strength
    c%material%damping = damping
    c%material%adhesion_law = ADH_TOMAS
    c%material%tail_eps = tail_eps
    c%reference%n_hertz = n_hertz
    c%reference%n_gap = n_gap
    c%reference%max_steps = max_steps
    c%grid%v_min = v_min
    c%grid%v_max = v_max
    c%grid%n_points = n_points
    c%has_v0 = (v0 /= ABSENT)
    c%v0 = v0
  end subroutine to_case

  ! A key without a default: given or not, and its value.
  subroutine optional_value(x, given, value)
    real(dp), intent(in) :: x
    logical, intent(out) :: given
    real(dp), intent(out) :: value
    given = (x /= ABSENT)
    value = x
  end subroutine optional_value

end module case_input
