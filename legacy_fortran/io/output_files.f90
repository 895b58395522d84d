! Output files: opened for writing, and closed so that a failed write leaves no half file
! behind (the file is deleted, unless it is a device). The callers turn a failure into the
! program's error message; nothing here stops the program.
module output_files
  implicit none
  private
  public :: open_output, close_output, delete_file

contains

  ! Open PATH for writing; OK false and MSG set when it cannot be.
  subroutine open_output(path, unit, ok, msg)
    character(len=*), intent(in) :: path
    integer, intent(out) :: unit
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    integer :: ios
    character(len=256) :: iom
    iom = ''
    open(newunit=unit, file=path, status='replace', action='write', iostat=ios, iomsg=iom)
    ok = (ios == 0)
    msg = ''
    if (.not. ok) msg = path//': cannot write: '//trim(iom)
  end subroutine open_output

  ! Close after writing, IOS_WRITE being the status of the writes; a failed write (disk full,
  ! ...) deletes the file rather than leaving half of it. OK false and MSG set on failure.
  subroutine close_output(unit, path, ios_write, ok, msg)
    integer, intent(in) :: unit
    character(len=*), intent(in) :: path
    integer, intent(in) :: ios_write
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    integer :: ios_close
    ok = .false.
    msg = path//': write failed'
    if (ios_write /= 0) then
      if (is_device(path)) then
        close(unit, iostat=ios_close)
      else
        close(unit, status='delete', iostat=ios_close)
      end if
      return
    end if
    flush(unit, iostat=ios_close)
    if (ios_close == 0) close(unit, iostat=ios_close)
    if (ios_close /= 0) then
      call delete_file(path)
      return
    end if
    ok = .true.
    msg = ''
  end subroutine close_output

  ! Standard Fortran cannot tell a device from a file; never delete one (as root, deleting
  ! /dev/full would remove the device node).
  logical function is_device(path)
    character(len=*), intent(in) :: path
    is_device = (index(path, '/dev/') == 1)
  end function is_device

  subroutine delete_file(path)
    character(len=*), intent(in) :: path
    integer :: du, ios_del
    if (is_device(path)) return
    open(newunit=du, file=path, status='old', iostat=ios_del)
    if (ios_del == 0) close(du, status='delete', iostat=ios_del)
  end subroutine delete_file

end module output_files
