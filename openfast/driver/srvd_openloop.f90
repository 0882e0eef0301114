! Open-loop ServoDyn driver: runs a ServoDyn input file's structural controllers under a prescribed motion of
! every StC mesh (nacelle, tower, blade roots, platform) and writes ServoDyn's output channels at full precision.
!   srvd_openloop SRVD_FILE OUT_FILE [DT NSTEPS [MOTION_FILE]]
! MOTION_FILE receives the prescribed motion of every StC mesh node at t = -dt, 0, dt, ..., NSTEPS dt (per node:
! TranslationDisp, Orientation column by column, TranslationVel, RotationVel, TranslationAcc, RotationAcc), so
! the loads can be recomputed from the motion ServoDyn saw (tests/openfast/test_openfast_servodyn.py).
! Built against any servodynlib (OpenFAST's own or the one with stc_tmdi's StrucCtrl), so the two can be compared
! channel by channel (tests/openfast/test_openfast_openloop.py).  It exists because ServoDyn's own driver cannot exercise
! StCs (it never moves their meshes).  The glue code's conventions are kept: three input levels (InterpOrder 2)
! at t + dt, t, t - dt; UpdateStates(t, n) then CalcOutput at t + dt.
program srvd_openloop
   use NWTC_Library
   use ServoDyn_Types
   use ServoDyn
   implicit none
   integer, parameter :: NumInp = 3
   type(SrvD_InitInputType) :: InitIn
   type(SrvD_InitOutputType) :: InitOut
   type(SrvD_InputType) :: u(NumInp)
   type(SrvD_ParameterType) :: p
   type(SrvD_ContinuousStateType) :: x
   type(SrvD_DiscreteStateType) :: xd
   type(SrvD_ConstraintStateType) :: z
   type(SrvD_OtherStateType) :: OtherState
   type(SrvD_OutputType) :: y
   type(SrvD_MiscVarType) :: m
   real(DbKi) :: dt, t, InputTime(NumInp)
   integer(IntKi) :: n, nsteps, j, un, ErrStat
   character(ErrMsgLen) :: ErrMsg
   character(1024) :: arg, outfile, motionfile

   call NWTC_Init(ProgNameIN='srvd_openloop')
   if (command_argument_count() < 2) call ProgAbort('usage: srvd_openloop SRVD_FILE OUT_FILE [DT NSTEPS]')
   call get_command_argument(1, InitIn%InputFile)
   call get_command_argument(2, outfile)
   dt = 0.01_DbKi
   nsteps = 1000
   if (command_argument_count() >= 4) then
      call get_command_argument(3, arg); read(arg, *) dt
      call get_command_argument(4, arg); read(arg, *) nsteps
   end if
   motionfile = ''
   if (command_argument_count() >= 5) call get_command_argument(5, motionfile)

   call set_init_input(InitIn)
   call SrvD_Init(InitIn, u(1), p, x, xd, z, OtherState, y, m, dt, InitOut, ErrStat, ErrMsg)
   call check('SrvD_Init')
   do j = 2, NumInp
      call SrvD_CopyInput(u(1), u(j), MESH_NEWCOPY, ErrStat, ErrMsg)
      call check('SrvD_CopyInput')
   end do

   if (len_trim(motionfile) > 0) call record_motion(u(2))

   call GetNewUnit(un, ErrStat, ErrMsg)
   open(un, file=trim(outfile), status='replace', action='write')
   write(un, '(A)', advance='no') 'Time'
   do j = 1, size(InitOut%WriteOutputHdr)
      write(un, '(1X,A)', advance='no') trim(InitOut%WriteOutputHdr(j))
   end do
   write(un, *)

   t = 0.0_DbKi
   call set_motion(u(1), t)
   call SrvD_CalcOutput(t, u(1), p, x, xd, z, OtherState, y, m, ErrStat, ErrMsg)
   call check('SrvD_CalcOutput')
   call write_row(t)
   do n = 0, nsteps - 1
      t = n * dt
      do j = 1, NumInp
         InputTime(j) = t - (j - 2) * dt
         call set_motion(u(j), InputTime(j))
      end do
      call SrvD_UpdateStates(t, n, u, InputTime, p, x, xd, z, OtherState, m, ErrStat, ErrMsg)
      call check('SrvD_UpdateStates')
      call SrvD_CalcOutput(t + dt, u(1), p, x, xd, z, OtherState, y, m, ErrStat, ErrMsg)
      call check('SrvD_CalcOutput')
      call write_row(t + dt)
   end do
   close(un)
   call SrvD_End(u(1), p, x, xd, z, OtherState, y, m, ErrStat, ErrMsg)
   call NormStop()

