! Fortran interface to the stc_tmdi C ABI (hand-written; the types come from stc_types.f90, which
! tools/regen.py generates from the registry).  A coupled solver, OpenFAST among them, uses the
! bind(C) types directly and calls these interfaces.  C matrices are row-major: the helpers below
! move a Fortran direction cosine matrix (column-major, OpenFAST's Orientation(:,:)) in and out.
module stc_tmdi_shim
   use, intrinsic :: iso_c_binding
   use stc_types
   implicit none
   private
   public :: StC_Init, StC_CalcContStateDeriv, StC_CalcOutput, StC_UpdateStates, StC_End
   public :: StC_Simulate, StC_NumKept, StC_SeriesSample
   public :: StC_ValidateInputFile, stc_set_orientation, stc_get_orientation, stc_message
   public :: stc_set_string
   public :: StC_JacobianPInput, StC_JacobianPContState, StC_JacobianName

   interface
      integer(c_int) function StC_ValidateInputFile(inp, num_mesh_pts, field, msg) bind(C, name="StC_ValidateInputFile")
         import :: c_int, c_char, StC_InputFile
         type(StC_InputFile), intent(in) :: inp
         integer(c_int), value :: num_mesh_pts
         character(kind=c_char), intent(out) :: field(*), msg(*)
      end function

      integer(c_int) function StC_Init(inp, init, p, x, other, initout, msg) bind(C, name="StC_Init")
         import :: c_int, c_char, StC_InputFile, StC_InitInputType, StC_ParameterType, &
                   StC_ContinuousStateType, StC_OtherStateType, StC_InitOutputType
         type(StC_InputFile), intent(in) :: inp
         type(StC_InitInputType), intent(in) :: init
         type(StC_ParameterType), intent(out) :: p
         type(StC_ContinuousStateType), intent(out) :: x(*)
         type(StC_OtherStateType), intent(out) :: other(*)
         type(StC_InitOutputType), intent(out) :: initout
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function StC_CalcContStateDeriv(t, u, p, x, m, dxdt, msg) bind(C, name="StC_CalcContStateDeriv")
         import :: c_int, c_double, c_char, StC_InputType, StC_ParameterType, StC_ContinuousStateType, &
                   StC_MiscVarType
         real(c_double), value :: t
         type(StC_InputType), intent(in) :: u(*)
         type(StC_ParameterType), intent(in) :: p
         type(StC_ContinuousStateType), intent(in) :: x(*)
         type(StC_MiscVarType), intent(inout) :: m(*)
         type(StC_ContinuousStateType), intent(out) :: dxdt(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function StC_CalcOutput(t, u, p, x, m, y, msg) bind(C, name="StC_CalcOutput")
         import :: c_int, c_double, c_char, StC_InputType, StC_ParameterType, StC_ContinuousStateType, &
                   StC_MiscVarType, StC_OutputType
         real(c_double), value :: t
         type(StC_InputType), intent(in) :: u(*)
         type(StC_ParameterType), intent(in) :: p
         type(StC_ContinuousStateType), intent(in) :: x(*)
         type(StC_MiscVarType), intent(inout) :: m(*)
         type(StC_OutputType), intent(out) :: y(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function StC_UpdateStates(t, dt, u, u_times, n_levels, interp_order, method, p, x, &
                                               other, m, msg) bind(C, name="StC_UpdateStates")
         import :: c_int, c_double, c_char, StC_InputType, StC_ParameterType, StC_ContinuousStateType, &
                   StC_OtherStateType, StC_MiscVarType
         real(c_double), value :: t, dt
         type(StC_InputType), intent(in) :: u(*)
         real(c_double), intent(in) :: u_times(*)
         integer(c_int), value :: n_levels, interp_order, method
         type(StC_ParameterType), intent(in) :: p
         type(StC_ContinuousStateType), intent(inout) :: x(*)
         type(StC_OtherStateType), intent(inout) :: other(*)
         type(StC_MiscVarType), intent(inout) :: m(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function StC_NumKept(n_times, samples_per_step, every) bind(C, name="StC_NumKept")
         import :: c_int
         integer(c_int), value :: n_times, samples_per_step, every
      end function

      !> A whole prescribed history in C: the series' fields are c_loc() of arrays laid out
      !> (3, n_points, n_times) in Fortran (C's [n_times][n_points][3]), c_null_ptr for zeros.
      integer(c_int) function StC_Simulate(p, u, x0, method, interp_order, samples_per_step, every, &
                                           t_out, x_out, y_out, x_last, other, m, msg) bind(C, name="StC_Simulate")
         import :: c_int, c_char, c_double, c_ptr, StC_ParameterType, StC_InputSeriesType, &
                   StC_ContinuousStateType, StC_OutputType, StC_OtherStateType, StC_MiscVarType
         type(StC_ParameterType), intent(in) :: p
         type(StC_InputSeriesType), intent(in) :: u
         type(c_ptr), value :: x0
         integer(c_int), value :: method, interp_order, samples_per_step, every
         real(c_double), intent(out) :: t_out(*)
         type(StC_ContinuousStateType), intent(out) :: x_out(*)
         type(StC_OutputType), intent(out) :: y_out(*)
         type(StC_ContinuousStateType), intent(out) :: x_last(*)
         type(StC_OtherStateType), intent(inout) :: other(*)
         type(StC_MiscVarType), intent(inout) :: m(*)
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function StC_SeriesSample(u, num_mesh_pts, k, out) bind(C, name="StC_SeriesSample")
         import :: c_int, StC_InputSeriesType, StC_InputType
         type(StC_InputSeriesType), intent(in) :: u
         integer(c_int), value :: num_mesh_pts, k
         type(StC_InputType), intent(out) :: out(*)
      end function

      integer(c_int) function StC_End(p, msg) bind(C, name="StC_End")
         import :: c_int, c_char, StC_ParameterType
         type(StC_ParameterType), intent(inout) :: p
         character(kind=c_char), intent(out) :: msg(*)
      end function
      !> Jacobians per mesh point (stc_tmdi.h): C row-major [STC_JAC_NY][STC_JAC_NU] tables are
      !> dYdu(STC_JAC_NU, STC_JAC_NY, n_points) here, so d y_r / d u_c is dYdu(c+1, r+1, i) with the
      !> 0-based offsets STC_JAC_U_*, STC_JAC_Y_*.  c_null_ptr-able tables are passed by c_loc.
      integer(c_int) function StC_JacobianPInput(t, u, p, x, m, dYdu, dXdu, msg) bind(C, name="StC_JacobianPInput")
         import :: c_int, c_double, c_char, c_ptr, StC_InputType, StC_ParameterType, &
                   StC_ContinuousStateType, StC_MiscVarType
         real(c_double), value :: t
         type(StC_InputType), intent(in) :: u(*)
         type(StC_ParameterType), intent(in) :: p
         type(StC_ContinuousStateType), intent(in) :: x(*)
         type(StC_MiscVarType), intent(inout) :: m(*)
         type(c_ptr), value :: dYdu, dXdu
         character(kind=c_char), intent(out) :: msg(*)
      end function

      integer(c_int) function StC_JacobianPContState(t, u, p, x, m, dYdx, dXdx, msg) &
            bind(C, name="StC_JacobianPContState")
         import :: c_int, c_double, c_char, c_ptr, StC_InputType, StC_ParameterType, &
                   StC_ContinuousStateType, StC_MiscVarType
         real(c_double), value :: t
         type(StC_InputType), intent(in) :: u(*)
         type(StC_ParameterType), intent(in) :: p
         type(StC_ContinuousStateType), intent(in) :: x(*)
         type(StC_MiscVarType), intent(inout) :: m(*)
         type(c_ptr), value :: dYdx, dXdx
         character(kind=c_char), intent(out) :: msg(*)
      end function

      !> name: a C string (c_f_pointer it, or copy up to the NUL)
      integer(c_int) function StC_JacobianName(table, k, name, msg) bind(C, name="StC_JacobianName")
         import :: c_int, c_char, c_ptr
         integer(c_int), value :: table, k
         type(c_ptr), intent(out) :: name
         character(kind=c_char), intent(out) :: msg(*)
      end function
   end interface

contains

   !> Stores a Fortran DCM (v_local = R v_global, column-major) in a C row-major field.
   subroutine stc_set_orientation(c_field, r)
      real(c_double), intent(out) :: c_field(3, 3)
      real(c_double), intent(in) :: r(3, 3)
      c_field = transpose(r)
   end subroutine

   !> The Fortran DCM held in a C row-major field.
   function stc_get_orientation(c_field) result(r)
      real(c_double), intent(in) :: c_field(3, 3)
      real(c_double) :: r(3, 3)
      r = transpose(c_field)
   end function

   !> A C message buffer as a Fortran string (up to the first NUL).
   function stc_message(buf) result(text)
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
   subroutine stc_set_string(c_field, text)
      character(kind=c_char), intent(out) :: c_field(:)
      character(len=*), intent(in) :: text
      integer :: i, n
      n = min(len_trim(text), size(c_field) - 1)
      do i = 1, n
         c_field(i) = text(i:i)
      end do
      c_field(n + 1:) = c_null_char
   end subroutine

end module stc_tmdi_shim
