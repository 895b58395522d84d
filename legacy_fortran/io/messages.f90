! The one-line messages of docs/model.md section 1.4 for a structured parameter error: the
! same words as the C++ (cpp/kernels/src/parameter_error.cpp, describe) with the numbers in
! gfortran's g0 and es10.3 forms, which the C++ copies (cpp/io/src/number_text.cpp).
module messages
  use mi_kinds, only: dp, i8
  use parameter_error, only: param_error_t, RULE_POSITIVE, RULE_NON_NEGATIVE, &
                             RULE_POISSON_RATIO, RULE_MICRO_RADIUS, RULE_TAIL_EPS_RANGE, &
                             RULE_INTEGER_AT_LEAST, RULE_STEPS_PER_CONTACT, &
                             RULE_GREATER_THAN_V_MIN, RULE_KAPPA_TOMAS, &
                             RULE_KAPPA_PLASTIC_CORE, RULE_OVERLAP_TOO_LARGE
  implicit none
  private
  public :: error_text, real_text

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
      d = 'kappa_p = p_vdW/p_f = '//v//' must be < 2/3 for adhesion_law "tomas"'
    case (RULE_KAPPA_PLASTIC_CORE)
      d = 'kappa_p = p_vdW/p_f = '//v//' must be < 1 for adhesion_law "plastic-core"'
    case (RULE_OVERLAP_TOO_LARGE)
      d = 'an impact at '//v//' m/s would overlap by about '//short_text(err%estimate)// &
          ' m > R/2 = '//short_text(err%limit)//' m; the contact model needs h << R'
    case default
      d = 'invalid value'//got(v)
    end select
  end function describe

  function got(value) result(s)
    character(len=*), intent(in) :: value
    character(len=:), allocatable :: s
    s = ' (got '//value//')'
  end function got

  ! gfortran's g0 of a real(8): 17 significant digits.
  function real_text(x) result(s)
    real(dp), intent(in) :: x
    character(len=:), allocatable :: s
    character(len=32) :: buf
    write(buf, '(g0)') x
    s = trim(adjustl(buf))
  end function real_text

  ! es10.3, for estimates.
  function short_text(x) result(s)
    real(dp), intent(in) :: x
    character(len=:), allocatable :: s
    character(len=32) :: buf
    write(buf, '(es10.3)') x
    s = trim(adjustl(buf))
  end function short_text

  function integer_text(n) result(s)
    integer(i8), intent(in) :: n
    character(len=:), allocatable :: s
    character(len=24) :: buf
    write(buf, '(i0)') n
    s = trim(buf)
  end function integer_text

end module messages
