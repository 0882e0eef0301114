"""Verification of the module against the independent network model of Eq. 25 (paper Section 3).

For each of the paper's three configurations (tower-top FA+SS TMDI, blade flap+edge TMDIs,
semi-submersible column heave TMDI) the module (C core, through ``Model.simulate``) and the
reference (``stc_tmdi.analysis.reference``, numpy RK4 of Eq. 25) are driven by the same analytic
kinematics (``stc_tmdi.cases``), sampled at every RK4 stage time: the module steps through samples at
half steps (``samples_per_step=2``), the reference evaluates its terminals at its stage times.

The reference sees the motion of P and T projected on the damper axis (row ``axis`` of P's
orientation), plus gravity along it.  It has no rotating frame: with the rotations of the
kinematics set to zero both models solve the same equation, and agree to truncation error; with
the realistic rotations the module's centripetal, Coriolis and tangential terms and the gravity
turning in the local frame (Eqs. 7-18) are what the reference lacks, and the figures measure them.

Inerter forces are compared over the paper's windows: transient (0-5 s), transition (5-20 s) and
steady state (20 s to the end), per mesh point and direction: normalised RMS error
``rms(F_module - F_ref) / rms(F_ref)`` and peak error ``max|F_module - F_ref| / max|F_ref|``.
"""
import csv
import math
import os
import time

import numpy as np

from ..cases import blade_case, semisub_case, tower_case

from . import reference
from ..io.deck import read_deck
from .._paths import data_file
from ..errors import StcError
from ..core.inputs import Inputs
from ..core.model import Model

# the three phases of Figs. 5-7 (paper Sec. 3 names them; their bounds, s, are chosen)
WINDOWS = (("transient", 0.0, 5.0), ("transition", 5.0, 20.0), ("steady", 20.0, None))
AXES = "xyz"

# name -> deck, kinematics, points of the kinematics, axes, duration (s), dt (s), tolerance with rotations.
# Durations and steps: paper Sec. 3 (Figs. 5-6: 500 s and 100 s at dt 5e-4 s; Fig. 7: dt 1e-4 s, its
# 500 s chosen as the tower's);
# tol_rot chosen: the effect of the rotations the reference lacks, 1e-3 (1e-2 for the spinning blades).
CASES = {
    "tower": dict(deck="TMDI-Twr-FA-SS.dat", make=tower_case, points=(0,), axes=(0, 1),
                  labels=("FA", "SS"), duration=500.0, dt=5e-4, tol_rot=1e-3),
    "blade": dict(deck="TMDI-Bld-Flap-Edge.dat", make=blade_case, points=(0, 1, 2),
                  axes=(0, 1), labels=("flap", "edge"), duration=100.0, dt=5e-4, tol_rot=1e-2),
    "semisub": dict(deck="TMDI-Sub-Heave-Col1.dat", make=semisub_case, points=(0,),
                    axes=(2,), labels=("heave",), duration=500.0, dt=1e-4, tol_rot=1e-3,
                    rot_note="heave only: the column kinematics have no rotations"),
}
DURATION_RANGE = (1.0, 3600.0)   # s: at least a few thousand steps; at most an hour of kinematics
                                 # (the 5e-4 s steps of an hour already take minutes)
TOL_NO_ROT = 1e-6      # chosen: module vs reference with the rotations set to zero (both RK4)
MIN_HALVING = 10.0     # chosen: fourth order shrinks 16 times when dt halves; 10 leaves a margin
# At the paper's steps the two agree to round-off (1e-14), which no step change can shrink; the
# fourth-order convergence of their difference is shown where truncation dominates: dt = 0.02 s
# and 0.01 s (rotations set to zero).
HALVING_DT = 0.02
ROUND_OFF = 1e-11  # chosen: a discrepancy below this is round-off: no truncation error to shrink
CHUNK_STEPS = 100000   # chosen: steps per chunk, bounds the memory of the sampled kinematics
MODULE_FIELDS = ("acc_p", "acc_t", "orient_p", "omega_p", "alpha_p")


