"""Prescribed motion of the StC mesh: the motion file formats and their reader.

A motion history gives, for every mesh point, the motion of node P (spring-damper attachment)
and of node T (inerter terminal) in the global frame, sampled at uniform times, plus optional
controller commands.  ``read_motion`` turns a file into ``(t, Inputs)`` (the columns into the Inputs:
stc_tmdi.io.motion_inputs), ``write_motion`` (stc_tmdi.io.motion_write) writes one; the generators
of a harmonic or a random (spectrum-shaped) history in memory are in stc_tmdi.signals.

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
See ``stc_tmdi.signals.spec.motion_help()``; ``harmonic:`` gives a sinusoidal motion with exact analytic velocity and
acceleration, ``spectrum:`` a seeded random-phase sum of sinusoids shaped by the spectra of the
paper's Appendix B (Kaimal B.1, JONSWAP B.2-B.4), also with exact derivatives.
"""
import difflib
import os
import re

import numpy as np

from ..errors import DeckError, StcError, clip
from .motion_columns import (_UNITS, AXES, DT_TOL, ORTHO_TOL, STEP_TOL, _canonical_units,  # noqa: F401
                             _example_names, _parse_name, command_columns, node_columns)
from .motion_inputs import build_inputs as _build_inputs, point_of as _point_of  # private: st.motion is the public names
from .motion_write import write_motion  # noqa: F401  (the format's writer, next to its reader)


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
    lines = _read_lines(path)
    nodes = nodes.upper()
    if nodes not in ("PT", "P"):
        raise StcError(f"read_motion: nodes must be 'PT' or 'P', got {nodes!r}")
    i_names = _names_line(path, lines)
    csv = "," in lines[i_names]
    names = _split(lines[i_names], csv)
    names_lno = i_names + 1
    units, i_data = _units_line(path, lines, i_names, names, csv)
    keys = _column_keys(path, names_lno, names)
    factors = _unit_factors(path, names_lno, names, keys, units)
    n_points = _mesh_points(path, names_lno, names, keys, n_points)
    data, rows_lno = _data_rows(path, lines, i_data, names_lno, names, csv)
    data = data * factors
    t_out = _sample_times(path, data[:, 0], rows_lno, dt)
    return t_out, _build_inputs(path, names_lno, names, keys, data, rows_lno, n_points, fill_zeros, nodes)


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


def _read_lines(path):
    """The file's lines; DeckError when it is not a readable text file."""
    try:
        with open(path, "r", encoding="utf-8") as f:
            return f.read().splitlines()
    except UnicodeDecodeError:
        raise DeckError(path, None, "file", "not a text file (a binary .outb is not a motion file)") from None
    except OSError as exc:
        raise DeckError(path, None, "file", f"cannot read: {exc.strerror or exc}") from None


def _names_line(path, lines):
    """The 0-based index of the names line: the first line whose first word is Time and whose
    second is a column name (a header line may well start with the word "Time"), else the first
    line that starts with Time."""
    first_time = None
    for i, line in enumerate(lines):
        words = [w for w in re.split(r"[\s,]+", line.strip()) if w]
        if words and words[0].lower() == "time":
            first_time = i if first_time is None else first_time
            if len(words) > 1 and _parse_name(words[1]) not in (None, ("time",)):
                return i
    if first_time is None:
        raise DeckError(path, None, "Time", "no names line (a line whose first column is 'Time')",
                        expected="a header, a names line 'Time P1_TDx ...', a units line and rows")
    return first_time


def _units_line(path, lines, i_names, names, csv):
    """(the units without parentheses or None, the index of the first data line): the units line
    is required in the text format, optional in CSV."""
    i_data = i_names + 1
    units = None
    if i_data < len(lines):
        fields = _split(lines[i_data], csv)
        if fields and fields[0] and not _is_number(fields[0]):
            units = [_strip_parens(u) for u in fields]
            i_data += 1
    if units is None and not csv:
        raise DeckError(path, i_names + 2, "units", "no units line after the names line",
                        expected="units in parentheses, e.g. (s)  (m)  (m/s)")
    if units is not None and len(units) != len(names):
        raise DeckError(path, i_names + 2, "units",
                        f"{len(units)} units for {len(names)} column names")
    return units, i_data


def _column_keys(path, names_lno, names):
    """The parsed column names (motion_columns._parse_name); DeckError for an unknown or duplicate
    name, or a first column other than Time."""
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
            raise DeckError(path, names_lno, name, f"duplicate column (also column {seen[key] + 1}: {clip(names[seen[key]])})")
        seen[key] = c
        keys.append(key)
    return keys


def _unit_factors(path, names_lno, names, keys, units):
    """The factor to SI of every column (1 without a units line); DeckError for a unit that does
    not fit its column."""
    factors = np.ones(len(names))
    if units is not None:
        for c, (key, u) in enumerate(zip(keys, units)):
            canon = _canonical_units(key)
            ok = _UNITS[canon]
            if u.lower() not in ok:
                raise DeckError(path, names_lno + 1, names[c], f"unit ({clip(u)}) does not fit this column",
                                expected=" or ".join(f"({v})" for v in ok if v) or "(-)")
            factors[c] = ok[u.lower()]
    return factors


def _mesh_points(path, names_lno, names, keys, n_points):
    """The deck's mesh points (default: the largest point of the columns); DeckError for a column
    of point 0 or of a point past them."""
    pts = sorted({_point_of(key) for key in keys if key[0] != "time"})
    if pts and pts[0] < 1:
        c = next(c for c, key in enumerate(keys) if key[0] != "time" and _point_of(key) < 1)
        raise DeckError(path, names_lno, names[c], "mesh points are numbered from 1")
    if n_points is None:
        n_points = pts[-1] if pts else 1
    n_points = int(n_points)
    if pts and pts[-1] > n_points:
        c = next(c for c, key in enumerate(keys) if key[0] != "time" and _point_of(key) > n_points)
        raise DeckError(path, names_lno, names[c],
                        f"column of mesh point {pts[-1]}, but the deck has {n_points} mesh point(s)")
    return n_points


def _data_rows(path, lines, i_data, names_lno, names, csv):
    """(the data as read, one row per time, the 1-based line of each row); blank lines and lines
    starting with # or ! are skipped.  DeckError for fewer than two rows, or a field that is not a
    finite number."""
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
    return data, rows_lno


def _locate_bad_field(path, rows, lines_no, names, csv):
    """Find the first row/field that np.loadtxt refused, for a message with line and column."""
    n = len(names)
    for text, lno in zip(rows, lines_no):
        fields = _split(text, csv)
        if len(fields) != n:
            raise DeckError(path, lno, "row", f"{len(fields)} fields, but the names line has {n} columns")
        for f, name in zip(fields, names):
            if not _is_number(f):
                raise DeckError(path, lno, name, f"not a number: {clip(f)!r}")
    raise DeckError(path, None, "data", "the data rows could not be read as numbers")


def _sample_times(path, t, rows_lno, dt):
    """``t0 + k*step`` for the file's times t, step the requested dt or the file's mean step;
    DeckError when the times do not increase, are not uniform (STEP_TOL of the median step) or
    do not match dt (DT_TOL)."""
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
    return t[0] + step * np.arange(len(t))
