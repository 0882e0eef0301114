! Fortran interface to the stc_tmdi C ABI (hand-written; the types come from stc_tmdi_c_types.f90,
! which tools/regen.py generates from the registry).  A coupled solver, OpenFAST among them, uses
! the bind(C) types directly and calls these interfaces.  Every name here is stcc_* (the C symbols
! stay StC_*, mapped by bind(C, name=...)): OpenFAST's StrucCtrl and StrucCtrl_Types own StC_Init,
! StC_ParameterType, ..., and Fortran names are case-insensitive, so a file may use both modules.
! C matrices are row-major: the helpers below move a Fortran direction cosine matrix
! (column-major, OpenFAST's Orientation(:,:)) in and out.
module stc_tmdi_c
   use, intrinsic :: iso_c_binding
   use stc_tmdi_c_types
   implicit none
   private
   public :: stcc_Init, stcc_CalcContStateDeriv, stcc_CalcOutput, stcc_UpdateStates, stcc_End
   public :: stcc_Simulate, stcc_SimulateBatch, stcc_NumKept, stcc_SeriesSample, stcc_CheckABI
   public :: stcc_ValidateInputFile, stcc_set_orientation, stcc_get_orientation, stcc_message
   public :: stcc_set_string
   public :: stcc_JacobianPInput, stcc_JacobianPContState, stcc_JacobianName

   interface
      integer(c_int) function stcc_ValidateInputFile(inp, num_mesh_pts, field, msg) &
            bind(C, name="StC_ValidateInputFile")
         import :: c_int, c_char, stcc_InputFile
         type(stcc_InputFile), intent(in) :: inp
         integer(c_int), value :: num_mesh_pts
         character(kind=c_char), intent(out) :: field(*), msg(*)  ! STC_FIELD_LEN, STC_MSG_LEN
      end function

      !> StC_Init itself; callers use stcc_Init, which checks the ABI first.
      integer(c_int) function c_init(inp, init, p, x, other, initout, msg) bind(C, name="StC_Init")
         import :: c_int, c_char, stcc_InputFile, stcc_InitInputType, stcc_ParameterType, &
                   stcc_ContinuousStateType, stcc_OtherStateType, stcc_InitOutputType
         type(stcc_InputFile), intent(in) :: inp
         type(stcc_InitInputType), intent(in) :: init
         type(stcc_ParameterType), intent(out) :: p
         type(stcc_ContinuousStateType), intent(out) :: x(*)
         type(stcc_OtherStateType), intent(out) :: other(*)
         type(stcc_InitOutputType), intent(out) :: initout
         character(kind=c_char), intent(out) :: msg(*)
      end function

      !> STC_OK when types of these sizes (stcc_abi_sizes()) and this version fit the library.
      integer(c_int) function stcc_CheckABI(version_major, version_minor, n_types, sizes, msg) &
            bind(C, name="StC_CheckABI")
         import :: c_int, c_char, c_size_t
         integer(c_int), value :: version_major, version_minor, n_types
         integer(c_size_t), intent(in) :: sizes(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function stcc_CalcContStateDeriv(t, u, p, x, m, dxdt, msg) &
            bind(C, name="StC_CalcContStateDeriv")
         import :: c_int, c_double, c_char, stcc_InputType, stcc_ParameterType, stcc_ContinuousStateType, &
                   stcc_MiscVarType
         real(c_double), value :: t
         type(stcc_InputType), intent(in) :: u(*)
         type(stcc_ParameterType), intent(in) :: p
         type(stcc_ContinuousStateType), intent(in) :: x(*)
         type(stcc_MiscVarType), intent(inout) :: m(*)
         type(stcc_ContinuousStateType), intent(out) :: dxdt(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function stcc_CalcOutput(t, u, p, x, m, y, msg) bind(C, name="StC_CalcOutput")
         import :: c_int, c_double, c_char, stcc_InputType, stcc_ParameterType, stcc_ContinuousStateType, &
                   stcc_MiscVarType, stcc_OutputType
         real(c_double), value :: t
         type(stcc_InputType), intent(in) :: u(*)
         type(stcc_ParameterType), intent(in) :: p
         type(stcc_ContinuousStateType), intent(in) :: x(*)
         type(stcc_MiscVarType), intent(inout) :: m(*)
         type(stcc_OutputType), intent(out) :: y(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      !> Step n of OpenFAST's UpdateStates(t, n, ...): the same n again corrects that step (x at t
      !> again), n + 1 is the next, anything else an error; on error x and other are unchanged.
      integer(c_int) function stcc_UpdateStates(t, n, dt, u, u_times, n_levels, interp_order, method, p, x, &
                                                other, m, msg) bind(C, name="StC_UpdateStates")
         import :: c_int, c_double, c_char, stcc_InputType, stcc_ParameterType, stcc_ContinuousStateType, &
                   stcc_OtherStateType, stcc_MiscVarType
         real(c_double), value :: t, dt
         integer(c_int), value :: n
         type(stcc_InputType), intent(in) :: u(*)
         real(c_double), intent(in) :: u_times(*)
         integer(c_int), value :: n_levels, interp_order, method
         type(stcc_ParameterType), intent(in) :: p
         type(stcc_ContinuousStateType), intent(inout) :: x(*)
         type(stcc_OtherStateType), intent(inout) :: other(*)
         type(stcc_MiscVarType), intent(inout) :: m(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function stcc_NumKept(n_times, samples_per_step, every, n_keep, msg) &
            bind(C, name="StC_NumKept")
         import :: c_int, c_char
         integer(c_int), value :: n_times, samples_per_step, every
         integer(c_int), intent(out) :: n_keep
         character(kind=c_char), intent(out) :: msg(*)
      end function

      !> A whole prescribed history in C: the series' fields are c_loc() of arrays laid out
      !> (3, n_points, n_times) in Fortran (C's [n_times][n_points][3]), c_null_ptr for zeros.
      integer(c_int) function stcc_Simulate(p, u, x0, method, interp_order, samples_per_step, every, &
                                            t_out, x_out, y_out, x_last, other, m, msg) bind(C, name="StC_Simulate")
         import :: c_int, c_char, c_double, c_ptr, stcc_ParameterType, stcc_InputSeriesType, &
                   stcc_ContinuousStateType, stcc_OutputType, stcc_OtherStateType, stcc_MiscVarType
         type(stcc_ParameterType), intent(in) :: p
         type(stcc_InputSeriesType), intent(in) :: u
         type(c_ptr), value :: x0
         integer(c_int), value :: method, interp_order, samples_per_step, every
         real(c_double), intent(out) :: t_out(*)
         type(stcc_ContinuousStateType), intent(out) :: x_out(*)
         type(stcc_OutputType), intent(out) :: y_out(*)
         type(stcc_ContinuousStateType), intent(out) :: x_last(*)
         type(stcc_OtherStateType), intent(inout) :: other(*)
         type(stcc_MiscVarType), intent(inout) :: m(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      !> Many devices p(n_dev) on one input history (x0: c_null_ptr or n_dev * NumMeshPts states;
      !! x_out, y_out: n_keep * NumMeshPts per device, device after device).
      integer(c_int) function stcc_SimulateBatch(n_dev, p, u, x0, method, interp_order, samples_per_step, &
                                                 every, n_threads, t_out, x_out, y_out, x_last, msg) &
            bind(C, name="StC_SimulateBatch")
         import :: c_int, c_char, c_double, c_ptr, stcc_ParameterType, stcc_InputSeriesType, &
                   stcc_ContinuousStateType, stcc_OutputType
         integer(c_int), value :: n_dev
         type(stcc_ParameterType), intent(in) :: p(*)
         type(stcc_InputSeriesType), intent(in) :: u
         type(c_ptr), value :: x0
         integer(c_int), value :: method, interp_order, samples_per_step, every, n_threads
         real(c_double), intent(out) :: t_out(*)
         type(stcc_ContinuousStateType), intent(out) :: x_out(*)
         type(stcc_OutputType), intent(out) :: y_out(*)
         type(stcc_ContinuousStateType), intent(out) :: x_last(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function stcc_SeriesSample(u, num_mesh_pts, k, out, msg) bind(C, name="StC_SeriesSample")
         import :: c_int, c_char, stcc_InputSeriesType, stcc_InputType
         type(stcc_InputSeriesType), intent(in) :: u
         integer(c_int), value :: num_mesh_pts, k
         type(stcc_InputType), intent(out) :: out(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      !> Jacobians per mesh point (stc_tmdi.h): C row-major [STC_JAC_NY][STC_JAC_NU] tables are
      !> dYdu(STC_JAC_NU, STC_JAC_NY, n_points) here, so d y_r / d u_c is dYdu(c+1, r+1, i) with the
      !> 0-based offsets STC_JAC_U_*, STC_JAC_Y_*.  c_null_ptr-able tables are passed by c_loc.
      integer(c_int) function stcc_JacobianPInput(t, u, p, x, m, dYdu, dXdu, msg) bind(C, name="StC_JacobianPInput")
         import :: c_int, c_double, c_char, c_ptr, stcc_InputType, stcc_ParameterType, &
                   stcc_ContinuousStateType, stcc_MiscVarType
         real(c_double), value :: t
         type(stcc_InputType), intent(in) :: u(*)
         type(stcc_ParameterType), intent(in) :: p
         type(stcc_ContinuousStateType), intent(in) :: x(*)
         type(stcc_MiscVarType), intent(inout) :: m(*)
         type(c_ptr), value :: dYdu, dXdu
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function stcc_JacobianPContState(t, u, p, x, m, dYdx, dXdx, msg) &
            bind(C, name="StC_JacobianPContState")
         import :: c_int, c_double, c_char, c_ptr, stcc_InputType, stcc_ParameterType, &
                   stcc_ContinuousStateType, stcc_MiscVarType
         real(c_double), value :: t
         type(stcc_InputType), intent(in) :: u(*)
         type(stcc_ParameterType), intent(in) :: p
         type(stcc_ContinuousStateType), intent(in) :: x(*)
         type(stcc_MiscVarType), intent(inout) :: m(*)
         type(c_ptr), value :: dYdx, dXdx
         character(kind=c_char), intent(out) :: msg(*)
      end function

      !> name: a C string (c_f_pointer it, or copy up to the NUL)
      integer(c_int) function stcc_JacobianName(table, k, name, msg) bind(C, name="StC_JacobianName")
         import :: c_int, c_char, c_ptr
         integer(c_int), value :: table, k
         type(c_ptr), intent(out) :: name
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function stcc_End(p, msg) bind(C, name="StC_End")
         import :: c_int, c_char, stcc_ParameterType
         type(stcc_ParameterType), intent(inout) :: p
         character(kind=c_char), intent(out) :: msg(*)
      end function
   end interface

contains

   !> StC_Init after StC_CheckABI with the sizes this file was compiled with: a shim built against
   !> other headers than the library's stops here with STC_FATAL and a message, before any struct
   !> of the wrong layout crosses.
   integer(c_int) function stcc_Init(inp, init, p, x, other, initout, msg) result(status)
      type(stcc_InputFile), intent(in) :: inp
      type(stcc_InitInputType), intent(in) :: init
      type(stcc_ParameterType), intent(out) :: p
      type(stcc_ContinuousStateType), intent(out) :: x(*)
      type(stcc_OtherStateType), intent(out) :: other(*)
      type(stcc_InitOutputType), intent(out) :: initout
      character(kind=c_char), intent(out) :: msg(*)
      status = stcc_CheckABI(STC_VERSION_MAJOR, STC_VERSION_MINOR, STC_N_TYPES, stcc_abi_sizes(), msg)
      if (status /= STC_OK) return
      status = c_init(inp, init, p, x, other, initout, msg)
   end function

   !> Stores a Fortran DCM (v_local = R v_global, column-major) in a C row-major field.
   subroutine stcc_set_orientation(c_field, r)
      real(c_double), intent(out) :: c_field(3, 3)
      real(c_double), intent(in) :: r(3, 3)
      c_field = transpose(r)
   end subroutine

   !> The Fortran DCM held in a C row-major field.
   function stcc_get_orientation(c_field) result(r)
      real(c_double), intent(in) :: c_field(3, 3)
      real(c_double) :: r(3, 3)
      r = transpose(c_field)
   end function

   !> A C message buffer as a Fortran string (up to the first NUL).
   function stcc_message(buf) result(text)
      character(kind=c_char), intent(in) :: buf(STC_MSG_LEN)
      character(len=STC_MSG_LEN) :: text
      integer :: i
      text = ' '
      do i = 1, STC_MSG_LEN
         if (buf(i) == c_null_char) exit
         text(i:i) = buf(i)
      end do
   end function

   !> Copies a Fortran string into a C char array field, NUL-terminated.
   subroutine stcc_set_string(c_field, text)
      character(kind=c_char), intent(out) :: c_field(:)
      character(len=*), intent(in) :: text
      integer :: i, n
      n = min(len_trim(text), size(c_field) - 1)
      do i = 1, n
         c_field(i) = text(i:i)
      end do
      c_field(n + 1:) = c_null_char
   end subroutine

end module stc_tmdi_c
