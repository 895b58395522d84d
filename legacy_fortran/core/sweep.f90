! Velocity sweeps and thresholds (docs/model.md section 6): the velocity grid (log-spaced,
! linear or an explicit list), the COR curve, the critical sticking velocities and the yield velocity, located by bisection on the
! outcome of the reference scheme. The bisection is GSL's (midpoint (lo + hi) / 2, keep
! the half whose ends differ, stop when hi - lo < epsrel * min(lo, hi)) step for step, so
! the C++ port, which calls GSL, finds the same doubles.
module sweep
  use, intrinsic :: iso_c_binding, only: c_double
  use mi_kinds, only: dp, i8
  use material, only: material_t
  use impact, only: reference_options_t, report_t, simulate_impact, OUTCOME_REBOUND, &
                    OUTCOME_STICK, OUTCOME_UNFINISHED, OUTCOME_FAILED
  use parameter_error, only: param_error_t, fail_real, fail_count, fail_detail, RULE_POSITIVE, &
                             RULE_INTEGER_AT_LEAST, RULE_GREATER_THAN_V_MIN, RULE_BOUND, &
                             RULE_COUNT_BOUND, RULE_ASCENDING
  implicit none
  private
  public :: velocity_grid_t, validate_grid, validate_speed, velocity_grid, run_sweep, &
            threshold_t, find_thresholds, THRESHOLD_EPSREL, MAX_GRID_POINTS, &
            GRID_LOG, GRID_LINEAR, GRID_LIST, grid_name, list_key

  real(dp), parameter :: THRESHOLD_EPSREL = 1.0e-6_dp
  ! Yield probe below the grid: yielding even at v_min / 1000 counts as "at any velocity".
  real(dp), parameter :: YIELD_PROBE_FACTOR = 1.0e-3_dp

  ! How the velocities are placed (case key grid; GRID_LIST: the key velocities).
  integer, parameter :: GRID_LOG = 1, GRID_LINEAR = 2, GRID_LIST = 3

  ! The case keys v_min, v_max [m/s], n_points, grid and velocities [m/s]. A list grid is its
  ! velocities; v_min, v_max and n_points are then its first, last and count.
  type velocity_grid_t
    real(dp) :: v_min = 0.01_dp
    real(dp) :: v_max = 50.0_dp
    integer(i8) :: n_points = 120_i8
    integer :: spacing = GRID_LOG
    real(dp), allocatable :: velocities(:)
  end type velocity_grid_t

  type threshold_t
    logical :: is_yield          ! else a critical sticking velocity
    logical :: found             ! yield only: false = never yields on the grid
    real(dp) :: v0               ! 0 for a yield "at any velocity"
    logical :: coincides_with_yield
    integer :: outcome_below, outcome_above   ! sticking only
  end type threshold_t

  integer, parameter :: KIND_STICKING = 1, KIND_YIELD = 2
  ! The grid's and the velocities' ranges (docs/model.md section 1.4).
  integer(i8), parameter :: MAX_GRID_POINTS = 1000000_i8
  real(dp), parameter :: MIN_SPEED = 1.0e-100_dp

  interface
    ! C's pow(), the one std::pow calls, as an opaque external function rather than the **
    ! intrinsic: gfortran -O3 -march=native would vectorise a ** loop into libmvec's SIMD pow
    ! (its driver declares pow SIMD-capable even without fast-math), which differs by ULPs.
    pure real(c_double) function c_pow(x, y) bind(c, name='pow')
      import :: c_double
      real(c_double), value, intent(in) :: x, y
    end function c_pow
  end interface

