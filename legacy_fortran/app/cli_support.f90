! What the modes of microimpact_f90 share (the C++ twin: cpp/app/cli_support.cpp): ending the
! program with a message and a status, warnings and notes on stderr, the checks before an
! impact or a sweep runs (docs/model.md sections 1.4 and 5.2), command-line arguments and
! output files that end the program when they cannot be opened or finished.
module cli_support
  use, intrinsic :: iso_c_binding, only: c_int
  use mi_kinds, only: dp, i8
  use material, only: material_t, check_velocity
  use parameter_error, only: param_error_t
  use impact, only: reference_options_t, report_t, OUTCOME_UNFINISHED, OUTCOME_FAILED
  use impact_checks, only: check_impact, check_sweep, warning_t, impact_warnings, sweep_warnings
  use messages, only: error_text, failure_text, warning_text, integer_text
  use output_files, only: output_t, open_output, close_output, write_standard, STDOUT_FD, STDERR_FD
  use file_identity, only: same_file, own_descriptor
  implicit none
  private
  public :: c_exit, fail, fail_numerical, warn, note, say, print_line, prepare_impact, &
            prepare_sweep, warn_about_sweep, argument, open_checked, close_checked, &
            check_distinct_files, EXIT_NUMERICAL_FAILURE

  ! A result that broke a validity check (docs/model.md section 4.3).
  integer(c_int), parameter :: EXIT_NUMERICAL_FAILURE = 3_c_int

  interface
    ! C's exit(): ends with a status and no "STOP n" banner on stderr.
    subroutine c_exit(status) bind(c, name='exit')
      import :: c_int
      integer(c_int), value :: status
    end subroutine c_exit
  end interface

