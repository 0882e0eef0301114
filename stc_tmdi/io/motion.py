"""Prescribed motion of the StC mesh: the motion file formats and the built-in generators.

A motion history gives, for every mesh point, the motion of node P (spring-damper attachment)
and of node T (inerter terminal) in the global frame, sampled at uniform times, plus optional
controller commands.  ``read_motion`` turns a file into ``(t, Inputs)``, ``write_motion`` writes
one, ``generate_motion`` builds a harmonic or a random (spectrum-shaped) history in memory.

Columns (names are case-insensitive; k is the 1-based mesh point, N is the node P or T)
--------------------------------------------------------------------------------------
The naming follows ElastoDyn's motion channels (PtfmTDxi, PtfmRVxi, ...): T/R = translational/
rotational, D/V/A = displacement/velocity/acceleration.

=================================  ===========  ===============================================
column                             units        meaning (global frame)
=================================  ===========  ===============================================
``Time``                           s            first column; uniform, strictly increasing
``N{k}_TDx  N{k}_TDy  N{k}_TDz``   m            displacement from the reference position
``N{k}_TVx  ..``                   m/s          translational velocity
``N{k}_TAx  ..``                   m/s^2        translational acceleration (no gravity)
``N{k}_RDx  N{k}_RDy  N{k}_RDz``   rad          orientation as three rotation angles, or ...
``N{k}_R11 N{k}_R12 .. N{k}_R33``  \\-           ... as the nine DCM entries R[i][j], row-major
``N{k}_RVx  ..``                   rad/s        rotational velocity
``N{k}_RAx  ..``                   rad/s^2      rotational acceleration
``Cmd{k}_Kx  ..``                  N/m          commanded stiffness     (optional)
``Cmd{k}_Cx  ..``                  N/(m/s)      commanded damping       (optional)
``Cmd{k}_Bx  ..``                  N/(m/s)      commanded brake damping (optional)
``Cmd{k}_Fx  ..``                  N            commanded force, local  (optional)
``Cmd{k}_Mx  ..``                  N-m          commanded moment, local (optional)
=================================  ===========  ===============================================

Angles and rates may also be given in degrees (units ``deg``, ``deg/s``, ``deg/s^2``); they are
converted to radians.  ``m/s2`` is accepted for ``m/s^2``.

Orientation.  R is the direction cosine matrix that maps a global vector into the local frame,
v_local = R v_global (OpenFAST's mesh Orientation).  Rotation angles (rx, ry, rz) = (RDx, RDy,
RDz) mean OpenFAST's ``EulerConstruct`` convention, R = Rz(rz) Ry(ry) Rx(rx) with the passive
elementary rotations Rx(a) = [[1,0,0],[0,c,s],[0,-s,c]], Ry(a) = [[c,0,-s],[0,1,0],[s,0,c]],
Rz(a) = [[c,s,0],[-s,c,0],[0,0,1]] (c = cos a, s = sin a), i.e. with cx = cos rx, sx = sin rx ...::

    R = [[ cy*cz,   cx*sz + sx*sy*cz,   sx*sz - cx*sy*cz],
         [-cy*sz,   cx*cz - sx*sy*sz,   sx*cz + cx*sy*sz],
         [ sy,     -sx*cy,              cx*cy           ]]

For small angles R ~ I - skew(r): a body rotated by +r about the global axes.  Writing angles
extracts them back with rx = atan2(-R32, R33), ry = asin(R31), rz = atan2(-R21, R11) (valid
for |ry| < pi/2).  DCM entries read from a file must be orthonormal to 1e-3.

Which columns are required.  For each mesh point, node P needs all of TD, TV, TA, orientation
(angles or DCM), RV and RA; node T (needed when the deck has an inerter: ``nodes="PT"``, the
default) needs TD, TV and TA, and its orientation, RV and RA default to P's (T's orientation is
P's; the TMDI uses T's translational motion only).  A missing required column is an error that
lists all of them, unless ``fill_zeros=True`` (``--fill-zeros``): then missing columns are zeros
(zero angles: the identity orientation).  An orientation is all three angles or all nine DCM
entries, never a mix or part.  Controller commands are optional, by axis triple.

File formats
------------
Text (``.out``-like, any extension but ``.csv``): any number of free header lines; the names
line is the first line whose first word is ``Time`` followed by a column name; the next line is
the units line (required), every unit in parentheses as OpenFAST writes them (``(s)  (m)  (m/s)
...``; bare units are accepted too); then one row per time, fields separated by tabs or spaces.  Blank lines and lines starting with ``#`` or ``!`` in the data are skipped.
CSV (a names line with commas; ``write_motion`` picks it for ``.csv``): ``#`` comment lines, a names row starting with
``Time``, an optional units row (parentheses optional), then rows.
Time: strictly increasing and uniform (every step within 1 % of the median step).  The times
returned are ``t0 + k*dt`` exactly, with dt the requested ``dt`` (it must match the file's step
to 1e-4 relative) or the file's mean step.

Generators (``--motion SPEC``)
------------------------------
See ``motion_help()``; ``harmonic:`` gives a sinusoidal motion with exact analytic velocity and
acceleration, ``spectrum:`` a seeded random-phase sum of sinusoids shaped by the spectra of the
paper's Appendix B (Kaimal B.1, JONSWAP B.2-B.4), also with exact derivatives.
"""
import difflib
import math
import os
import re

import numpy as np

from ..errors import DeckError, StcError
from ..core.inputs import Inputs

