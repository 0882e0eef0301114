"""The Fortran writer of tools/regen.py: csrc/fortran/stc_tmdi_c_types.f90, the bind(C) types
(stcc_*), the constants and the types' sizes for the ABI check."""
from regen_registry import BANNER, units_text

F_SCALAR = {"LOGICAL": "integer(c_int)", "IntKi": "integer(c_int)", "ReKi": "real(c_double)",
            "DbKi": "real(c_double)", "R8Ki": "real(c_double)"}


def f_type_name(type_name):
    """The Fortran name of a registry type: stcc_*, never OpenFAST's own StC_* of StrucCtrl_Types
    (Fortran names are case-insensitive, so StC_InputFile would clash in a file using both)."""
    return "stcc_" + type_name


def f_header(params, types, order):
    out = [f"! {BANNER}",
           "! C arrays are row-major: a C field double R[3][3] is R(3,3) here with the indices swapped,",
           "! so R_C[i][j] is R(j+1,i+1); the shim (stc_tmdi_c.f90) transposes orientations.",
           "! The types are stcc_* (C's StC_* would clash with OpenFAST's StrucCtrl_Types).",
           "module stc_tmdi_c_types", "   use, intrinsic :: iso_c_binding", "   implicit none", ""]
    for name, value in params.items():
        out.append(f"   integer(c_int), parameter :: {name} = {value}")
    out.append(f"   integer(c_int), parameter :: STC_N_TYPES = {len(order)}  ! types below (StC_CheckABI)")
    out.append("")
    for tname in order:
        out.append(f"   type, bind(C) :: {f_type_name(tname)}")
        for f in types[tname]:
            if f.char_len:
                decl, dims = "character(kind=c_char)", [f.char_len]
            elif f.is_pointer:
                decl, dims = "type(c_ptr)", []
            else:
                decl = F_SCALAR.get(f.ftype) or f"type({f_type_name(f.ftype)})"
                dims = list(reversed(f.dims))
            shape = "(" + ",".join(str(d) for d in dims) + ")" if dims else ""
            out.append(f"      {decl} :: {f.name}{shape}  ! {f.desc} {units_text(f)}")
        out.append(f"   end type {f_type_name(tname)}")
        out.append("")
    out += ["contains", "",
            "   !> c_sizeof of every type above, in the order of the C header's STC_ABI_SIZES (StC_CheckABI).",
            "   function stcc_abi_sizes() result(sizes)",
            "      integer(c_size_t) :: sizes(STC_N_TYPES)"]
    out += [f"      type({f_type_name(t)}) :: t{k}" for k, t in enumerate(order, 1)]
    items = [f"c_sizeof(t{k})" for k in range(1, len(order) + 1)]
    lines = [", ".join(items[i:i + 5]) for i in range(0, len(items), 5)]
    out.append("      sizes = [" + ", &\n               ".join(lines) + "]")
    out += ["   end function", "", "end module stc_tmdi_c_types"]
    return "\n".join(out) + "\n"

