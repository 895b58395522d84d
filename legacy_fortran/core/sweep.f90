! Velocity sweeps (docs/model.md section 6.1): the velocity grid (log-spaced, linear or an
! explicit list) and the COR curve; the thresholds of a curve are in thresholds.f90.
module sweep
  use, intrinsic :: iso_c_binding, only: c_double
  use mi_kinds, only: dp, i8
  use material, only: material_t
  use impact, only: reference_options_t, report_t, simulate_impact
  use parameter_error, only: param_error_t, fail_real, fail_count, fail_detail, RULE_POSITIVE, &
                             RULE_INTEGER_AT_LEAST, RULE_GREATER_THAN_V_MIN, RULE_BOUND, &
                             RULE_COUNT_BOUND, RULE_ASCENDING
  implicit none
  private
  public :: velocity_grid_t, validate_grid, validate_speed, velocity_grid, run_sweep, &
            MAX_GRID_POINTS, GRID_LOG, GRID_LINEAR, GRID_LIST, grid_name, list_key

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
    ! Allocated before the loop: gfortran -Wall -O2 cannot see that the first assignment in
    ! the loop sets key's length and warned "'.key' may be used uninitialized" (harmless).
    key = ''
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

end module sweep