AXES = "xyz"
_NODE_FIELDS = {  # column group -> (Inputs field stem, canonical units)
    "TD": ("disp", "m"), "TV": ("vel", "m/s"), "TA": ("acc", "m/s^2"),
    "RD": ("orient", "rad"), "RV": ("omega", "rad/s"), "RA": ("alpha", "rad/s^2"),
}
_CMD_FIELDS = {"K": ("cmd_stiff", "N/m"), "C": ("cmd_damp", "N/(m/s)"),
               "B": ("cmd_brake", "N/(m/s)"), "F": ("cmd_force", "N"), "M": ("cmd_moment", "N-m")}
# canonical unit -> accepted spellings (lower case) and their factor to the canonical unit
_DEG = math.pi / 180.0
_UNITS = {
    "s": {"s": 1.0, "sec": 1.0},
    "m": {"m": 1.0},
    "m/s": {"m/s": 1.0},
    "m/s^2": {"m/s^2": 1.0, "m/s2": 1.0, "m/s/s": 1.0},
    "rad": {"rad": 1.0, "deg": _DEG},
    "rad/s": {"rad/s": 1.0, "deg/s": _DEG},
    "rad/s^2": {"rad/s^2": 1.0, "rad/s2": 1.0, "deg/s^2": _DEG, "deg/s2": _DEG},
    "-": {"-": 1.0, "": 1.0, "1": 1.0},
    "N/m": {"n/m": 1.0},
    "N/(m/s)": {"n/(m/s)": 1.0, "n-s/m": 1.0, "ns/m": 1.0},
    "N": {"n": 1.0},
    "N-m": {"n-m": 1.0, "nm": 1.0, "n.m": 1.0},
}
_RE_NODE = re.compile(r"^([PT])(\d+)_(TD|TV|TA|RD|RV|RA)([XYZ])$", re.I)
_RE_DCM = re.compile(r"^([PT])(\d+)_R([123])([123])$", re.I)
_RE_CMD = re.compile(r"^CMD(\d+)_([KCBFM])([XYZ])$", re.I)
ORTHO_TOL = 1e-3      # max |R R^T - I| accepted for DCM entries read from a file
STEP_TOL = 1e-2       # max |dt_i - median dt| / median dt for a uniform time column
DT_TOL = 1e-4         # max relative difference between the file's step and the requested dt


# --------------------------------------------------------------------------------------------
# orientation conventions
# --------------------------------------------------------------------------------------------
def euler_to_dcm(angles):
    """DCM R (global to local) of rotation angles (rx, ry, rz) in rad, shape (..., 3) -> (..., 3, 3).

    OpenFAST's EulerConstruct: R = Rz(rz) Ry(ry) Rx(rx), passive elementary rotations.
    """
    a = np.asarray(angles, dtype=float)
    cx, cy, cz = np.cos(a[..., 0]), np.cos(a[..., 1]), np.cos(a[..., 2])
    sx, sy, sz = np.sin(a[..., 0]), np.sin(a[..., 1]), np.sin(a[..., 2])
    r = np.empty(a.shape[:-1] + (3, 3))
    r[..., 0, 0] = cy * cz
    r[..., 0, 1] = cx * sz + sx * sy * cz
    r[..., 0, 2] = sx * sz - cx * sy * cz
    r[..., 1, 0] = -cy * sz
    r[..., 1, 1] = cx * cz - sx * sy * sz
    r[..., 1, 2] = sx * cz + cx * sy * sz
    r[..., 2, 0] = sy
    r[..., 2, 1] = -sx * cy
    r[..., 2, 2] = cx * cy
    return r


def dcm_to_euler(dcm):
    """Rotation angles (rx, ry, rz) in rad of a DCM, the inverse of ``euler_to_dcm`` for |ry| < pi/2."""
    r = np.asarray(dcm, dtype=float)
    rx = np.arctan2(-r[..., 2, 1], r[..., 2, 2])
    ry = np.arctan2(r[..., 2, 0], np.hypot(r[..., 2, 1], r[..., 2, 2]))
    rz = np.arctan2(-r[..., 1, 0], r[..., 0, 0])
    return np.stack([rx, ry, rz], axis=-1)


