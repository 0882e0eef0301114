! StC_Init's work: the deck (file or FileInfo), the prescribed forces, the C core's validation and init, the
! parameters and states in OpenFAST's types, and the meshes (node P; node T for a TMDI) with OpenFAST's
! positions: P at the component's reference point plus the deck's StC_P_X/Y/Z in its reference frame.
module stc_of_init
   use, intrinsic :: iso_c_binding
   use NWTC_Library
   use StrucCtrl_Types
   use stc_tmdi_c_types
   use stc_tmdi_c
   use stc_of_deck
   use stc_of_bridge
   implicit none
   private
   public :: stc_of_init_all

contains

subroutine stc_of_init_all(InitInp, u, p, x, OtherState, y, m, Interval, InitOut, ErrStat, ErrMsg)
   type(StC_InitInputType),       intent(inout) :: InitInp
   type(StC_InputType),           intent(inout) :: u
   type(StC_ParameterType),       intent(inout) :: p
   type(StC_ContinuousStateType), intent(inout) :: x
   type(StC_OtherStateType),      intent(inout) :: OtherState
   type(StC_OutputType),          intent(inout) :: y
   type(StC_MiscVarType),         intent(inout) :: m
   real(DbKi),                    intent(inout) :: Interval
   type(StC_InitOutputType),      intent(inout) :: InitOut
   integer(IntKi),                intent(inout) :: ErrStat
   character(*),                  intent(inout) :: ErrMsg
   type(FileInfoType) :: FileInfo
   type(stc_deck_type), target :: d
   type(stcc_InitInputType) :: ci
   type(stcc_InitOutputType) :: co_init
   type(stcc_ParameterType) :: cp
   type(stcc_ContinuousStateType) :: cx(STC_MAX_POINTS)
   type(stcc_OtherStateType) :: co(STC_MAX_POINTS)
   type(stcc_MiscVarType) :: cm(STC_MAX_POINTS)
   character(kind=c_char) :: msg(STC_MSG_LEN), field(STC_FIELD_LEN)
   character(1024) :: PriPath, fieldname, env
   integer(c_int) :: status
   integer(IntKi) :: ErrStat2, i, np
   character(ErrMsgLen) :: ErrMsg2
   character(*), parameter :: RoutineName = 'StC_Init'

   np = InitInp%NumMeshPts
   call GetPath(InitInp%InputFile, PriPath)
   if (InitInp%UseInputFile) then
      call ProcessComFile(InitInp%InputFile, FileInfo, ErrStat2, ErrMsg2)
   else
      call NWTC_Library_CopyFileInfoType(InitInp%PassedPrimaryInputData, FileInfo, MESH_NEWCOPY, ErrStat2, ErrMsg2)
   end if
   if (failed()) return
   call stc_of_parse_deck(FileInfo, PriPath, np, d, ErrStat2, ErrMsg2, InitInp%RootName, InitInp%InputFile)
   if (failed()) return

   ! the C core's rules (OpenFAST's StC_ValidatePrimaryData plus the TMDI's): any error is fatal here, as
   ! OpenFAST's own validation errors are, with the file, the line and the field
   d%inp%F_TBL = c_loc(d%F_TBL(1, 1))
   status = stcc_ValidateInputFile(d%inp, int(np, c_int), field, msg)
   if (status /= STC_OK) then
      fieldname = field_text(field)
      ErrMsg2 = stcc_message(msg)
      if (index(ErrMsg2, trim(fieldname)) /= 1) ErrMsg2 = trim(fieldname)//': '//ErrMsg2   ! the rule names it
      ErrMsg2 = trim(stc_of_field_where(FileInfo, d, fieldname))//': '//ErrMsg2
      ErrStat2 = merge(ErrID_Fatal, int(status, IntKi), status >= STC_SEVERE)
      if (failed()) return
   end if

   call prescribed_forces()
   if (ErrStat >= AbortErrLev) return
   ci%NumMeshPts = np
   ci%Gravity = InitInp%Gravity
   ci%InitRefPos = 0.0_c_double
   ci%InitRefOrient = 0.0_c_double
   do i = 1, np
      ci%InitRefPos(:, i) = InitInp%InitRefPos(:, i)
      call stcc_set_orientation(ci%InitRefOrient(:, :, i), InitInp%InitRefOrient(:, :, i))
   end do
   ci%PrescribedForces = c_null_ptr
   if (size(p%Prescribed) > 0) ci%PrescribedForces = c_loc_of(p%Prescribed)
   status = stcc_Init(d%inp, ci, cp, cx, co, co_init, msg)
   if (status /= STC_OK) then
      ErrStat2 = merge(ErrID_Fatal, int(status, IntKi), status >= STC_SEVERE)
      ErrMsg2 = trim(InitInp%InputFile)//': '//trim(stcc_message(msg))
      if (failed()) return
   end if

   p%DT = Interval
   p%NumMeshPts = np
   p%NumNodes = co_init%NumNodes
   p%StC_DOF_MODE = d%inp%StC_DOF_MODE
   p%StC_CMODE = d%inp%StC_CMODE
   call get_environment_variable('STC_TMDI_TABLE', env)
   p%TableAddsK = trim(env) /= 'corrected'
   call move_alloc(d%F_TBL, p%F_TBL)
   call AllocAry(p%StC_CChan, np, 'p%StC_CChan', ErrStat2, ErrMsg2); if (failed()) return
   p%StC_CChan = d%inp%StC_CChan(1:np)
   cp%F_TBL = c_null_ptr              ! stored without addresses: c_param points them at every call
   cp%PrescribedForces = c_null_ptr
   p%CParam = transfer(cp, [0.0_R8Ki])
   OtherState%COther = transfer(co(1:np), [0.0_R8Ki])
   m%CMisc = spread(0.0_R8Ki, 1, np * storage_size(cm(1)) / 64)   ! the C work array is all doubles
   call AllocAry(x%StC_x, 6, np, 'x%StC_x', ErrStat2, ErrMsg2); if (failed()) return
   call put_states(cx, np, x)
   call misc_arrays(); if (ErrStat >= AbortErrLev) return

   call AllocAry(InitOut%RelPosition, 3, np, 'RelPosition', ErrStat2, ErrMsg2); if (failed()) return
   call AllocAry(InitOut%RelPositionT, 3, np, 'RelPositionT', ErrStat2, ErrMsg2); if (failed()) return
   InitOut%NumNodes = p%NumNodes
   do i = 1, np
      InitOut%RelPosition(:, i) = [d%inp%StC_P_X, d%inp%StC_P_Y, d%inp%StC_P_Z]
      InitOut%RelPositionT(:, i) = 0.0_ReKi
      if (p%NumNodes == 2) InitOut%RelPositionT(:, i) = [d%inp%StC_T_X, d%inp%StC_T_Y, d%inp%StC_T_Z]
   end do
   call meshes(); if (ErrStat >= AbortErrLev) return
   Interval = p%DT
   call controller_arrays()

