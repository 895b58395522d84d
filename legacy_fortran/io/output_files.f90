! Output files, written through the C library's creat, write(2), fsync and close
! (iso_c_binding) rather than Fortran units: libgfortran 12 does not report a failed write(2)
! (ENOSPC on a full disk or on /dev/full, EFBIG past a file-size limit) through iostat, neither
! on WRITE nor on FLUSH nor on CLOSE, and keeps the unwritten records in its buffer
! (docs/robustness.md). Each output is an output_t: 64 KiB of buffer in front of a file
! descriptor; the first failed write(2) is kept (its errno) and stops further writes;
! close_output reports it and deletes a regular file it could not finish (never a /dev path).
! Standard output and standard error are written the same way (write_standard), unbuffered, so
! that no Fortran unit holds output a runtime must flush at exit: flang 19 deadlocks in that
! flush when it fails (stdout on /dev/full), and buffers stderr until exit.
! The callers turn a failure into the program's error message; nothing here stops the program.
module output_files
  use, intrinsic :: iso_c_binding, only: c_char, c_int, c_size_t, c_intptr_t, c_ptr, &
                                         c_null_char, c_f_pointer
  use file_identity, only: own_descriptor
  implicit none
  private
  public :: output_t, open_output, put_line, close_output, delete_file, write_standard

  ! The file descriptors of standard output and standard error.
  integer(c_int), parameter, public :: STDOUT_FD = 1, STDERR_FD = 2

  integer, parameter :: BUFFER_SIZE = 65536
  ! errno values of Linux: an I/O error (a write(2) that wrote nothing), and fsync on a
  ! descriptor that cannot be synced (a FIFO, a device), which is not a failure.
  integer(c_int), parameter :: EIO = 5, EINVAL = 22

  type :: output_t
    integer(c_int) :: fd = -1
    integer(c_int) :: err = 0          ! errno of the first failure, 0 while none
    integer :: n = 0                   ! bytes waiting in the buffer
    character(len=:), allocatable :: path
    character(len=:), allocatable :: buffer   ! BUFFER_SIZE characters while open
  end type output_t

  interface
    function c_creat(path, mode) bind(c, name='creat') result(fd)
      import :: c_char, c_int
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int), value :: mode
      integer(c_int) :: fd
    end function c_creat
    function c_write(fd, buf, count) bind(c, name='write') result(written)
      import :: c_char, c_int, c_size_t, c_intptr_t
      integer(c_int), value :: fd
      character(kind=c_char), intent(in) :: buf(*)
      integer(c_size_t), value :: count
      integer(c_intptr_t) :: written
    end function c_write
    function c_fsync(fd) bind(c, name='fsync') result(rc)
      import :: c_int
      integer(c_int), value :: fd
      integer(c_int) :: rc
    end function c_fsync
    function c_close(fd) bind(c, name='close') result(rc)
      import :: c_int
      integer(c_int), value :: fd
      integer(c_int) :: rc
    end function c_close
    function c_dup(fd) bind(c, name='dup') result(copy)
      import :: c_int
      integer(c_int), value :: fd
      integer(c_int) :: copy
    end function c_dup
    function c_unlink(path) bind(c, name='unlink') result(rc)
      import :: c_char, c_int
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int) :: rc
    end function c_unlink
    function c_strerror(errnum) bind(c, name='strerror') result(text)
      import :: c_int, c_ptr
      integer(c_int), value :: errnum
      type(c_ptr) :: text
    end function c_strerror
    ! glibc's (and musl's) errno.
    function c_errno_location() bind(c, name='__errno_location') result(where)
      import :: c_ptr
      type(c_ptr) :: where
    end function c_errno_location
  end interface