contains

   subroutine check(where)
      character(*), intent(in) :: where
      if (ErrStat /= ErrID_None) call WrScr(trim(where)//': '//trim(ErrMsg))
      if (ErrStat >= AbortErrLev) call ProgAbort(trim(where)//' failed')
   end subroutine

   !> The motion of every StC mesh node (nacelle, tower, substructure, blades) at every sample time, into
   !> motionfile; uu is scratch (its motion is overwritten before the run uses it).
   subroutine record_motion(uu)
      type(SrvD_InputType), intent(inout) :: uu
      integer :: um, k, a, b
      call GetNewUnit(um, ErrStat, ErrMsg)
      open(um, file=trim(motionfile), status='replace', action='write')
      do k = -1, nsteps
         call set_motion(uu, k * dt)
         write(um, '(ES24.16E3)', advance='no') k * dt
         if (allocated(uu%NStCMotionMesh)) then
            do a = 1, size(uu%NStCMotionMesh); call write_mesh(um, uu%NStCMotionMesh(a)); end do
         end if
         if (allocated(uu%TStCMotionMesh)) then
            do a = 1, size(uu%TStCMotionMesh); call write_mesh(um, uu%TStCMotionMesh(a)); end do
         end if
         if (allocated(uu%SStCMotionMesh)) then
            do a = 1, size(uu%SStCMotionMesh); call write_mesh(um, uu%SStCMotionMesh(a)); end do
         end if
         if (allocated(uu%BStCMotionMesh)) then
            do b = 1, size(uu%BStCMotionMesh, 2)
               do a = 1, size(uu%BStCMotionMesh, 1); call write_mesh(um, uu%BStCMotionMesh(a, b)); end do
            end do
         end if
         write(um, *)
      end do
      close(um)
   end subroutine

   subroutine write_mesh(um, mesh)
      integer, intent(in) :: um
      type(MeshType), intent(in) :: mesh
      integer :: k
      do k = 1, mesh%Nnodes
         write(um, '(24(1X,ES24.16E3))', advance='no') mesh%TranslationDisp(:, k), mesh%Orientation(:, :, k), &
            mesh%TranslationVel(:, k), mesh%RotationVel(:, k), mesh%TranslationAcc(:, k), mesh%RotationAcc(:, k)
      end do
   end subroutine

   subroutine write_row(time)
      real(DbKi), intent(in) :: time
      write(un, '(ES24.16E3)', advance='no') time
      do j = 1, size(y%WriteOutput)
         write(un, '(1X,ES24.16E3)', advance='no') y%WriteOutput(j)
      end do
      write(un, *)
   end subroutine

   !> A 3-bladed turbine: tower base at the origin, nacelle at 150 m, blade roots on a 3 m hub radius, the
   !> platform reference point at the origin; every reference orientation the identity except the blades'.
   subroutine set_init_input(ii)
      type(SrvD_InitInputType), intent(inout) :: ii
      integer :: k
      real(R8Ki) :: ang(3)
      ii%RootName = outfile(1:max(1, index(outfile, '.', back=.true.) - 1))
      ii%NumBl = 3
      ii%Gravity = [0.0_ReKi, 0.0_ReKi, -9.80665_ReKi]
      ii%InterpOrder = 2
      ii%Linearize = .false.
      ii%TMax = nsteps * dt
      ii%AirDens = 1.225_ReKi
      ii%AvgWindSpeed = 10.0_ReKi
      ii%NacRefPos = [0.0_ReKi, 0.0_ReKi, 150.0_ReKi]
      ii%NacTransDisp = 0.0_R8Ki
      ii%NacRefOrient = identity3()
      ii%NacOrient = identity3()
      ii%TwrBaseRefPos = 0.0_ReKi
      ii%TwrBaseTransDisp = 0.0_R8Ki
      ii%TwrBaseRefOrient = identity3()
      ii%TwrBaseOrient = identity3()
      ii%PtfmRefPos = 0.0_ReKi
      ii%PtfmTransDisp = 0.0_R8Ki
      ii%PtfmRefOrient = identity3()
      ii%PtfmOrient = identity3()
      call AllocAry(ii%BladeRootRefPos, 3, 3, 'BladeRootRefPos', ErrStat, ErrMsg)
      call AllocAry(ii%BladeRootTransDisp, 3, 3, 'BladeRootTransDisp', ErrStat, ErrMsg)
      call AllocAry(ii%BladeRootRefOrient, 3, 3, 3, 'BladeRootRefOrient', ErrStat, ErrMsg)
      call AllocAry(ii%BladeRootOrient, 3, 3, 3, 'BladeRootOrient', ErrStat, ErrMsg)
      call AllocAry(ii%BlPitchInit, 3, 'BlPitchInit', ErrStat, ErrMsg)
      ii%BlPitchInit = 0.0_ReKi
      do k = 1, 3
         ang = [real(k - 1, R8Ki) * TwoPi_R8 / 3.0_R8Ki, 0.1_R8Ki, 0.05_R8Ki]   ! azimuth, cone, pitch
         ii%BladeRootRefOrient(:, :, k) = EulerConstruct(ang)
         ii%BladeRootOrient(:, :, k) = ii%BladeRootRefOrient(:, :, k)
         ii%BladeRootRefPos(:, k) = ii%NacRefPos + real(3.0_R8Ki * ii%BladeRootRefOrient(3, :, k), ReKi)
         ii%BladeRootTransDisp(:, k) = 0.0_R8Ki
      end do
   end subroutine

   function identity3() result(r)
      real(R8Ki) :: r(3, 3)
      integer :: k
      r = 0.0_R8Ki
      do k = 1, 3
         r(k, k) = 1.0_R8Ki
      end do
   end function

   subroutine set_motion(uu, time)
      type(SrvD_InputType), intent(inout) :: uu
      real(DbKi), intent(in) :: time
      integer :: a, b
      if (allocated(uu%NStCMotionMesh)) then
         do a = 1, size(uu%NStCMotionMesh)
            call move(uu%NStCMotionMesh(a), time, 1.0_R8Ki)
         end do
      end if
      if (allocated(uu%TStCMotionMesh)) then
         do a = 1, size(uu%TStCMotionMesh)
            call move(uu%TStCMotionMesh(a), time, 0.8_R8Ki)
         end do
      end if
      if (allocated(uu%SStCMotionMesh)) then
         do a = 1, size(uu%SStCMotionMesh)
            call move(uu%SStCMotionMesh(a), time, 0.5_R8Ki)
         end do
      end if
      if (allocated(uu%BStCMotionMesh)) then
         do b = 1, size(uu%BStCMotionMesh, 2)
            do a = 1, size(uu%BStCMotionMesh, 1)
               call move(uu%BStCMotionMesh(a, b), time, 1.0_R8Ki + 0.3_R8Ki * a)
            end do
         end do
      end if
   end subroutine

   !> A smooth two-frequency motion of every node, translations of order 0.5 m and rotations of order 0.02 rad,
   !> velocities and accelerations its exact derivatives (scale s varies it between components).
   subroutine move(mesh, time, s)
      type(MeshType), intent(inout) :: mesh
      real(DbKi), intent(in) :: time
      real(R8Ki), intent(in) :: s
      real(R8Ki), parameter :: w1 = 1.3_R8Ki, w2 = 3.7_R8Ki
      real(R8Ki) :: amp(3), ph(3), th(3), thd(3), thdd(3), tt
      integer :: k, i
      tt = real(time, R8Ki)
      do k = 1, mesh%Nnodes
         amp = s * [0.5_R8Ki, 0.3_R8Ki, 0.1_R8Ki]
         ph = [0.0_R8Ki, 0.7_R8Ki, 1.9_R8Ki] + 0.1_R8Ki * k
         do i = 1, 3
            mesh%TranslationDisp(i, k) = amp(i) * (sin(w1 * tt + ph(i)) + 0.2_R8Ki * sin(w2 * tt))
            mesh%TranslationVel(i, k) = amp(i) * (w1 * cos(w1 * tt + ph(i)) + 0.2_R8Ki * w2 * cos(w2 * tt))
            mesh%TranslationAcc(i, k) = -amp(i) * (w1**2 * sin(w1 * tt + ph(i)) + 0.2_R8Ki * w2**2 * sin(w2 * tt))
            th(i) = 0.02_R8Ki * s * sin(w2 * tt + ph(i))
            thd(i) = 0.02_R8Ki * s * w2 * cos(w2 * tt + ph(i))
            thdd(i) = -0.02_R8Ki * s * w2**2 * sin(w2 * tt + ph(i))
         end do
         mesh%Orientation(:, :, k) = matmul(EulerConstruct(th), mesh%RefOrientation(:, :, k))
         mesh%RotationVel(:, k) = thd
         mesh%RotationAcc(:, k) = thdd
      end do
   end subroutine

end program srvd_openloop
