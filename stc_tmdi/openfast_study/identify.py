"""The first tower modes and their loads identified from OpenFAST runs, for the reduced-order study.

Two measurements, each on the tower-top displacement of the coupled OpenFAST model:

- ``free_decay``: frequency and damping ratio of a mode from a free decay (a run from an initial
  tower-top offset in steady wind and still water, ``decay_case``): the signal band-passed around
  the mode, its Hilbert envelope fitted by a decaying exponential, the frequency from the zero
  crossings.  Aerodynamic, hydrodynamic and controller damping are all in it, as in the campaign.
- ``modal_force``: the load history that makes the mode's single-degree-of-freedom equation
  M1 (q'' + 2 zeta1 w1 q' + w1^2 q) = F1 (the first-mode row of Eq. 27 without the device)
  reproduce a run's tower-top displacement q = x_top / phi1(top); its spectrum, ``force_psd``,
  is what the surrogate's identified loads (``structure.loads.identified_loads``) synthesise.
"""
import json
import math
import os

import numpy as np
from scipy.signal import butter, hilbert, sosfiltfilt, welch

from ..errors import StcError
from ..structure.identified import array_key

DECAY_BAND = (0.7, 1.3)         # band-pass around the mode, as fractions of its frequency
ENVELOPE_FLOOR = 0.1            # the fit stops where the envelope falls below 10 % of its start
MIN_PERIODS = 1.5               # a fit over fewer periods than this is refused
MAX_ZETA = 0.3                  # a decay this fast leaves too few periods to fit


def _finite_series(t, x, what):
    t, x = np.asarray(t, dtype=float), np.asarray(x, dtype=float)
    if t.ndim != 1 or t.shape != x.shape or len(t) < 16:
        raise StcError(f"{what}: t and x must be 1-D of the same length (>= 16 samples)", field=what)
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise StcError(f"{what}: non-finite samples", field=what)
    dt = np.diff(t)
    if np.any(dt <= 0) or np.ptp(dt) > 1e-6 * dt.mean():
        raise StcError(f"{what}: samples must be uniform in time", field=what)
    return t, x, float(dt.mean())


def free_decay(t, x, *, f_guess, t_start=0.0, t_end=None):
    """Frequency (Hz) and damping ratio of the mode near ``f_guess`` (Hz) in the free decay x(t)
    between ``t_start`` and ``t_end`` (s): (freq, zeta, cycles), ``cycles`` the periods fitted.

    A first estimate from the band-passed signal (DECAY_BAND around ``f_guess``; its Hilbert
    envelope's log-slope and its zero crossings) sets the span, from one period after
    ``t_start`` until the envelope falls below ENVELOPE_FLOOR of its start; then the raw signal
    over that span is fitted by least squares with x = a + b t + A exp(-zeta wn t) cos(wd t + phi)
    (a slow drift allowed: a settling mean), which holds at any damping, where the band-pass's own
    ringing would bias the envelope of a heavily damped mode."""
    t, x, dt = _finite_series(t, x, "decay")
    lo, hi = DECAY_BAND
    sos = butter(4, [lo * f_guess, hi * f_guess], btype="band", fs=1.0 / dt, output="sos")
    y = sosfiltfilt(sos, x - x.mean())
    env = np.abs(hilbert(y))
    first = max(t_start, t[0]) + 1.0 / f_guess
    last = t[-1] if t_end is None else min(t_end, t[-1])
    keep = (t >= first) & (t <= last)
    if keep.sum() < 16:
        raise StcError(f"decay: nothing left between {first:g} s and {last:g} s", field="decay")
    peak = env.max()
    y, env, tt, xx = y[keep], env[keep], t[keep], x[keep]
    period = int(round(1.0 / (f_guess * dt)))
    if env[0] < ENVELOPE_FLOOR * peak:
        raise StcError(f"decay: at {first:g} s, where the fit starts, the mode has decayed below "
                       f"{ENVELOPE_FLOOR:g} of its peak (too damped, or t_start too late)", field="decay")
    below = np.nonzero(env < ENVELOPE_FLOOR * env[0])[0]
    stop = below[0] if len(below) else len(env)
    if stop < MIN_PERIODS * period:
        raise StcError(f"decay: the envelope falls below {ENVELOPE_FLOOR:g} of its start within "
                       f"{MIN_PERIODS:g} periods", field="decay")
    sigma0 = max(-np.polyfit(tt[:stop], np.log(env[:stop]), 1)[0], 1e-6)
    cross = np.nonzero(np.diff(np.sign(y[:stop])))[0]
    wd0 = 2 * math.pi * ((len(cross) - 1) / (2.0 * (tt[cross[-1]] - tt[cross[0]])) if len(cross) >= 3 else f_guess)
    sigma, wd = _fit_damped_cosine(tt[:stop] - tt[0], xx[:stop], sigma0, wd0, env[0])
    zeta = sigma / math.hypot(sigma, wd)
    fd = wd / (2 * math.pi)
    if not 0.0 < zeta <= MAX_ZETA or not lo * f_guess < fd < hi * f_guess:
        raise StcError(f"decay: damping ratio {zeta:.3g} at {fd:.4g} Hz is outside what this fit resolves "
                       f"(0 < zeta <= {MAX_ZETA:g}, within {lo:g}-{hi:g} of {f_guess:g} Hz)", field="decay")
    return fd / math.sqrt(1 - zeta * zeta), zeta, (tt[stop - 1] - tt[0]) * fd


