! The host program of coupled_modal.c in Fortran, through the shim: one structural mode (P at
! mode-shape value 1, T at phiT, along global x) and a TMDI on the x axis, integrated together
! with the host's RK4.  "jacobian" coupling solves the acceleration loop at every stage with the
! acceleration columns of StC_JacobianPInput; "loose" coupling lags the accelerations by one
! evaluation, whose error grows by lambda = -phiT^2 (m b / (m + b)) / M1 per evaluation (the
! derivation is in coupled_modal.c).  Prints the same lines as coupled_modal.c (a subset of the
! cases), for tests/core/test_core_host_programs.py.
module coupled_host
   use, intrinsic :: iso_c_binding
   use stc_tmdi_c_types
   use stc_tmdi_c
   implicit none
   real(c_double), parameter :: pi = acos(-1d0)

   type :: host
      real(c_double) :: M1, K1, C1, phiT, F0 = 0d0, w = 0d0, a_lag(2) = 0d0, etadd = 0d0
      logical :: loose = .false.
      type(stcc_ParameterType) :: p
      type(stcc_MiscVarType) :: m(1)
   end type

   character(kind=c_char) :: msg(STC_MSG_LEN)
   real(c_double), target :: dYdu(STC_JAC_NU, STC_JAC_NY)

contains

   subroutine check(status, what)
      integer(c_int), intent(in) :: status
      character(len=*), intent(in) :: what
      if (status /= STC_OK) then
         write (0, '(a)') 'coupled_modal_f: '//what//': '//trim(stcc_message(msg))
         stop 1
      end if
   end subroutine

   subroutine one_mode(s, M1, w1, zeta1, phiT, m, b, k, c)
      type(host), intent(out) :: s
      real(c_double), intent(in) :: M1, w1, zeta1, phiT, m, b, k, c
      type(stcc_InputFile) :: inp
      type(stcc_InitInputType) :: init
      type(stcc_InitOutputType) :: io
      type(stcc_ContinuousStateType) :: x(1)
      type(stcc_OtherStateType) :: other(1)
      s%M1 = M1; s%K1 = M1 * w1**2; s%C1 = 2d0 * zeta1 * M1 * w1; s%phiT = phiT
      inp = stcc_InputFile(Echo=0, StC_DOF_MODE=STC_DOF_MODE_INDEPT, StC_X_DOF=1, StC_Y_DOF=0, StC_Z_DOF=0, &
                          StC_P_X=0d0, StC_P_Y=0d0, StC_P_Z=0d0, StC_T_X=0d0, StC_T_Y=0d0, StC_T_Z=-10d0, &
                          StC_X_DSP=0d0, StC_Y_DSP=0d0, StC_Z_DSP=0d0, StC_Z_PreLdC=c_null_char, &
                          StC_X_PSP=1d3, StC_X_NSP=-1d3, StC_Y_PSP=0d0, StC_Y_NSP=0d0, StC_Z_PSP=0d0, StC_Z_NSP=0d0, &
                          StC_X_M=m, StC_Y_M=0d0, StC_Z_M=0d0, StC_Omni_M=0d0, StC_X_K=k, StC_Y_K=0d0, &
                          StC_Z_K=0d0, StC_X_C=c, StC_Y_C=0d0, StC_Z_C=0d0, StC_X_b=b, StC_Y_b=0d0, StC_Z_b=0d0, &
                          StC_X_KS=0d0, StC_Y_KS=0d0, StC_Z_KS=0d0, StC_X_CS=0d0, StC_Y_CS=0d0, StC_Z_CS=0d0, &
                          Use_F_TBL=0, NKInpSt=0, F_TBL=c_null_ptr, StC_CMODE=0, StC_CChan=0, StC_SA_MODE=1, &
                          StC_X_C_HIGH=0d0, StC_X_C_LOW=0d0, StC_Y_C_HIGH=0d0, StC_Y_C_LOW=0d0, StC_Z_C_HIGH=0d0, &
                          StC_Z_C_LOW=0d0, StC_X_C_BRAKE=0d0, StC_Y_C_BRAKE=0d0, StC_Z_C_BRAKE=0d0, L_X=0d0, &
                          B_X=0d0, area_X=0d0, area_ratio_X=0d0, headLossCoeff_X=0d0, rho_X=0d0, L_Y=0d0, B_Y=0d0, &
                          area_Y=0d0, area_ratio_Y=0d0, headLossCoeff_Y=0d0, rho_Y=0d0, PrescribedForcesCoordSys=1, &
                          PrescribedForcesFile=c_null_char)
      call stcc_set_string(inp%StC_Z_PreLdC, "none")
      init%NumMeshPts = 1
      init%Gravity = 0d0  ! the structure moves along x only
      init%InitRefPos = 0d0
      init%InitRefOrient = 0d0
      init%InitRefOrient(1, 1, 1) = 1d0; init%InitRefOrient(2, 2, 1) = 1d0; init%InitRefOrient(3, 3, 1) = 1d0
      init%NumPrescribed = 0
      init%PrescribedForces = c_null_ptr
      call check(stcc_Init(inp, init, s%p, x, other, io, msg), "StC_Init")
   end subroutine

   subroutine stc_inputs(s, z, aP, aT, u)
      type(host), intent(in) :: s
      real(c_double), intent(in) :: z(8), aP, aT
      type(stcc_InputType), intent(out) :: u(1)
      real(c_double) :: eye(3, 3)
      eye = 0d0; eye(1, 1) = 1d0; eye(2, 2) = 1d0; eye(3, 3) = 1d0
      u(1)%P%TranslationDisp = 0d0; u(1)%P%TranslationVel = 0d0; u(1)%P%RotationVel = 0d0
      u(1)%P%RotationAcc = 0d0; u(1)%P%TranslationAcc = 0d0
      u(1)%T = u(1)%P
      call stcc_set_orientation(u(1)%P%Orientation, eye)
      call stcc_set_orientation(u(1)%T%Orientation, eye)
      u(1)%CmdStiff = 0d0; u(1)%CmdDamp = 0d0; u(1)%CmdBrake = 0d0; u(1)%CmdForce = 0d0; u(1)%CmdMoment = 0d0
      u(1)%P%TranslationDisp(1) = z(1); u(1)%P%TranslationVel(1) = z(2); u(1)%P%TranslationAcc(1) = aP
      u(1)%T%TranslationDisp(1) = s%phiT * z(1); u(1)%T%TranslationVel(1) = s%phiT * z(2)
      u(1)%T%TranslationAcc(1) = aT
   end subroutine

   !> dz/dt, z = (eta, etad, StC x(6))
   subroutine rhs(s, t, z, dz)
      type(host), intent(inout) :: s
      real(c_double), intent(in) :: t, z(8)
      real(c_double), intent(out) :: dz(8)
      type(stcc_InputType) :: u(1)
      type(stcc_OutputType) :: y(1)
      type(stcc_ContinuousStateType) :: x(1), dx(1)
      real(c_double) :: r, a, jPP, jPT, jTP, jTT
      integer :: cP, cT, rP, rT
      r = s%F0 * cos(s%w * t) - s%C1 * z(2) - s%K1 * z(1)
      x(1)%StC_x = z(3:8)
      if (s%loose) then
         call stc_inputs(s, z, s%a_lag(1), s%a_lag(2), u)
         call check(stcc_CalcOutput(t, u, s%p, x, s%m, y, msg), "StC_CalcOutput")
         s%etadd = (r + y(1)%ForceP(1) + s%phiT * y(1)%ForceT(1)) / s%M1
      else
         call stc_inputs(s, z, 0d0, 0d0, u)
         call check(stcc_CalcOutput(t, u, s%p, x, s%m, y, msg), "StC_CalcOutput")
         call check(stcc_JacobianPInput(t, u, s%p, x, s%m, c_loc(dYdu), c_null_ptr, msg), "StC_JacobianPInput")
         cP = STC_JAC_U_P_TRANSLATIONACC + 1; cT = STC_JAC_U_T_TRANSLATIONACC + 1
         rP = STC_JAC_Y_FORCEP + 1; rT = STC_JAC_Y_FORCET + 1
         jPP = dYdu(cP, rP); jPT = dYdu(cT, rP); jTP = dYdu(cP, rT); jTT = dYdu(cT, rT)
         a = s%M1 - (jPP + jPT * s%phiT) - s%phiT * (jTP + jTT * s%phiT)
         s%etadd = (r + y(1)%ForceP(1) + s%phiT * y(1)%ForceT(1)) / a
      end if
      if (.not. s%loose) call stc_inputs(s, z, s%etadd, s%phiT * s%etadd, u)  ! loose: keeps the lagged inputs
      s%a_lag = [s%etadd, s%phiT * s%etadd]
      call check(stcc_CalcContStateDeriv(t, u, s%p, x, s%m, dx, msg), "StC_CalcContStateDeriv")
      dz(1) = z(2); dz(2) = s%etadd; dz(3:8) = dx(1)%StC_x
   end subroutine

   subroutine rk4(s, t, dt, z)
      type(host), intent(inout) :: s
      real(c_double), intent(in) :: t, dt
      real(c_double), intent(inout) :: z(8)
      real(c_double) :: k1(8), k2(8), k3(8), k4(8)
      call rhs(s, t, z, k1)
      call rhs(s, t + dt / 2, z + dt / 2 * k1, k2)
      call rhs(s, t + dt / 2, z + dt / 2 * k2, k3)
      call rhs(s, t + dt, z + dt * k3, k4)
      z = z + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
   end subroutine

   real(c_double) function free_decay_peak(s, loose, dt, steps) result(peak)
      type(host), intent(inout) :: s
      logical, intent(in) :: loose
      real(c_double), intent(in) :: dt
      integer, intent(in) :: steps
      real(c_double) :: z(8)
      integer :: i
      s%loose = loose; s%a_lag = 0d0
      z = 0d0; z(1) = 1d0; peak = 0d0
      do i = 0, steps - 1
         call rk4(s, i * dt, dt, z)
         if (.not. abs(z(1)) < 1d12) then
            peak = huge(1d0)
            return
         end if
         peak = max(peak, abs(z(1)))
      end do
   end function

   real(c_double) function measured_lambda(s) result(lam)
      type(host), intent(inout) :: s
      real(c_double) :: z(8), dz(8), a(3)
      integer :: it
      s%loose = .true.; s%a_lag = 0d0
      z = 0d0; z(1) = 1d0
      do it = 1, 3
         call rhs(s, 0d0, z, dz)
         a(it) = s%etadd
      end do
      lam = (a(3) - a(2)) / (a(2) - a(1))
   end function