contains

   logical function failed()
      call SetErrStat(ErrStat2, ErrMsg2, ErrStat, ErrMsg, RoutineName)
      failed = ErrStat >= AbortErrLev
   end function

   !> The C field-name buffer (STC_FIELD_LEN bytes, NUL-terminated) as a Fortran string.
   function field_text(buf) result(text)
      character(kind=c_char), intent(in) :: buf(STC_FIELD_LEN)
      character(STC_FIELD_LEN) :: text
      integer :: k
      text = ' '
      do k = 1, STC_FIELD_LEN
         if (buf(k) == c_null_char) exit
         text(k:k) = buf(k)
      end do
   end function

   function c_loc_of(a) result(ptr)
      real(R8Ki), target, intent(in) :: a(:,:)
      type(c_ptr) :: ptr
      ptr = c_loc(a(1, 1))
   end function

   !> Mode 6: each mesh point's file (or the passed FileInfo) of rows t FX FY FZ MX MY MZ, one after another.
   subroutine prescribed_forces()
      type(FileInfoType) :: fi
      real(R8Ki) :: row(7)
      integer(IntKi) :: k, L, r, total
      ci%NumPrescribed = 0
      if (d%inp%StC_DOF_MODE /= STC_DOF_MODE_PRESCRIBED) then
         call AllocAry(p%Prescribed, 7, 0, 'p%Prescribed', ErrStat2, ErrMsg2); if (failed()) return
         return
      end if
      if (.not. InitInp%UseInputFile_PrescribeFrc .and. np > 1) then
         ErrStat2 = ErrID_Fatal
         ErrMsg2 = 'a passed prescribed-force FileInfo serves one mesh point only'
         if (failed()) return
      end if
      total = 0
      do k = 1, 2   ! count the rows, then read them
         if (k == 2) then
            call AllocAry(p%Prescribed, 7, total, 'p%Prescribed', ErrStat2, ErrMsg2); if (failed()) return
            total = 0
         end if
         do i = 1, np
            if (InitInp%UseInputFile_PrescribeFrc) then
               call ProcessComFile(d%PrescribedFile(i), fi, ErrStat2, ErrMsg2)
            else
               call NWTC_Library_CopyFileInfoType(InitInp%PassedPrescribeFrcData, fi, MESH_NEWCOPY, ErrStat2, ErrMsg2)
            end if
            if (failed()) return
            ci%NumPrescribed(i) = fi%NumLines
            if (k == 2) then
               do r = 1, fi%NumLines
                  L = r
                  call ParseAry(fi, L, 'prescribed force row', row, 7, ErrStat2, ErrMsg2)
                  if (failed()) return
                  p%Prescribed(:, total + r) = row
               end do
            end if
            total = total + fi%NumLines
            call NWTC_Library_DestroyFileInfoType(fi, ErrStat2, ErrMsg2)
         end do
      end do
   end subroutine

   subroutine misc_arrays()
      call AllocAry(m%F_P, 3, np, 'm%F_P', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(m%M_P, 3, np, 'm%M_P', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(m%F_T, 3, np, 'm%F_T', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(m%F_TL, 3, np, 'm%F_TL', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(m%InerterForce, 3, np, 'm%InerterForce', ErrStat2, ErrMsg2); if (failed()) return
      m%F_P = 0.0_ReKi
      m%M_P = 0.0_ReKi
      m%F_T = 0.0_ReKi
      m%F_TL = 0.0_ReKi
      m%InerterForce = 0.0_ReKi
   end subroutine

   !> One point mesh per mesh point, with p%NumNodes nodes (P, then T), each a point element; the output mesh
   !> a sibling carrying force and moment.  As in OpenFAST, node positions are reference positions and the
   !> initial motion is the component's at init.
   subroutine meshes()
      real(ReKi) :: posP(3), posT(3)
      integer(IntKi) :: k
      allocate(u%Mesh(np), y%Mesh(np), stat=ErrStat2)
      if (ErrStat2 /= 0) then
         ErrStat2 = ErrID_Fatal
         ErrMsg2 = 'Error allocating the StC meshes.'
         if (failed()) return
      end if
      do i = 1, np
         posP = InitInp%InitRefPos(:, i) + real(matmul(InitOut%RelPosition(:, i), InitInp%InitRefOrient(:, :, i)), ReKi)
         posT = posP + real(matmul(InitOut%RelPositionT(:, i), InitInp%InitRefOrient(:, :, i)), ReKi)
         call MeshCreate(BlankMesh=u%Mesh(i), IOS=COMPONENT_INPUT, Nnodes=p%NumNodes, ErrStat=ErrStat2, &
                         ErrMess=ErrMsg2, TranslationDisp=.true., Orientation=.true., TranslationVel=.true., &
                         RotationVel=.true., TranslationAcc=.true., RotationAcc=.true.)
         if (failed()) return
         call MeshPositionNode(u%Mesh(i), 1, posP, ErrStat2, ErrMsg2, InitInp%InitRefOrient(:, :, i))
         if (failed()) return
         if (p%NumNodes == 2) then
            call MeshPositionNode(u%Mesh(i), 2, posT, ErrStat2, ErrMsg2, InitInp%InitRefOrient(:, :, i))
            if (failed()) return
         end if
         do k = 1, p%NumNodes
            call MeshConstructElement(u%Mesh(i), ELEMENT_POINT, ErrStat2, ErrMsg2, k)
            if (failed()) return
         end do
         call MeshCommit(u%Mesh(i), ErrStat2, ErrMsg2)
         if (failed()) return
         call MeshCopy(SrcMesh=u%Mesh(i), DestMesh=y%Mesh(i), CtrlCode=MESH_SIBLING, IOS=COMPONENT_OUTPUT, &
                       ErrStat=ErrStat2, ErrMess=ErrMsg2, Force=.true., Moment=.true.)
         if (failed()) return
         u%Mesh(i)%RemapFlag = .true.
         y%Mesh(i)%RemapFlag = .true.
         do k = 1, p%NumNodes
            u%Mesh(i)%Orientation(:, :, k) = InitInp%InitOrient(:, :, i)
            u%Mesh(i)%TranslationDisp(:, k) = InitInp%InitTransDisp(:, i)
         end do
      end do
   end subroutine

   !> The controller's arrays, sized to the highest channel (ServoDyn resizes them later), with the deck's
   !> stiffness and damping and the initial mass motion on each requested channel (as OpenFAST sets them).
   subroutine controller_arrays()
      integer(IntKi) :: nc, ch
      nc = maxval(p%StC_CChan)
      if (nc <= 0) return
      call AllocAry(u%CmdStiff, 3, nc, 'u%CmdStiff', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(u%CmdDamp, 3, nc, 'u%CmdDamp', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(u%CmdBrake, 3, nc, 'u%CmdBrake', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(u%CmdForce, 3, nc, 'u%CmdForce', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(u%CmdMoment, 3, nc, 'u%CmdMoment', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(y%MeasDisp, 3, nc, 'y%MeasDisp', ErrStat2, ErrMsg2); if (failed()) return
      call AllocAry(y%MeasVel, 3, nc, 'y%MeasVel', ErrStat2, ErrMsg2); if (failed()) return
      u%CmdStiff = 0.0_ReKi
      u%CmdDamp = 0.0_ReKi
      u%CmdBrake = 0.0_ReKi
      u%CmdForce = 0.0_ReKi
      u%CmdMoment = 0.0_ReKi
      y%MeasDisp = 0.0_ReKi
      y%MeasVel = 0.0_ReKi
      do i = 1, np
         ch = p%StC_CChan(i)
         if (ch <= 0) cycle
         u%CmdStiff(:, ch) = [d%inp%StC_X_K, d%inp%StC_Y_K, d%inp%StC_Z_K]
         u%CmdDamp(:, ch) = [d%inp%StC_X_C, d%inp%StC_Y_C, d%inp%StC_Z_C]
         y%MeasDisp(:, ch) = x%StC_x([1, 3, 5], i)
         y%MeasVel(:, ch) = x%StC_x([2, 4, 6], i)
      end do
   end subroutine

end subroutine stc_of_init_all

end module stc_of_init
