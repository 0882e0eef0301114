"""Column TMDIs of the paper's Fig. 7: OC4 DeepCwind semi-submersible in heave."""
import math

import numpy as np

from ..constants import G
from ..errors import StcError
from ..signals.harmonic import HarmonicSum
from ..signals.spectra import jonswap, wavenumber
from ._build import bins, components, count, merge_params, phasors, positive, sdof, zeros
from .kinematics import Kinematics

# Sources: "Sec. 3" of the paper (docs/README.md); OC4 DeepCwind (Robertson et al. 2014,
# NREL/TP-5000-60601: not in this repository) for the platform.
SEMISUB_DEFAULTS = {
    "hs": 1.79, "tp": 10.0, "gamma": 1.0,   # m, s, -: paper Sec. 3 (JONSWAP of the semi-submersible case)
    "f_heave": 0.0578,                  # Hz: OC4 DeepCwind heave natural frequency (Robertson et al. 2014)
    "zeta_heave": 0.05,                 # chosen: linearised heave-plate drag (assumed)
    "draft": 20.0,                      # m: OC4 DeepCwind draft (Robertson et al. 2014)
    "water_depth": 200.0,               # m: OC4 DeepCwind site (Robertson et al. 2014)
    "column_radius": 28.87,             # m: offset columns 50 m apart (OC4), 50 / sqrt(3) from the centre
    "p_z": 0.0,                         # m: P 12 m below the column top (paper Sec. 3), the top 12 m above SWL (OC4)
    "columns": (1, 2, 3),               # the three offset columns (paper Sec. 3: one TMDI per column)
    "f_min": 0.02, "f_max": 0.5,        # chosen: Hz, the band of the sea (Tp 10 s) and of the heave mode
    "n_log": 80, "n_peak": 40,          # chosen: bins over the band and per resonance
}


def semisub_case(seed=0, duration=500.0, rotations=True, **overrides):  # chosen: as the tower case
    """Column TMDIs of the paper's Fig. 7: OC4 DeepCwind semi-submersible in heave.

    Heave z(t) = Re sum X(f) a_n e^{i(w t + phi)} from a JONSWAP sea (Eqs. B.2-B.4) through the
    heave response X(f) = [cosh(k (d - T)) / cosh(k d)] / (1 - r^2 + 2 i zeta r): the wave pressure
    at the draft T over a single heave mode (natural frequency f_heave, damping zeta).  One point
    per offset column (``columns``: 1 upwind at azimuth 180 deg, 2 and 3 at -60 and +60 deg, radius
    ``column_radius``), P at z = ``p_z`` (12 m below the column top), T at P; local = global, the
    damper axis z up, gravity along -z.  No rotations (``rotations`` is accepted and ignored).
    The start-up transient of Fig. 7 is the TMDI's: released at rest on P at t = 0 under its
    weight with no pre-load.  ``overrides``: any key of ``SEMISUB_DEFAULTS``.
    """
    p = _semisub_params(overrides)
    cols = p["columns"]
    rng = np.random.default_rng([int(seed), 3])      # chosen: stream 3 of the seed (tower 1, blade 2)
    fp = 1.0 / p["tp"]
    # dense bins over +-8 zeta of the heave resonance and 0.6-2 f_p of the sea (gamma = 1: a broad peak)
    # (chosen, as in the tower case)
    dense = [(p["f_heave"] * (1 - 8 * p["zeta_heave"]), p["f_heave"] * (1 + 8 * p["zeta_heave"]), p["n_peak"]),
             (0.6 * fp, 2.0 * fp, p["n_peak"])]
    f, df = components(rng, bins(p["f_min"], p["f_max"], p["n_log"], dense))
    k = wavenumber(f, p["water_depth"])
    depth_factor = np.cosh(k * (p["water_depth"] - p["draft"])) / np.cosh(k * p["water_depth"])
    rao = depth_factor * sdof(f, p["f_heave"], p["zeta_heave"])
    a_eta = np.sqrt(2.0 * jonswap(f, hs=p["hs"], tp=p["tp"], gamma=p["gamma"]) * df)       # Eqs. B.2-B.4
    coef = (rao * a_eta * phasors(rng, len(f)))[:, None]
    hsum = HarmonicSum(2 * math.pi * f, coef)
    npt = len(cols)
    az = {1: math.pi, 2: -math.pi / 3, 3: math.pi / 3}
    ref = np.array([[p["column_radius"] * math.cos(az[c]), p["column_radius"] * math.sin(az[c]), p["p_z"]]
                    for c in cols])

    def modal(t):
        q, qd, qdd = hsum(t)
        return {"heave": (q[:, 0], qd[:, 0], qdd[:, 0])}

    desc = _description(p, seed, f, coef, hsum)
    return Kinematics(name="semisub", n_points=npt, t_offset=(0.0, 0.0, 0.0), params=p, description=desc,
                      rotations=False, duration=duration, evaluate=_evaluate, modal=modal,
                      ref_pos_p=ref, ref_orient=np.broadcast_to(np.eye(3), (npt, 3, 3)).copy(), ref_pos_t=ref)


