! OpenFAST's StrucCtrl module, provided by stc_tmdi: the same public routines and argument lists as OpenFAST's
! (the types come from StrucCtrl_Types, which OpenFAST's registry tool generates from openfast/StrucCtrl_Registry.txt),
! with the physics and the integration delegated to the C core (csrc/) through its bind(C) interface
! (csrc/fortran/stc_tmdi_c.f90).  A TMDI (an inertance on an enabled axis) gets a second mesh node T, at P plus the
! deck's StC_T_X/Y/Z offset in P's reference frame; ServoDyn copies the meshes whole, so the glue code maps node T
! to the structure like node P, and the load at T (Eq. 24 of the paper) reaches it.
!
! Where the core departs from OpenFAST on purpose (docs/stc-notes.md: with the spring-force table, OpenFAST's loads add
! k q on top of the table force), this module follows OpenFAST so that results match; the environment variable
! STC_TMDI_TABLE=corrected, read at StC_Init, selects the core's correction instead (p%TableAddsK false).
module StrucCtrl
   use, intrinsic :: iso_c_binding
   use NWTC_Library
   use StrucCtrl_Types
   use stc_tmdi_c_types
   use stc_tmdi_c, only: stcc_UpdateStates, stcc_CalcOutput, stcc_CalcContStateDeriv
   use stc_of_bridge
   use stc_of_init, only: stc_of_init_all
   implicit none
   private

   type(ProgDesc), parameter :: StC_Ver = ProgDesc('StrucCtrl (stc_tmdi core)', '', '')

   public :: StC_Init, StC_End, StC_UpdateStates, StC_CalcOutput, StC_CalcContStateDeriv

contains

!> Reads the deck (InitInp%InputFile, or the FileInfo a driver passes), validates it with the C core's rules,
!> sets the parameters and initial states, and builds the meshes (node P, and node T for a TMDI).
subroutine StC_Init(InitInp, u, p, x, xd, z, OtherState, y, m, Interval, InitOut, ErrStat, ErrMsg)
   type(StC_InitInputType),       intent(inout) :: InitInp
   type(StC_InputType),           intent(  out) :: u
   type(StC_ParameterType),       intent(  out) :: p
   type(StC_ContinuousStateType), intent(  out) :: x
   type(StC_DiscreteStateType),   intent(  out) :: xd
   type(StC_ConstraintStateType), intent(  out) :: z
   type(StC_OtherStateType),      intent(  out) :: OtherState
   type(StC_OutputType),          intent(inout) :: y
   type(StC_MiscVarType),         intent(  out) :: m
   real(DbKi),                    intent(inout) :: Interval
   type(StC_InitOutputType),      intent(  out) :: InitOut
   integer(IntKi),                intent(  out) :: ErrStat
   character(*),                  intent(  out) :: ErrMsg
   character(*), parameter :: RoutineName = 'StC_Init'

   ErrStat = ErrID_None
   ErrMsg = ''
   call NWTC_Init(EchoLibVer=.false.)
   call DispNVD(StC_Ver)
   call stc_of_init_all(InitInp, u, p, x, OtherState, y, m, Interval, InitOut, ErrStat, ErrMsg)
   xd%DummyDiscState = 0.0_ReKi
   z%DummyConstrState = 0.0_ReKi
end subroutine StC_Init

!> Releases everything (the C core owns no memory; StC_End marks its parameters unusable).
subroutine StC_End(u, p, x, xd, z, OtherState, y, m, ErrStat, ErrMsg)
   type(StC_InputType),           intent(inout) :: u
   type(StC_ParameterType),       intent(inout) :: p
   type(StC_ContinuousStateType), intent(inout) :: x
   type(StC_DiscreteStateType),   intent(inout) :: xd
   type(StC_ConstraintStateType), intent(inout) :: z
   type(StC_OtherStateType),      intent(inout) :: OtherState
   type(StC_OutputType),          intent(inout) :: y
   type(StC_MiscVarType),         intent(inout) :: m
   integer(IntKi),                intent(  out) :: ErrStat
   character(*),                  intent(  out) :: ErrMsg
   integer(IntKi) :: ErrStat2
   character(ErrMsgLen) :: ErrMsg2
   ErrStat = ErrID_None
   ErrMsg = ''
   call StC_DestroyInput(u, ErrStat2, ErrMsg2)
   call StC_DestroyParam(p, ErrStat2, ErrMsg2)
   call StC_DestroyContState(x, ErrStat2, ErrMsg2)
   call StC_DestroyDiscState(xd, ErrStat2, ErrMsg2)
   call StC_DestroyConstrState(z, ErrStat2, ErrMsg2)
   call StC_DestroyOtherState(OtherState, ErrStat2, ErrMsg2)
   call StC_DestroyOutput(y, ErrStat2, ErrMsg2)
   call StC_DestroyMisc(m, ErrStat2, ErrMsg2)
end subroutine StC_End

!> Advances x from t to t + p%DT with the core's RK4 (OpenFAST's StC method); step n of OpenFAST's counter
!> (the same n again corrects).  The inputs at the RK4 stage times t, t + dt/2, t + dt are interpolated through
!> the glue code's levels by OpenFAST's own StC_Input_ExtrapInterp, as OpenFAST's StrucCtrl does (its mesh
!> interpolation of orientations differs from the core's in round-off-sized terms), and handed to the core as
!> three levels at exactly those times, which the core's quadratic interpolation reproduces.
subroutine StC_UpdateStates(t, n, Inputs, InputTimes, p, x, xd, z, OtherState, m, ErrStat, ErrMsg)
   real(DbKi),                    intent(in   ) :: t
   integer(IntKi),                intent(in   ) :: n
   type(StC_InputType),           intent(inout) :: Inputs(:)
   real(DbKi),                    intent(in   ) :: InputTimes(:)
   type(StC_ParameterType),       intent(in   ) :: p
   type(StC_ContinuousStateType), intent(inout) :: x
   type(StC_DiscreteStateType),   intent(inout) :: xd
   type(StC_ConstraintStateType), intent(inout) :: z
   type(StC_OtherStateType),      intent(inout) :: OtherState
   type(StC_MiscVarType),         intent(inout) :: m
   integer(IntKi),                intent(  out) :: ErrStat
   character(*),                  intent(  out) :: ErrMsg
   type(stcc_ParameterType) :: cp
   type(stcc_InputType) :: cu(3 * STC_MAX_POINTS)
   type(stcc_ContinuousStateType) :: cx(STC_MAX_POINTS)
   type(stcc_OtherStateType) :: co(STC_MAX_POINTS)
   type(stcc_MiscVarType) :: cm(STC_MAX_POINTS)
   real(c_double) :: times(3)
   character(kind=c_char) :: msg(STC_MSG_LEN)
   integer(c_int) :: status
   integer(IntKi) :: ErrStat2
   character(ErrMsgLen) :: ErrMsg2
   integer :: k, np
   character(*), parameter :: RoutineName = 'StC_UpdateStates'

   ErrStat = ErrID_None
   ErrMsg = ''
   np = p%NumMeshPts
   if (.not. allocated(m%u_interp%Mesh)) then   ! once: the interpolation target, with the meshes' layout
      call StC_CopyInput(Inputs(1), m%u_interp, MESH_NEWCOPY, ErrStat2, ErrMsg2)
      call SetErrStat(ErrStat2, ErrMsg2, ErrStat, ErrMsg, RoutineName)
      if (ErrStat >= AbortErrLev) return
   end if
   times = [t, t + 0.5_DbKi * p%DT, t + p%DT]
   do k = 1, 3
      call StC_Input_ExtrapInterp(Inputs, InputTimes, m%u_interp, times(k), ErrStat2, ErrMsg2)
      call SetErrStat(ErrStat2, ErrMsg2, ErrStat, ErrMsg, RoutineName)
      if (ErrStat >= AbortErrLev) return
      call c_inputs(m%u_interp, p, cu((k - 1) * np + 1:k * np))
   end do
   call c_param(p, cp)
   call c_states(x, np, cx)
   call c_other(OtherState, np, co)
   call c_misc(m, np, cm)
   status = stcc_UpdateStates(t, int(n, c_int), p%DT, cu, times, 3_c_int, 2_c_int, STC_METHOD_RK4, cp, cx, co, &
                              cm, msg)
   call c_status(status, msg, ErrStat, ErrMsg, RoutineName)
   if (status >= STC_SEVERE) return
   call put_states(cx, np, x)
   call put_other(co, np, OtherState)
   call put_misc(cm, np, m)