def module_inerter_force(model, kin, points, t):
    """Inerter force (n_steps + 1, n_points, 3) of the module at the step times t, its inputs
    sampled at every half step, the run done in chunks (x and the history carried over)."""
    dt = t[1] - t[0]
    out = np.empty((len(t), len(points), 3))
    x0, resume, k = None, False, 0
    while k < len(t) - 1:
        n = min(CHUNK_STEPS, len(t) - 1 - k)
        th = t[k] + np.arange(2 * n + 1) * (dt / 2)
        u = Inputs(len(points), n_times=len(th))
        for name, arr in kin.kin(th, fields=MODULE_FIELDS, points=list(points)).items():
            setattr(u, name, np.ascontiguousarray(arr))
        res = model.simulate(th, u, x0=x0, samples_per_step=2, resume=resume)
        out[k:k + n + 1] = res.inerter_force
        x0, resume, k = res.x[-1], True, k + n
    return out


def integrate_half_steps(a, dt, y0):
    """The integral of a (samples at half steps t0 + k dt/2) from y0, at the same samples: per step
    Simpson's rule to the step's end, the quadratic through its three samples to its middle."""
    a0, am, a1 = a[0:-2:2], a[1:-1:2], a[2::2]
    y = np.empty_like(a)
    y[0] = y0
    y[2::2] = y0 + np.cumsum(dt / 6 * (a0 + 4 * am + a1))
    y[1::2] = y[0:-2:2] + dt / 24 * (5 * a0 + 8 * am - a1)
    return y


def reference_inerter_force(kin, point, axis, t, m, b, k, c):
    """Inerter force of Eq. 25 at the step times t, in chunks of half-step samples.

    The terminals are P's and T's motion along the damper axis.  Without rotations that axis is
    fixed and the projections of the global motion are exact.  With rotations the projection of
    P's displacement from its reference position on a turning axis is not a motion along it (a
    blade root swings metres across the turning edgewise axis while moving nowhere along it), so
    terminal 1 is the double integral of P's acceleration along the axis, the quantity the module
    sees (Eqs. 7, 12, 17), started from the projections at t = 0."""
    dt = t[1] - t[0]
    out = np.empty(len(t))
    um0 = vm0 = None
    i = 0
    while i < len(t) - 1:
        n = min(CHUNK_STEPS, len(t) - 1 - i)
        ts = t[i] + np.arange(n + 1) * dt
        s = kin.axis_samples(t[i] + np.arange(2 * n + 1) * (dt / 2), axis, point)
        u1, v1 = s["u1"], s["v1"]
        if kin.rotations:
            if i == 0:
                p_u, p_v = s["u1"][0], s["v1"][0]
            v1 = integrate_half_steps(s["a1"], dt, p_v)
            u1 = integrate_half_steps(v1, dt, p_u)
            p_u, p_v = u1[-1], v1[-1]
        r = reference.simulate_network_sampled(ts, m=m, b=b, k=k, c=c, u1=u1, v1=v1,
                                               a2=s["a2"], g=s["g"], um0=um0, vm0=vm0)
        out[i:i + n + 1] = r["inerter_force"]
        um0, vm0, i = r["u_m"][-1], r["v_m"][-1], i + n
    return out


def nrmse_peak(f_mod, f_ref):
    """(rms(F_mod - F_ref) / rms(F_ref), max|F_mod - F_ref| / max|F_ref|) of two histories."""
    d = f_mod - f_ref
    rms_r, max_r = np.sqrt(np.mean(f_ref * f_ref)), np.abs(f_ref).max()
    return (np.sqrt(np.mean(d * d)) / rms_r if rms_r > 0 else np.inf,
            np.abs(d).max() / max_r if max_r > 0 else np.inf)


def errors(t, f_mod, f_ref):
    """{window: (nrmse, peak error)} of two histories over the paper's windows."""
    out = {}
    for name, a, b in WINDOWS:
        sel = (t >= a) & (t <= (t[-1] if b is None else b))
        if sel.any():
            out[name] = nrmse_peak(f_mod[sel], f_ref[sel])
    return out


