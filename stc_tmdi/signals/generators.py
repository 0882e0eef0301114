"""Motion generators: harmonic and spectrum-shaped histories of P and T, as ``Inputs``.

Both take keyword arguments (``harmonic(t, f=0.18, ax=1.0)``); ``stc_tmdi.signals.spec`` reads
the same keys from the ``--motion harmonic:KEY=VALUE,...`` text of the command line.
"""
import difflib
import math

import numpy as np

from .._checks import real
from ..core.inputs import Inputs
from ..errors import StcError
from .harmonic import HarmonicSum
from .rotations import euler_rates, euler_to_dcm
from .spectra import jonswap, kaimal

HARMONIC_KEYS = {
    "f": "frequency (Hz), required",
    "ax": "P's displacement amplitude along global x (m)", "ay": "... y (m)", "az": "... z (m)",
    "phase": "phase (rad) of every sinusoid at t = 0",
    "rx": "amplitude (rad) of P's rotation angle RDx", "ry": "... RDy (rad)", "rz": "... RDz (rad)",
    "tr": "T's amplitudes as a ratio of P's (default 0: T at rest)",
    "tx": "T's own displacement amplitude along x (m)", "ty": "... y (m)", "tz": "... z (m)",
    "dphase": "phase step (rad) from one mesh point to the next (blades: 2.0944)",
}
SPECTRUM_KEYS = {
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
WORD_KEYS = ("kind", "turb", "comp", "dir")      # spectrum keys whose values are words


def unknown_key(kind, key, allowed):
    close = difflib.get_close_matches(key, list(allowed), n=1)
    hint = f" (did you mean {close[0]}?)" if close else ""
    return StcError(f"--motion {kind}: unknown key {key!r}{hint}; keys: {', '.join(allowed)}", field=key)


def _numbers(kind, values, allowed, words=()):
    """The keyword arguments checked: known keys, words lower-cased, every other a finite float."""
    out = {}
    for key, val in values.items():
        if key not in allowed:
            raise unknown_key(kind, key, allowed)
        out[key] = str(val).lower() if key in words else real(key, val, where=f"--motion {kind}: ")
    return out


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


def harmonic(t, n_points=1, **values):
    """A sinusoidal motion of P (and T) with exact analytic velocity and acceleration.

    Keyword arguments: the keys of ``HARMONIC_KEYS`` (``f`` in Hz is required; amplitudes in m
    and rad, phases in rad).  Every mesh point k (0-based) gets phase + k dphase.
    Returns ``Inputs(n_points, n_times=len(t))``; raises StcError naming the key.
    """
    t, n_points = _check_t(t), int(n_points)
    values = _numbers("harmonic", values, HARMONIC_KEYS)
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


def spectrum(t, n_points=1, **values):
    """A seeded random-phase sum of sinusoids shaped by a spectrum of the paper's Appendix B.

    Keyword arguments: the keys of ``SPECTRUM_KEYS`` (``kind`` "jonswap" or "kaimal" is
    required; ``turb``, ``comp`` and ``dir`` are words, the others numbers).  The displacement
    along each axis of ``dir`` is sum_i A_i cos(2 pi f_i t + phi_i) at the midpoints f_i of nf
    bins of [fmin, fmax], A_i = sqrt(2 S(f_i) df); velocity and acceleration are its exact
    derivatives.  Returns ``Inputs(n_points, n_times=len(t))``; raises StcError naming the key.
    """
    t, n_points = _check_t(t), int(n_points)
    values = _numbers("spectrum", values, SPECTRUM_KEYS, WORD_KEYS)
    spec, fmin, fmax, nf, seed, axes = _spectrum_settings(values, t)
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
    cols = ["xyz".index(a) for a in phases]
    # A cos(w t + phi) = Re (A e^{i phi}) e^{i w t}
    coef = np.stack([amp * np.exp(1j * ph) for ph in phases.values()], axis=1)
    d[:, cols], v[:, cols], acc[:, cols] = HarmonicSum(w, coef)(t)
    u = Inputs(n_points, n_times=len(t))
    for k in range(n_points):  # translations only: orientations stay NULL (identity) for the core
        u.disp_p[:, k], u.vel_p[:, k], u.acc_p[:, k] = d, v, acc
        u.disp_t[:, k], u.vel_t[:, k], u.acc_t[:, k] = tr * d, tr * v, tr * acc
    return u


def _spectrum_settings(values, t):
    """(S(f), fmin, fmax, nf, seed, axes) of a spectrum generator's checked ``values`` for the
    sample times t; StcError naming the key that does not fit."""
    kind = values.get("kind")
    if kind not in ("jonswap", "kaimal"):
        raise StcError(f"--motion spectrum: kind must be jonswap or kaimal, got {kind!r}", field="kind")
    dt = float(np.median(np.diff(t)))
    nyq = 0.5 / dt

    def positive(key, default=None, required=False):
        if key not in values:
            if required:
                raise StcError(f"--motion spectrum: kind={kind} needs {key}= ({SPECTRUM_KEYS[key]})", field=key)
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
        fmin_d, fmax_d = 0.5 / tp, 4.0 / tp       # chosen: S_w(4 f_p) / S_w(f_p) < 1e-2, S_w(f_p / 2) ~ 0
    else:
        for key in ("hs", "tp", "gamma"):
            if key in values:
                raise StcError(f"--motion spectrum: {key} is a jonswap key, not one of kind=kaimal", field=key)
        u_hub = positive("u", 10.59)              # rated wind: paper Table B.1 (Gaertner et al. 2020 Table 1.1)
        positive("std", required=True)       # Eq. B.1 is a wind-speed spectrum: its shape only
        spec = lambda f: kaimal(f, u_hub=u_hub, comp=values.get("comp", "x"), turb=values.get("turb", "ntm"))  # noqa: E731
        fmin_d, fmax_d = 0.01, 1.0                # chosen: the band of the tower and blade modes (0.17-0.65 Hz)
    fmin = positive("fmin", fmin_d)
    fmax = positive("fmax")
    if fmax is None:
        fmax = min(fmax_d, 0.5 * nyq)             # chosen: half the Nyquist frequency, 4 samples a period
    elif fmax >= nyq:
        raise StcError(f"--motion spectrum: fmax={fmax:g} Hz is not below the Nyquist frequency "
                       f"1/(2 dt) = {nyq:g} Hz of the time step", field="fmax")
    if fmin >= fmax:
        raise StcError(f"--motion spectrum: fmin={fmin:g} Hz must be below fmax={fmax:g} Hz", field="fmin")
    nf = values.get("nf", 256.0)                  # chosen: enough sinusoids for a Gaussian-looking sum
    if nf != int(nf) or nf < 1:
        raise StcError(f"--motion spectrum: nf must be a positive integer, got {nf:g}", field="nf")
    nf = int(nf)
    seed = values.get("seed", 1.0)                # chosen: any fixed seed, for reproducible runs
    if seed != int(seed) or seed < 0:
        raise StcError(f"--motion spectrum: seed must be a non-negative integer, got {seed:g}", field="seed")
    axes = values.get("dir", "x")
    if not axes or any(a not in "xyz" for a in axes) or len(set(axes)) != len(axes):
        raise StcError(f"--motion spectrum: dir must be x, y, z, xy, xz, yz or xyz, got {axes!r}", field="dir")
    return spec, fmin, fmax, nf, seed, axes
