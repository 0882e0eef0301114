! Between OpenFAST's StrucCtrl types (meshes, allocatable arrays) and the C core's bind(C) structs.
! The C parameters, other states and work arrays live in the registry types as raw bytes (CParam, COther,
! CMisc: see openfast/StrucCtrl_Registry.txt), so ServoDyn's copies and checkpoints carry them like any
! other field; the two arrays the C parameters point to are re-pointed at every call, so a copied or
! restored parameter set never uses a stale address.
module stc_of_bridge
   use, intrinsic :: iso_c_binding
   use NWTC_Library
   use StrucCtrl_Types
   use stc_tmdi_c_types
   use stc_tmdi_c, only: stcc_set_orientation, stcc_message
   implicit none
   private
   public :: c_param, c_other, c_misc, put_other, put_misc, c_inputs, c_states, put_states, c_status

contains

   !> The C parameters of p, pointing at p's spring table and prescribed forces.
   subroutine c_param(p, cp)
      type(StC_ParameterType), intent(in) :: p
      type(stcc_ParameterType), intent(out) :: cp
      cp = transfer(p%CParam, cp)
      cp%F_TBL = c_null_ptr
      cp%PrescribedForces = c_null_ptr
      if (cp%Use_F_TBL /= 0) call point_at(p%F_TBL, cp%F_TBL)
      if (allocated(p%Prescribed)) then
         if (size(p%Prescribed) > 0) call point_at(p%Prescribed, cp%PrescribedForces)
      end if
   end subroutine

   !> The address of a(1,1): the dummy is a target, and an allocatable actual is passed without a copy.
   subroutine point_at(a, ptr)
      real(R8Ki), target, intent(in) :: a(:,:)
      type(c_ptr), intent(out) :: ptr
      ptr = c_loc(a(1, 1))
   end subroutine

   subroutine c_other(OtherState, np, co)
      type(StC_OtherStateType), intent(in) :: OtherState
      integer, intent(in) :: np
      type(stcc_OtherStateType), intent(out) :: co(STC_MAX_POINTS)
      co(1:np) = transfer(OtherState%COther, co(1:np), np)
   end subroutine

   subroutine put_other(co, np, OtherState)
      type(stcc_OtherStateType), intent(in) :: co(STC_MAX_POINTS)
      integer, intent(in) :: np
      type(StC_OtherStateType), intent(inout) :: OtherState
      OtherState%COther = transfer(co(1:np), OtherState%COther, size(OtherState%COther))
   end subroutine

   subroutine c_misc(m, np, cm)
      type(StC_MiscVarType), intent(in) :: m
      integer, intent(in) :: np
      type(stcc_MiscVarType), intent(out) :: cm(STC_MAX_POINTS)
      cm(1:np) = transfer(m%CMisc, cm(1:np), np)
   end subroutine

   subroutine put_misc(cm, np, m)
      type(stcc_MiscVarType), intent(in) :: cm(STC_MAX_POINTS)
      integer, intent(in) :: np
      type(StC_MiscVarType), intent(inout) :: m
      m%CMisc = transfer(cm(1:np), m%CMisc, size(m%CMisc))
   end subroutine

   !> The C inputs of every mesh point (cu(1:NumMeshPts)) from one input level: node 1 of each mesh is P,
   !> node 2 (a TMDI's) is T; the controller's commands of the point's channel, zero without one.
   subroutine c_inputs(u, p, cu)
      type(StC_InputType), intent(in) :: u
      type(StC_ParameterType), intent(in) :: p
      type(stcc_InputType), intent(out) :: cu(:)
      integer :: i, ch
      do i = 1, p%NumMeshPts
         call node(u%Mesh(i), 1, cu(i)%P)
         if (p%NumNodes == 2) then
            call node(u%Mesh(i), 2, cu(i)%T)
         else
            call node_zero(cu(i)%T)
         end if
         cu(i)%CmdStiff = 0.0_c_double
         cu(i)%CmdDamp = 0.0_c_double
         cu(i)%CmdBrake = 0.0_c_double
         cu(i)%CmdForce = 0.0_c_double
         cu(i)%CmdMoment = 0.0_c_double
         ch = p%StC_CChan(i)
         if (ch > 0) then
            if (allocated(u%CmdStiff)) cu(i)%CmdStiff = u%CmdStiff(:, ch)
            if (allocated(u%CmdDamp)) cu(i)%CmdDamp = u%CmdDamp(:, ch)
            if (allocated(u%CmdBrake)) cu(i)%CmdBrake = u%CmdBrake(:, ch)
            if (allocated(u%CmdForce)) cu(i)%CmdForce = u%CmdForce(:, ch)
            if (allocated(u%CmdMoment)) cu(i)%CmdMoment = u%CmdMoment(:, ch)
         end if
      end do
   end subroutine

   subroutine node(mesh, k, c)
      type(MeshType), intent(in) :: mesh
      integer, intent(in) :: k
      type(stcc_NodeMotionType), intent(out) :: c
      c%TranslationDisp = mesh%TranslationDisp(:, k)
      call stcc_set_orientation(c%Orientation, mesh%Orientation(:, :, k))
      c%TranslationVel = mesh%TranslationVel(:, k)
      c%RotationVel = mesh%RotationVel(:, k)
      c%TranslationAcc = mesh%TranslationAcc(:, k)
      c%RotationAcc = mesh%RotationAcc(:, k)
   end subroutine

   subroutine node_zero(c)
      type(stcc_NodeMotionType), intent(out) :: c
      c%TranslationDisp = 0.0_c_double
      c%Orientation = 0.0_c_double
      c%TranslationVel = 0.0_c_double
      c%RotationVel = 0.0_c_double
      c%TranslationAcc = 0.0_c_double
      c%RotationAcc = 0.0_c_double
   end subroutine

   subroutine c_states(x, np, cx)
      type(StC_ContinuousStateType), intent(in) :: x
      integer, intent(in) :: np
      type(stcc_ContinuousStateType), intent(out) :: cx(STC_MAX_POINTS)
      integer :: i
      do i = 1, np
         cx(i)%StC_x = x%StC_x(:, i)
      end do
   end subroutine

   subroutine put_states(cx, np, x)
      type(stcc_ContinuousStateType), intent(in) :: cx(STC_MAX_POINTS)
      integer, intent(in) :: np
      type(StC_ContinuousStateType), intent(inout) :: x
      integer :: i
      do i = 1, np
         x%StC_x(:, i) = cx(i)%StC_x
      end do
   end subroutine

   !> A C status and message into OpenFAST's ErrStat/ErrMsg: the status values are ErrIDs one to one.
   subroutine c_status(status, msg, ErrStat, ErrMsg, RoutineName)
      integer(c_int), intent(in) :: status
      character(kind=c_char), intent(in) :: msg(STC_MSG_LEN)
      integer(IntKi), intent(inout) :: ErrStat
      character(*), intent(inout) :: ErrMsg
      character(*), intent(in) :: RoutineName
      if (status /= STC_OK) call SetErrStat(int(status, IntKi), trim(stcc_message(msg)), ErrStat, ErrMsg, RoutineName)
   end subroutine

end module stc_of_bridge
