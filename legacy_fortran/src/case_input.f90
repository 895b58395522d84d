! Case data and options (MODEL.md section 1): the namelist deck &case, its defaults and
! its validation. A deck is generated mechanically from a cases/*.toml file.
module case_input
  use mi_kinds, only: dp, i8
  implicit none
  private
  public :: case_t, read_case, ADH_TOMAS, ADH_PLASTIC_CORE

  integer, parameter :: ADH_TOMAS = 1, ADH_PLASTIC_CORE = 2
  ! Marks a name the deck did not set (for the defaults that depend on other names).
  real(dp), parameter :: ABSENT = -huge(1.0_dp)
  ! Physical-range guards (docs/model.md): the model is for micro-particles, and fewer than
  ! 50 steps per Hertz contact time cannot resolve the contact.
  real(dp), parameter :: MAX_RADIUS = 1.0e-3_dp
  integer(i8), parameter :: MIN_N_HERTZ = 50_i8

  type case_t
    real(dp) :: radius, mass, young, poisson, substrate_young, substrate_poisson
    real(dp) :: a0, adhesion_force, hamaker, yield_strength, damping
    logical :: elastic            ! no yield_strength given: never yields
    integer :: adhesion_law
    real(dp) :: tail_eps
    integer(i8) :: n_hertz, n_gap, max_steps, n_points
    real(dp) :: v_min, v_max
    logical :: has_v0             ! v0 is set by trajectory cases only
    real(dp) :: v0
  end type case_t

contains

  ! Read and validate the deck PATH. On failure OK is false and MSG holds a one-line reason
  ! naming the parameter.
  subroutine read_case(path, c, ok, msg)
    character(len=*), intent(in) :: path
    type(case_t), intent(out) :: c
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg

    real(dp) :: radius, mass, young, poisson, substrate_young, substrate_poisson
    real(dp) :: a0, adhesion_force, hamaker, yield_strength, damping, tail_eps
    real(dp) :: v_min, v_max, v0
    integer(i8) :: n_hertz, n_gap, max_steps, n_points
    character(len=64) :: adhesion_law
    namelist /case/ radius, mass, young, poisson, substrate_young, substrate_poisson, &
                    a0, adhesion_force, hamaker, yield_strength, damping, adhesion_law, &
                    tail_eps, n_hertz, n_gap, max_steps, v_min, v_max, n_points, v0
    integer :: u, ios
    character(len=256) :: iom

    radius = 0.6e-6_dp
    mass = 1.8e-15_dp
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

    ! The substrate defaults to the particle, also when the particle's values are overridden.
    if (substrate_young == ABSENT) substrate_young = young
    if (substrate_poisson == ABSENT) substrate_poisson = poisson

    c%radius = radius
    c%mass = mass
    c%young = young
    c%poisson = poisson
    c%substrate_young = substrate_young
    c%substrate_poisson = substrate_poisson
    c%a0 = a0
    c%adhesion_force = adhesion_force
    c%hamaker = hamaker
    c%elastic = (yield_strength == ABSENT)
    c%yield_strength = yield_strength
    c%damping = damping
    c%tail_eps = tail_eps
    c%n_hertz = n_hertz
    c%n_gap = n_gap
    c%max_steps = max_steps
    c%v_min = v_min
    c%v_max = v_max
    c%n_points = n_points
    c%has_v0 = (v0 /= ABSENT)
    c%v0 = v0

    select case (trim(adhesion_law))
    case ('tomas')
      c%adhesion_law = ADH_TOMAS
    case ('plastic-core')
      c%adhesion_law = ADH_PLASTIC_CORE
    case default
      msg = trim(path)//': adhesion_law: unknown value "'//trim(adhesion_law)// &
            '" (expected "tomas" or "plastic-core")'
      return
    end select

    if (.not. positive(path, 'radius', radius, msg)) return
    if (.not. (radius <= MAX_RADIUS)) then
      msg = trim(path)//': radius: must be <= 1e-3 m: the contact model is for micro-particles (got ' &
            //real_text(radius)//')'
      return
    end if
    if (.not. positive(path, 'mass', mass, msg)) return
    if (.not. positive(path, 'young', young, msg)) return
    if (.not. poisson_ratio(path, 'poisson', poisson, msg)) return
    if (.not. positive(path, 'substrate_young', substrate_young, msg)) return
    if (.not. poisson_ratio(path, 'substrate_poisson', substrate_poisson, msg)) return
    if (.not. positive(path, 'a0', a0, msg)) return
    if (.not. non_negative(path, 'adhesion_force', adhesion_force, msg)) return
    if (.not. non_negative(path, 'hamaker', hamaker, msg)) return
    if (.not. c%elastic) then
      if (.not. positive(path, 'yield_strength', yield_strength, msg)) return
    end if
    if (.not. non_negative(path, 'damping', damping, msg)) return
    if (.not. (tail_eps > 0.0_dp .and. tail_eps <= 1.0_dp)) then
      msg = trim(path)//': tail_eps: must be in (0, 1] (got '//real_text(tail_eps)//')'
      return
    end if
    if (.not. at_least(path, 'n_hertz', n_hertz, MIN_N_HERTZ, msg)) then
      msg = trim(msg)//': fewer steps per Hertz contact time cannot resolve the contact'
      return
    end if
    if (.not. at_least(path, 'n_gap', n_gap, 1_i8, msg)) return
    if (.not. at_least(path, 'max_steps', max_steps, 1_i8, msg)) return
    if (.not. at_least(path, 'n_points', n_points, 2_i8, msg)) return
    if (.not. positive(path, 'v_min', v_min, msg)) return
    if (.not. positive(path, 'v_max', v_max, msg)) return
    if (.not. (v_max > v_min)) then
      msg = trim(path)//': v_max: must be greater than v_min (got '//real_text(v_max)// &
            ' <= '//real_text(v_min)//')'
      return
    end if
    if (c%has_v0) then
      if (.not. positive(path, 'v0', v0, msg)) return
    end if
    ok = .true.
    msg = ''
  end subroutine read_case

  ! Finite and > 0 (NaN fails every comparison, so it is caught too).
  logical function positive(path, name, x, msg)
    character(len=*), intent(in) :: path, name
    real(dp), intent(in) :: x
    character(len=*), intent(inout) :: msg
    positive = (x > 0.0_dp .and. x <= huge(x))
    if (.not. positive) msg = trim(path)//': '//name//': must be a finite number > 0 (got ' &
                              //real_text(x)//')'
  end function positive

  logical function non_negative(path, name, x, msg)
    character(len=*), intent(in) :: path, name
    real(dp), intent(in) :: x
    character(len=*), intent(inout) :: msg
    non_negative = (x >= 0.0_dp .and. x <= huge(x))
    if (.not. non_negative) msg = trim(path)//': '//name// &
                                  ': must be a finite number >= 0 (got '//real_text(x)//')'
  end function non_negative

  logical function poisson_ratio(path, name, x, msg)
    character(len=*), intent(in) :: path, name
    real(dp), intent(in) :: x
    character(len=*), intent(inout) :: msg
    poisson_ratio = (x > -1.0_dp .and. x < 0.5_dp)
    if (.not. poisson_ratio) msg = trim(path)//': '//name//': must be in (-1, 0.5) (got ' &
                                   //real_text(x)//')'
  end function poisson_ratio

  logical function at_least(path, name, n, lowest, msg)
    character(len=*), intent(in) :: path, name
    integer(i8), intent(in) :: n, lowest
    character(len=*), intent(inout) :: msg
    character(len=24) :: a, b
    at_least = (n >= lowest)
    if (.not. at_least) then
      write(a, '(i0)') n
      write(b, '(i0)') lowest
      msg = trim(path)//': '//name//': must be an integer >= '//trim(b)//' (got '//trim(a)//')'
    end if
  end function at_least

  function real_text(x) result(s)
    real(dp), intent(in) :: x
    character(len=:), allocatable :: s
    character(len=32) :: buf
    write(buf, '(g0)') x
    s = trim(adjustl(buf))
  end function real_text

end module case_input
