! Invalid parameters as structured errors (docs/model.md section 1.4): which key, which rule,
! which value. The kernel and core modules set them; the io module messages turns them into
! the one-line messages, the same words as the C++ (kernels/src/parameter_error.cpp for the
! kernels' rules, core/src/run_error.cpp for the core's).
module parameter_error
  use mi_kinds, only: dp, i8
  implicit none
  private
  public :: param_error_t, fail_real, fail_count
  public :: RULE_POSITIVE, RULE_NON_NEGATIVE, RULE_POISSON_RATIO, RULE_MICRO_RADIUS, &
            RULE_TAIL_EPS_RANGE, RULE_INTEGER_AT_LEAST, RULE_STEPS_PER_CONTACT, &
            RULE_GREATER_THAN_V_MIN, RULE_KAPPA_TOMAS, RULE_KAPPA_PLASTIC_CORE, &
            RULE_OVERLAP_TOO_LARGE, RULE_BOUND, RULE_COUNT_BOUND, RULE_IMPLIED_DENSITY, &
            RULE_BOTH_GIVEN, RULE_NEEDS_KEY, RULE_ADHESION_OVERLAP, RULE_TIME_STEP, &
            RULE_DAMPING_STABILITY, RULE_STEP_BUDGET, RULE_ASCENDING, RULE_AT_LEAST, fail_detail

  ! The rules in one list: the C++ keeps the kernels' (enum class Rule) apart from the core's
  ! (RunRule, cpp/core/include/microimpact/core/run_error.hpp), for the DEM engine that links the
  ! C++ kernels alone; no program links these kernels without the core.
  integer, parameter :: RULE_POSITIVE = 1, RULE_NON_NEGATIVE = 2, RULE_POISSON_RATIO = 3, &
                        RULE_MICRO_RADIUS = 4, RULE_TAIL_EPS_RANGE = 5, &
                        RULE_INTEGER_AT_LEAST = 6, RULE_STEPS_PER_CONTACT = 7, &
                        RULE_GREATER_THAN_V_MIN = 8, RULE_KAPPA_TOMAS = 9, &
                        RULE_KAPPA_PLASTIC_CORE = 10, RULE_OVERLAP_TOO_LARGE = 11, &
                        RULE_BOUND = 12, RULE_COUNT_BOUND = 13, RULE_IMPLIED_DENSITY = 14, &
                        RULE_BOTH_GIVEN = 15, RULE_NEEDS_KEY = 16, RULE_ADHESION_OVERLAP = 17, &
                        RULE_TIME_STEP = 18, RULE_DAMPING_STABILITY = 19, RULE_STEP_BUDGET = 20, &
                        RULE_ASCENDING = 21, RULE_AT_LEAST = 22

  type param_error_t
    logical :: failed = .false.
    character(len=32) :: key = ''     ! the key (or command-line argument) with the bad value
    integer :: rule = 0
    real(dp) :: value = 0.0_dp, limit = 0.0_dp, estimate = 0.0_dp
    integer(i8) :: count = 0_i8, count_limit = 0_i8
    character(len=160) :: detail = ''   ! the words of a bound, or the other key
  end type param_error_t

contains

  ! A real-valued rule broken; LIMIT and ESTIMATE as the rule says.
  subroutine fail_real(err, key, rule, value, limit, estimate)
    type(param_error_t), intent(inout) :: err
    character(len=*), intent(in) :: key
    integer, intent(in) :: rule
    real(dp), intent(in) :: value
    real(dp), intent(in), optional :: limit, estimate
    err%failed = .true.
    err%key = key
    err%rule = rule
    err%value = value
    if (present(limit)) err%limit = limit
    if (present(estimate)) err%estimate = estimate
  end subroutine fail_real

  ! An integer rule broken.
  subroutine fail_count(err, key, rule, count, count_limit)
    type(param_error_t), intent(inout) :: err
    character(len=*), intent(in) :: key
    integer, intent(in) :: rule
    integer(i8), intent(in) :: count, count_limit
    err%failed = .true.
    err%key = key
    err%rule = rule
    err%count = count
    err%count_limit = count_limit
  end subroutine fail_count

  ! A rule worded by DETAIL (bounds, both given, needs a key), with the value or count.
  subroutine fail_detail(err, key, rule, detail, value, count, limit)
    type(param_error_t), intent(inout) :: err
    character(len=*), intent(in) :: key, detail
    integer, intent(in) :: rule
    real(dp), intent(in) :: value
    integer(i8), intent(in), optional :: count
    real(dp), intent(in), optional :: limit   ! RULE_AT_LEAST: the bound
    err%failed = .true.
    err%key = key
    err%rule = rule
    err%detail = detail
    err%value = value
    if (present(count)) err%count = count
    if (present(limit)) err%limit = limit
  end subroutine fail_detail

end module parameter_error
