"""Writer of the motion files that stc_tmdi.io.motion reads (exact: values round-trip)."""
import os

import numpy as np

from ..core.inputs import Inputs
from ..errors import StcError
from ..signals.rotations import dcm_to_euler
from .motion_columns import _CMD_FIELDS, _NODE_FIELDS, AXES, command_columns, node_columns


def _fmt(x):
    return repr(float(x))  # shortest string that reads back to the same double


def write_motion(path, t, inputs, *, fmt=None, orientation="dcm", description="", nodes=None):
    """Write a motion history in the format ``read_motion`` reads (exact: values round-trip).

    Parameters
    ----------
    path : str
    t : array (n,)
        Times (s).
    inputs : stc_tmdi.Inputs
        A history with ``n_times == n``.
    fmt : "out" or "csv", optional
        Default: "csv" for a path ending in .csv, else "out".  Text table (tab-separated, header, names, units in parentheses) or CSV (comment lines,
        names row, units row).
    orientation : "dcm" or "angles"
        Nine DCM entries R11..R33, or the rotation angles RDx, RDy, RDz (rad).
    description : str
        A line written into the header.
    nodes : "P" or "PT", optional
        Nodes to write; default P, and T when any T field of ``inputs`` is set.
    """
    if fmt is None:
        fmt = "csv" if os.fspath(path).lower().endswith(".csv") else "out"
    if fmt not in ("out", "csv"):
        raise StcError(f"write_motion: fmt must be 'out' or 'csv', got {fmt!r}")
    if orientation not in ("dcm", "angles"):
        raise StcError(f"write_motion: orientation must be 'dcm' or 'angles', got {orientation!r}")
    t = np.asarray(t, dtype=float).reshape(-1)
    if not isinstance(inputs, Inputs) or inputs.n_times is None:
        raise StcError("write_motion: inputs must be an Inputs history (Inputs(n_points, n_times=...))")
    if inputs.n_times != len(t):
        raise StcError(f"write_motion: {len(t)} times but inputs has n_times={inputs.n_times}")
    given = inputs.given()
    if nodes is None:
        nodes = "PT" if any(f.endswith("_t") for f in given) else "P"
    cols, arrays = [("Time", "s")], [t[:, None]]
    n = inputs.n_points
    for k in range(1, n + 1):
        for node in nodes.upper():
            nl = node.lower()
            for grp in ("TD", "TV", "TA"):
                cols += [(f"{node}{k}_{grp}{a}", _NODE_FIELDS[grp][1]) for a in AXES]
                arrays.append(getattr(inputs, f"{_NODE_FIELDS[grp][0]}_{nl}")[:, k - 1, :])
            r = getattr(inputs, f"orient_{nl}")[:, k - 1]
            if orientation == "angles":
                cols += [(f"{node}{k}_RD{a}", "rad") for a in AXES]
                arrays.append(dcm_to_euler(r))
            else:
                cols += [(f"{node}{k}_R{i}{j}", "-") for i in "123" for j in "123"]
                arrays.append(r.reshape(len(t), 9))
            for grp in ("RV", "RA"):
                cols += [(f"{node}{k}_{grp}{a}", _NODE_FIELDS[grp][1]) for a in AXES]
                arrays.append(getattr(inputs, f"{_NODE_FIELDS[grp][0]}_{nl}")[:, k - 1, :])
        for letter, (field, units) in _CMD_FIELDS.items():
            if field in given:
                cols += command_columns(field, k)
                arrays.append(getattr(inputs, field)[:, k - 1, :])
    data = np.hstack(arrays)
    sep = "," if fmt == "csv" else "\t"
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        if fmt == "csv":
            f.write("# stc_tmdi prescribed motion (global frame, SI); columns: see stc_tmdi.motion\n")
            if description:
                f.write(f"# {description}\n")
            f.write(sep.join(c for c, _ in cols) + "\n")
            f.write(sep.join(u for _, u in cols) + "\n")
        else:
            f.write("stc_tmdi prescribed motion (global frame, SI); columns: see stc_tmdi.motion\n")
            f.write((description or "") + "\n\n")
            f.write(sep.join(c for c, _ in cols) + "\n")
            f.write(sep.join(f"({u})" for _, u in cols) + "\n")
        for row in data.tolist():
            f.write(sep.join(map(_fmt, row)) + "\n")
