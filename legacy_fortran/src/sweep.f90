! Velocity sweeps and thresholds (MODEL.md section 6): the log-spaced grid, the COR curve,
! the critical sticking velocities and the yield velocity, located by bisection on the
! outcome of the reference scheme. The bisection is GSL's (midpoint (lo + hi) / 2, keep
! the half whose ends differ, stop when hi - lo < epsrel * min(lo, hi)) step for step, so
! the C++ port, which calls GSL, finds the same doubles.
module sweep
  use mi_kinds, only: dp, i8
  use material, only: material_t
  use impact, only: report_t, simulate_impact, OUTCOME_REBOUND, OUTCOME_STICK, &
                    OUTCOME_UNFINISHED
  implicit none
  private
  public :: velocity_grid, run_sweep, threshold_t, find_thresholds, THRESHOLD_EPSREL

  real(dp), parameter :: THRESHOLD_EPSREL = 1.0e-6_dp
  ! Yield probe below the grid: yielding even at v_min / 1000 counts as "at any velocity".
  real(dp), parameter :: YIELD_PROBE_FACTOR = 1.0e-3_dp

  type threshold_t
    logical :: is_yield          ! else a critical sticking velocity
    logical :: found             ! yield only: false = never yields on the grid
    real(dp) :: v0               ! 0 for a yield "at any velocity"
    logical :: coincides_with_yield
    integer :: outcome_below, outcome_above   ! sticking only
  end type threshold_t

  integer, parameter :: KIND_STICKING = 1, KIND_YIELD = 2

contains

  ! v_i = v_min (v_max/v_min)^(i/(n-1)), i = 0 .. n-1, both ends exact.
  subroutine velocity_grid(v_min, v_max, n, v)
    real(dp), intent(in) :: v_min, v_max
    integer(i8), intent(in) :: n
    real(dp), intent(out) :: v(:)
    integer(i8) :: i
    do i = 0_i8, n - 1_i8
      v(i + 1) = v_min*(v_max/v_min)**(real(i, dp)/real(n - 1_i8, dp))
    end do
    v(n) = v_max
  end subroutine velocity_grid

  subroutine run_sweep(mat, v, reps)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v(:)
    type(report_t), intent(out) :: reps(:)
    integer :: i
    do i = 1, size(v)
      call simulate_impact(mat, v(i), reps(i))
    end do
  end subroutine run_sweep

  ! Thresholds of the curve whose grid reports are REPS. Sticking velocities come in
  ! ascending order after the single yield entry. OK is false (MSG set) when an impact
  ! of the search ends unfinished, so the outcome is unknown.
  subroutine find_thresholds(mat, reps, th, n_th, ok, msg)
    type(material_t), intent(in) :: mat
    type(report_t), intent(in) :: reps(:)
    type(threshold_t), intent(out) :: th(:)
    integer, intent(out) :: n_th
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    type(report_t) :: probe
    real(dp) :: v_lo, v_hi
    logical :: y_lo, y_hi
    integer :: i, first

    ok = .true.
    msg = ''
    n_th = 1
    th(1)%is_yield = .true.
    th(1)%found = .false.
    th(1)%v0 = 0.0_dp
    th(1)%coincides_with_yield = .false.
    th(1)%outcome_below = 0
    th(1)%outcome_above = 0

    if (.not. mat%elastic) then
      first = 0
      do i = 1, size(reps)
        if (reps(i)%hist%yielded) then
          first = i
          exit
        end if
      end do
      if (first == 1) then
        call simulate_impact(mat, YIELD_PROBE_FACTOR*reps(1)%v0, probe)
        if (probe%hist%yielded) then
          th(1)%found = .true.
          th(1)%v0 = 0.0_dp
        else
          call bisect(mat, KIND_YIELD, probe%v0, reps(1)%v0, v_lo, v_hi, y_lo, y_hi, ok, msg)
          if (.not. ok) return
          th(1)%found = .true.
          th(1)%v0 = 0.5_dp*(v_lo + v_hi)
        end if
      else if (first > 1) then
        call bisect(mat, KIND_YIELD, reps(first - 1)%v0, reps(first)%v0, v_lo, v_hi, &
                    y_lo, y_hi, ok, msg)
        if (.not. ok) return
        th(1)%found = .true.
        th(1)%v0 = 0.5_dp*(v_lo + v_hi)
      end if
    end if

    do i = 1, size(reps) - 1
      if (reps(i)%outcome == OUTCOME_UNFINISHED .or. reps(i + 1)%outcome == OUTCOME_UNFINISHED) cycle
      if (reps(i)%outcome == reps(i + 1)%outcome) cycle
      call bisect(mat, KIND_STICKING, reps(i)%v0, reps(i + 1)%v0, v_lo, v_hi, y_lo, y_hi, ok, msg)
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
  subroutine bisect(mat, what, a, b, lo, hi, y_lo, y_hi, ok, msg)
    type(material_t), intent(in) :: mat
    integer, intent(in) :: what
    real(dp), intent(in) :: a, b
    real(dp), intent(out) :: lo, hi
    logical, intent(out) :: y_lo, y_hi, ok
    character(len=*), intent(out) :: msg
    integer, parameter :: MAX_ITERATIONS = 200
    real(dp) :: f_lo, f_hi, f_mid, mid
    logical :: y_mid
    integer :: iter

    ok = .true.
    msg = ''
    lo = a
    hi = b
    call evaluate(lo, f_lo, y_lo)
    if (ok) call evaluate(hi, f_hi, y_hi)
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
      character(len=32) :: buf
      call simulate_impact(mat, v0, rep)
      if (rep%outcome == OUTCOME_UNFINISHED) then
        write(buf, '(es24.16e3)') v0
        ok = .false.
        msg = 'threshold search: the impact at v0 = '//trim(adjustl(buf))// &
              ' m/s is unfinished within max_steps'
      end if
      f = indicator(what, rep)
      yielded = rep%hist%yielded
    end subroutine evaluate
  end subroutine bisect

end module sweep
