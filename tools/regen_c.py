"""The C writers of tools/regen.py: csrc/include/stc_types.h (structs and constants) and
csrc/include/stc_fields.h (the field lists the C core needs, as X-macros)."""
import math

from regen_registry import BANNER, C_SCALAR, REAL_TYPES, c_struct_name, is_real, units_text


def c_header(params, types, order):
    out = [f"/* {BANNER} */", "#ifndef STC_TYPES_H", "#define STC_TYPES_H", ""]
    for name, value in params.items():
        out.append(f"#define {name} {value}")
    out.append("")
    for tname in order:
        out.append(f"typedef struct {c_struct_name(tname)} {{")
        for f in types[tname]:
            comment = f"/* {f.desc} {units_text(f)} */"
            if f.char_len:
                out.append(f"    char {f.name}[{f.char_len}]; {comment}")
                continue
            ctype = C_SCALAR.get(f.ftype) or c_struct_name(f.ftype)
            if f.is_pointer:
                out.append(f"    const {ctype} *{f.name}; {comment}")
            else:
                dims = "".join(f"[{d}]" for d in f.dims)
                out.append(f"    {ctype} {f.name}{dims}; {comment}")
        out.append(f"}} {c_struct_name(tname)};")
        out.append("")
    # one line: the cffi cdef keeps the integer #defines of this file and drops the other lines
    out += ["/* Every struct above, in this order, for StC_CheckABI:",
            " * `size_t sizes[STC_N_TYPES] = STC_ABI_SIZES;` */",
            f"#define STC_N_TYPES {len(order)}",
            "#define STC_ABI_SIZES {" + ", ".join(f"sizeof({c_struct_name(t)})" for t in order) + "}", ""]
    out.append("#endif /* STC_TYPES_H */")
    return "\n".join(out) + "\n"


def n_doubles(tname, types):
    """Doubles in a type made of real fields and such types only, else None (C layout: no padding)."""
    total = 0
    for f in types[tname]:
        if f.is_pointer or f.char_len:
            return None
        if f.ftype in types:
            inner = n_doubles(f.ftype, types)
        else:
            inner = 1 if f.ftype in REAL_TYPES else None
        if inner is None:
            return None
        total += inner * math.prod(f.dims)
    return total


def macro_name(tname, what):
    return f"STC_{tname.upper()}_{what}"


def x_macro(name, items):
    return [f"#define {name}(X) \\"] + [f"    X({it}) \\" for it in items] + ["    /* end */", ""]


def series_targets(types):
    """(series field, StC_InputType field path, doubles per sample) from the Ctrl column."""
    out = []
    for f in types["InputSeriesType"]:
        if not f.is_pointer:
            continue
        tname, field = "InputType", None
        for part in f.ctrl.split("."):
            match = [g for g in types.get(tname, []) if g.name == part]
            if not match:
                raise SystemExit(f"registry line {f.line_no}: InputSeriesType {f.name}: Ctrl {f.ctrl!r} "
                                 "is not a field of InputType")
            field, tname = match[0], match[0].ftype
        if not is_real(field):
            raise SystemExit(f"registry line {f.line_no}: {f.ctrl} is not a real field of InputType")
        out.append((f.name, f.ctrl, math.prod(field.dims)))
    return out


def c_fields(params, types, order):
    """X-macro field lists, so no C file keeps a list of fields by hand."""
    out = [f"/* {BANNER} */",
           "/* Field lists of the registry's types for the C core (not part of the ABI): X-macros, used as",
           " * `#define CHECK(name, rows, cols) ...  STC_INPUTFILE_REALS(CHECK)`. */",
           "#ifndef STC_FIELDS_H", "#define STC_FIELDS_H", "",
           "/* Real fields (not pointers) of each type, registry order: X(field, rows, cols), rows the first",
           " * dimension (1 for a scalar), cols the product of the others (1 for a scalar or a vector). */"]
    for tname in order:
        items = []
        for f in types[tname]:
            if is_real(f):
                rows = f.dims[0] if f.dims else 1
                items.append(f"{f.name}, {rows}, {math.prod(f.dims[1:])}")
        out += x_macro(macro_name(tname, "REALS"), items)
    out.append("/* Fields of each type that are registry types: X(field, C type). */")
    for tname in order:
        items = [f"{f.name}, {c_struct_name(f.ftype)}" for f in types[tname] if f.ftype in types]
        if items:
            out += x_macro(macro_name(tname, "STRUCTS"), items)
    out.append("/* Doubles in each type made of doubles only (the C code checks sizeof against these). */")
    for tname in order:
        n = n_doubles(tname, types)
        if n is not None:
            out.append(f"#define {macro_name(tname, 'N_DOUBLES')} {n}")
    out += ["", "/* Series fields and the StC_InputType field each sample fills: X(series field, input field,",
            " * doubles per sample). */"]
    out += x_macro(macro_name("InputSeriesType", "TARGETS"),
                   [f"{name}, {path}, {n}" for name, path, n in series_targets(types)])
    inp = {f.name: f for f in types["InputFile"]}
    same = [f.name for f in types["ParameterType"]
            if f.name in inp and (inp[f.name].ftype, inp[f.name].dims) == (f.ftype, f.dims)]
    out.append("/* StC_ParameterType fields that start as the StC_InputFile field of the same name and type. */")
    out += x_macro("STC_PARAMETERTYPE_FROM_INPUTFILE", same)
    out.append("/* Every struct of stc_types.h in the order of STC_ABI_SIZES: X(C type). */")
    out += x_macro("STC_ABI_TYPES", [c_struct_name(t) for t in order])
    out.append("#endif /* STC_FIELDS_H */")
    return "\n".join(out) + "\n"