def _fit_damped_cosine(t, x, sigma0, wd0, amp0):
    """(sigma, wd) of the least-squares fit x = a + b t + exp(-sigma t) (c cos wd t + s sin wd t):
    the amplitudes enter linearly, so they are solved for inside each evaluation."""
    from scipy.optimize import least_squares

    def basis(p):
        e = np.exp(-p[0] * t)
        return np.column_stack([np.ones_like(t), t, e * np.cos(p[1] * t), e * np.sin(p[1] * t)])

    def residual(p):
        b = basis(p)
        coef, *_ = np.linalg.lstsq(b, x, rcond=None)
        return (b @ coef - x) / amp0

    fit = least_squares(residual, [sigma0, wd0], bounds=([0.0, 0.5 * wd0], [np.inf, 1.5 * wd0]),
                        x_scale=[max(sigma0, 1e-3), wd0], xtol=1e-12, ftol=1e-12)
    return float(fit.x[0]), float(fit.x[1])


def modal_force(t, x, *, shape, mass, freq, zeta):
    """F1(t) (N) of the first-mode equation M1 (q'' + 2 zeta w q' + w^2 q) = F1 with q = x / shape:
    x (m) the tower-top displacement along the mode, ``shape`` phi1(top), ``mass`` M1 (kg),
    ``freq`` (Hz), ``zeta`` the mode's damping ratio.  Central differences (one-sided at the
    ends): at frequency f their relative errors are (2 pi f dt)^2 / 12 on q'' and / 6 on q'
    (0.4 % and 0.8 % at 1 Hz for OpenFAST's dt = 0.025 s output)."""
    t, x, dt = _finite_series(t, x, "modal_force")
    w = 2 * math.pi * freq
    q = x / shape
    qd = np.gradient(q, dt)
    qdd = np.gradient(qd, dt)
    qdd[1:-1] = (q[2:] - 2 * q[1:-1] + q[:-2]) / (dt * dt)
    return mass * (qdd + 2 * zeta * w * qd + w * w * q)


def force_psd(t, force, *, segment=100.0, f_max=2.5):
    """(f, S): the one-sided Welch PSD (N^2/Hz) of a load's fluctuation up to ``f_max`` (Hz), with
    segments of ``segment`` (s), half overlap, Hann window."""
    t, force, dt = _finite_series(t, force, "force_psd")
    n = int(round(segment / dt))
    if n > len(t):
        raise StcError(f"force_psd: a {segment:g} s segment is longer than the {t[-1] - t[0]:g} s record",
                       field="segment")
    f, s = welch(force - force.mean(), fs=1.0 / dt, nperseg=n)
    keep = f <= f_max
    return f[keep], s[keep]


# --- the campaign's identification: decay cases and the no-device runs -> package data ---------------

DECAY_START = 0.0               # s: the fit starts EDGE_PERIODS after the release
AXES = (("fa", "TwrTpTDxi", "FA1"), ("ss", "TwrTpTDyi", "SS1"))
# s: the identified loads' step, the campaign's DT_Out.  Not the study's 0.05 s: a lightly damped
# mode's response to loads resampled at 0.05 s lost 14 % of its std (SS1, zeta 0.28 %, DLC 1.2),
# at 0.025 s it is OpenFAST's to 0.1 %
DATA_DT = 0.025


def _columns(outb, names):
    from ..io.outfile import read_out
    got, _, data = read_out(outb)
    col = {n: i for i, n in enumerate(got)}
    missing = [n for n in names if n not in col]
    if missing:
        raise StcError(f"{outb}: no channel {', '.join(missing)}", field="channels")
    return data[:, 0].astype(float), {n: data[:, col[n]].astype(float) for n in names}


def decay_modes(outb, *, f_guess):
    """{axis: {"freq", "zeta", "cycles"}} of the first FA and SS modes from a free-decay run."""
    t, ch = _columns(outb, [c for _, c, _ in AXES])
    out = {}
    for axis, channel, _ in AXES:
        freq, zeta, cycles = free_decay(t, ch[channel], f_guess=f_guess, t_start=DECAY_START)
        out[axis] = {"freq": freq, "zeta": zeta, "cycles": cycles}
    return out


