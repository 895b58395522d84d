! Formatted text output (docs/formats.md): every real in ES25.17E3, so that a value read
! back from the text is the same double; a missing value is the word null.
module report_io
  use, intrinsic :: iso_fortran_env, only: compiler_version, compiler_options
  use mi_kinds, only: dp, i8
  use mi_version, only: VERSION
  use material, only: material_t, ADH_TOMAS
  use case_data, only: case_t
  use impact, only: report_t, outcome_name, OUTCOME_REBOUND, OUTCOME_STICK
  use sweep, only: threshold_t
  use contact_law, only: branch_name
  implicit none
  private
  public :: write_header, write_impact_table, write_thresholds, write_trace_columns, &
            trace_to_file, trace_unit, trace_status, real_field

  ! The trajectory dump: simulate_impact hands every step to trace_to_file, which writes it
  ! to trace_unit; the first failed write is kept in trace_status and stops further writes.
  integer :: trace_unit = -1
  integer :: trace_status = 0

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
    ! A number that is not finite is never written (docs/model.md section 4.3).
    if (valid .and. abs(x) <= huge(x)) then
      write(s, RFMT) x
    else
      s = '                     null'
    end if
  end function real_field

  ! The head of every table: the program and its version, the deck, the compiler, every input
  ! value (absent keys as null; the same keys as the C++'s, in the same order) and the derived
  ! constants.
  subroutine write_header(u, mode, deck, c, mat, ios)
    integer, intent(in) :: u
    character(len=*), intent(in) :: mode, deck
    type(case_t), intent(in) :: c
    type(material_t), intent(in) :: mat
    integer, intent(out) :: ios
    write(u, '(a)', iostat=ios) '# microimpact_f90 '//mode//' (legacy Fortran reference)'
    if (ios == 0) write(u, '(a)', iostat=ios) '# program: microimpact_f90 '//VERSION// &
                                               ', legacy Fortran reference, reference integrator'
    if (ios == 0) write(u, '(a)', iostat=ios) '# deck: '//deck
    if (ios == 0) write(u, '(a)', iostat=ios) '# compiler: '//compiler_version()
    if (ios == 0) write(u, '(a)', iostat=ios) '# flags: '//compiler_options()
    if (ios == 0) call write_inputs(u, c, ios)
    if (ios == 0) call write_constants(u, mat, ios)
  end subroutine write_header

  subroutine write_inputs(u, c, ios)
    integer, intent(in) :: u
    type(case_t), intent(in) :: c
    integer, intent(out) :: ios
    character(len=12) :: law
    law = 'tomas'
    if (c%material%adhesion_law /= ADH_TOMAS) law = 'plastic-core'
    call input_real(u, 'radius[m]', c%material%radius, .true., ios)
    call input_real(u, 'mass[kg]', c%material%mass, c%material%has_mass, ios)
    call input_real(u, 'density[kg/m^3]', c%material%density, c%material%has_density, ios)
    call input_real(u, 'radius2[m]', c%material%radius2, c%material%has_radius2, ios)
    call input_real(u, 'mass2[kg]', c%material%mass2, c%material%has_mass2, ios)
    call input_real(u, 'density2[kg/m^3]', c%material%density2, c%material%has_density2, ios)
    call input_real(u, 'young[Pa]', c%material%young, .true., ios)
    call input_real(u, 'poisson[-]', c%material%poisson, .true., ios)
    call input_real(u, 'substrate_young[Pa]', c%material%substrate_young, .true., ios)
    call input_real(u, 'substrate_poisson[-]', c%material%substrate_poisson, .true., ios)
    call input_real(u, 'a0[m]', c%material%a0, .true., ios)
    call input_real(u, 'adhesion_force[N]', c%material%adhesion_force, .true., ios)
    call input_real(u, 'hamaker[J]', c%material%hamaker, .true., ios)
    call input_real(u, 'yield_strength[Pa]', c%material%yield_strength, .not. c%material%elastic, ios)
    call input_real(u, 'damping[-]', c%material%damping, .true., ios)
    if (ios == 0) write(u, '(a)', iostat=ios) '# input: adhesion_law = '//trim(law)
    call input_real(u, 'tail_eps[-]', c%material%tail_eps, .true., ios)
    call input_integer(u, 'n_hertz[-]', c%reference%n_hertz, ios)
    call input_integer(u, 'n_gap[-]', c%reference%n_gap, ios)
    call input_integer(u, 'max_steps[-]', c%reference%max_steps, ios)
    call input_real(u, 'v_min[m/s]', c%grid%v_min, .true., ios)
    call input_real(u, 'v_max[m/s]', c%grid%v_max, .true., ios)
    call input_integer(u, 'n_points[-]', c%grid%n_points, ios)
    call input_real(u, 'v0[m/s]', c%v0, c%has_v0, ios)
  end subroutine write_inputs

  subroutine input_real(u, name, x, given, ios)
    integer, intent(in) :: u
    character(len=*), intent(in) :: name
    real(dp), intent(in) :: x
    logical, intent(in) :: given
    integer, intent(inout) :: ios
    if (ios == 0) write(u, '(a)', iostat=ios) '# input: '//name//' = '//trim(adjustl(real_field(x, given)))
  end subroutine input_real

  subroutine input_integer(u, name, n, ios)
    integer, intent(in) :: u
    character(len=*), intent(in) :: name
    integer(i8), intent(in) :: n
    integer, intent(inout) :: ios
    character(len=24) :: buf
    write(buf, '(i0)') n
    if (ios == 0) write(u, '(a)', iostat=ios) '# input: '//name//' = '//trim(buf)
  end subroutine input_integer

  subroutine write_constants(u, mat, ios)
    integer, intent(in) :: u
    type(material_t), intent(in) :: mat
    integer, intent(out) :: ios
    logical :: plastic
    plastic = .not. mat%elastic
    write(u, '(a)', iostat=ios) '# E_star[Pa] = '//real_field(mat%E_star, .true.)
    if (ios == 0) write(u, '(a)', iostat=ios) '# k_H[N/m^1.5] = '//real_field(mat%k_H, .true.)
    if (ios == 0) write(u, '(a)', iostat=ios) '# h_Y[m] = '//real_field(mat%h_Y, plastic)
    if (ios == 0) write(u, '(a)', iostat=ios) '# F_Y[N] = '//real_field(mat%F_Y, plastic)
    if (ios == 0) write(u, '(a)', iostat=ios) '# kappa_p[-] = '//real_field(mat%kappa_p, plastic)
    if (ios == 0) write(u, '(a)', iostat=ios) '# p_vdW[Pa] = '//real_field(mat%p_vdW, .true.)
    if (ios == 0) write(u, '(a)', iostat=ios) '# gamma[J/m^2] = '//real_field(mat%gamma, .true.)
    if (ios == 0) write(u, '(a)', iostat=ios) '# s_c[m] = '//real_field(mat%s_c, .true.)
  end subroutine write_constants

  subroutine write_impact_table(u, reps, ios)
    integer, intent(in) :: u
    type(report_t), intent(in) :: reps(:)
    integer, intent(out) :: ios
    integer :: i
    logical :: rebound
    character(len=12) :: steps
    write(u, '(a)', iostat=ios) '# columns: '//IMPACT_COLUMNS
    do i = 1, size(reps)
      if (ios /= 0) return
      rebound = (reps(i)%outcome == OUTCOME_REBOUND)
      write(steps, '(i12)') reps(i)%steps
      write(u, '(a)', iostat=ios) &
        real_field(reps(i)%v0, .true.)//' '// &
        real_field(reps(i)%cor, reps(i)%outcome == OUTCOME_REBOUND .or. &
                   reps(i)%outcome == OUTCOME_STICK)//' '// &
        adjustr(outcome_name(reps(i)%outcome))//' '// &
        merge('1', '0', reps(i)%hist%yielded)//' '// &
        real_field(reps(i)%hist%h_U, .true.)//' '//real_field(reps(i)%hist%F_U, .true.)//' '// &
        real_field(reps(i)%hist%F_HA, .true.)//' '//real_field(reps(i)%hist%h_A, .true.)//' '// &
        real_field(reps(i)%contact_time, reps(i)%has_contact_time)//' '//steps//' '// &
        real_field(reps(i)%E_in, .true.)//' '//real_field(reps(i)%E_out, rebound)//' '// &
        real_field(reps(i)%W_damping, .true.)//' '//real_field(reps(i)%W_contact, rebound)//' '// &
        real_field(reps(i)%W_contact_closed_form, rebound)//' '// &
        real_field(reps(i)%W_plastic, rebound)//' '//real_field(reps(i)%W_adhesion, rebound)
    end do
  end subroutine write_impact_table

  subroutine write_thresholds(u, th, n_th, ios)
    integer, intent(in) :: u
    type(threshold_t), intent(in) :: th(:)
    integer, intent(in) :: n_th
    integer, intent(out) :: ios
    integer :: i
    character(len=10) :: below, above
    write(u, '(a)', iostat=ios) '# columns: kind v0[m/s] coincides_with_yield from to'
    do i = 1, n_th
      if (ios /= 0) return
      if (th(i)%is_yield) then
        write(u, '(a8,1x,a,1x,i1,1x,a10,1x,a10)', iostat=ios) 'yield', &
          real_field(th(i)%v0, th(i)%found), 0, 'elastic', 'yielded'
      else
        below = outcome_name(th(i)%outcome_below)
        above = outcome_name(th(i)%outcome_above)
        write(u, '(a8,1x,a,1x,i1,1x,a10,1x,a10)', iostat=ios) 'sticking', &
          real_field(th(i)%v0, .true.), merge(1, 0, th(i)%coincides_with_yield), &
          adjustr(below), adjustr(above)
      end if
    end do
  end subroutine write_thresholds

  subroutine write_trace_columns(u, ios)
    integer, intent(in) :: u
    integer, intent(out) :: ios
    write(u, '(a)', iostat=ios) '# columns: step t[s] h[m] v[m/s] F[N] F_d[N] branch'
  end subroutine write_trace_columns

  subroutine trace_to_file(n, t, h, v, F, F_d, branch)
    integer(i8), intent(in) :: n
    real(dp), intent(in) :: t, h, v, F, F_d
    integer, intent(in) :: branch
    if (trace_status /= 0) return
    write(trace_unit, '(i12,5(1x,a),1x,a4)', iostat=trace_status) &
      n, real_field(t, .true.), real_field(h, .true.), real_field(v, .true.), real_field(F, .true.), &
      real_field(F_d, .true.), adjustr(branch_name(branch))
  end subroutine trace_to_file

end module report_io
