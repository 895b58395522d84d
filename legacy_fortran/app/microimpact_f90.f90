! microimpact_f90: the legacy Fortran reference of the microimpact project.
!
!   microimpact_f90 sweep      DECK OUT          COR curve over the deck's velocity grid
!   microimpact_f90 thresholds DECK OUT          critical sticking and yield velocities
!   microimpact_f90 run        DECK V0 OUT [TRACE]   one impact (V0 = - takes the deck's v0)
!   microimpact_f90 check      DECK              is the deck valid? (no simulation)
!
! DECK is a namelist file with one group &case (the case keys of docs/model.md). Output is
! formatted text (docs/formats.md). Bad input: one line on stderr naming the problem, exit
! status 2, and no output file left behind. The main program of the app layer: it reads
! (io), computes (core, kernels) and writes (io).
program microimpact_f90
  use, intrinsic :: iso_c_binding, only: c_int
  use, intrinsic :: iso_fortran_env, only: error_unit, output_unit
  use mi_kinds, only: dp, i8
  use material, only: material_t, derive_material, check_velocity
  use parameter_error, only: param_error_t
  use case_data, only: case_t
  use case_input, only: read_case
  use messages, only: error_text
  use impact, only: report_t, simulate_impact
  use sweep, only: velocity_grid, run_sweep, threshold_t, find_thresholds
  use report_io, only: write_header, write_impact_table, write_thresholds, &
                       write_trace_columns, trace_to_file, trace_unit, trace_status
  use output_files, only: open_output, close_output, delete_file
  implicit none

  interface  ! C's exit(): ends with a status and no "STOP n" banner on stderr.
    subroutine c_exit(status) bind(c, name='exit')
      import :: c_int
      integer(c_int), value :: status
    end subroutine c_exit
  end interface

  character(len=:), allocatable :: mode, deck, out_path, trace_path, v0_text
  type(case_t) :: c
  type(material_t) :: mat
  logical :: ok
  character(len=512) :: msg

  call parse_arguments()
  call read_case(deck, c, ok, msg)
  if (.not. ok) call fail(trim(msg))
  call derive_checked()
  select case (mode)
  case ('sweep', 'thresholds')
    call sweep_mode()
  case ('run')
    call run_mode()
  case ('check')
    call check_mode()
  end select
  call c_exit(0_c_int)

contains

  ! MODE DECK OUT, run DECK V0 OUT [TRACE] or check DECK; --help prints the usage.
  subroutine parse_arguments()
    integer :: nargs
    deck = ''
    out_path = ''
    trace_path = ''
    v0_text = ''
    nargs = command_argument_count()
    if (nargs < 1) call fail('missing mode; try: microimpact_f90 --help')
    mode = argument(1)
    select case (mode)
    case ('-h', '--help', 'help')
      call usage()
      call c_exit(0_c_int)
    case ('sweep', 'thresholds')
      if (nargs /= 3) call fail(mode//': expected DECK OUT; try: microimpact_f90 --help')
      deck = argument(2)
      out_path = argument(3)
    case ('run')
      if (nargs /= 4 .and. nargs /= 5) &
        call fail('run: expected DECK V0 OUT [TRACE]; try: microimpact_f90 --help')
      deck = argument(2)
      v0_text = argument(3)
      out_path = argument(4)
      if (nargs == 5) trace_path = argument(5)
    case ('check')
      if (nargs /= 2) call fail('check: expected DECK; try: microimpact_f90 --help')
      deck = argument(2)
    case default
      call fail('unknown mode "'//mode//'" (expected sweep, thresholds, run or check)')
    end select
  end subroutine parse_arguments

  ! The derived constants, or a message naming the deck.
  subroutine derive_checked()
    type(param_error_t) :: err
    call derive_material(c%material, mat, err)
    if (err%failed) call fail(error_text(deck, err))
  end subroutine derive_checked

  ! The physical-range guard (docs/model.md section 1.4) for an impact at V0 set by KEY.
  subroutine check_velocity_checked(key, v0)
    character(len=*), intent(in) :: key
    real(dp), intent(in) :: v0
    type(param_error_t) :: err
    call check_velocity(mat, key, v0, err)
    if (err%failed) call fail(error_text(deck, err))
  end subroutine check_velocity_checked

  subroutine check_mode()
    call check_velocity_checked('v_max', c%grid%v_max)
    if (c%has_v0) call check_velocity_checked('v0', c%v0)
    write(output_unit, '(a)') 'valid'
  end subroutine check_mode

  ! sweep and thresholds: the COR curve over the grid, and its thresholds.
  subroutine sweep_mode()
    type(report_t), allocatable :: reps(:)
    type(threshold_t), allocatable :: th(:)
    real(dp), allocatable :: v(:)
    real(dp) :: v_fail
    integer :: u, ios, n_th
    character(len=32) :: buf
    call check_velocity_checked('v_max', c%grid%v_max)
    allocate(v(c%grid%n_points), reps(c%grid%n_points))
    call velocity_grid(c%grid, v)
    call run_sweep(mat, c%reference, v, reps)
    if (mode == 'thresholds') then
      allocate(th(size(v) + 1))
      call find_thresholds(mat, c%reference, reps, th, n_th, ok, v_fail)
      if (.not. ok) then
        write(buf, '(es24.16e3)') v_fail
        call fail('threshold search: the impact at v0 = '//trim(adjustl(buf))// &
                  ' m/s is unfinished within max_steps')
      end if
    end if
    call open_checked(out_path, u)
    call write_header(u, mode, deck, mat, ios)
    if (ios == 0) then
      if (mode == 'sweep') then
        call write_impact_table(u, reps, ios)
      else
        call write_thresholds(u, th, n_th, ios)
      end if
    end if
    call close_checked(u, out_path, ios)
  end subroutine sweep_mode

  ! run: one impact at V0 (- takes the deck's v0), its report and optionally its trace.
  subroutine run_mode()
    type(report_t) :: reps(1)
    real(dp) :: v0
    integer :: u, ios
    v0 = impact_velocity()
    if (len(trace_path) > 0) then
      call open_checked(trace_path, trace_unit)
      call write_header(trace_unit, 'trace', deck, mat, trace_status)
      if (trace_status == 0) call write_trace_columns(trace_unit, trace_status)
      call simulate_impact(mat, v0, c%reference, reps(1), trace_to_file)
      call close_checked(trace_unit, trace_path, trace_status)
    else
      call simulate_impact(mat, v0, c%reference, reps(1))
    end if
    call open_checked(out_path, u)
    call write_header(u, mode, deck, mat, ios)
    if (ios == 0) call write_impact_table(u, reps, ios)
    if (ios /= 0 .and. len(trace_path) > 0) call delete_file(trace_path)
    call close_checked(u, out_path, ios)
  end subroutine run_mode

  ! V0 from the command line as a finite number > 0, or the deck's v0 for "-"; checked.
  real(dp) function impact_velocity() result(v0)
    integer :: ios
    if (v0_text == '-') then
      if (.not. c%has_v0) call fail(deck//': v0: not set in the deck (needed for V0 = -)')
      v0 = c%v0
      call check_velocity_checked('v0', v0)
      return
    end if
    read(v0_text, *, iostat=ios) v0
    if (ios /= 0) call fail('V0: not a number: "'//v0_text//'"')
    if (.not. (v0 > 0.0_dp .and. v0 <= huge(v0))) &
      call fail('V0: must be a finite number > 0 (got "'//v0_text//'")')
    call check_velocity_checked('V0', v0)
  end function impact_velocity

  function argument(i) result(s)
    integer, intent(in) :: i
    character(len=:), allocatable :: s
    integer :: n
    call get_command_argument(i, length=n)
    allocate(character(len=n) :: s)
    if (n > 0) call get_command_argument(i, s)
  end function argument

  subroutine open_checked(path, unit)
    character(len=*), intent(in) :: path
    integer, intent(out) :: unit
    call open_output(path, unit, ok, msg)
    if (.not. ok) call fail(trim(msg))
  end subroutine open_checked

  subroutine close_checked(unit, path, ios_write)
    integer, intent(in) :: unit, ios_write
    character(len=*), intent(in) :: path
    call close_output(unit, path, ios_write, ok, msg)
    if (.not. ok) call fail(trim(msg))
  end subroutine close_checked

  subroutine fail(text)
    character(len=*), intent(in) :: text
    write(error_unit, '(a)') 'microimpact_f90: error: '//text
    call c_exit(2_c_int)
  end subroutine fail

  subroutine usage()
    write(output_unit, '(a)') &
      'usage: microimpact_f90 sweep      DECK OUT', &
      '       microimpact_f90 thresholds DECK OUT', &
      '       microimpact_f90 run        DECK V0 OUT [TRACE]', &
      '       microimpact_f90 check      DECK', &
      '', &
      'The legacy Fortran reference of microimpact (docs/model.md). DECK is a namelist file', &
      'with one group &case holding any of the case keys of docs/model.md (absent keys', &
      'take their defaults); `microimpact deck CASE --out DECK` turns a case file into one', &
      '(the build does it for cases/*.toml: build/decks/*.nml).', &
      '', &
      '  sweep       one impact per velocity of the grid v_min..v_max (n_points, log-spaced)', &
      '  thresholds  critical sticking velocities and the yield velocity of that curve', &
      '  run         one impact at V0 m/s (V0 = - takes v0 from the deck); TRACE, if given,', &
      '              receives every step: step t h v F F_d branch', &
      '  check       read and validate DECK, derive the constants, apply the overlap guard to', &
      '              v_max and v0 (if set); print valid. No simulation, no output file', &
      '', &
      'Output: formatted text, every real in ES25.17E3, null for a missing value.', &
      'Exit status: 0 success, 2 bad input or unwritable output (one line on stderr).'
  end subroutine usage

end program microimpact_f90