end subroutine StC_UpdateStates

!> Loads at P (Eq. 23) and T (Eq. 24) on the output meshes, the local loads ServoDyn writes (m%F_P, m%M_P) and
!> the measured motion of the mass for the controller.
subroutine StC_CalcOutput(Time, u, p, x, xd, z, OtherState, y, m, ErrStat, ErrMsg)
   real(DbKi),                    intent(in   ) :: Time
   type(StC_InputType),           intent(in   ) :: u
   type(StC_ParameterType),       intent(in   ) :: p
   type(StC_ContinuousStateType), intent(in   ) :: x
   type(StC_DiscreteStateType),   intent(in   ) :: xd
   type(StC_ConstraintStateType), intent(in   ) :: z
   type(StC_OtherStateType),      intent(in   ) :: OtherState
   type(StC_OutputType),          intent(inout) :: y
   type(StC_MiscVarType),         intent(inout) :: m
   integer(IntKi),                intent(  out) :: ErrStat
   character(*),                  intent(  out) :: ErrMsg
   type(stcc_ParameterType) :: cp
   type(stcc_InputType) :: cu(STC_MAX_POINTS)
   type(stcc_ContinuousStateType) :: cx(STC_MAX_POINTS)
   type(stcc_MiscVarType) :: cm(STC_MAX_POINTS)
   type(stcc_OutputType) :: cy(STC_MAX_POINTS)
   character(kind=c_char) :: msg(STC_MSG_LEN)
   integer(c_int) :: status
   integer :: i, j, np, ch

   ErrStat = ErrID_None
   ErrMsg = ''
   np = p%NumMeshPts
   call c_param(p, cp)
   call c_inputs(u, p, cu(1:np))
   call c_states(x, np, cx)
   call c_misc(m, np, cm)
   status = stcc_CalcOutput(Time, cu, cp, cx, cm, cy, msg)
   call c_status(status, msg, ErrStat, ErrMsg, 'StC_CalcOutput')
   if (status >= STC_SEVERE) return
   call put_misc(cm, np, m)
   do i = 1, np
      m%F_P(:, i) = cy(i)%ForcePLocal
      m%M_P(:, i) = cy(i)%MomentPLocal
      m%F_T(:, i) = cy(i)%ForceT
      m%F_TL(:, i) = cy(i)%ForceTLocal
      m%InerterForce(:, i) = cy(i)%InerterForce
      y%Mesh(i)%Force(:, 1) = cy(i)%ForceP
      y%Mesh(i)%Moment(:, 1) = cy(i)%MomentP
      if (p%TableAddsK .and. cp%Use_F_TBL /= 0) then
         ! OpenFAST's StC_CalcOutput adds the linear spring k q to the table force (docs/stc-notes.md): follow it
         do j = 1, 3
            if (table_axis(cp, j)) m%F_P(j, i) = m%F_P(j, i) + cp%K(j) * x%StC_x(2 * j - 1, i)
         end do
         y%Mesh(i)%Force(:, 1) = matmul(transpose(u%Mesh(i)%Orientation(:, :, 1)), m%F_P(:, i))
      end if
      if (p%NumNodes == 2) then
         y%Mesh(i)%Force(:, 2) = cy(i)%ForceT
         y%Mesh(i)%Moment(:, 2) = cy(i)%MomentT
      end if
      ch = p%StC_CChan(i)
      if (ch > 0 .and. allocated(y%MeasDisp) .and. allocated(y%MeasVel)) then
         if (ch <= size(y%MeasDisp, 2) .and. ch <= size(y%MeasVel, 2)) then
            y%MeasDisp(:, ch) = cy(i)%MeasDisp
            y%MeasVel(:, ch) = cy(i)%MeasVel
         end if
      end if
   end do
