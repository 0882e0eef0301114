! OpenFAST's own StC (modules/servodyn/src/StrucCtrl.f90 of the OpenFAST sources, built by
! tests/bench/bench_openfast.py from the tarball, never copied here): ns per StC_UpdateStates step (RK4,
! inputs at t and t + dt, linear interpolation) and per StC_CalcOutput call, one mesh point, on the
! motion tests/c/bench_core.c gives our core (node P: OpenFAST has no node T): the same ring of 1024 steps of tower-top
! accelerations, rotation rate and a small tilt, dt = 5e-4 s.
!
!   bench_openfast_stc DECK N_STEPS ROUNDS
! prints "step_ns <best>", "output_ns <best>" and the final states (best of ROUNDS rounds).
program bench_openfast_stc
   use NWTC_Library
   use StrucCtrl
   use StrucCtrl_Types
   implicit none
   integer, parameter :: RING = 1024
   real(DbKi), parameter :: DT = 5.0e-4_DbKi
   type(StC_InitInputType) :: init
   type(StC_InputType) :: u0, u(2)
   type(StC_ParameterType) :: p
   type(StC_ContinuousStateType) :: x
   type(StC_DiscreteStateType) :: xd
   type(StC_ConstraintStateType) :: z
   type(StC_OtherStateType) :: other
   type(StC_OutputType) :: y
   type(StC_MiscVarType) :: m
   type(StC_InitOutputType) :: initout
   real(DbKi) :: interval, times(2), step_ns, output_ns, el, sink
   real(R8Ki) :: acc(3, 0:RING), omega(3, 0:RING), alpha(3, 0:RING)
   real(R8Ki) :: orient(3, 3, 0:RING)
   integer(IntKi) :: err, n, round, n_steps, rounds, k
   integer(8) :: c0, c1, rate
   character(ErrMsgLen) :: msg
   character(1024) :: deck, arg

   call get_command_argument(1, deck)
   call get_command_argument(2, arg)
   read(arg, *) n_steps
   call get_command_argument(3, arg)
   read(arg, *) rounds
   do k = 0, RING
      call motion(k, acc(:, k), omega(:, k), alpha(:, k), orient(:, :, k))
   end do

   init%InputFile = deck
   init%RootName = 'bench_openfast_stc'
   init%NumMeshPts = 1
   init%Gravity = (/ 0.0_ReKi, 0.0_ReKi, -9.80665_ReKi /)
   allocate(init%InitRefPos(3, 1), init%InitTransDisp(3, 1), init%InitOrient(3, 3, 1), init%InitRefOrient(3, 3, 1))
   init%InitRefPos = 0.0_ReKi
   init%InitTransDisp = 0.0_R8Ki
   init%InitOrient = 0.0_R8Ki
   init%InitRefOrient = 0.0_R8Ki
   do k = 1, 3
      init%InitOrient(k, k, 1) = 1.0_R8Ki
      init%InitRefOrient(k, k, 1) = 1.0_R8Ki
   end do
   interval = DT
   call StC_Init(init, u0, p, x, xd, z, other, y, m, interval, initout, err, msg)
   if (err >= AbortErrLev) call fail(msg)
   do k = 1, 2
      call StC_CopyInput(u0, u(k), MESH_NEWCOPY, err, msg)
      if (err >= AbortErrLev) call fail(msg)
   end do

   step_ns = huge(1.0_DbKi)
   output_ns = huge(1.0_DbKi)
   sink = 0.0_DbKi
   do round = 1, rounds
      x%StC_x = 0.0_ReKi
      call system_clock(c0, rate)
      do n = 0, n_steps - 1
         call set_level(u(1), mod(n, RING))
         call set_level(u(2), mod(n, RING) + 1)
         times = (/ n * DT, (n + 1) * DT /)
         call StC_UpdateStates(times(1), n, u, times, p, x, xd, z, other, m, err, msg)
         if (err >= AbortErrLev) call fail(msg)
      end do
      call system_clock(c1)
      el = real(c1 - c0, DbKi) / real(rate, DbKi) / n_steps * 1.0e9_DbKi
      step_ns = min(step_ns, el)
      call system_clock(c0, rate)
      do n = 0, n_steps - 1
         call set_level(u(1), mod(n, RING))
         x%StC_x(1, 1) = 1.0e-4_ReKi * iand(n, 255)
         call StC_CalcOutput(n * DT, u(1), p, x, xd, z, other, y, m, err, msg)
         if (err >= AbortErrLev) call fail(msg)
         sink = sink + y%Mesh(1)%Force(1, 1)
      end do
      call system_clock(c1)
      el = real(c1 - c0, DbKi) / real(rate, DbKi) / n_steps * 1.0e9_DbKi
      output_ns = min(output_ns, el)
   end do
   print '(A, F12.2)', 'step_ns ', step_ns
   print '(A, F12.2)', 'output_ns ', output_ns
   print '(A, ES12.4)', 'checksum ', sink

contains

   ! The same motion as bench_core.c's motion(): step k of the ring.
   subroutine motion(k, a, w, al, R)
      integer, intent(in) :: k
      real(R8Ki), intent(out) :: a(3), w(3), al(3), R(3, 3)
      real(R8Ki) :: om, s, c
      om = 2.0_R8Ki * Pi_D * 3.0_R8Ki / (RING * DT)
      s = sin(om * k * DT)
      c = cos(om * k * DT)
      a = (/ 0.3_R8Ki * s, 0.15_R8Ki * c, 0.02_R8Ki * s * c /)
      w = (/ 1.0e-3_R8Ki * c, 2.0e-3_R8Ki * s, 0.0_R8Ki /)
      al = (/ -om * 1.0e-3_R8Ki * s, om * 2.0e-3_R8Ki * c, 0.0_R8Ki /)
      call tilt(2.0e-3_R8Ki * s, 1.0e-3_R8Ki * c, R)
   end subroutine motion

   ! bench_core.c's tilt(): angle a about y, then b about x, v_local = R v_global.
   subroutine tilt(a, b, R)
      real(R8Ki), intent(in) :: a, b
      real(R8Ki), intent(out) :: R(3, 3)
      real(R8Ki) :: Ry(3, 3), Rx(3, 3)
      Ry = transpose(reshape((/ cos(a), 0.0_R8Ki, -sin(a), 0.0_R8Ki, 1.0_R8Ki, 0.0_R8Ki, &
                                sin(a), 0.0_R8Ki, cos(a) /), (/ 3, 3 /)))
      Rx = transpose(reshape((/ 1.0_R8Ki, 0.0_R8Ki, 0.0_R8Ki, 0.0_R8Ki, cos(b), sin(b), &
                                0.0_R8Ki, -sin(b), cos(b) /), (/ 3, 3 /)))
      R = matmul(Rx, Ry)
   end subroutine tilt

   subroutine set_level(v, k)
      type(StC_InputType), intent(inout) :: v
      integer, intent(in) :: k
      v%Mesh(1)%TranslationAcc(:, 1) = acc(:, k)
      v%Mesh(1)%RotationVel(:, 1) = omega(:, k)
      v%Mesh(1)%RotationAcc(:, 1) = alpha(:, k)
      v%Mesh(1)%Orientation(:, :, 1) = orient(:, :, k)
   end subroutine set_level

   subroutine fail(text)
      character(*), intent(in) :: text
      print '(A)', 'bench_openfast_stc: '//trim(text)
      stop 1
   end subroutine fail
end program bench_openfast_stc
