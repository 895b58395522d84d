! The one-line messages of docs/model.md section 1.4 for a structured parameter error: the
! same words as the C++ (describe: the kernels' rules in cpp/kernels/src/parameter_error.cpp,
! the core's in cpp/core/src/run_error.cpp) with the numbers in
! the ES24.16E3 and ES10.3 forms, which the C++ copies (cpp/io/src/number_text.cpp).
module messages
  use, intrinsic :: ieee_arithmetic, only: ieee_is_nan
  use mi_kinds, only: dp, i8
  use parameter_error, only: param_error_t, RULE_POSITIVE, RULE_NON_NEGATIVE, &
                             RULE_POISSON_RATIO, RULE_MICRO_RADIUS, RULE_TAIL_EPS_RANGE, &
                             RULE_INTEGER_AT_LEAST, RULE_STEPS_PER_CONTACT, &
                             RULE_GREATER_THAN_V_MIN, RULE_KAPPA_TOMAS, &
                             RULE_KAPPA_PLASTIC_CORE, RULE_OVERLAP_TOO_LARGE, RULE_BOUND, &
                             RULE_COUNT_BOUND, RULE_IMPLIED_DENSITY, RULE_BOTH_GIVEN, &
                             RULE_NEEDS_KEY, RULE_ADHESION_OVERLAP, RULE_TIME_STEP, &
                             RULE_DAMPING_STABILITY, RULE_STEP_BUDGET, RULE_ASCENDING, RULE_AT_LEAST
  use impact, only: report_t, FAILURE_NON_FINITE, FAILURE_ENERGY_GAIN, &
                    FAILURE_NEGATIVE_DAMPING_WORK
  use impact_checks, only: warning_t, WARNING_LARGE_OVERLAP, WARNING_MANY_STEPS
  use material, only: material_params_t, DEFAULT_MASS, sphere_volume
  implicit none
  private
  public :: error_text, failure_text, unfinished_text, warning_text, default_mass_note, &
            real_text, short_text, integer_text

contains

  ! "PATH: KEY: description".
  function error_text(path, err) result(msg)
    character(len=*), intent(in) :: path
    type(param_error_t), intent(in) :: err
    character(len=:), allocatable :: msg
    msg = trim(path)//': '//trim(err%key)//': '//describe(err)
  end function error_text

  function describe(err) result(d)
    type(param_error_t), intent(in) :: err
    character(len=:), allocatable :: d, v
    v = real_text(err%value)
    select case (err%rule)
    case (RULE_POSITIVE)
      d = 'must be a finite number > 0'//got(v)
    case (RULE_NON_NEGATIVE)
      d = 'must be a finite number >= 0'//got(v)
    case (RULE_POISSON_RATIO)
      d = 'must be in (-1, 0.5)'//got(v)
    case (RULE_MICRO_RADIUS)
      d = 'must be <= 1e-3 m: the contact model is for micro-particles'//got(v)
    case (RULE_TAIL_EPS_RANGE)
      d = 'must be in (0, 1]'//got(v)
    case (RULE_INTEGER_AT_LEAST)
      d = 'must be an integer >= '//integer_text(err%count_limit)//got(integer_text(err%count))
    case (RULE_STEPS_PER_CONTACT)
      d = 'must be an integer >= '//integer_text(err%count_limit)//got(integer_text(err%count))// &
          ': fewer steps per Hertz contact time cannot resolve the contact'
    case (RULE_GREATER_THAN_V_MIN)
      d = 'must be greater than v_min'//got(v//' <= '//real_text(err%limit))
    case (RULE_KAPPA_TOMAS)
      d = 'kappa_p = p_vdW/p_f = '//v//' must be < 2/3 for adhesion_law "tomas"'//kappa_remedies(err)
    case (RULE_KAPPA_PLASTIC_CORE)
      d = 'kappa_p = p_vdW/p_f = '//v//' must be < 1 for adhesion_law "plastic-core"'//kappa_remedies(err)
    case (RULE_OVERLAP_TOO_LARGE)
      d = 'an impact at '//v//' m/s would overlap by about '//short_text(err%estimate)// &
          ' m > R/2 = '//short_text(err%limit)//' m; the contact model needs h << R'
    case default
      d = describe_more(err, v)
    end select
  end function describe

  ! What would make Tomas's law defined, each change alone (docs/model.md section 1.4): the
  ! same words as kappa_remedies in cpp/kernels/src/parameter_error.cpp.
  function kappa_remedies(err) result(d)
    type(param_error_t), intent(in) :: err
    character(len=:), allocatable :: d
    d = '; valid with '
    if (err%limit > 0.0_dp) d = d//'yield_strength > '//real_text(err%limit)//' Pa, or '
    d = d//trim(err%detail)//' < '//real_text(err%estimate)
    if (trim(err%detail) == 'hamaker') then
      d = d//' J'
    else
      d = d//' J/m^2'
    end if
    if (err%count == 1_i8) d = d//', or adhesion_law = "plastic-core" (which needs kappa_p < 1)'
  end function kappa_remedies

  ! The rules added with the valid ranges (docs/model.md sections 1.4 and 5.2).
  function describe_more(err, v) result(d)
    type(param_error_t), intent(in) :: err
    character(len=*), intent(in) :: v
    character(len=:), allocatable :: d
    select case (err%rule)
    case (RULE_BOUND)
      d = trim(err%detail)//got(v)
    case (RULE_COUNT_BOUND)
      d = trim(err%detail)//got(integer_text(err%count))
    case (RULE_IMPLIED_DENSITY)
      d = 'implies a density of '//short_text(err%estimate)//' kg/m^3 for a radius of '// &
          short_text(err%limit)//' m, outside the range of solids [1, 1e5] kg/m^3 (give mass or density)'
    case (RULE_BOTH_GIVEN)
      d = 'cannot be given together with '//trim(err%detail)
    case (RULE_NEEDS_KEY)
      d = 'needs '//trim(err%detail)
    case (RULE_ADHESION_OVERLAP)
      d = 'adhesion alone would press the contact in by about '//short_text(err%estimate)// &
          ' m > R/2 = '//short_text(err%limit)//' m; the contact model needs h << R (got '//v//')'
    case (RULE_TIME_STEP)
      d = 'the time step of an impact at '//v//' m/s underflows (dt = '//short_text(err%estimate)// &
          ' s): the case''s scales are outside double precision'
    case (RULE_DAMPING_STABILITY)
      d = 'at v0 = '//v//' m/s the damping makes the scheme unstable: alpha_d sqrt(k_H/m) h^0.25 dt = '// &
          short_text(err%estimate)//' > '//short_text(err%limit)// &
          ' (lower damping or raise n_hertz; docs/model.md section 5.2)'
    case (RULE_STEP_BUDGET)
      d = 'must be >= '//integer_text(err%count_limit)//' (got '//integer_text(err%count)// &
          '): an impact at '//v//' m/s takes at least that many steps to end its contact'
    case (RULE_ASCENDING)
      d = 'must be greater than the velocity before it'//got(v//' <= '//real_text(err%limit))
    case (RULE_AT_LEAST)
      d = 'must be >= '//real_text(err%limit)//', '//trim(err%detail)//got(v)
    case default
      d = 'invalid value'//got(v)
    end select
  end function describe_more

  ! Why the impact of REP is not a result, and the likely cause (docs/model.md section 4.3).
  function failure_text(rep) result(d)
    type(report_t), intent(in) :: rep
    character(len=:), allocatable :: d
    d = 'numerical failure of the impact at v0 = '//real_text(rep%v0)//' m/s: '
    select case (rep%failure)
    case (FAILURE_NON_FINITE)
      d = d//'a value became NaN or infinite at step '//integer_text(rep%failure_step)// &
          '; likely cause: inputs at the edge of double precision'
    case (FAILURE_ENERGY_GAIN)
      d = d//'E_out = '//short_text(rep%failure_value)//' J exceeds E_in = '//short_text(rep%E_in)// &
          ' J by more than 1e-4 E_in (the scheme created energy); likely cause: a time step too '// &
          'coarse for the contact (raise n_hertz or n_gap)'
    case (FAILURE_NEGATIVE_DAMPING_WORK)
      d = d//'W_damping = '//short_text(rep%failure_value)//' J < 0 (the damping added energy); '// &
          'likely cause: a damping factor too large for the time step (raise n_hertz)'
    case default
      d = d//'unknown'
    end select
  end function failure_text

  ! The impact of REP ran out of steps.
  function unfinished_text(rep, max_steps) result(d)
    type(report_t), intent(in) :: rep
    integer(i8), intent(in) :: max_steps
    character(len=:), allocatable :: d
    d = 'the impact at v0 = '//real_text(rep%v0)//' m/s is unfinished after max_steps = '// &
        integer_text(max_steps)//' steps: no COR (raise max_steps)'
  end function unfinished_text

  ! A legal but suspicious impact (docs/model.md section 5.2), or a sweep's summary of such
  ! impacts (COUNT > 0).
  function warning_text(w) result(d)
    type(warning_t), intent(in) :: w
    character(len=:), allocatable :: d
    if (w%count > 0_i8) then
      d = summary_text(w)
    else if (w%kind == WARNING_LARGE_OVERLAP) then
      d = 'the largest overlap of an impact at '//real_text(w%v0)//' m/s is about '// &
          short_text(w%value)//' m > 0.05 R = '//short_text(w%limit)// &
          ' m: Hertz theory holds only for h << R'
    else
      d = 'an impact at '//real_text(w%v0)//' m/s takes about '//short_text(w%value)// &
          ' steps (more than 1e7): it will be slow'
    end if
  end function warning_text

  ! A summary of a sweep's warnings of one kind: how many impacts, the worst of them.
  function summary_text(w) result(d)
    type(warning_t), intent(in) :: w
    character(len=:), allocatable :: d
    logical :: one
    one = w%count == 1_i8
    d = integer_text(w%count)//trim(merge(' impact  ', ' impacts ', one))//' '
    if (w%kind == WARNING_LARGE_OVERLAP) then
      d = d//trim(merge('overlaps', 'overlap ', one))//' more than 0.05 R = '//short_text(w%limit)// &
          ' m (the largest about '//short_text(w%value)//' m, at '//real_text(w%v0)// &
          ' m/s): Hertz theory holds only for h << R'
    else
      d = d//trim(merge('takes', 'take ', one))//' more than 1e7 steps (the most about '// &
          short_text(w%value)//', at '//real_text(w%v0)//' m/s): the sweep will be slow'
    end if
  end function summary_text

  ! The note printed when the default mass goes with another radius (docs/model.md section
  ! 1.1), or an empty text.
  function default_mass_note(p) result(d)
    type(material_params_t), intent(in) :: p
    character(len=:), allocatable :: d
    d = ''
    if (p%has_mass .or. p%has_density .or. p%radius == 0.6e-6_dp) return
    d = 'mass: not given, so the default '//real_text(DEFAULT_MASS)//' kg is used: a density of '// &
        short_text(DEFAULT_MASS/sphere_volume(p%radius))//' kg/m^3 for radius = '// &
        real_text(p%radius)//' m (give mass or density)'
  end function default_mass_note

  function got(value) result(s)
    character(len=*), intent(in) :: value
    character(len=:), allocatable :: s
    s = ' (got '//value//')'
  end function got

  ! A value in a message: ES24.16E3, 17 significant digits and a three-digit exponent
  ! (5.0000000000000000E-001), which every compiler writes alike (G0 is processor dependent:
  ! flang writes .5 where gfortran writes 0.50000000000000000); Inf, -Inf, NaN spelt out,
  ! since those spellings are processor dependent too.
  function real_text(x) result(s)
    real(dp), intent(in) :: x
    character(len=:), allocatable :: s
    character(len=32) :: buf
    if (special_text(x, s)) return
    write(buf, '(es24.16e3)') x
    s = trim(adjustl(buf))
  end function real_text

  ! An estimate in a message: ES10.3 (3.000E-07; 1.000-100 beyond two exponent digits).
  function short_text(x) result(s)
    real(dp), intent(in) :: x
    character(len=:), allocatable :: s
    character(len=32) :: buf
    if (special_text(x, s)) return
    write(buf, '(es10.3)') x
    s = trim(adjustl(buf))
  end function short_text

  ! Inf, -Inf or NaN for a value that is not finite (true), else false.
  logical function special_text(x, s)
    real(dp), intent(in) :: x
    character(len=:), allocatable, intent(out) :: s
    special_text = .true.
    if (ieee_is_nan(x)) then
      s = 'NaN'
    else if (x > huge(x)) then
      s = 'Inf'
    else if (x < -huge(x)) then
      s = '-Inf'
    else
      special_text = .false.
    end if
  end function special_text

  function integer_text(n) result(s)
    integer(i8), intent(in) :: n
    character(len=:), allocatable :: s
    character(len=24) :: buf
    write(buf, '(i0)') n
    s = trim(buf)
  end function integer_text

end module messages