contains

  ! Open PATH for writing (created, or truncated, mode 0666 less the umask; a descriptor of
  ! this process, /dev/stdout or /proc/self/fd/N, is written through as it is: a shell's `>>`
  ! keeps appending); OK false and MSG set when it cannot be.
  subroutine open_output(path, out, ok, msg)
    character(len=*), intent(in) :: path
    type(output_t), intent(inout) :: out
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    out%path = path
    if (.not. allocated(out%buffer)) allocate(character(len=BUFFER_SIZE) :: out%buffer)
    out%n = 0
    out%err = 0
    if (own_descriptor(path) >= 0) then
      out%fd = c_dup(int(own_descriptor(path), c_int))
    else
      out%fd = c_creat(path//c_null_char, int(o'666', c_int))
    end if
    ok = (out%fd >= 0)
    msg = ''
    if (.not. ok) msg = path//': cannot write: '//error_text(errno())
  end subroutine open_output

  ! TEXT and a newline: one record of formatted sequential output.
  subroutine put_line(out, text)
    type(output_t), intent(inout) :: out
    character(len=*), intent(in) :: text
    call put(out, text)
    call put(out, achar(10))
  end subroutine put_line

  subroutine put(out, text)
    type(output_t), intent(inout) :: out
    character(len=*), intent(in) :: text
    if (out%err /= 0) return
    if (out%n + len(text) > BUFFER_SIZE) call drain(out)
    if (len(text) > BUFFER_SIZE) then
      call write_all(out, text)
    else if (out%err == 0) then
      out%buffer(out%n + 1:out%n + len(text)) = text
      out%n = out%n + len(text)
    end if
  end subroutine put

  subroutine drain(out)
    type(output_t), intent(inout) :: out
    if (out%n > 0) call write_all(out, out%buffer(1:out%n))
    out%n = 0
  end subroutine drain

  ! write(2) until every byte is written (a pipe may take fewer at a time); the errno of a
  ! failure is kept in OUT%ERR.
  subroutine write_all(out, text)
    type(output_t), intent(inout) :: out
    character(len=*), intent(in) :: text
    integer(c_size_t) :: done, total
    integer(c_intptr_t) :: written
    done = 0
    total = len(text, kind=c_size_t)
    do while (done < total .and. out%err == 0)
      written = c_write(out%fd, text(done + 1:), total - done)
      if (written < 0) then
        out%err = errno()
      else if (written == 0) then
        out%err = EIO
      else
        done = done + int(written, c_size_t)
      end if
    end do
  end subroutine write_all

  ! Write what is buffered, sync and close: OK false and MSG set ("PATH: cannot write:
  ! REASON") if any write, the sync or the close failed; a regular file is then deleted
  ! rather than left half written.
  subroutine close_output(out, ok, msg)
    type(output_t), intent(inout) :: out
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    call drain(out)
    if (out%err == 0) then
      if (c_fsync(out%fd) /= 0) out%err = errno()
      if (out%err == EINVAL) out%err = 0
    end if
    if (c_close(out%fd) /= 0 .and. out%err == 0) out%err = errno()
    out%fd = -1
    ok = (out%err == 0)
    msg = ''
    if (ok) return
    msg = out%path//': cannot write: '//error_text(out%err)
    call delete_file(out%path)
  end subroutine close_output

  ! TEXT and a newline on standard output or standard error (FD), at once: OK false and MSG
  ! set ("standard output: cannot write: REASON") if the write failed.
  subroutine write_standard(fd, text, ok, msg)
    integer(c_int), intent(in) :: fd
    character(len=*), intent(in) :: text
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    type(output_t) :: out
    out%fd = fd
    call write_all(out, text//achar(10))
    ok = (out%err == 0)
    msg = ''
    if (ok) return
    if (fd == STDOUT_FD) then
      msg = 'standard output: cannot write: '//error_text(out%err)
    else
      msg = 'standard error: cannot write: '//error_text(out%err)
    end if
  end subroutine write_standard

  ! Standard Fortran cannot tell a device from a file; never delete one (as root, deleting
  ! /dev/full would remove the device node), nor what a descriptor of this process names.
  logical function is_device(path)
    character(len=*), intent(in) :: path
    is_device = (index(path, '/dev/') == 1 .or. own_descriptor(path) >= 0)
  end function is_device

  subroutine delete_file(path)
    character(len=*), intent(in) :: path
    integer(c_int) :: rc
    if (is_device(path)) return
    rc = c_unlink(path//c_null_char)
  end subroutine delete_file

  integer(c_int) function errno()
    integer(c_int), pointer :: value
    call c_f_pointer(c_errno_location(), value)
    errno = value
  end function errno

  ! strerror(ERR) as a Fortran string.
  function error_text(err) result(text)
    integer(c_int), intent(in) :: err
    character(len=:), allocatable :: text
    character(kind=c_char), pointer :: chars(:)
    integer :: n, i
    call c_f_pointer(c_strerror(err), chars, [256])
    n = 0
    do while (n < 256)
      if (chars(n + 1) == c_null_char) exit
      n = n + 1
    end do
    allocate(character(len=n) :: text)
    do i = 1, n
      text(i:i) = chars(i)
    end do
  end function error_text

end module output_files