contains

  ! Bad input or unwritable output: one line on stderr, exit status 2.
  subroutine fail(text)
    character(len=*), intent(in) :: text
    call say('microimpact_f90: error: '//text)
    call c_exit(2_c_int)
  end subroutine fail

  ! A numerical failure: one line on stderr, exit status 3.
  subroutine fail_numerical(text)
    character(len=*), intent(in) :: text
    call say('microimpact_f90: error: '//text)
    call c_exit(EXIT_NUMERICAL_FAILURE)
  end subroutine fail_numerical

  subroutine warn(deck, text)
    character(len=*), intent(in) :: deck, text
    call say('microimpact_f90: warning: '//deck//': '//text)
  end subroutine warn

  subroutine note(deck, text)
    character(len=*), intent(in) :: deck, text
    call say('microimpact_f90: note: '//deck//': '//text)
  end subroutine note

  ! One line on stderr (output_files: through write(2), never a Fortran unit); if even that
  ! fails there is nowhere left to say so.
  subroutine say(text)
    character(len=*), intent(in) :: text
    logical :: ok
    character(len=64) :: msg
    call write_standard(STDERR_FD, text, ok, msg)
  end subroutine say

  ! One line on stdout, or the program ends with exit status 2 naming standard output.
  subroutine print_line(text)
    character(len=*), intent(in) :: text
    logical :: ok
    character(len=128) :: msg
    call write_standard(STDOUT_FD, text, ok, msg)
    if (.not. ok) call fail(trim(msg))
  end subroutine print_line

  ! One impact at V0 (set by KEY): the physical-range guard and the scheme's limits, or the
  ! program ends; the warnings go to stderr.
  subroutine prepare_impact(deck, mat, opts, key, v0)
    character(len=*), intent(in) :: deck, key
    type(material_t), intent(in) :: mat
    type(reference_options_t), intent(in) :: opts
    real(dp), intent(in) :: v0
    type(param_error_t) :: err
    type(warning_t) :: w(2)
    integer :: i, n
    call check_velocity(mat, key, v0, err)
    call check_impact(mat, v0, opts, err)
    if (err%failed) call fail(error_text(deck, err))
    call impact_warnings(mat, v0, opts, w, n)
    do i = 1, n
      call warn(deck, warning_text(w(i)))
    end do
  end subroutine prepare_impact

  ! A sweep over V: the guard at the largest velocity, the last (KEY: v_max, or the list's
  ! velocities[n]) and the scheme's limits at every velocity; each kind of warning once, at
  ! its worst velocity.
  subroutine prepare_sweep(deck, mat, opts, key, v)
    character(len=*), intent(in) :: deck, key
    type(material_t), intent(in) :: mat
    type(reference_options_t), intent(in) :: opts
    real(dp), intent(in) :: v(:)
    type(param_error_t) :: err
    type(warning_t) :: worst(2)
    integer :: k
    call check_velocity(mat, key, v(size(v)), err)
    call check_sweep(mat, v, opts, err)
    if (err%failed) call fail(error_text(deck, err))
    call sweep_warnings(mat, v, opts, worst)
    do k = 1, 2
      if (worst(k)%kind /= 0) call warn(deck, warning_text(worst(k)))
    end do
  end subroutine prepare_sweep

  ! Unfinished and failed impacts of a sweep, said on stderr; the index of the first failed
  ! one in FIRST_FAILED (0: none).
  subroutine warn_about_sweep(deck, reps, max_steps, first_failed)
    character(len=*), intent(in) :: deck
    type(report_t), intent(in) :: reps(:)
    integer(i8), intent(in) :: max_steps
    integer, intent(out) :: first_failed
    integer :: i, n_unfinished, n_failed
    n_unfinished = count(reps%outcome == OUTCOME_UNFINISHED)
    n_failed = count(reps%outcome == OUTCOME_FAILED)
    first_failed = 0
    do i = size(reps), 1, -1
      if (reps(i)%outcome == OUTCOME_FAILED) first_failed = i
    end do
    if (n_unfinished > 0) call warn(deck, integer_text(int(n_unfinished, i8))//' of '// &
                                    integer_text(int(size(reps), i8))// &
                                    ' impacts unfinished within max_steps = '//integer_text(max_steps))
    if (n_failed > 0) call warn(deck, integer_text(int(n_failed, i8))//' of '// &
                                integer_text(int(size(reps), i8))// &
                                ' impacts failed (outcome failed, no COR); the first: '// &
                                failure_text(reps(first_failed)))
  end subroutine warn_about_sweep

  ! Command-line argument I, of its own length.
  function argument(i) result(s)
    integer, intent(in) :: i
    character(len=:), allocatable :: s
    integer :: n
    call get_command_argument(i, length=n)
    allocate(character(len=n) :: s)
    if (n > 0) call get_command_argument(i, s)
  end function argument

  subroutine open_checked(path, out)
    character(len=*), intent(in) :: path
    type(output_t), intent(inout) :: out
    logical :: ok
    character(len=512) :: msg
    call open_output(path, out, ok, msg)
    if (.not. ok) call fail(trim(msg))
  end subroutine open_checked

  subroutine close_checked(out)
    type(output_t), intent(inout) :: out
    logical :: ok
    character(len=512) :: msg
    call close_output(out, ok, msg)
    if (.not. ok) call fail(trim(msg))
  end subroutine close_checked

  ! No output replaces the deck or the other output (the C++ twin: check_distinct_files),
  ! decided by the file system; a descriptor of this process is written in place and
  ! replaces nothing. TRACE_PATH may be empty.
  subroutine check_distinct_files(deck, out_path, trace_path)
    character(len=*), intent(in) :: deck, out_path, trace_path
    call refuse_output_on_deck('OUT', out_path, deck)
    call refuse_output_on_deck('TRACE', trace_path, deck)
    if (len(trace_path) == 0 .or. own_descriptor(out_path) >= 0 .or. own_descriptor(trace_path) >= 0) return
    if (same_file(out_path, trace_path)) &
      call fail('OUT '//out_path//' and TRACE '//trace_path//' are the same file: give one of them another name')
  end subroutine check_distinct_files

  subroutine refuse_output_on_deck(name, path, deck)
    character(len=*), intent(in) :: name, path, deck
    if (len(path) == 0 .or. own_descriptor(path) >= 0) return
    if (same_file(path, deck)) &
      call fail(name//' '//path//' is the deck '//deck//': an output never replaces an input')
  end subroutine refuse_output_on_deck

end module cli_support