def run_loads(outb, structure, modes):
    """(t, {axis: F1(t)}) of one run: the first-mode loads (N) that reproduce its tower-top
    displacement on ``structure``'s FA1/SS1 (mass, phi(top)) with the identified ``modes``,
    sampled every DATA_DT from t = 0."""
    t, ch = _columns(outb, [c for _, c, _ in AXES])
    step = int(round(DATA_DT / (t[1] - t[0])))
    if step < 1 or abs(step * (t[1] - t[0]) - DATA_DT) > 1e-9:
        raise StcError(f"{outb}: output step {t[1] - t[0]:g} s does not divide {DATA_DT:g} s", field="DT_Out")
    loads = {}
    for axis, channel, label in AXES:
        j = structure.labels.index(label)
        f = modal_force(t, ch[channel], shape=structure.shapes["top"][j], mass=structure.mass[j],
                        freq=modes[axis]["freq"], zeta=modes[axis]["zeta"])
        loads[axis] = f[::step]
    return t[::step] - t[0], loads


KEEP_RTOL = 1e-9    # earlier data is kept only if the decays agree this closely: the same model and solver


def identify_campaign(work, out, *, structure, dlcs=("1.2", "6.1"), max_seeds=10, keep=None):
    """Identify the first modes of each DLC from its free-decay case (run now unless done) and the
    first-mode loads of every finished no-device run of the campaign in ``work``; write them to
    ``out`` (.npz, read by ``structure.identified.load``; written whole or not at all) and return
    its metadata dict.

    keep: an earlier identified .npz (e.g. of the same campaign on another machine, whose work
    folder is gone): its runs that ``work`` lacks are kept, once the modes identified now agree
    with its modes to KEEP_RTOL (the same model and OpenFAST give the same free decay; anything
    else is refused rather than mixing loads identified on different modes)."""
    from . import campaign
    from .cases import case_name
    meta = {"dt": DATA_DT, "structure": {label: {"freq": float(structure.freq[j]), "mass": float(structure.mass[j]),
                                                   "phi_top": float(structure.shapes["top"][j])}
                                           for j, label in enumerate(structure.labels)},
            "modes": {}, "runs": [], "openfast": _versions(work)}
    arrays = {}
    for dlc in dlcs:
        modes = decay_modes(campaign.decay_task(work, dlc), f_guess=structure.freq[0])
        meta["modes"][dlc] = modes
        for seed in range(max_seeds):
            if not campaign.case_finished(work, dlc, "none", seed):
                continue
            folder = os.path.join(work, "cases", case_name(dlc, "none", seed))
            _, loads = run_loads(os.path.join(folder, "IEA15.outb"), structure, modes)
            for axis, f in loads.items():
                arrays[array_key(dlc, seed, axis)] = f.astype(np.float32)
            meta["runs"].append({"dlc": dlc, "seed": seed})
    if keep is not None:
        _keep_earlier(keep, meta, arrays)
    if not meta["runs"]:
        raise StcError(f"{work}: no finished no-device run to identify loads from", field="work")
    tmp = out + ".part.npz"
    np.savez_compressed(tmp, meta=np.array(json.dumps(meta)), **arrays)
    os.replace(tmp, out)
    return meta


def _keep_earlier(path, meta, arrays):
    """Add to ``meta``/``arrays`` the runs of the identified data ``path`` that they lack (see
    identify_campaign's ``keep``)."""
    from ..structure.identified import load
    earlier = load(path)
    for dlc, modes in meta["modes"].items():
        if dlc not in earlier.modes:
            continue
        for axis, now in modes.items():
            for key in ("freq", "zeta"):
                was = earlier.modes[dlc][axis][key]
                if abs(now[key] - was) > KEEP_RTOL * abs(was):
                    raise StcError(f"{path}: DLC {dlc} {axis.upper()}1 {key} {was:.12g} there, {now[key]:.12g} "
                                   "identified now: not the same model and OpenFAST, its loads are not kept",
                                   field="keep")
    have = {(r["dlc"], r["seed"]) for r in meta["runs"]}
    for (dlc, seed), loads in sorted(earlier.loads.items()):
        if dlc in meta["modes"] and (dlc, seed) not in have:
            for axis, f in loads.items():
                arrays[array_key(dlc, seed, axis)] = f.astype(np.float32)
            # the run keeps the record of the executables it ran with (an earlier keep's, if any)
            record = earlier.source["runs"][(dlc, seed)]
            meta["runs"].append({"dlc": dlc, "seed": seed,
                                 "executables": record.get("executables") or earlier.source["openfast"]})
    meta["runs"].sort(key=lambda r: (r["dlc"], r["seed"]))


def _versions(work):
    path = os.path.join(work, "bin", "versions.json")
    if not os.path.isfile(path):
        return {}
    with open(path) as fh:
        return {k: v.get("sha256") for k, v in json.load(fh).items()}