end module

program coupled_modal_f
   use coupled_host
   implicit none
   type(host) :: s
   real(c_double), parameter :: betas(4) = [0.25d0, 0.45d0, 0.55d0, 1d0]
   real(c_double) :: M1, w1, mu, phiT, m, b, k, c, pred, meas, jac, loose, g, w, period, dt, re, im, z(8), nu, xi
   real(c_double) :: zeta1, beta, phi, ust, tt
   integer :: i, ig, it, per_period, settle, keep
   M1 = 1d6; w1 = 2d0 * pi * 0.2d0; mu = 0.5d0; phiT = 2d0
   write (*, '(a,3(1x,a,1x,es25.16e3))') 'stability_params', 'M1', M1, 'mu', mu, 'phiT', phiT
   do i = 1, size(betas)
      m = mu * M1; b = betas(i) * M1; k = (m + b) * w1**2; c = 0.2d0 * sqrt(k * (m + b))
      call one_mode(s, M1, w1, 0.01d0, phiT, m, b, k, c)
      pred = -phiT**2 * (m * b / (m + b)) / M1
      meas = measured_lambda(s)
      jac = free_decay_peak(s, .false., 0.02d0, 2500)
      loose = free_decay_peak(s, .true., 0.02d0, 2500)
      write (*, '(a,5(1x,a,1x,es25.16e3))') 'stability', 'beta', betas(i), 'lambda_pred', pred, &
         'lambda_meas', meas, 'jac_peak', jac, 'loose_peak', loose
   end do

   M1 = 1d6; w1 = 2d0 * pi; zeta1 = 0.02d0; mu = 0.01d0; beta = 0.1d0; phi = 0.625d0; nu = 0.9d0; xi = 0.12d0
   m = mu * M1; b = beta * M1; k = nu**2 * w1**2 * (m + b); c = 2d0 * xi * sqrt((m + b) * k)  ! Eq. 28
   ust = 1d-3
   write (*, '(a,6(1x,a,1x,es25.16e3))') 'frf_params', 'mu', mu, 'beta', beta, 'phi', phi, 'nu', nu, &
      'xi_d', xi, 'zeta1', zeta1
   do ig = 0, 12
      g = 0.7d0 + 0.05d0 * ig; w = g * w1; period = 2d0 * pi / w
      per_period = 100; settle = ceiling(100d0 / period); keep = 4; dt = period / per_period
      call one_mode(s, M1, w1, zeta1, phi, m, b, k, c)
      s%F0 = ust * M1 * w1**2; s%w = w; s%loose = .false.
      z = 0d0; re = 0d0; im = 0d0
      do it = 0, (settle + keep) * per_period - 1
         if (it >= settle * per_period) then  ! eta ~ Re(H u_st e^{j w t}): project on e^{-j w t}
            tt = it * dt
            re = re + z(1) * cos(w * tt)
            im = im - z(1) * sin(w * tt)
         end if
         call rk4(s, it * dt, dt, z)
      end do
      re = re * 2d0 / (keep * per_period) / ust; im = im * 2d0 / (keep * per_period) / ust
      write (*, '(a,3(1x,a,1x,es25.16e3))') 'frf', 'g', g, 're', re, 'im', im
   end do
end program
