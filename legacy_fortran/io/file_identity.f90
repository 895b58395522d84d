! Which file a path names, as the file system decides it (the C++ twin: cpp/io/src/output_path.cpp),
! so that no output replaces the deck or another output of the same run (docs/robustness.md,
! "Output paths"), and which paths are descriptors of this process (/dev/stdout, /dev/fd/N,
! /proc/self/fd/N): written through the descriptor, so that a shell's `>>` keeps appending and
! nothing is truncated. Through the C library (iso_c_binding): standard Fortran has neither
! device and inode numbers nor a canonical path.
module file_identity
  use, intrinsic :: iso_c_binding, only: c_char, c_int, c_long, c_ptr, c_null_char, c_associated
  implicit none
  private
  public :: same_file, own_descriptor

  ! The head of struct stat on 64-bit Linux (x86_64 and aarch64 alike: st_dev, then st_ino);
  ! the rest is room for the remainder of the structure (144 bytes on x86_64, 128 on aarch64).
  type, bind(c) :: stat_head_t
    integer(c_long) :: dev, ino
    integer(c_long) :: rest(32)
  end type stat_head_t

  integer, parameter :: PATH_MAX = 4096

  interface
    function c_stat(path, buf) bind(c, name='stat') result(rc)
      import :: c_char, c_int, stat_head_t
      character(kind=c_char), intent(in) :: path(*)
      type(stat_head_t), intent(out) :: buf
      integer(c_int) :: rc
    end function c_stat
    function c_realpath(path, resolved) bind(c, name='realpath') result(p)
      import :: c_char, c_ptr
      character(kind=c_char), intent(in) :: path(*)
      character(kind=c_char), intent(out) :: resolved(*)
      type(c_ptr) :: p
    end function c_realpath
  end interface

contains

  ! A and B are one file: the same device and inode where both exist; else the same canonical
  ! directory (links, `.` and `..` resolved) and the same name.
  logical function same_file(a, b)
    character(len=*), intent(in) :: a, b
    type(stat_head_t) :: sa, sb
    character(len=:), allocatable :: ca, cb
    if (c_stat(a//c_null_char, sa) == 0 .and. c_stat(b//c_null_char, sb) == 0) then
      same_file = (sa%dev == sb%dev .and. sa%ino == sb%ino)
      return
    end if
    ca = canonical(a)
    cb = canonical(b)
    same_file = (len(ca) > 0 .and. ca == cb)
  end function same_file

  ! The descriptor N a path names in this process (/dev/stdout 1, /dev/stderr 2, /dev/fd/N,
  ! /proc/self/fd/N), or -1.
  integer function own_descriptor(path) result(fd)
    character(len=*), intent(in) :: path
    fd = -1
    if (path == '/dev/stdout') then
      fd = 1
    else if (path == '/dev/stderr') then
      fd = 2
    else if (index(path, '/dev/fd/') == 1) then
      fd = digits_value(path(9:))
    else if (index(path, '/proc/self/fd/') == 1) then
      fd = digits_value(path(15:))
    end if
  end function own_descriptor

  ! TEXT as a small non-negative integer (1 to 6 digits), or -1.
  integer function digits_value(text) result(n)
    character(len=*), intent(in) :: text
    integer :: i
    n = -1
    if (len(text) < 1 .or. len(text) > 6) return
    if (verify(text, '0123456789') /= 0) return
    n = 0
    do i = 1, len(text)
      n = 10 * n + (iachar(text(i:i)) - iachar('0'))
    end do
  end function digits_value

  ! The canonical directory of PATH joined with its last name, or '' when the directory does
  ! not exist.
  function canonical(path) result(full)
    character(len=*), intent(in) :: path
    character(len=:), allocatable :: full, dir
    integer :: slash
    logical :: ok
    slash = index(path, '/', back=.true.)
    if (slash == 0) then
      call real_path('.', dir, ok)
    else if (slash == 1) then
      call real_path('/', dir, ok)
    else
      call real_path(path(:slash - 1), dir, ok)
    end if
    full = ''
    if (.not. ok) return
    if (dir == '/') then
      full = '/'//path(slash + 1:)
    else
      full = dir//'/'//path(slash + 1:)
    end if
  end function canonical

  ! realpath(3) of an existing directory.
  subroutine real_path(dir, text, ok)
    character(len=*), intent(in) :: dir
    character(len=:), allocatable, intent(out) :: text
    logical, intent(out) :: ok
    character(kind=c_char) :: buf(PATH_MAX + 1)
    integer :: n, i
    text = ''
    ok = c_associated(c_realpath(dir//c_null_char, buf))
    if (.not. ok) return
    n = 0
    do while (n < PATH_MAX)
      if (buf(n + 1) == c_null_char) exit
      n = n + 1
    end do
    text = repeat(' ', n)
    do i = 1, n
      text(i:i) = buf(i)
    end do
  end subroutine real_path

end module file_identity