end subroutine StC_CalcOutput

!> The axes whose linear spring OpenFAST keeps in the loads when the table is on: the enabled axes of
!> mode 1, x and y of the omni XY mode, all three of omni XYZ.
logical function table_axis(cp, j)
   type(stcc_ParameterType), intent(in) :: cp
   integer, intent(in) :: j
   select case (cp%StC_DOF_MODE)
   case (STC_DOF_MODE_INDEPT)
      table_axis = cp%DOF(j) /= 0
   case (STC_DOF_MODE_OMNI)
      table_axis = j <= 2
   case (STC_DOF_MODE_OMNI_XYZ)
      table_axis = .true.
   case default
      table_axis = .false.
   end select
end function

!> dx/dt (Eqs. 19-22) at Time.
subroutine StC_CalcContStateDeriv(Time, u, p, x, xd, z, OtherState, m, dxdt, ErrStat, ErrMsg)
   real(DbKi),                    intent(in   ) :: Time
   type(StC_InputType),           intent(in   ) :: u
   type(StC_ParameterType),       intent(in   ) :: p
   type(StC_ContinuousStateType), intent(in   ) :: x
   type(StC_DiscreteStateType),   intent(in   ) :: xd
   type(StC_ConstraintStateType), intent(in   ) :: z
   type(StC_OtherStateType),      intent(in   ) :: OtherState
   type(StC_MiscVarType),         intent(inout) :: m
   type(StC_ContinuousStateType), intent(inout) :: dxdt
   integer(IntKi),                intent(  out) :: ErrStat
   character(*),                  intent(  out) :: ErrMsg
   type(stcc_ParameterType) :: cp
   type(stcc_InputType) :: cu(STC_MAX_POINTS)
   type(stcc_ContinuousStateType) :: cx(STC_MAX_POINTS), cd(STC_MAX_POINTS)
   type(stcc_MiscVarType) :: cm(STC_MAX_POINTS)
   character(kind=c_char) :: msg(STC_MSG_LEN)
   integer(c_int) :: status
   integer(IntKi) :: ErrStat2
   character(ErrMsgLen) :: ErrMsg2
   integer :: np

   ErrStat = ErrID_None
   ErrMsg = ''
   np = p%NumMeshPts
   if (.not. allocated(dxdt%StC_x)) then
      call AllocAry(dxdt%StC_x, 6, np, 'dxdt%StC_x', ErrStat2, ErrMsg2)
      call SetErrStat(ErrStat2, ErrMsg2, ErrStat, ErrMsg, 'StC_CalcContStateDeriv')
      if (ErrStat >= AbortErrLev) return
   end if
   call c_param(p, cp)
   call c_inputs(u, p, cu(1:np))
   call c_states(x, np, cx)
   call c_misc(m, np, cm)
   status = stcc_CalcContStateDeriv(Time, cu, cp, cx, cm, cd, msg)
   call c_status(status, msg, ErrStat, ErrMsg, 'StC_CalcContStateDeriv')
   if (status >= STC_SEVERE) return
   call put_states(cd, np, dxdt)
   call put_misc(cm, np, m)
end subroutine StC_CalcContStateDeriv

end module StrucCtrl
