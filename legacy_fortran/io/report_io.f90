! Formatted text output (docs/formats.md): every real in ES25.17E3, so that a value read
! back from the text is the same double; a missing value is the word null. The lines are
! formatted here (internal writes) and written by output_files, which sees every failed write.
module report_io
  use, intrinsic :: iso_fortran_env, only: compiler_version, compiler_options
  use mi_kinds, only: dp, i8
  use material, only: material_t
  use impact, only: report_t, outcome_name, OUTCOME_REBOUND, OUTCOME_UNFINISHED
  use sweep, only: threshold_t
  use contact_law, only: branch_name
  use output_files, only: output_t, put_line
  implicit none
  private
  public :: write_header, write_impact_table, write_thresholds, write_trace_columns, &
            trace_to_file, trace_out, real_field

  ! The trajectory dump: simulate_impact hands every step to trace_to_file, which writes it
  ! to trace_out (the first failed write is kept there and stops further writes).
  type(output_t), save :: trace_out

  character(len=*), parameter :: RFMT = '(es25.17e3)'
  character(len=*), parameter :: IMPACT_COLUMNS = &
    'v0[m/s] cor[-] outcome yielded h_U[m] F_U[N] F_HA[N] h_A[m] contact_time[s] steps ' // &
    'E_in[J] E_out[J] W_damping[J] W_contact[J] W_contact_closed_form[J] W_plastic[J] ' // &
    'W_adhesion[J]'

contains

  function real_field(x, valid) result(s)
    real(dp), intent(in) :: x
    logical, intent(in) :: valid
    character(len=25) :: s
    if (valid) then
      write(s, RFMT) x
    else
      s = '                     null'
    end if
  end function real_field

  subroutine write_header(out, mode, deck, mat)
    type(output_t), intent(inout) :: out
    character(len=*), intent(in) :: mode, deck
    type(material_t), intent(in) :: mat
    logical :: plastic
    plastic = .not. mat%elastic
    call put_line(out, '# microimpact_f90 '//mode//' (legacy Fortran reference)')
    call put_line(out, '# deck: '//deck)
    call put_line(out, '# compiler: '//compiler_version())
    call put_line(out, '# flags: '//compiler_options())
    call put_line(out, '# E_star[Pa] = '//real_field(mat%E_star, .true.))
    call put_line(out, '# k_H[N/m^1.5] = '//real_field(mat%k_H, .true.))
    call put_line(out, '# h_Y[m] = '//real_field(mat%h_Y, plastic))
    call put_line(out, '# F_Y[N] = '//real_field(mat%F_Y, plastic))
    call put_line(out, '# kappa_p[-] = '//real_field(mat%kappa_p, plastic))
    call put_line(out, '# p_vdW[Pa] = '//real_field(mat%p_vdW, .true.))
    call put_line(out, '# gamma[J/m^2] = '//real_field(mat%gamma, .true.))
    call put_line(out, '# s_c[m] = '//real_field(mat%s_c, .true.))
  end subroutine write_header

  subroutine write_impact_table(out, reps)
    type(output_t), intent(inout) :: out
    type(report_t), intent(in) :: reps(:)
    integer :: i
    logical :: rebound
    character(len=12) :: steps
    call put_line(out, '# columns: '//IMPACT_COLUMNS)
    do i = 1, size(reps)
      rebound = (reps(i)%outcome == OUTCOME_REBOUND)
      write(steps, '(i12)') reps(i)%steps
      call put_line(out, &
        real_field(reps(i)%v0, .true.)//' '// &
        real_field(reps(i)%cor, reps(i)%outcome /= OUTCOME_UNFINISHED)//' '// &
        adjustr(outcome_name(reps(i)%outcome))//' '// &
        merge('1', '0', reps(i)%hist%yielded)//' '// &
        real_field(reps(i)%hist%h_U, .true.)//' '//real_field(reps(i)%hist%F_U, .true.)//' '// &
        real_field(reps(i)%hist%F_HA, .true.)//' '//real_field(reps(i)%hist%h_A, .true.)//' '// &
        real_field(reps(i)%contact_time, reps(i)%has_contact_time)//' '//steps//' '// &
        real_field(reps(i)%E_in, .true.)//' '//real_field(reps(i)%E_out, rebound)//' '// &
        real_field(reps(i)%W_damping, .true.)//' '//real_field(reps(i)%W_contact, rebound)//' '// &
        real_field(reps(i)%W_contact_closed_form, rebound)//' '// &
        real_field(reps(i)%W_plastic, rebound)//' '//real_field(reps(i)%W_adhesion, rebound))
    end do
  end subroutine write_impact_table

  ! Each line ends with a right-adjusted word, never a blank: trim gives the record exactly.
  subroutine write_thresholds(out, th, n_th)
    type(output_t), intent(inout) :: out
    type(threshold_t), intent(in) :: th(:)
    integer, intent(in) :: n_th
    integer :: i
    character(len=10) :: below, above
    character(len=128) :: line
    call put_line(out, '# columns: kind v0[m/s] coincides_with_yield from to')
    do i = 1, n_th
      if (th(i)%is_yield) then
        write(line, '(a8,1x,a,1x,i1,1x,a10,1x,a10)') 'yield', &
          real_field(th(i)%v0, th(i)%found), 0, 'elastic', 'yielded'
      else
        below = outcome_name(th(i)%outcome_below)
        above = outcome_name(th(i)%outcome_above)
        write(line, '(a8,1x,a,1x,i1,1x,a10,1x,a10)') 'sticking', &
          real_field(th(i)%v0, .true.), merge(1, 0, th(i)%coincides_with_yield), &
          adjustr(below), adjustr(above)
      end if
      call put_line(out, trim(line))
    end do
  end subroutine write_thresholds

  subroutine write_trace_columns(out)
    type(output_t), intent(inout) :: out
    call put_line(out, '# columns: step t[s] h[m] v[m/s] F[N] F_d[N] branch')
  end subroutine write_trace_columns

  ! The line ends with the right-adjusted branch name: trim gives the record exactly.
  subroutine trace_to_file(n, t, h, v, F, F_d, branch)
    integer(i8), intent(in) :: n
    real(dp), intent(in) :: t, h, v, F, F_d
    integer, intent(in) :: branch
    character(len=192) :: line
    if (trace_out%err /= 0) return
    write(line, '(i12,5(1x,es25.17e3),1x,a4)') n, t, h, v, F, F_d, adjustr(branch_name(branch))
    call put_line(trace_out, trim(line))
  end subroutine trace_to_file

end module report_io
