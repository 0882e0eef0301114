! Fortran test program: a coupled-solver-style caller of the C ABI through the bind(C) types.
! Checks the TMDI derivative against Eq. 7 and the load at T against Eq. 24, and that a rotated
! orientation passed column-major arrives right.
program test_fortran
   use, intrinsic :: iso_c_binding
   use stc_tmdi_c_types
   use stc_tmdi_c
   implicit none
   type(stcc_InputFile) :: inp
   type(stcc_InitInputType) :: init
   type(stcc_ParameterType) :: p
   type(stcc_ContinuousStateType) :: x(1), dxdt(1)
   type(stcc_OtherStateType) :: other(1)
   type(stcc_InitOutputType) :: initout
   type(stcc_MiscVarType) :: m(1)
   type(stcc_InputType) :: u(1)
   type(stcc_OutputType) :: y(1)
   character(kind=c_char) :: msg(STC_MSG_LEN)
   real(c_double) :: r(3, 3), expected, mx, bx, kx, cx, ang
   integer :: passed, failed, status, crossings, k
   integer(c_int) :: n_keep
   integer(c_size_t) :: sizes(STC_N_TYPES)
   type(stcc_InputType) :: u2(2)
   type(stcc_ContinuousStateType) :: x0, x_step
   integer, parameter :: nt = 2001
   type(stcc_InputSeriesType) :: series
   real(c_double), target :: t_out(nt)
   type(stcc_ContinuousStateType) :: x_out(nt)
   type(stcc_OutputType) :: y_out(nt)
   type(stcc_ContinuousStateType) :: x_last(1)

   passed = 0; failed = 0
   mx = 322.2d0; bx = 322.2d3; kx = 399.04d3; cx = 42.225d3
   inp = stcc_InputFile(Echo=0, StC_DOF_MODE=STC_DOF_MODE_INDEPT, StC_X_DOF=1, StC_Y_DOF=0, StC_Z_DOF=0, &
                       StC_P_X=0d0, StC_P_Y=0d0, StC_P_Z=0d0, StC_T_X=0d0, StC_T_Y=0d0, StC_T_Z=-28.9d0, &
                       StC_X_DSP=0d0, StC_Y_DSP=0d0, StC_Z_DSP=0d0, StC_Z_PreLdC=c_null_char, &
                       StC_X_PSP=0d0, StC_X_NSP=0d0, StC_Y_PSP=0d0, StC_Y_NSP=0d0, StC_Z_PSP=0d0, StC_Z_NSP=0d0, &
                       StC_X_M=mx, StC_Y_M=0d0, StC_Z_M=0d0, StC_Omni_M=0d0, StC_X_K=kx, StC_Y_K=0d0, &
                       StC_Z_K=0d0, StC_X_C=cx, StC_Y_C=0d0, StC_Z_C=0d0, StC_X_b=bx, StC_Y_b=0d0, StC_Z_b=0d0, &
                       StC_X_KS=0d0, StC_Y_KS=0d0, StC_Z_KS=0d0, StC_X_CS=0d0, StC_Y_CS=0d0, StC_Z_CS=0d0, &
                       Use_F_TBL=0, NKInpSt=0, F_TBL=c_null_ptr, StC_CMODE=0, StC_CChan=0, StC_SA_MODE=1, &
                       StC_X_C_HIGH=0d0, StC_X_C_LOW=0d0, StC_Y_C_HIGH=0d0, StC_Y_C_LOW=0d0, StC_Z_C_HIGH=0d0, &
                       StC_Z_C_LOW=0d0, StC_X_C_BRAKE=0d0, StC_Y_C_BRAKE=0d0, StC_Z_C_BRAKE=0d0, L_X=0d0, &
                       B_X=0d0, area_X=0d0, area_ratio_X=0d0, headLossCoeff_X=0d0, rho_X=0d0, L_Y=0d0, B_Y=0d0, &
                       area_Y=0d0, area_ratio_Y=0d0, headLossCoeff_Y=0d0, rho_Y=0d0, PrescribedForcesCoordSys=1, &
                       PrescribedForcesFile=c_null_char)
   call stcc_set_string(inp%StC_Z_PreLdC, "none")
   init%NumMeshPts = 1
   init%Gravity = [0d0, 0d0, -9.80665d0]
   init%InitRefPos = 0d0
   init%InitRefOrient = 0d0
   call stcc_set_orientation(init%InitRefOrient(:, :, 1), reshape([1d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 0d0, 1d0], [3, 3]))
   status = stcc_Init(inp, init, p, x, other, initout, msg)
   call check(status == STC_OK, "StC_Init: "//trim(stcc_message(msg)))
   call check(initout%NumNodes == 2, "two nodes for a TMDI")
   call check(abs(initout%RefPosT(3, 1) + 28.9d0) < 1d-12, "node T 28.9 m below P")

   ! P rotated 30 degrees about global z; acceleration of P along global x, of T along global y
   ang = acos(-1d0) / 6d0
   r = reshape([cos(ang), -sin(ang), 0d0, sin(ang), cos(ang), 0d0, 0d0, 0d0, 1d0], [3, 3])  ! columns
   u(1)%P%TranslationDisp = 0d0; u(1)%P%TranslationVel = 0d0; u(1)%P%RotationVel = 0d0
   u(1)%P%RotationAcc = 0d0; u(1)%T = u(1)%P
   u(1)%CmdStiff = 0d0; u(1)%CmdDamp = 0d0; u(1)%CmdBrake = 0d0; u(1)%CmdForce = 0d0; u(1)%CmdMoment = 0d0
   call stcc_set_orientation(u(1)%P%Orientation, r)
   call stcc_set_orientation(u(1)%T%Orientation, r)
   u(1)%P%TranslationAcc = [1d0, 0d0, 0d0]
   u(1)%T%TranslationAcc = [0d0, 2d0, 0d0]
   x(1)%StC_x = [0.1d0, 0.2d0, 0d0, 0d0, 0d0, 0d0]
   status = stcc_CalcContStateDeriv(0d0, u, p, x, m, dxdt, msg)
   call check(status == STC_OK, "deriv: "//trim(stcc_message(msg)))
   ! local x of P's and T's accelerations: R a with R(1,:) = (cos, sin, 0)
   expected = (-kx * 0.1d0 - cx * 0.2d0 - mx * cos(ang) - bx * (cos(ang) - 2d0 * sin(ang))) / (mx + bx)  ! Eq. 7
   call check(abs(dxdt(1)%StC_x(2) - expected) < 1d-12 * abs(expected), "Eq. 7 through Fortran")
   status = stcc_CalcOutput(0d0, u, p, x, m, y, msg)
   call check(status == STC_OK, "output")
   expected = bx * (dxdt(1)%StC_x(2) + cos(ang) - 2d0 * sin(ang))  ! Eq. 24, local x
   call check(abs(y(1)%InerterForce(1) - expected) < 1d-9 * abs(expected), "Eq. 24 through Fortran")
   call check(abs(y(1)%ForceT(1) - cos(ang) * expected) < 1d-9 * abs(expected), "load at T, global x")
   call check(abs(y(1)%ForceT(2) - sin(ang) * expected) < 1d-9 * abs(expected), "load at T, global y")

   ! a free decay through StC_Simulate: P and T fixed (every series field NULL), from x0 = 0.5 m
   series%n_times = nt
   series%t0 = 0d0
   series%dt = 0.01d0
   series%disp_p = c_null_ptr; series%orient_p = c_null_ptr; series%vel_p = c_null_ptr
   series%omega_p = c_null_ptr; series%acc_p = c_null_ptr; series%alpha_p = c_null_ptr
   series%disp_t = c_null_ptr; series%orient_t = c_null_ptr; series%vel_t = c_null_ptr
   series%omega_t = c_null_ptr; series%acc_t = c_null_ptr; series%alpha_t = c_null_ptr
   series%cmd_stiff = c_null_ptr; series%cmd_damp = c_null_ptr; series%cmd_brake = c_null_ptr
   series%cmd_force = c_null_ptr; series%cmd_moment = c_null_ptr
   inp%StC_X_DSP = 0.5d0
   status = stcc_Init(inp, init, p, x, other, initout, msg)
   call check(stcc_NumKept(nt, 1, 1, n_keep, msg) == STC_OK .and. n_keep == nt, "stcc_NumKept")
   status = stcc_Simulate(p, series, c_null_ptr, STC_METHOD_RK4, 1, 1, 1, t_out, x_out, y_out, x_last, other, m, msg)
   call check(status == STC_OK, "StC_Simulate: "//trim(stcc_message(msg)))
   crossings = 0
   do k = 2, nt
      if ((x_out(k - 1)%StC_x(1) > 0d0) .neqv. (x_out(k)%StC_x(1) > 0d0)) crossings = crossings + 1
   end do
   ! two zero crossings per period of sqrt(k/(m+b)): 20 s at 0.177 Hz
   call check(abs(crossings - nint(2d0 * sqrt(kx / (mx + bx)) / (2d0 * acos(-1d0)) * 20d0)) <= 1, &
              "decay frequency through StC_Simulate")
   call check(abs(t_out(nt) - 20d0) < 1d-12, "record times")
   call check(all(x_last(1)%StC_x == x_out(nt)%StC_x), "last state")

   ! the ABI check stcc_Init runs: the sizes of these types pass, a changed one is named
   sizes = stcc_abi_sizes()
   call check(stcc_CheckABI(STC_VERSION_MAJOR, STC_VERSION_MINOR, STC_N_TYPES, sizes, msg) == STC_OK, &
              "ABI of the generated types")
   sizes(4) = sizes(4) + 8
   status = stcc_CheckABI(STC_VERSION_MAJOR, STC_VERSION_MINOR, STC_N_TYPES, sizes, msg)
   call check(status == STC_FATAL .and. index(stcc_message(msg), "StC_ParameterType is") > 0, &
              "a struct size that differs: "//trim(stcc_message(msg)))

   ! the step counter: a correction (the same n, x at t again) repeats the step bit for bit;
   ! n + 2 is refused and names both steps
   status = stcc_Init(inp, init, p, x, other, initout, msg)
   x0 = x(1)
   u(1)%P%TranslationAcc = [0.3d0, 0d0, 0d0]
   u2(1) = u(1); u2(2) = u(1)
   u2(2)%P%TranslationAcc = [0.5d0, 0d0, 0d0]
   status = stcc_UpdateStates(0d0, 0_c_int, 0.01d0, u2, [0d0, 0.01d0], 2, 1, STC_METHOD_ABM4, p, x, other, m, msg)
   x_step = x(1)
   x(1) = x0
   status = stcc_UpdateStates(0d0, 0_c_int, 0.01d0, u2, [0d0, 0.01d0], 2, 1, STC_METHOD_ABM4, p, x, other, m, msg)
   call check(status == STC_OK .and. all(x(1)%StC_x == x_step%StC_x), "a correction pass repeats the step")
   status = stcc_UpdateStates(0.01d0, 2_c_int, 0.01d0, u2, [0.01d0, 0.02d0], 2, 1, STC_METHOD_ABM4, p, x, &
                              other, m, msg)
   call check(status == STC_SEVERE .and. index(stcc_message(msg), "n = 2 after n = 0") > 0, &
              "a step counter that jumps: "//trim(stcc_message(msg)))

   inp%StC_X_b = -1d0
   status = stcc_Init(inp, init, p, x, other, initout, msg)
   call check(status == STC_SEVERE .and. index(stcc_message(msg), "StC_X_b") > 0, "negative inertance refused")

   print '(a, i0, a, i0, a)', "Fortran shim tests: ", passed, " passed, ", failed, " failed"
   if (failed > 0) error stop 1

contains
   subroutine check(ok, what)
      logical, intent(in) :: ok
      character(len=*), intent(in) :: what
      if (ok) then
         passed = passed + 1
      else
         failed = failed + 1
         print '(a, a)', "FAIL: ", trim(what)
      end if
   end subroutine
end program test_fortran
