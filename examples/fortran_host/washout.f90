! The C interface of washout (include/washout/washout.h) for Fortran 2003 and later, by
! ISO_C_BINDING: the report's own language calling the port.  The derived types have the
! layout of the C structs; set struct_size to c_sizeof(the variable).
module washout
  use, intrinsic :: iso_c_binding
  implicit none
  private
  public :: washout_config, washout_input, washout_output
  public :: washout_create, washout_engage, washout_step, washout_idle, washout_freeze, &
            washout_resume, washout_park, washout_destroy, washout_status
  public :: WASHOUT_OK, WASHOUT_HEADING_DEFAULT, WASHOUT_ACCEL_INERTIAL, &
            WASHOUT_ACCEL_SPECIFIC_FORCE

  integer(c_int), parameter :: WASHOUT_OK = 0
  integer(c_int), parameter :: WASHOUT_HEADING_DEFAULT = 0
  integer(c_int), parameter :: WASHOUT_ACCEL_INERTIAL = 0, WASHOUT_ACCEL_SPECIFIC_FORCE = 1

  type, bind(c) :: washout_config
    integer(c_size_t) :: struct_size = 0
    type(c_ptr) :: preset = c_null_ptr    ! NUL-terminated: see c_string
    type(c_ptr) :: machine = c_null_ptr
    real(c_double) :: dt = 0
    integer(c_int) :: heading = WASHOUT_HEADING_DEFAULT
    type(c_ptr) :: algorithm = c_null_ptr    ! "quasi-optimum" or "classical"; null: the quasi-optimum
    type(c_ptr) :: preset_file = c_null_ptr  ! a preset file's path, or null (washout.h)
  end type

  type, bind(c) :: washout_input
    integer(c_size_t) :: struct_size = 0
    real(c_double) :: dt = 0
    real(c_double) :: attitude(3) = 0    ! phi, theta, psi, rad
    real(c_double) :: accel(3) = 0       ! ft/s^2, as accel_kind says
    integer(c_int) :: accel_kind = WASHOUT_ACCEL_INERTIAL
    real(c_double) :: gravity = 0
    real(c_double) :: omega(3) = 0       ! p, q, r, rad/s
  end type

  type, bind(c) :: washout_output
    integer(c_size_t) :: struct_size = 0
    real(c_double) :: position(3) = 0, gimbal_angles(3) = 0, velocity(3) = 0, gimbal_rates(3) = 0
    real(c_double) :: legs(6) = 0
    integer(c_int) :: limited = 0        ! unsigned in C
    integer(c_int) :: state = 0
  end type

  interface
    integer(c_int) function washout_create(config, filter) bind(c, name="washout_create")
      import :: c_int, c_ptr, washout_config
      type(washout_config), intent(in) :: config
      type(c_ptr), intent(out) :: filter
    end function
    integer(c_int) function washout_engage(filter, first) bind(c, name="washout_engage")
      import :: c_int, c_ptr, washout_input
      type(c_ptr), value :: filter
      type(washout_input), intent(in) :: first
    end function
    integer(c_int) function washout_step(filter, frame, command) bind(c, name="washout_step")
      import :: c_int, c_ptr, washout_input, washout_output
      type(c_ptr), value :: filter
      type(washout_input), intent(in) :: frame
      type(washout_output), intent(inout) :: command
    end function
    integer(c_int) function washout_idle(filter, command) bind(c, name="washout_idle")
      import :: c_int, c_ptr, washout_output
      type(c_ptr), value :: filter
      type(washout_output), intent(inout) :: command
    end function
    integer(c_int) function washout_freeze(filter) bind(c, name="washout_freeze")
      import :: c_int, c_ptr
      type(c_ptr), value :: filter
    end function
    integer(c_int) function washout_resume(filter) bind(c, name="washout_resume")
      import :: c_int, c_ptr
      type(c_ptr), value :: filter
    end function
    integer(c_int) function washout_park(filter) bind(c, name="washout_park")
      import :: c_int, c_ptr
      type(c_ptr), value :: filter
    end function
    subroutine washout_destroy(filter) bind(c, name="washout_destroy")
      import :: c_ptr
      type(c_ptr), value :: filter
    end subroutine
    type(c_ptr) function status_string(status) bind(c, name="washout_status_string")
      import :: c_int, c_ptr
      integer(c_int), value :: status
    end function
    integer(c_size_t) function c_strlen(s) bind(c, name="strlen")
      import :: c_size_t, c_ptr
      type(c_ptr), value :: s
    end function
  end interface

contains

  ! The English description of a status code, as a Fortran string.
  function washout_status(status) result(text)
    integer(c_int), intent(in) :: status
    character(len=:), allocatable :: text
    character(kind=c_char), pointer :: chars(:)
    type(c_ptr) :: p
    integer :: i, n
    p = status_string(status)
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: text)
    do i = 1, n
      text(i:i) = chars(i)
    end do
  end function

end module washout