contains

  ! The rules of docs/model.md section 1.4 for the grid, in their order.
  subroutine validate_grid(g, err)
    type(velocity_grid_t), intent(in) :: g
    type(param_error_t), intent(inout) :: err
    if (err%failed) return
    if (g%spacing == GRID_LIST) then
      call validate_list(g%velocities, err)
      return
    end if
    if (.not. (g%n_points >= 2_i8)) then
      call fail_count(err, 'n_points', RULE_INTEGER_AT_LEAST, g%n_points, 2_i8)
      return
    else if (.not. (g%n_points <= MAX_GRID_POINTS)) then
      call fail_detail(err, 'n_points', RULE_COUNT_BOUND, &
                       'must be an integer <= 1000000: a longer sweep runs for days', 0.0_dp, g%n_points)
      return
    end if
    call validate_speed('v_min', g%v_min, err)
    call validate_speed('v_max', g%v_max, err)
    if (.not. err%failed .and. .not. (g%v_max > g%v_min)) &
      call fail_real(err, 'v_max', RULE_GREATER_THAN_V_MIN, g%v_max, g%v_min)
  end subroutine validate_grid

  ! An explicit list: 2 to MAX_GRID_POINTS velocities, each valid and above the one before it;
  ! velocity i is named velocities[i].
  subroutine validate_list(v, err)
    real(dp), intent(in) :: v(:)
    type(param_error_t), intent(inout) :: err
    character(len=:), allocatable :: key
    integer :: i
    if (size(v) < 2) then
      call fail_detail(err, 'velocities', RULE_COUNT_BOUND, 'must hold at least 2 velocities', &
                       0.0_dp, int(size(v), i8))
    else if (size(v, kind=i8) > MAX_GRID_POINTS) then
      call fail_detail(err, 'velocities', RULE_COUNT_BOUND, &
                       'must hold at most 1000000 velocities: a longer sweep runs for days', 0.0_dp, &
                       size(v, kind=i8))
    end if
    do i = 1, size(v)
      if (err%failed) return
      key = list_key(int(i, i8))
      call validate_speed(key, v(i), err)
      if (.not. err%failed .and. i > 1) then
        if (.not. (v(i) > v(i - 1))) call fail_real(err, key, RULE_ASCENDING, v(i), v(i - 1))
      end if
    end do
  end subroutine validate_list

  ! velocities[I], the name of a list's I-th velocity (digits by hand: the core does no I/O).
  function list_key(i) result(key)
    integer(i8), intent(in) :: i
    character(len=:), allocatable :: key
    character(len=20) :: digits
    integer(i8) :: n
    integer :: k
    n = i
    k = len(digits)
    do
      digits(k:k) = achar(iachar('0') + int(mod(n, 10_i8)))
      n = n/10_i8
      if (n == 0_i8) exit
      k = k - 1
    end do
    key = 'velocities['//digits(k:)//']'
  end function list_key

  ! An impact velocity (v_min, v_max, v0): finite, > 0 and >= 1e-100 m/s.
  subroutine validate_speed(key, v, err)
    character(len=*), intent(in) :: key
    real(dp), intent(in) :: v
    type(param_error_t), intent(inout) :: err
    if (err%failed) return
    if (.not. (v > 0.0_dp .and. v <= huge(v))) then
      call fail_real(err, key, RULE_POSITIVE, v)
    else if (.not. (v >= MIN_SPEED)) then
      call fail_detail(err, key, RULE_BOUND, &
                       'must be >= 1e-100 m/s: below, E_in = m v0^2/2 leaves the range of doubles', v)
    end if
  end subroutine validate_speed

  ! The grid's velocities, both ends exact (docs/model.md section 6.1): log v_min
  ! (v_max/v_min)^(i/(n-1)), linear v_min + ((v_max - v_min) i)/(n-1), i = 0 .. n-1, or the list.
  subroutine velocity_grid(g, v)
    type(velocity_grid_t), intent(in) :: g
    real(dp), intent(out) :: v(:)
    integer(i8) :: i
    if (g%spacing == GRID_LIST) then
      v = g%velocities
      return
    end if
    do i = 0_i8, g%n_points - 1_i8
      if (g%spacing == GRID_LINEAR) then
        v(i + 1) = g%v_min + ((g%v_max - g%v_min)*real(i, dp))/real(g%n_points - 1_i8, dp)
      else
        v(i + 1) = g%v_min*c_pow(g%v_max/g%v_min, real(i, dp)/real(g%n_points - 1_i8, dp))
      end if
    end do
    v(g%n_points) = g%v_max
  end subroutine velocity_grid

  ! The word of the key grid: log, linear or list.
  function grid_name(spacing) result(name)
    integer, intent(in) :: spacing
    character(len=:), allocatable :: name
    select case (spacing)
    case (GRID_LINEAR)
      name = 'linear'
    case (GRID_LIST)
      name = 'list'
    case default
      name = 'log'
    end select
  end function grid_name

  subroutine run_sweep(mat, opts, v, reps)
    type(material_t), intent(in) :: mat
    type(reference_options_t), intent(in) :: opts
    real(dp), intent(in) :: v(:)
    type(report_t), intent(out) :: reps(:)
    integer :: i
    do i = 1, size(v)
      call simulate_impact(mat, v(i), opts, reps(i))
    end do
  end subroutine run_sweep

  ! Thresholds of the curve whose grid reports are REPS: the yield entry first, then the
  ! sticking velocities in ascending order. OK is false (FAILED set to its report) when an
  ! impact of the search ends unfinished or failed, so its outcome is unknown; grid pairs with
  ! such an end are skipped.
  subroutine find_thresholds(mat, opts, reps, th, n_th, ok, failed)
    type(material_t), intent(in) :: mat
    type(reference_options_t), intent(in) :: opts
    type(report_t), intent(in) :: reps(:)
    type(threshold_t), intent(out) :: th(:)
    integer, intent(out) :: n_th
    logical, intent(out) :: ok
    type(report_t), intent(out) :: failed
    real(dp) :: v_lo, v_hi
    logical :: y_lo, y_hi
    integer :: i

    n_th = 1
    call find_yield_velocity(mat, opts, reps, th(1), ok, failed)
    if (.not. ok) return
    do i = 1, size(reps) - 1
      if (unknown(reps(i)) .or. unknown(reps(i + 1))) cycle
      if (reps(i)%outcome == reps(i + 1)%outcome) cycle
      call bisect(mat, opts, KIND_STICKING, reps(i), reps(i + 1), v_lo, v_hi, y_lo, y_hi, &
                  ok, failed)
      if (.not. ok) return
      n_th = n_th + 1
      th(n_th)%is_yield = .false.
      th(n_th)%found = .true.
      th(n_th)%outcome_below = reps(i)%outcome
      th(n_th)%outcome_above = reps(i + 1)%outcome
      ! The yield point lies inside the final bracket: the outcome jumps with the yield
      ! (the "tomas" pull-off jump), so report the yield velocity itself.
      th(n_th)%coincides_with_yield = (y_lo .neqv. y_hi) .and. th(1)%found
      if (th(n_th)%coincides_with_yield) then
        th(n_th)%v0 = th(1)%v0
      else
        th(n_th)%v0 = 0.5_dp*(v_lo + v_hi)
      end if
    end do
  end subroutine find_thresholds

  ! The yield velocity: the first grid point that yields and its predecessor are bisected; if
  ! the first point yields, a probe at v_min / 1000 decides between 0 ("at any velocity") and
  ! a bisection between the probe and the first point. Not found for an elastic case or a
  ! curve that never yields on the grid.
  subroutine find_yield_velocity(mat, opts, reps, yield, ok, failed)
    type(material_t), intent(in) :: mat
    type(reference_options_t), intent(in) :: opts
    type(report_t), intent(in) :: reps(:)
    type(threshold_t), intent(out) :: yield
    logical, intent(out) :: ok
    type(report_t), intent(out) :: failed
    type(report_t) :: probe
    real(dp) :: v_lo, v_hi
    logical :: y_lo, y_hi
    integer :: i, first

    ok = .true.
    yield = threshold_t(.true., .false., 0.0_dp, .false., 0, 0)
    if (mat%elastic) return
    first = 0
    do i = 1, size(reps)
      if (reps(i)%hist%yielded) then
        first = i
        exit
      end if
    end do
    if (first == 0) return
    if (first == 1) then
      call simulate_impact(mat, YIELD_PROBE_FACTOR*reps(1)%v0, opts, probe)
      yield%found = .true.
      if (probe%hist%yielded) return
      call bisect(mat, opts, KIND_YIELD, probe, reps(1), v_lo, v_hi, y_lo, y_hi, ok, failed)
    else
      call bisect(mat, opts, KIND_YIELD, reps(first - 1), reps(first), v_lo, v_hi, &
                  y_lo, y_hi, ok, failed)
    end if
    if (.not. ok) return
    yield%found = .true.
    yield%v0 = 0.5_dp*(v_lo + v_hi)
  end subroutine find_yield_velocity

  ! No outcome to bisect on: unfinished, or failed (docs/model.md section 4.3).
  pure logical function unknown(rep)
    type(report_t), intent(in) :: rep
    unknown = (rep%outcome == OUTCOME_UNFINISHED .or. rep%outcome == OUTCOME_FAILED)
  end function unknown

  ! Signed indicator whose sign change is sought: +1 rebound / -1 stick, or +1 yielded / -1 not.
  real(dp) function indicator(what, rep)
    integer, intent(in) :: what
    type(report_t), intent(in) :: rep
    logical :: up
    if (what == KIND_YIELD) then
      up = rep%hist%yielded
    else
      up = (rep%outcome == OUTCOME_REBOUND)
    end if
    if (up) then
      indicator = 1.0_dp
    else
      indicator = -1.0_dp
    end if
  end function indicator

  ! Bisect [A, B] on the indicator WHAT until the bracket [LO, HI] is below THRESHOLD_EPSREL
  ! relative; Y_LO and Y_HI tell whether the impacts at its ends yielded.
  subroutine bisect(mat, opts, what, end_a, end_b, lo, hi, y_lo, y_hi, ok, failed)
    type(material_t), intent(in) :: mat
    type(reference_options_t), intent(in) :: opts
    integer, intent(in) :: what
    type(report_t), intent(in) :: end_a, end_b
    real(dp), intent(out) :: lo, hi
    logical, intent(out) :: y_lo, y_hi, ok
    type(report_t), intent(out) :: failed
    integer, parameter :: MAX_ITERATIONS = 200
    real(dp) :: f_lo, f_hi, f_mid, mid
    logical :: y_mid
    integer :: iter

    ! The ends are impacts the caller already has (grid points, the probe): not run again.
    ok = .true.
    lo = end_a%v0
    hi = end_b%v0
    call take(end_a, f_lo, y_lo)
    if (ok) call take(end_b, f_hi, y_hi)
    if (.not. ok) return
    do iter = 1, MAX_ITERATIONS
      mid = (lo + hi)/2.0_dp
      call evaluate(mid, f_mid, y_mid)
      if (.not. ok) return
      if ((f_lo > 0.0_dp .and. f_mid < 0.0_dp) .or. (f_lo < 0.0_dp .and. f_mid > 0.0_dp)) then
        hi = mid
        f_hi = f_mid
        y_hi = y_mid
      else
        lo = mid
        f_lo = f_mid
        y_lo = y_mid
      end if
      if (abs(hi - lo) < THRESHOLD_EPSREL*min(abs(lo), abs(hi))) exit
    end do
  contains
    subroutine evaluate(v0, f, yielded)
      real(dp), intent(in) :: v0
      real(dp), intent(out) :: f
      logical, intent(out) :: yielded
      type(report_t) :: rep
      call simulate_impact(mat, v0, opts, rep)
      call take(rep, f, yielded)
    end subroutine evaluate
    subroutine take(rep, f, yielded)
      type(report_t), intent(in) :: rep
      real(dp), intent(out) :: f
      logical, intent(out) :: yielded
      if (unknown(rep)) then
        ok = .false.
        failed = rep
      end if
      f = indicator(what, rep)
      yielded = rep%hist%yielded
    end subroutine take
  end subroutine bisect

end module sweep