def _semisub_params(overrides):
    """SEMISUB_DEFAULTS with ``overrides``, checked (StcError naming semisub_case); ``columns`` a
    tuple of column numbers."""
    case = "semisub_case"
    p = merge_params(SEMISUB_DEFAULTS, overrides, case)
    positive(p, case, "hs", "tp", "gamma", "f_heave", "zeta_heave", "water_depth", "column_radius",
              "f_min", "f_max")
    count(p, case, "n_log", "n_peak")
    cols = tuple(int(c) for c in np.atleast_1d(p["columns"]))
    if not cols or any(c not in (1, 2, 3) for c in cols):
        raise StcError(f"{case}: columns must be a subset of (1, 2, 3), got {p['columns']!r}")
    p["columns"] = cols
    if not 0 <= p["draft"] < p["water_depth"]:
        raise StcError(f"{case}: draft must be in [0, water_depth), got {p['draft']!r}")
    return p


def _evaluate(t, want, mq, pts):
    """The Kinematics' evaluate: P and T (at P) of every column heave together; no rotations."""
    out = zeros(want, len(t), len(pts))
    z = mq["heave"]
    for o, name in enumerate(("disp", "vel", "acc")):
        for node in ("p", "t"):                                 # T at P
            if f"{name}_{node}" in want:
                out[f"{name}_{node}"][:, :, 2] = z[o][:, None]
    for node in ("p", "t"):
        if f"orient_{node}" in want:
            out[f"orient_{node}"][:] = np.eye(3)
    return out


def _description(p, seed, f, coef, hsum):
    """The case's description: its sources, assumptions and resulting statistics."""
    cols = p["columns"]
    std = math.sqrt(hsum.variance()[0])
    acc_std = math.sqrt(0.5 * np.sum(np.abs((2 * math.pi * f) ** 2 * coef[:, 0]) ** 2))
    return f"""\
semisub: OC4 DeepCwind semi-submersible, heave, columns {cols}, seed {seed}
  Sea: JONSWAP Hs = {p['hs']:g} m, Tp = {p['tp']:g} s, gamma = {p['gamma']:g} (paper Sec. 3, Eqs. B.2-B.4), linear waves in {p['water_depth']:g} m of water.
  Heave response: single mode at {p['f_heave']:g} Hz (OC4 DeepCwind heave natural frequency, OC4 Phase II, Robertson et al.),
    damping ratio {p['zeta_heave']:g} (assumed, linearised heave-plate drag), excited by the wave pressure at the {p['draft']:g} m draft.
  Result: heave std {std:.4f} m, heave acceleration std {acc_std:.4f} m/s^2.
  Points: offset columns at radius {p['column_radius']:g} m (OC4: 50 m apart), P {p['p_z']:g} m above SWL (12 m below the column top),
    T at P (h = 0); local = global, damper axis z (up), gravity (0, 0, -{G:g}) m/s^2 along it.
  Start-up (Fig. 7): the TMDI mass is released at rest on P at t = 0 under its weight with no pre-load.
  {len(f)} sinusoids, {f.min():.4f} to {f.max():.3f} Hz."""