def run_case(name, *, duration=None, dt=None, seed=0, rotations=True, halving=True):
    """Module against reference for one case; returns a dict of histories and error rows."""
    case = CASES[name]
    check_run(duration=duration, seed=seed)
    duration = case["duration"] if duration is None else float(duration)
    dt = case["dt"] if dt is None else float(dt)
    deck = read_deck(data_file(case["deck"]))
    rows, histories = [], {}
    plan = [(False, dt)] + ([(True, dt)] if rotations else [])
    if halving:
        plan += [(False, HALVING_DT), (False, HALVING_DT / 2)]
    for rot, step in plan:
        kin = case["make"](seed=seed, duration=duration, rotations=rot)
        model = Model(deck, n_points=len(case["points"]), gravity=kin.gravity)
        t = np.arange(int(round(duration / step)) + 1) * step
        t0 = time.perf_counter()
        f_mod = module_inerter_force(model, kin, case["points"], t)
        t_mod = time.perf_counter() - t0
        for i, point in enumerate(case["points"]):
            for axis, label in zip(case["axes"], case["labels"]):
                m, b = model.mass[axis], model.inertance[axis]
                k, c = model.stiffness[axis], model.damping[axis]
                t0 = time.perf_counter()
                f_ref = reference_inerter_force(kin, point, axis, t, m, b, k, c)
                t_ref = time.perf_counter() - t0
                err = errors(t, f_mod[:, i, axis], f_ref)
                total = nrmse_peak(f_mod[:, i, axis], f_ref)[0]
                for window, (nrmse, peak) in err.items():
                    rows.append(dict(case=name, rotations=rot, dt=step, point=point + 1,
                                     direction=label, window=window, nrmse=nrmse, peak=peak,
                                     whole=total, t_module=t_mod, t_reference=t_ref))
                if step == dt:
                    histories[(rot, point, label)] = (t, f_mod[:, i, axis].copy(), f_ref)
    return dict(name=name, rows=rows, histories=histories, dt=dt, duration=duration,
                description=case["make"](seed=seed, duration=duration).description)


def judge(result):
    """The checks of a case's rows: list of (what, value, limit, ok)."""
    name, rows, dt = result["name"], result["rows"], result["dt"]
    checks = []
    base = [r for r in rows if not r["rotations"] and r["dt"] == dt]
    if base:
        worst = max(r["nrmse"] for r in base)
        checks.append((f"{name}: NRMSE without rotations", worst, TOL_NO_ROT, worst <= TOL_NO_ROT))
    coarse = [r for r in rows if not r["rotations"] and r["dt"] == HALVING_DT]
    half = [r for r in rows if not r["rotations"] and r["dt"] == HALVING_DT / 2]
    if coarse and half:
        ratios = []
        for r in coarse:
            if r["whole"] <= ROUND_OFF:  # e.g. a blade's flap axis, where P does not move along it
                continue
            h = next(x for x in half if (x["point"], x["direction"], x["window"]) ==
                     (r["point"], r["direction"], r["window"]))
            ratios.append(r["whole"] / max(h["whole"], 1e-300))
        what = f"{name}: discrepancy ratio when dt halves ({HALVING_DT:g} to {HALVING_DT / 2:g} s)"
        if ratios:
            worst = min(ratios)
            checks.append((what, worst, MIN_HALVING, worst >= MIN_HALVING))
        else:
            worst = max(r["whole"] for r in coarse)
            checks.append((what + ", none: round-off already at the coarse step", worst, ROUND_OFF,
                           worst <= ROUND_OFF))
    rot = [r for r in rows if r["rotations"]]
    if rot:
        worst = max(r["nrmse"] for r in rot)
        tol = CASES[name]["tol_rot"]
        what = f"{name}: NRMSE with the realistic rotations"
        if CASES[name].get("rot_note"):      # the same run as without rotations: say so
            what += f" ({CASES[name]['rot_note']})"
        checks.append((what, worst, tol, worst <= tol))
    return checks


def write_tables(results, out_dir):
    """CSV and Markdown tables of every error figure; returns their paths."""
    rows = [r for res in results for r in res["rows"]]
    csv_path = os.path.join(out_dir, "verify_errors.csv")
    keys = ["case", "rotations", "dt", "point", "direction", "window", "nrmse", "peak", "whole",
            "t_module", "t_reference"]
    with open(csv_path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.6e}" if isinstance(r[k], float) else r[k]) for k in keys})
    md_path = os.path.join(out_dir, "verify_errors.md")
    L = ["# Module against the Eq. 25 reference: inerter force errors", "",
         "NRMSE = rms(F_module - F_ref) / rms(F_ref); peak = max|F_module - F_ref| / max|F_ref|, "
         "per window.", "",
         "| case | rotations | dt (s) | point | direction | window | NRMSE | peak error |",
         "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        L.append(f"| {r['case']} | {'on' if r['rotations'] else 'off'} | {r['dt']:g} | {r['point']} | "
                 f"{r['direction']} | {r['window']} | {r['nrmse']:.3e} | {r['peak']:.3e} |")
    L += ["", "| check | value | limit | result |", "|---|---|---|---|"]
    for res in results:
        for what, value, limit, ok in judge(res):
            L.append(f"| {what} | {value:.3e} | {limit:g} | {'pass' if ok else 'FAIL'} |")
    with open(md_path, "w") as fh:
        fh.write("\n".join(L) + "\n")
    return csv_path, md_path


