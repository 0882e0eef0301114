"""The Inputs history of a motion file's columns (the format is documented in stc_tmdi.io.motion):
node P's and T's motion per mesh point, the orientations from angles or DCM entries, T's defaults
and the controller commands, with one error listing every missing column."""
import numpy as np

from ..core.inputs import Inputs
from ..errors import DeckError
from ..signals.rotations import euler_to_dcm
from .motion_columns import _CMD_FIELDS, _NODE_FIELDS, AXES, ORTHO_TOL


def point_of(key):
    """The 1-based mesh point of a parsed column name other than Time."""
    return key[1] if key[0] == "cmd" else key[2]


def build_inputs(path, names_lno, names, keys, data, rows_lno, n_points, fill_zeros, nodes):
    """``Inputs(n_points, n_times=len(data))`` of the columns ``keys`` (parsed ``names``) of ``data``
    (SI); DeckError naming the line ``names_lno`` for a missing or inconsistent column, or the data
    line (``rows_lno``) of a DCM that is not orthonormal."""
    col = {key: c for c, key in enumerate(keys)}
    u = Inputs(n_points, n_times=data.shape[0])
    missing = []
    for k in range(1, n_points + 1):
        for node in "PT":
            required = node in nodes
            missing += _node_motion(u, col, data, k, node, required, fill_zeros)
            missing += _orientation(u, path, names_lno, names, col, data, rows_lno, k, node, required)
    if "T" in nodes or any(key[0] in ("node", "dcm") and key[1] == "T" for key in keys):
        _t_rotation_from_p(u, keys, n_points)
    for k in range(1, n_points + 1):
        missing += _commands(u, col, data, k, fill_zeros)
    if missing and not fill_zeros:
        _refuse_missing(path, names_lno, keys, n_points, missing)
    return u


def _fill_triple(arr, k, cs, data, label, fill_zeros):
    """Copies the columns cs (x, y, z; None where absent) into arr[:, k - 1, axis]; returns the
    names (``label`` + axis) of the absent columns, to report unless fill_zeros."""
    for a, c in enumerate(cs):
        if c is not None:
            arr[:, k - 1, a] = data[:, c]
    return [] if fill_zeros else [f"{label}{AXES[a]}" for a in range(3) if cs[a] is None]


def _node_motion(u, col, data, k, node, required, fill_zeros):
    """The displacement, velocity, acceleration and rotation rates of node ``node`` of mesh point
    ``k`` into u; returns the names of the missing columns."""
    missing = []
    for grp in ("TD", "TV", "TA", "RV", "RA"):
        cs = [col.get(("node", node, k, grp, a)) for a in range(3)]
        field = f"{_NODE_FIELDS[grp][0]}_{node.lower()}"
        rot_of_t = node == "T" and grp in ("RV", "RA")
        if all(c is None for c in cs):
            if rot_of_t:
                continue            # T's rotation defaults to P's (_t_rotation_from_p)
            if required:
                missing += [f"{node}{k}_{grp}{AXES[a]}" for a in range(3)]
            continue
        missing += _fill_triple(getattr(u, field), k, cs, data, f"{node}{k}_{grp}", fill_zeros)
    return missing


def _orientation(u, path, names_lno, names, col, data, rows_lno, k, node, required):
    """The orientation of node ``node`` of mesh point ``k`` into u, from all three angles or all
    nine DCM entries (never a mix or part); returns the missing columns' name (P's only: T's
    orientation defaults to P's)."""
    ang = [col.get(("node", node, k, "RD", a)) for a in range(3)]
    dcm = [[col.get(("dcm", node, k, i, j)) for j in range(3)] for i in range(3)]
    flat = [c for row in dcm for c in row]
    n_ang = sum(c is not None for c in ang)
    n_dcm = sum(c is not None for c in flat)
    if n_ang and n_dcm:
        raise DeckError(path, names_lno, f"{node}{k}_RDx",
                        f"orientation of {node}{k} given both as angles and as DCM entries; give one")
    if 0 < n_ang < 3:
        raise DeckError(path, names_lno, names[next(c for c in ang if c is not None)],
                        f"orientation of {node}{k}: {n_ang} of the three angles {node}{k}_RDx, "
                        f"{node}{k}_RDy, {node}{k}_RDz (give all three)")
    if 0 < n_dcm < 9:
        absent = [f"{node}{k}_R{i + 1}{j + 1}" for i in range(3) for j in range(3) if dcm[i][j] is None]
        raise DeckError(path, names_lno, absent[0],
                        f"orientation of {node}{k}: DCM entries {', '.join(absent)} missing "
                        "(give all nine, or three angles RDx, RDy, RDz)")
    if n_ang == 3:
        getattr(u, f"orient_{node.lower()}")[:, k - 1] = euler_to_dcm(data[:, ang])
    elif n_dcm == 9:
        r = data[:, flat].reshape(data.shape[0], 3, 3)
        err = np.abs(r @ np.swapaxes(r, 1, 2) - np.eye(3)).max(axis=(1, 2))
        if (err > ORTHO_TOL).any():
            i = int(np.argmax(err > ORTHO_TOL))
            raise DeckError(path, rows_lno[i], f"{node}{k}_R11..R33",
                            f"the DCM is not orthonormal (max |R R^T - I| = {err[i]:.3g})",
                            expected=f"a rotation matrix to {ORTHO_TOL:g}")
        getattr(u, f"orient_{node.lower()}")[:, k - 1] = r
    elif node == "P" and required:
        return [f"{node}{k}_RDx..RDz or {node}{k}_R11..R33"]
    return []


def _t_rotation_from_p(u, keys, n_points):
    """T's orientation and rotation rates, where the file has none, are P's (T's orientation is
    P's: docs/DESIGN.md)."""
    for k in range(1, n_points + 1):
        if not any(key[0] == "dcm" and key[1] == "T" and key[2] == k for key in keys) and \
                not any(key[0] == "node" and key[1] == "T" and key[2] == k and key[3] == "RD" for key in keys):
            u.orient_t[:, k - 1] = u.orient_p[:, k - 1]
        for grp, field in (("RV", "omega"), ("RA", "alpha")):
            if not any(key[0] == "node" and key[1] == "T" and key[2] == k and key[3] == grp for key in keys):
                getattr(u, f"{field}_t")[:, k - 1] = getattr(u, f"{field}_p")[:, k - 1]


def _commands(u, col, data, k, fill_zeros):
    """The controller commands of mesh point ``k`` into u (optional, by axis triple); returns the
    missing columns of a triple given in part."""
    missing = []
    for letter, (field, _units) in _CMD_FIELDS.items():
        cs = [col.get(("cmd", k, letter, a)) for a in range(3)]
        if all(c is None for c in cs):
            continue
        missing += _fill_triple(getattr(u, field), k, cs, data, f"Cmd{k}_{letter}", fill_zeros)
    return missing


def _refuse_missing(path, names_lno, keys, n_points, missing):
    """DeckError listing every missing column, and the mesh points the file has no column of."""
    by_point = {point_of(key) for key in keys if key[0] != "time"}
    absent_pts = [k for k in range(1, n_points + 1) if k not in by_point]
    note = ""
    if absent_pts:
        note = (f"; the file has no columns at all for mesh point(s) "
                f"{', '.join(map(str, absent_pts))} of the deck's {n_points}")
    raise DeckError(path, names_lno, missing[0],
                    f"missing column(s): {', '.join(missing)}{note}",
                    expected="all of them, or --fill-zeros to take missing columns as zeros")