def _rot_active(axis, a):
    """Active rotation matrices about a global axis (0, 1, 2) by angles a (n,) -> (n, 3, 3)."""
    c, s = np.cos(a), np.sin(a)
    m = np.zeros(np.shape(a) + (3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m[..., axis, axis] = 1.0
    m[..., i, i] = c
    m[..., j, j] = c
    m[..., i, j] = -s
    m[..., j, i] = s
    return m


def euler_rates(angles, rates, accels):
    """Rotational velocity and acceleration (global, rad/s and rad/s^2) of the frame whose
    orientation is ``euler_to_dcm(angles)``, given the angles' first and second time derivatives.

    The local axes in global coordinates are Q = R^T = Ax(rx) Ay(ry) Az(rz) (active rotations), so
    omega = rx' e1 + ry' A1 e2 + rz' A2 e3 with A1 = Ax, A2 = Ax Ay, and its derivative
    alpha = rx'' e1 + ry'' A1 e2 + ry' (rx' e1 x A1 e2) + rz'' A2 e3 + rz' (w12 x A2 e3),
    w12 = rx' e1 + ry' A1 e2.  All arrays (n, 3).
    """
    th, d1, d2 = (np.asarray(v, dtype=float) for v in (angles, rates, accels))
    a1 = _rot_active(0, th[:, 0])
    a2 = a1 @ _rot_active(1, th[:, 1])
    e1 = np.zeros_like(th)
    e1[:, 0] = 1.0
    u2 = a1[:, :, 1]            # A1 e2
    u3 = a2[:, :, 2]            # A2 e3
    w12 = d1[:, :1] * e1 + d1[:, 1:2] * u2
    omega = w12 + d1[:, 2:3] * u3
    alpha = (d2[:, :1] * e1 + d2[:, 1:2] * u2 + d1[:, 1:2] * np.cross(d1[:, :1] * e1, u2)
             + d2[:, 2:3] * u3 + d1[:, 2:3] * np.cross(w12, u3))
    return omega, alpha


# --------------------------------------------------------------------------------------------
# column names
# --------------------------------------------------------------------------------------------
def node_columns(node, k, orientation="dcm"):
    """Column names and canonical units of node ``node`` ("P"/"T") of mesh point k (1-based)."""
    cols = []
    for grp in ("TD", "TV", "TA"):
        cols += [(f"{node}{k}_{grp}{a}", _NODE_FIELDS[grp][1]) for a in AXES]
    if orientation == "angles":
        cols += [(f"{node}{k}_RD{a}", "rad") for a in AXES]
    else:
        cols += [(f"{node}{k}_R{i}{j}", "-") for i in "123" for j in "123"]
    for grp in ("RV", "RA"):
        cols += [(f"{node}{k}_{grp}{a}", _NODE_FIELDS[grp][1]) for a in AXES]
    return cols


def command_columns(field, k):
    """Column names and units of controller command ``field`` (e.g. "cmd_force") of point k."""
    for letter, (name, units) in _CMD_FIELDS.items():
        if name == field:
            return [(f"Cmd{k}_{letter}{a}", units) for a in AXES]
    raise StcError(f"command_columns: {field!r} is not a controller command field")


def _parse_name(name):
    """('node', node, k, group, axis) / ('dcm', node, k, i, j) / ('cmd', k, letter, axis) / ('time',)."""
    if name.lower() == "time":
        return ("time",)
    m = _RE_NODE.match(name)
    if m:
        return ("node", m.group(1).upper(), int(m.group(2)), m.group(3).upper(), "xyz".index(m.group(4).lower()))
    m = _RE_DCM.match(name)
    if m:
        return ("dcm", m.group(1).upper(), int(m.group(2)), int(m.group(3)) - 1, int(m.group(4)) - 1)
    m = _RE_CMD.match(name)
    if m:
        return ("cmd", int(m.group(1)), m.group(2).upper(), "xyz".index(m.group(3).lower()))
    return None


def _canonical_units(key):
    if key[0] == "time":
        return "s"
    if key[0] == "dcm":
        return "-"
    if key[0] == "cmd":
        return _CMD_FIELDS[key[2]][1]
    return _NODE_FIELDS[key[3]][1]


def _example_names():
    names = ["Time"] + [c for c, _ in node_columns("P", 1)] + [f"P1_RD{a}" for a in AXES]
    names += [c for f in _CMD_FIELDS.values() for c, _ in command_columns(f[0], 1)]
    return names


# --------------------------------------------------------------------------------------------
# reading
# --------------------------------------------------------------------------------------------
def _split(line, csv):
    if csv:
        return [f.strip() for f in line.split(",")]
    return line.split()


def _strip_parens(u):
    u = u.strip()
    if len(u) >= 2 and u[0] == "(" and u[-1] == ")":
        return u[1:-1].strip()
    return u


def _is_number(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


def _locate_bad_field(path, rows, lines_no, names, csv):
    """Find the first row/field that np.loadtxt refused, for a message with line and column."""
    n = len(names)
    for text, lno in zip(rows, lines_no):
        fields = _split(text, csv)
        if len(fields) != n:
            raise DeckError(path, lno, "row", f"{len(fields)} fields, but the names line has {n} columns")
        for f, name in zip(fields, names):
            if not _is_number(f):
                raise DeckError(path, lno, name, f"not a number: {f!r}")
    raise DeckError(path, None, "data", "the data rows could not be read as numbers")


def read_motion(path, *, n_points=None, fill_zeros=False, dt=None, nodes="PT"):
    """Read a motion file (text or CSV, see the module docstring) into ``(t, inputs)``.

    Parameters
    ----------
    path : str
        The motion file.
    n_points : int, optional
        Mesh points of the deck (blades: one per blade); columns of another point are an error.
        Default: the largest point number in the columns.
    fill_zeros : bool
        Take missing required columns as zeros (``--fill-zeros``) instead of failing.
    dt : float, optional
        Requested time step (s); the file's step must match it to 1e-4 relative.
    nodes : "PT" or "P"
        Nodes whose columns are required: "PT" (default) when the deck has an inerter, "P" for a
        plain TMD (T's columns are then read when present, never required).

    Returns
    -------
    t : ndarray (n,)
        ``t0 + k*dt`` (s), dt the requested step or the file's mean step.
    inputs : stc_tmdi.Inputs
        ``Inputs(n_points, n_times=n)`` with the fields of the file set (global frame, SI).

    Raises DeckError (path, line, column) for every problem of the file.
    """
    path = os.fspath(path)
    try:
        with open(path, "r", encoding="utf-8") as f:
            lines = f.read().splitlines()
    except UnicodeDecodeError:
        raise DeckError(path, None, "file", "not a text file (a binary .outb is not a motion file)") from None
    except OSError as exc:
        raise DeckError(path, None, "file", f"cannot read: {exc.strerror or exc}") from None
    nodes = nodes.upper()
    if nodes not in ("PT", "P"):
        raise StcError(f"read_motion: nodes must be 'PT' or 'P', got {nodes!r}")

    # names line: the first line whose first word is Time and whose second is a column name
    # (a header line may well start with the word "Time")
    i_names = first_time = None
    for i, line in enumerate(lines):
        words = [w for w in re.split(r"[\s,]+", line.strip()) if w]
        if words and words[0].lower() == "time":
            first_time = i if first_time is None else first_time
            if len(words) > 1 and _parse_name(words[1]) not in (None, ("time",)):
                i_names = i
                break
    if i_names is None:
        i_names = first_time
    if i_names is None:
        raise DeckError(path, None, "Time", "no names line (a line whose first column is 'Time')",
                        expected="a header, a names line 'Time P1_TDx ...', a units line and rows")
    csv = "," in lines[i_names]
    names = _split(lines[i_names], csv)
    names_lno = i_names + 1

    # units line: required in the text format, optional in CSV
    i_data = i_names + 1
    units = None
    if i_data < len(lines):
        fields = _split(lines[i_data], csv)
        if fields and fields[0] and not _is_number(fields[0]):
            units = [_strip_parens(u) for u in fields]
            i_data += 1
    if units is None and not csv:
        raise DeckError(path, names_lno + 1, "units", "no units line after the names line",
                        expected="units in parentheses, e.g. (s)  (m)  (m/s)")
    if units is not None and len(units) != len(names):
        raise DeckError(path, names_lno + 1, "units",
                        f"{len(units)} units for {len(names)} column names")

    # column names
    keys, seen = [], {}
    for c, name in enumerate(names):
        key = _parse_name(name)
        if key is None:
            close = difflib.get_close_matches(name, _example_names(), n=3, cutoff=0.6)
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            raise DeckError(path, names_lno, name, f"unknown column{hint}",
                            expected="Time, P1_TDx.., P1_TVx.., P1_TAx.., P1_RDx.. or P1_R11.., "
                                     "P1_RVx.., P1_RAx.., the same for T1_.., Cmd1_Kx.. (see --help)")
        if c == 0 and key != ("time",):
            raise DeckError(path, names_lno, name, "the first column must be Time")
        if key in seen:
            raise DeckError(path, names_lno, name, f"duplicate column (also column {seen[key] + 1}: {names[seen[key]]})")
        seen[key] = c
        keys.append(key)

    # units of every column
    factors = np.ones(len(names))
    if units is not None:
        for c, (key, u) in enumerate(zip(keys, units)):
            canon = _canonical_units(key)
            ok = _UNITS[canon]
            if u.lower() not in ok:
                raise DeckError(path, names_lno + 1, names[c], f"unit ({u}) does not fit this column",
                                expected=" or ".join(f"({v})" for v in ok if v) or "(-)")
            factors[c] = ok[u.lower()]

    # mesh points
    pts = sorted({key[1] if key[0] == "cmd" else key[2] for key in keys if key[0] != "time"})
    if pts and pts[0] < 1:
        c = next(c for c, key in enumerate(keys) if key[0] != "time" and (key[1] if key[0] == "cmd" else key[2]) < 1)
        raise DeckError(path, names_lno, names[c], "mesh points are numbered from 1")
    if n_points is None:
        n_points = pts[-1] if pts else 1
    n_points = int(n_points)
    if pts and pts[-1] > n_points:
        c = next(c for c, key in enumerate(keys)
                 if key[0] != "time" and (key[1] if key[0] == "cmd" else key[2]) > n_points)
        raise DeckError(path, names_lno, names[c],
                        f"column of mesh point {pts[-1]}, but the deck has {n_points} mesh point(s)")

    # data rows
    rows, rows_lno = [], []
    for i in range(i_data, len(lines)):
        s = lines[i].strip()
        if not s or s[0] in "#!":
            continue
        rows.append(s)
        rows_lno.append(i + 1)
    if len(rows) < 2:
        raise DeckError(path, (rows_lno or [names_lno])[-1], "Time",
                        f"{len(rows)} data row(s); at least two time rows are needed")
    try:
        data = np.loadtxt(rows, delimiter="," if csv else None, ndmin=2, dtype=float)
        if data.shape[1] != len(names):
            raise ValueError("column count")
    except ValueError:
        _locate_bad_field(path, rows, rows_lno, names, csv)
    bad = ~np.isfinite(data)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise DeckError(path, rows_lno[r], names[c], f"{data[r, c]} is not a finite number")
    data = data * factors

    # time
    t = data[:, 0]
    steps = np.diff(t)
    if (steps <= 0).any():
        r = int(np.argmax(steps <= 0)) + 1
        raise DeckError(path, rows_lno[r], "Time",
                        f"time {t[r]:.10g} s is not after {t[r - 1]:.10g} s (line {rows_lno[r - 1]}): "
                        "time must increase strictly")
    med = float(np.median(steps))
    off = np.abs(steps - med) > STEP_TOL * med
    if off.any():
        r = int(np.argmax(off)) + 1
        raise DeckError(path, rows_lno[r], "Time",
                        f"time step {steps[r - 1]:.10g} s (from line {rows_lno[r - 1]}) differs from the "
                        f"file's step {med:.10g} s: the motion must be sampled uniformly")
    dt_file = (t[-1] - t[0]) / (len(t) - 1)
    if dt is not None:
        dt = float(dt)
        if not dt > 0:
            raise StcError(f"read_motion: dt must be > 0, got {dt}")
        if abs(dt_file - dt) > DT_TOL * dt:
            raise DeckError(path, rows_lno[1], "Time",
                            f"the file's time step {dt_file:.10g} s does not match the requested "
                            f"dt {dt:.10g} s", expected="a motion sampled at dt (or pass its dt)")
    step = dt if dt is not None else dt_file
    t_out = t[0] + step * np.arange(len(t))

    return t_out, _build_inputs(path, names_lno, names, keys, data, rows_lno, n_points, fill_zeros, nodes)


def _build_inputs(path, names_lno, names, keys, data, rows_lno, n_points, fill_zeros, nodes):
    nt = data.shape[0]
    col = {key: c for c, key in enumerate(keys)}
    u = Inputs(n_points, n_times=nt)
    missing = []
    by_point = {key[1] if key[0] == "cmd" else key[2] for key in keys if key[0] != "time"}

    for k in range(1, n_points + 1):
        for node in "PT":
            required = node in nodes
            # translational groups and rates
            for grp in ("TD", "TV", "TA", "RV", "RA"):
                cs = [col.get(("node", node, k, grp, a)) for a in range(3)]
                field = f"{_NODE_FIELDS[grp][0]}_{node.lower()}"
                rot_of_t = node == "T" and grp in ("RV", "RA")
                if all(c is None for c in cs):
                    if rot_of_t:
                        continue            # T's rotation defaults to P's, set below
                    if required:
                        missing += [f"{node}{k}_{grp}{AXES[a]}" for a in range(3)]
                    continue
                if any(c is None for c in cs) and not fill_zeros:
                    missing += [f"{node}{k}_{grp}{AXES[a]}" for a in range(3) if cs[a] is None]
                arr = getattr(u, field)
                for a, c in enumerate(cs):
                    if c is not None:
                        arr[:, k - 1, a] = data[:, c]
            # orientation
            ang = [col.get(("node", node, k, "RD", a)) for a in range(3)]
            dcm = [[col.get(("dcm", node, k, i, j)) for j in range(3)] for i in range(3)]
            flat = [c for row in dcm for c in row]
            n_ang = sum(c is not None for c in ang)
            n_dcm = sum(c is not None for c in flat)
            o_name = f"{node}{k}_RDx..RDz or {node}{k}_R11..R33"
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
                r = data[:, flat].reshape(nt, 3, 3)
                err = np.abs(r @ np.swapaxes(r, 1, 2) - np.eye(3)).max(axis=(1, 2))
                if (err > ORTHO_TOL).any():
                    i = int(np.argmax(err > ORTHO_TOL))
                    raise DeckError(path, rows_lno[i], f"{node}{k}_R11..R33",
                                    f"the DCM is not orthonormal (max |R R^T - I| = {err[i]:.3g})",
                                    expected=f"a rotation matrix to {ORTHO_TOL:g}")
                getattr(u, f"orient_{node.lower()}")[:, k - 1] = r
            elif node == "P" and required:
                missing.append(o_name)
    # T's orientation and rotation rates default to P's (T's orientation is P's: DESIGN.md)
    if "T" in nodes or any(key[0] in ("node", "dcm") and key[1] == "T" for key in keys):
        for k in range(1, n_points + 1):
            if not any(key[0] == "dcm" and key[1] == "T" and key[2] == k for key in keys) and \
                    not any(key[0] == "node" and key[1] == "T" and key[2] == k and key[3] == "RD" for key in keys):
                u.orient_t[:, k - 1] = u.orient_p[:, k - 1]
            for grp, field in (("RV", "omega"), ("RA", "alpha")):
                if not any(key[0] == "node" and key[1] == "T" and key[2] == k and key[3] == grp for key in keys):
                    getattr(u, f"{field}_t")[:, k - 1] = getattr(u, f"{field}_p")[:, k - 1]
    # controller commands: optional, by axis triple
    for k in range(1, n_points + 1):
        for letter, (field, _units) in _CMD_FIELDS.items():
            cs = [col.get(("cmd", k, letter, a)) for a in range(3)]
            if all(c is None for c in cs):
                continue
            if any(c is None for c in cs) and not fill_zeros:
                missing += [f"Cmd{k}_{letter}{AXES[a]}" for a in range(3) if cs[a] is None]
            arr = getattr(u, field)
            for a, c in enumerate(cs):
                if c is not None:
                    arr[:, k - 1, a] = data[:, c]

    if missing and not fill_zeros:
        absent_pts = [k for k in range(1, n_points + 1) if k not in by_point]
        note = ""
        if absent_pts:
            note = (f"; the file has no columns at all for mesh point(s) "
                    f"{', '.join(map(str, absent_pts))} of the deck's {n_points}")
        raise DeckError(path, names_lno, missing[0],
                        f"missing column(s): {', '.join(missing)}{note}",
                        expected="all of them, or --fill-zeros to take missing columns as zeros")
    return u


# --------------------------------------------------------------------------------------------
# writing
# --------------------------------------------------------------------------------------------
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


# --------------------------------------------------------------------------------------------
# generators
# --------------------------------------------------------------------------------------------
_HARMONIC_KEYS = {
    "f": "frequency (Hz), required",
    "ax": "P's displacement amplitude along global x (m)", "ay": "... y (m)", "az": "... z (m)",
    "phase": "phase (rad) of every sinusoid at t = 0",
    "rx": "amplitude (rad) of P's rotation angle RDx", "ry": "... RDy (rad)", "rz": "... RDz (rad)",
    "tr": "T's amplitudes as a ratio of P's (default 0: T at rest)",
    "tx": "T's own displacement amplitude along x (m)", "ty": "... y (m)", "tz": "... z (m)",
    "dphase": "phase step (rad) from one mesh point to the next (blades: 2.0944)",
}
_SPECTRUM_KEYS = {
    "kind": "jonswap or kaimal, required",
    "hs": "jonswap: significant wave height Hs (m), required",
    "tp": "jonswap: peak period Tp (s), required",
    "gamma": "jonswap: peak enhancement factor (default: Eq. B.3 of Tp/sqrt(Hs))",
    "u": "kaimal: mean wind speed at hub height (m/s), default 10.59",
    "turb": "kaimal: ntm or etm turbulence model for sigma_u (default ntm)",
    "comp": "kaimal: component x, y or z of Eq. B.1 (default x)",
    "std": "standard deviation (m) of each displacement axis (kaimal: required)",
    "dir": "global axes moved: x, y, z, xy, xz, yz or xyz (default x), independent phases per axis",
    "nf": "number of sinusoids (default 256)",
    "fmin": "lowest frequency (Hz); default jonswap 0.5/Tp, kaimal 0.01",
    "fmax": "highest frequency (Hz), below the Nyquist frequency 1/(2 dt); default jonswap 4/Tp, "
            "kaimal 1, lowered to 1/(4 dt) when above it",
    "seed": "random seed of the phases (integer, default 1)",
    "tr": "T's motion as a ratio of P's (default 0: T at rest)",
}


def motion_help():
    """Text for ``--help``: the motion file columns and the ``--motion`` generators."""
    hk = "\n".join(f"    {k:7s}{v}" for k, v in _HARMONIC_KEYS.items())
    sk = "\n".join(f"    {k:7s}{v}" for k, v in _SPECTRUM_KEYS.items())
    return f"""\
Motion (global frame, SI).  --motion FILE reads a text table (.out-like: header lines, a names
line starting with Time, a units line in parentheses, rows) or a .csv with the same names.
Columns per mesh point k (1-based) and node N = P (attachment) or T (inerter terminal):
  Time (s); N{{k}}_TDx/y/z (m) displacement from the reference position; N{{k}}_TVx.. (m/s);
  N{{k}}_TAx.. (m/s^2, no gravity); orientation as N{{k}}_RDx/y/z (rad) or the DCM N{{k}}_R11..R33;
  N{{k}}_RVx.. (rad/s); N{{k}}_RAx.. (rad/s^2); optional Cmd{{k}}_Kx.. (N/m), Cmd{{k}}_Cx..,
  Cmd{{k}}_Bx.. (N/(m/s)), Cmd{{k}}_Fx.. (N), Cmd{{k}}_Mx.. (N-m).  deg, deg/s, deg/s^2 accepted.
  R maps global to local (v_L = R v_G); angles: R = Rz(rz) Ry(ry) Rx(rx) (OpenFAST EulerConstruct).
  P needs every group; T needs TD, TV, TA (its orientation and rates default to P's).  Missing
  columns are an error that lists them, unless --fill-zeros.  Time must be uniform and match --dt.
Generators (exact analytic velocity and acceleration; T has P's orientation and rates), sampled
at dt = 5e-4 s unless --dt is given:
  --motion harmonic:f=0.18,ax=1.0[,KEY=VALUE...]
    d_P(t) = a sin(2 pi f t + phase), a = (ax, ay, az); angles r sin(2 pi f t + phase), r = (rx, ry, rz);
    d_T = tr * d_P or (tx, ty, tz) sin(2 pi f t + phase).  Keys:
{hk}
  --motion spectrum:kind=jonswap,hs=1.79,tp=10[,KEY=VALUE...]
    d(t) = sum_i A_i cos(2 pi f_i t + phi_i) along each axis of dir: nf frequencies at the midpoints
    of [fmin, fmax], A_i = sqrt(2 S(f_i) df) with S the JONSWAP spectrum (paper Eqs. B.2-B.4, m^2/Hz)
    or the Kaimal shape (Eq. B.1), scaled to std when given; phases phi_i uniform, seeded.  Keys:
{sk}"""


def _parse_spec(spec, allowed, strings=()):
    kind, _, rest = spec.partition(":")
    values = {}
    for item in filter(None, (s.strip() for s in rest.split(","))):
        key, eq, val = item.partition("=")
        key = key.strip().lower()
        if key not in allowed:
            close = difflib.get_close_matches(key, list(allowed), n=1)
            hint = f" (did you mean {close[0]}?)" if close else ""
            raise StcError(f"--motion {kind}: unknown key {key!r}{hint}; keys: {', '.join(allowed)}", field=key)
        if not eq:
            raise StcError(f"--motion {kind}: key {key!r} has no value (write {key}=VALUE)", field=key)
        if key in values:
            raise StcError(f"--motion {kind}: key {key!r} given twice", field=key)
        val = val.strip()
        if key in strings:
            values[key] = val.lower()
            continue
        try:
            x = float(val)
        except ValueError:
            raise StcError(f"--motion {kind}: {key}={val!r} is not a number", field=key) from None
        if not math.isfinite(x):
            raise StcError(f"--motion {kind}: {key}={val!r} is not a finite number", field=key)
        values[key] = x
    return kind.strip().lower(), values


def _check_t(t):
    t = np.asarray(t, dtype=float).reshape(-1)
    if len(t) < 2 or not np.all(np.isfinite(t)) or (np.diff(t) <= 0).any():
        raise StcError("generate_motion: t must be at least two finite, strictly increasing times (s)")
    return t


def _set_rigid_rotation(u, k, ang, dang, ddang):
    """P's and T's orientation and rates of point k from angles and their derivatives (n, 3)."""
    u.orient_p[:, k] = euler_to_dcm(ang)
    omega, alpha = euler_rates(ang, dang, ddang)
    u.omega_p[:, k] = omega
    u.alpha_p[:, k] = alpha
    u.orient_t[:, k] = u.orient_p[:, k]
    u.omega_t[:, k] = omega
    u.alpha_t[:, k] = alpha


def _harmonic(values, t, n_points):
    if "f" not in values:
        raise StcError("--motion harmonic: the frequency f (Hz) is required", field="f")
    f = values["f"]
    if f <= 0:
        raise StcError(f"--motion harmonic: f must be > 0 Hz, got {f:g}", field="f")
    own_t = [k for k in ("tx", "ty", "tz") if k in values]
    if own_t and "tr" in values:
        raise StcError(f"--motion harmonic: give T's amplitudes either as tr or as {', '.join(own_t)}, not both",
                       field="tr")
    w = 2.0 * math.pi * f
    amp = np.array([values.get(k, 0.0) for k in ("ax", "ay", "az")])
    rot = np.array([values.get(k, 0.0) for k in ("rx", "ry", "rz")])
    amp_t = (np.array([values.get(k, 0.0) for k in ("tx", "ty", "tz")]) if own_t
             else values.get("tr", 0.0) * amp)
    u = Inputs(n_points, n_times=len(t))
    for k in range(n_points):
        ph = w * t + values.get("phase", 0.0) + k * values.get("dphase", 0.0)
        s, c = np.sin(ph)[:, None], np.cos(ph)[:, None]
        # d = a sin(w t + ph), v = a w cos(.), acc = -a w^2 sin(.)
        u.disp_p[:, k] = amp * s
        u.vel_p[:, k] = amp * w * c
        u.acc_p[:, k] = -amp * w * w * s
        u.disp_t[:, k] = amp_t * s
        u.vel_t[:, k] = amp_t * w * c
        u.acc_t[:, k] = -amp_t * w * w * s
        if rot.any():  # untouched orientation fields stay NULL for the core: identity, no copy
            _set_rigid_rotation(u, k, rot * s, rot * w * c, -rot * w * w * s)
    return u


def jonswap(f, *, hs, tp, gamma=None):
    """One-sided JONSWAP spectrum S_w(f) (m^2/Hz) of the paper, Eqs. B.2-B.4; f in Hz (> 0)."""
    f = np.asarray(f, dtype=float)
    fp = 1.0 / tp
    if gamma is None:  # Eq. B.3
        x = tp / math.sqrt(hs)
        gamma = 5.0 if x <= 3.6 else (math.exp(5.75 - 1.15 * x) if x <= 5.0 else 1.0)
    sigma = np.where(f <= fp, 0.07, 0.09)
    a = np.exp(-(f - fp) ** 2 / (2.0 * sigma ** 2 * fp ** 2))           # Eq. B.4
    return (5.0 / 16.0 * hs ** 2 * fp ** 4 / f ** 5 * np.exp(-1.25 * (fp / f) ** 4)
            * (1.0 - 0.287 * math.log(gamma)) * gamma ** a)              # Eq. B.2


def kaimal(f, *, u_hub, comp="x", turb="ntm"):
    """One-sided Kaimal spectrum S_k(f) ((m/s)^2/Hz) of the paper, Eq. B.1, of component x, y or z."""
    f = np.asarray(f, dtype=float)
    sigma_u = 0.096 * (0.75 * u_hub + 5.6) if turb == "ntm" else 0.11 * u_hub
    length, ratio = {"x": (340.2, 1.0), "y": (113.4, 0.8), "z": (27.72, 0.5)}[comp]
    lu = length / u_hub
    return 4.0 * (ratio * sigma_u) ** 2 * lu / (1.0 + 6.0 * f * lu) ** (5.0 / 3.0)  # Eq. B.1


def _sum_of_cosines(t, w, amp, phase):
    """d = sum A_i cos(w_i t + phi_i) and its exact first and second derivatives, each (n,).

    On a uniform t the phasors of a block of rows are the block's first phasor times the fixed
    phasors exp(i w_i j dt) (both computed directly, so no round-off accumulates beyond a block):
    a complex product per entry instead of a cosine and a sine.
    """
    n, nf = len(t), len(w)
    block = max(1, min(n, 2 ** 21 // nf))           # bounded memory for long histories
    d, v, a = np.empty(n), np.empty(n), np.empty(n)
    aw, aww = amp * w, amp * w * w
    steps = np.diff(t)
    uniform = n > 1 and np.all(np.abs(steps - steps[0]) <= 1e-12 * max(abs(steps[0]), np.abs(t).max()))
    if uniform:
        step = np.exp(1j * np.outer(np.arange(block) * (t[1] - t[0]), w))
    for s in range(0, n, block):
        m = min(block, n - s)
        if uniform:
            z = step[:m] * np.exp(1j * (w * t[s] + phase))
        else:
            z = np.exp(1j * (np.outer(t[s:s + m], w) + phase))
        c, sn = z.real, z.imag
        d[s:s + m] = c @ amp
        v[s:s + m] = -(sn @ aw)
        a[s:s + m] = -(c @ aww)
    return d, v, a


def _spectrum(values, t, n_points):
    kind = values.get("kind")
    if kind not in ("jonswap", "kaimal"):
        raise StcError(f"--motion spectrum: kind must be jonswap or kaimal, got {kind!r}", field="kind")
    dt = float(np.median(np.diff(t)))
    nyq = 0.5 / dt

    def positive(key, default=None, required=False):
        if key not in values:
            if required:
                raise StcError(f"--motion spectrum: kind={kind} needs {key}= ({_SPECTRUM_KEYS[key]})", field=key)
            return default
        if values[key] <= 0:
            raise StcError(f"--motion spectrum: {key} must be > 0, got {values[key]:g}", field=key)
        return values[key]

    for key, ok in (("turb", ("ntm", "etm")), ("comp", ("x", "y", "z"))):
        if key in values and values[key] not in ok:
            raise StcError(f"--motion spectrum: {key} must be {' or '.join(ok)}, got {values[key]!r}", field=key)
    if kind == "jonswap":
        hs, tp = positive("hs", required=True), positive("tp", required=True)
        gamma = positive("gamma")
        spec = lambda f: jonswap(f, hs=hs, tp=tp, gamma=gamma)  # noqa: E731
        fmin_d, fmax_d = 0.5 / tp, 4.0 / tp
    else:
        for key in ("hs", "tp", "gamma"):
            if key in values:
                raise StcError(f"--motion spectrum: {key} is a jonswap key, not one of kind=kaimal", field=key)
        u_hub = positive("u", 10.59)
        positive("std", required=True)       # Eq. B.1 is a wind-speed spectrum: its shape only
        spec = lambda f: kaimal(f, u_hub=u_hub, comp=values.get("comp", "x"), turb=values.get("turb", "ntm"))  # noqa: E731
        fmin_d, fmax_d = 0.01, 1.0
    fmin = positive("fmin", fmin_d)
    fmax = positive("fmax")
    if fmax is None:
        fmax = min(fmax_d, 0.5 * nyq)
    elif fmax >= nyq:
        raise StcError(f"--motion spectrum: fmax={fmax:g} Hz is not below the Nyquist frequency "
                       f"1/(2 dt) = {nyq:g} Hz of the time step", field="fmax")
    if fmin >= fmax:
        raise StcError(f"--motion spectrum: fmin={fmin:g} Hz must be below fmax={fmax:g} Hz", field="fmin")
    nf = values.get("nf", 256.0)
    if nf != int(nf) or nf < 1:
        raise StcError(f"--motion spectrum: nf must be a positive integer, got {nf:g}", field="nf")
    nf = int(nf)
    seed = values.get("seed", 1.0)
    if seed != int(seed) or seed < 0:
        raise StcError(f"--motion spectrum: seed must be a non-negative integer, got {seed:g}", field="seed")
    axes = values.get("dir", "x")
    if not axes or any(a not in "xyz" for a in axes) or len(set(axes)) != len(axes):
        raise StcError(f"--motion spectrum: dir must be x, y, z, xy, xz, yz or xyz, got {axes!r}", field="dir")
    tr = values.get("tr", 0.0)

    df = (fmax - fmin) / nf
    freq = fmin + (np.arange(nf) + 0.5) * df
    amp = np.sqrt(2.0 * spec(freq) * df)            # one-sided S: var = sum A^2 / 2
    if "std" in values:
        amp *= values["std"] / math.sqrt(0.5 * np.sum(amp ** 2))
    rng = np.random.default_rng(int(seed))
    phases = {a: rng.uniform(0.0, 2.0 * math.pi, nf) for a in "xyz" if a in axes}
    w = 2.0 * math.pi * freq
    d = np.zeros((len(t), 3))
    v = np.zeros((len(t), 3))
    acc = np.zeros((len(t), 3))
    for a, ph in phases.items():
        i = "xyz".index(a)
        d[:, i], v[:, i], acc[:, i] = _sum_of_cosines(t, w, amp, ph)
    u = Inputs(n_points, n_times=len(t))
    for k in range(n_points):  # translations only: orientations stay NULL (identity) for the core
        u.disp_p[:, k], u.vel_p[:, k], u.acc_p[:, k] = d, v, acc
        u.disp_t[:, k], u.vel_t[:, k], u.acc_t[:, k] = tr * d, tr * v, tr * acc
    return u


def generate_motion(spec, *, t, n_points=1):
    """Build a motion history from a generator spec (``--motion harmonic:...`` or ``spectrum:...``).

    Parameters
    ----------
    spec : str
        ``harmonic:f=0.18,ax=1.0[,KEY=VALUE...]`` or ``spectrum:kind=jonswap,hs=..,tp=..[,...]``;
        the keys are listed by ``motion_help()``.
    t : array (n,)
        Times (s), strictly increasing.
    n_points : int
        Mesh points; every point gets the motion (harmonic: phase + (k-1)*dphase).

    Returns an ``Inputs(n_points, n_times=len(t))`` with every motion field of P and T set.
    Raises StcError naming the key for a bad spec.
    """
    if not isinstance(spec, str) or ":" not in spec:
        raise StcError(f"--motion {spec!r}: expected a file, harmonic:KEY=VALUE,... or spectrum:KEY=VALUE,...")
    t = _check_t(t)
    kind = spec.partition(":")[0].strip().lower()
    if kind == "harmonic":
        _, values = _parse_spec(spec, _HARMONIC_KEYS)
        return _harmonic(values, t, int(n_points))
    if kind == "spectrum":
        _, values = _parse_spec(spec, _SPECTRUM_KEYS, strings=("kind", "turb", "comp", "dir"))
        return _spectrum(values, t, int(n_points))
    raise StcError(f"--motion {spec!r}: unknown generator {kind!r}; generators: harmonic, spectrum")
