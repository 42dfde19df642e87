! A host in Fortran: replays a trajectory in the replay format through washout's C
! interface and writes t,x_c,y_c,z_c,phi_c,theta_c,psi_c, the numbers of
! `washout replay INPUT --preset PRESET --machine MACHINE --heading washout`; PRESET may
! be a preset file (a path ending in .json): then those of `washout replay INPUT
! --preset-file FILE --machine MACHINE`.
!
! Usage: washout_fortran_host INPUT.csv PRESET|FILE.json MACHINE OUTPUT.csv
program host
  use, intrinsic :: iso_c_binding
  use washout
  implicit none
  character(len=4096) :: input, preset, machine, output, line
  character(kind=c_char), allocatable, target :: preset_c(:), machine_c(:)
  type(washout_config) :: config
  type(washout_input) :: frame
  type(washout_output) :: command
  type(c_ptr) :: filter
  real(c_double), allocatable :: rows(:, :)
  real(c_double), allocatable :: values(:)
  integer :: n, k, u, ios, st, ncol, column(10)

  if (command_argument_count() /= 4) then
    print '(a)', 'usage: washout_fortran_host INPUT.csv PRESET MACHINE OUTPUT.csv'
    stop 2
  end if
  call get_command_argument(1, input)
  call get_command_argument(2, preset)
  call get_command_argument(3, machine)
  call get_command_argument(4, output)

  ! Read every data row (skipping '#' lines), the columns found by name in the header.
  allocate(rows(10, 200000))
  n = 0
  ncol = 0
  open(newunit=u, file=trim(input), status='old', action='read')
  do
    read(u, '(a)', iostat=ios) line
    if (ios /= 0) exit
    if (line(1:1) == '#') cycle
    if (ncol == 0) then
      call find_columns(line, column, ncol)
      if (any(column == 0)) then
        print '(a)', 'no header naming t, phi, theta, psi, ax, ay, az, p, q, r'
        stop 2
      end if
      allocate(values(ncol))
      cycle
    end if
    n = n + 1
    read(line, *) values
    rows(:, n) = values(column)
  end do
  close(u)

  preset_c = c_string(preset)
  machine_c = c_string(machine)
  config%struct_size = c_sizeof(config)
  if (len_trim(preset) > 5 .and. preset(max(1, len_trim(preset) - 4):len_trim(preset)) == '.json') then
    config%preset_file = c_loc(preset_c)
  else
    config%preset = c_loc(preset_c)
  end if
  config%machine = c_loc(machine_c)
  config%dt = rows(1, 2) - rows(1, 1)
  st = washout_create(config, filter)
  if (st /= WASHOUT_OK) then
    print '(2a)', 'washout_create: ', washout_status(st)
    stop 1
  end if

  frame%struct_size = c_sizeof(frame)
  command%struct_size = c_sizeof(command)
  open(newunit=u, file=trim(output), status='replace', action='write')
  write(u, '(a)') 't,x_c,y_c,z_c,phi_c,theta_c,psi_c'
  do k = 1, n
    frame%dt = 0
    if (k > 1) frame%dt = rows(1, k) - rows(1, k - 1)
    frame%attitude = rows(2:4, k)
    frame%accel = rows(5:7, k)
    frame%omega = rows(8:10, k)
    if (k == 1) then
      st = washout_engage(filter, frame)
      if (st /= WASHOUT_OK) exit
    end if
    st = washout_step(filter, frame, command)
    if (st /= WASHOUT_OK) exit
    write(u, '(es25.17e3, 6(",", es25.17e3))') rows(1, k), command%position, command%gimbal_angles
  end do
  close(u)
  call washout_destroy(filter)
  deallocate(rows, values, preset_c, machine_c)
  if (st /= WASHOUT_OK) then
    print '(a, i0, 2a)', 'frame ', k, ': ', washout_status(st)
    stop 1
  end if
  print '(i0, 4a)', n, ' frames through ', trim(preset), ' on ', trim(machine)

contains

  ! The positions (1-based) of t, phi, theta, psi, ax, ay, az, p, q, r in a header line.
  subroutine find_columns(header, column, ncol)
    character(len=*), intent(in) :: header
    integer, intent(out) :: column(10), ncol
    character(len=5), parameter :: names(10) = [character(len=5) :: 't', 'phi', 'theta', 'psi', &
                                                'ax', 'ay', 'az', 'p', 'q', 'r']
    integer :: start, comma, i
    column = 0
    ncol = 0
    start = 1
    do
      comma = index(header(start:), ',')
      ncol = ncol + 1
      if (comma == 0) then
        do i = 1, 10
          if (trim(header(start:)) == trim(names(i))) column(i) = ncol
        end do
        exit
      end if
      do i = 1, 10
        if (header(start:start + comma - 2) == trim(names(i))) column(i) = ncol
      end do
      start = start + comma
    end do
  end subroutine

  function c_string(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char), allocatable :: c(:)
    integer :: i
    allocate(c(len_trim(s) + 1))
    do i = 1, len_trim(s)
      c(i) = s(i:i)
    end do
    c(len_trim(s) + 1) = c_null_char
  end function

end program host
