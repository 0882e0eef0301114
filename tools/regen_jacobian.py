"""The Jacobians' tables for tools/regen.py: their rows, columns and states from the registry (sizes
and offsets go with the C constants) and csrc/src/stc_jac_names.h, the names for StC_JacobianName."""
import math

from regen_registry import BANNER


# Output fields that are rows of the Jacobians (StC_JacobianPInput, StC_JacobianPContState), in
# this order: the loads a host applies at P and T (global), the inerter force and relative
# acceleration, the controller's measured motion.  The local-frame copies of the loads are left out
# (they are R times the global rows).
JAC_OUTPUT_ROWS = ("ForceP", "MomentP", "ForceT", "MomentT", "InerterForce", "InerterRelAcc",
                   "MeasDisp", "MeasVel")
JAC_AXES = ("X", "Y", "Z")


def jacobian_tables(types):
    """Rows and columns of the Jacobians from the registry: (params, {table: names}).

    Columns (inputs): every InputType field in registry order, node fields as "<node> <field>
    <axis>" (an orientation is three columns, a small rotation about each local axis), commands as
    "<field> <axis>".  Rows (outputs): JAC_OUTPUT_ROWS as "<field> <axis>".  States: "StC_x 1"...
    params: STC_JAC_NU, _NY, _NX, the table ids and the first column (row) of each field,
    STC_JAC_U_<NODE>_<FIELD> and STC_JAC_Y_<FIELD> (0-based).
    """
    def vector(f, what):
        if f.dims != [3] and f.dims != [3, 3]:
            raise SystemExit(f"registry line {f.line_no}: {what} {f.name} must be a 3-vector or a 3x3 "
                             "orientation to be a Jacobian row or column")

    params, u_names, y_names = {}, [], []
    for f in types["InputType"]:
        nodes = [(f"{f.name} ", g) for g in types[f.ftype]] if f.ftype in types else [("", f)]
        for prefix, g in nodes:
            vector(g, "InputType field")
            params["STC_JAC_U_" + (prefix.strip() + "_" if prefix else "") + g.name.upper()] = len(u_names)
            u_names += [f"{prefix}{g.name} {a}" for a in JAC_AXES]
    outputs = {f.name: f for f in types["OutputType"]}
    for name in JAC_OUTPUT_ROWS:
        if name not in outputs:
            raise SystemExit(f"regen: Jacobian row {name} is not an OutputType field of the registry")
        vector(outputs[name], "OutputType field")
        params["STC_JAC_Y_" + name.upper()] = len(y_names)
        y_names += [f"{name} {a}" for a in JAC_AXES]
    n_x = math.prod(types["ContinuousStateType"][0].dims)
    x_names = [f"StC_x {k + 1}" for k in range(n_x)]
    head = {"STC_JAC_NU": len(u_names), "STC_JAC_NY": len(y_names), "STC_JAC_NX": n_x,
            "STC_JAC_TABLE_U": 1, "STC_JAC_TABLE_Y": 2, "STC_JAC_TABLE_X": 3}
    return {**head, **params}, {"U": u_names, "Y": y_names, "X": x_names}


def c_jacobian_names(types):
    """The row and column names of the Jacobians, for StC_JacobianName (internal to the core)."""
    _, names = jacobian_tables(types)
    out = [f"/* {BANNER} */",
           "/* Names of the Jacobians' columns (inputs, U), rows (outputs, Y) and states (X), in table",
           " * order, for StC_JacobianName (stc_jacobian.c); the sizes are STC_JAC_NU, _NY, _NX. */",
           "#ifndef STC_JAC_NAMES_H", "#define STC_JAC_NAMES_H", ""]
    for table, items in names.items():
        out.append(f"static const char *const stc_jac_{table.lower()}_names[STC_JAC_N{table}] = {{")
        out += [f'    "{n}",' for n in items]
        out += ["};", ""]
    out.append("#endif /* STC_JAC_NAMES_H */")
    return "\n".join(out) + "\n"