def plot_case(result, out_dir, rotations=True):
    """A figure like the paper's Figs. 5-7: both histories overlaid, a panel per window and
    direction (first mesh point).  Returns the PNG path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    name = result["name"]
    keys = [k for k in result["histories"] if k[0] == rotations and k[1] == 0]
    if not keys:
        keys = [k for k in result["histories"] if k[1] == 0]
    fig, axes = plt.subplots(len(keys), 3, figsize=(14, 3.2 * len(keys)), squeeze=False)
    for row, key in enumerate(keys):
        t, f_mod, f_ref = result["histories"][key]
        err = errors(t, f_mod, f_ref)
        for col, (window, a, b) in enumerate(WINDOWS):
            ax = axes[row, col]
            sel = (t >= a) & (t <= (t[-1] if b is None else b))
            step = max(1, int(sel.sum() // 4000))
            ts = t[sel][::step]
            ax.plot(ts, f_ref[sel][::step] / 1e3, color="0.2", lw=2.2, label="reference (Eq. 25)")
            ax.plot(ts, f_mod[sel][::step] / 1e3, color="tab:orange", lw=1.0, ls="--",
                    label="stc_tmdi module")
            diff = ax.twinx()  # the curves coincide: show their difference on its own scale
            diff.plot(ts, f_mod[sel][::step] - f_ref[sel][::step], color="tab:red", lw=0.6,
                      alpha=0.6)
            diff.set_ylabel("module - reference (N)", color="tab:red", fontsize=8)
            diff.tick_params(axis="y", labelcolor="tab:red", labelsize=7)
            n, p = err.get(window, (np.nan, np.nan))
            ax.set_title(f"({chr(97 + row * 3 + col)}) {window} {key[2]}: NRMSE {n:.1e}", fontsize=10)
            ax.set_xlabel("time (s)")
            ax.set_ylabel("inerter force (kN)")
            ax.grid(alpha=0.3)
            if row == 0 and col == 0:
                ax.legend(fontsize=8)
    state = "with rotations" if keys and keys[0][0] else "rotations set to zero"
    fig.suptitle(f"{name}: inerter force, module and reference, dt = {result['dt']:g} s ({state})")
    fig.tight_layout()
    path = os.path.join(out_dir, f"verify_{name}.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def check_run(*, duration=None, seed=0):
    """Raise StcError unless duration (s) is None or finite in 1..3600 and seed an integer >= 0."""
    if duration is not None:
        lo, hi = DURATION_RANGE
        try:
            d = float(duration)
        except (TypeError, ValueError):
            raise StcError(f"--duration {duration!r}: expected a time in seconds", field="duration") from None
        if not (math.isfinite(d) and lo <= d <= hi):
            raise StcError(f"--duration {d:g}: expected a finite time of {lo:g} to {hi:g} s",
                           field="duration")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise StcError(f"--seed {seed}: expected an integer >= 0", field="seed")


def verify(cases=("tower", "blade", "semisub"), *, out_dir="verify_out", duration=None, seed=0,
           quiet=False):
    """Run the cases, write figures and tables into out_dir; returns (results, checks)."""
    unknown = [c for c in cases if c not in CASES]
    if unknown:
        raise StcError(f"--case {', '.join(unknown)}: expected tower, blade, semisub or all")
    check_run(duration=duration, seed=seed)
    os.makedirs(out_dir, exist_ok=True)
    results, checks = [], []
    for name in cases:
        t0 = time.perf_counter()
        res = run_case(name, duration=duration, seed=seed)
        res["wall"] = time.perf_counter() - t0
        res["png"] = plot_case(res, out_dir)
        results.append(res)
        checks += judge(res)
        if not quiet:
            print(f"{name}: {res['wall']:.1f} s, figure {res['png']}")
    csv_path, md_path = write_tables(results, out_dir)
    return results, checks, (csv_path, md_path)
