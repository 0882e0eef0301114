"""The run summary (``<root>.sum``, like OpenFAST's) and the deck echo (``<root>.ech``)."""
import datetime
import math

import numpy as np

from .. import __version__
from ..io.outfile_target import io_error

AXES = "XYZ"
DEVICES = {0: "no StC", 1: "TMD", 2: "omni-directional XY TMD", 3: "omni-directional XYZ TMD",
           5: "TLCD", 6: "prescribed force and moment", 7: "external force (controller)"}


def device_name(model, deck):
    """What the deck is: TMDI (two nodes), or the StC of its DOF mode."""
    return "TMDI" if model.is_tmdi else DEVICES.get(deck.dof_mode, f"mode {deck.dof_mode}")


def omega_zeta(m, b, k, c):
    """Natural frequency sqrt(k/(m+b)) (rad/s) and damping ratio c/(2 sqrt(k (m+b))) of one axis
    (Eq. 28); (nan, nan) when m + b or k is not positive."""
    me = m + b
    if not (me > 0 and k > 0):
        return float("nan"), float("nan")
    return math.sqrt(k / me), c / (2 * math.sqrt(k * me))


def axis_table(model):
    """Derived quantities per axis: (axis, enabled, m, b, m+b, k, c, f (Hz), zeta)."""
    rows = []
    m, b, k, c, dof = model.mass, model.inertance, model.stiffness, model.damping, model.dof
    for j, ax in enumerate(AXES):
        omega, zeta = omega_zeta(m[j], b[j], k[j], c[j]) if dof[j] else (float("nan"), float("nan"))
        rows.append((ax, bool(dof[j]), m[j], b[j], m[j] + b[j], k[j], c[j], omega / (2 * math.pi), zeta))
    return rows


def write_summary(path, r):
    """Write the summary of a RunResult ``r``; returns the path."""
    model, deck = r.model, r.deck
    now = datetime.datetime.now().strftime("%d-%b-%Y at %H:%M:%S")
    L = [f"stc-tmdi {__version__} summary file, written on {now}", ""]
    L.append(f"Deck:        {deck.path}  (layout {deck.layout}, {deck.codes} mode codes)")
    nodes = "two-node mesh: P and T" if model.is_tmdi else "node P only"
    L.append(f"Device:      {device_name(model, deck)} ({nodes}), "
             f"StC_DOF_MODE {deck.dof_mode}, StC_CMODE {deck.cmode}")
    L.append(f"Motion:      {r.motion}  ({r.n_points} mesh point{'s' if r.n_points > 1 else ''})")
    L.append(f"Component:   {r.component}, instance {r.instance}")
    L.append(f"Integrator:  {r.method.upper()}, dt = {r.dt:.9g} s, input interpolation order {r.interp}")
    L.append(f"Output:      {r.out_path} ({r.fmt}), every {r.every} step(s): dt_out = "
             f"{r.dt * r.every:.9g} s, {r.rows} rows, {r.channels} channels")
    L.append(f"Run:         t = {r.t0:.9g} to {r.t_end:.9g} s, {r.n_steps} steps, {r.status}")
    ratio = (r.t_end - r.t0) / r.wall if r.wall > 0 else float("inf")
    L.append(f"Run time:    {r.wall:.3f} s ({ratio:.1f} x real time)")
    L += ["", "Per axis (local frame):",
          f"  {'axis':<5}{'on':<5}{'m (kg)':>12}{'b (kg)':>14}{'m+b (kg)':>14}{'k (N/m)':>14}"
          f"{'c (N s/m)':>14}{'f (Hz)':>10}{'zeta (-)':>10}"]
    for ax, on, m, b, me, k, c, f, z in axis_table(model):
        L.append(f"  {ax:<5}{'yes' if on else 'no':<5}{m:12.6g}{b:14.6g}{me:14.6g}{k:14.6g}{c:14.6g}"
                 f"{f:10.5f}{z:10.5f}")
    L += ["", "Nodes (reference positions, global, m):"]
    for i in range(r.n_points):
        p = model.ref_pos_p[i]
        L.append(f"  point {i + 1}: P ({p[0]:.6g}, {p[1]:.6g}, {p[2]:.6g})" +
                 (f"   T ({model.ref_pos_t[i][0]:.6g}, {model.ref_pos_t[i][1]:.6g}, "
                  f"{model.ref_pos_t[i][2]:.6g})" if model.is_tmdi else "   (no node T)"))
    if model.is_tmdi:
        o = model.t_offset
        L.append(f"  T relative to P, local: ({o[0]:.6g}, {o[1]:.6g}, {o[2]:.6g})")
    L += ["", "Peaks over the run (per mesh point):"]
    for i in range(r.n_points):
        s = r.peak_stroke[i]
        L.append(f"  point {i + 1}: stroke  X {s[0]:.6g} m   Y {s[1]:.6g} m   Z {s[2]:.6g} m")
        if model.is_tmdi:
            f = r.peak_inerter[i] / 1e3
            L.append(f"           inerter X {f[0]:.6g} kN  Y {f[1]:.6g} kN  Z {f[2]:.6g} kN")
    L += ["", "Deck values:"]
    for name, value in deck.items():
        if name == "F_TBL":
            continue
        L.append(f"  {name:<26} {_show(value)}")
    return _write(path, L)


def write_echo(path, deck):
    """Echo of the deck as read (OpenFAST writes one when Echo is true); returns the path."""
    L = [f"stc-tmdi {__version__} echo of {deck.path}", "",
         f"{'value':>26}  {'name':<26} line"]
    for name, value in deck.items():
        if name == "F_TBL":
            continue
        L.append(f"{_show(value):>26}  {name:<26} {deck.line_of(name) or '-'}")
    table = np.asarray(deck.spring_table)
    L += ["", f"Spring force table ({len(table)} rows): X F_X Y F_Y Z F_Z"]
    L += ["  " + "  ".join(f"{v:14.7E}" for v in row) for row in table]
    return _write(path, L)


def _write(path, lines):
    try:
        with open(path, "w") as fh:
            fh.write("\n".join(lines) + "\n")
    except OSError as exc:     # a full disk: name the file (the OSError of a write does not)
        raise io_error(path, exc) from None
    return path


def _show(value):
    if isinstance(value, (list, tuple)):
        return " ".join(str(v) for v in value)
    if isinstance(value, float):
        return f"{value:.9g}"
    return str(value)
