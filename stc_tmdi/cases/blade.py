"""Blade-root TMDIs of the paper's Fig. 6: IEA 15 MW rotor at the rated 7.56 rpm."""
import math

import numpy as np

from ..constants import G
from ..errors import StcError
from ..io.elastodyn import shape_polynomial as mode_shape
from ..signals.harmonic import HarmonicSum
from ..signals.rotations import chain, cross, dcm_of, active
from ..signals.spectra import kaimal
from ._build import bins, components, count, merge_params, phasors, positive, sdof, zeros
from .iea15 import (BLADE_MODAL_LOAD, BLADE_MODAL_MASS, BLADE_MODE_COEFFS, IEA15_HUB_RAD,
                    IEA15_TIP_RAD, IEA15_TOWER_HT)
from .kinematics import Kinematics

# Sources: "Sec." of the paper (docs/README.md); "ED" tests/data/rosco-iea15/IEA-15-240-RWT-
# Monopile_ElastoDyn.dat (line); Gaertner et al. 2020 (NREL/TP-5000-75698) Tables 1.1 and 2.1.
BLADE_DEFAULTS = {
    "rotor_rpm": 7.56,                  # rated rotor speed: Gaertner et al. 2020 Table 1.1 (ED:33 RotSpeed 7.55)
    "hub_radius": IEA15_HUB_RAD,        # ED:46 HubRad (m)
    "blade_length": IEA15_TIP_RAD - IEA15_HUB_RAD,   # ED:45-46 TipRad - HubRad (m)
    "h": 28.9,                          # inerter span (m): paper Sec. 3, as for the tower
    "n_blades": 3,                      # ED:44 NumBl
    "azimuth0": 0.0,                    # chosen: blade 1 up at t = 0 (deg)
    "hub_height": IEA15_TOWER_HT,       # ED:64 TowerHt (m): the hub held at the tower top
    "f_flap": 0.555, "f_edge": 0.642,   # Hz: isolated-blade frequencies, Gaertner et al. 2020 Table 2.1
    "zeta_flap": 0.10,                  # chosen: BldFlDmp1 3 % of the blade file plus aerodynamic flap damping
    "zeta_edge": 0.03,                  # BldEdDmp1 3 % of the IEA 15 MW blade file (not in this repository)
    "std_flap_tip": 1.0, "std_edge_tip": 0.2,   # chosen: tip standard deviations (m) of rated operation
    "edge_gravity": True,               # chosen: the 1P edgewise gravity response is included
    "u_hub": 10.59, "turb": "ntm",      # paper Table B.1 DLC 1.6: rated wind, normal turbulence
    "f_min": 0.01, "f_max": 4.0,        # chosen: Hz, one cycle in the default 100 s up to 6x the edge mode
    "n_log": 60, "n_peak": 40,          # chosen: bins over the band and per resonance
}


def blade_case(seed=0, duration=100.0, rotations=True, **overrides):    # 100 s: Fig. 6 (paper Sec. 3)
    """Blade-root TMDIs of the paper's Fig. 6: IEA 15 MW rotor spinning at the rated 7.56 rpm.

    Rotor axis along global x (downwind), hub fixed at (0, 0, hub_height), no tilt or precone.
    Blade k (k = 0, 1, 2) has azimuth psi_k = azimuth0 + 2 pi k / 3 + Omega t (psi = 0: pointing
    up); its frame is Q_k = Rx(psi_k): local z along the span, x flapwise (along the rotor axis,
    downwind), y edgewise (z x x; the blade moves towards -y).  P is the blade root (hub radius),
    T is ``h`` = 28.9 m out along the span, where the first flap and edge modes (ElastoDyn blade
    polynomials) deflect it by phi(x_T) q in local x and y and tilt it by their slopes.

    The modal coordinates q (tip deflections) respond as single modes (first flap and edge
    frequencies, damping zeta) to the longitudinal turbulence (Kaimal S_x, Eq. B.1, one
    independent realisation per blade), scaled to the tip standard deviations
    ``std_flap_tip`` and ``std_edge_tip``; the edge mode also carries the deterministic 1P
    response to gravity, g int(mu phi) sin(psi) / (m w^2 (1 - r^2 + 2 i zeta r)) with the blade's
    generalized mass and load (unscaled).  ``overrides``: any key of ``BLADE_DEFAULTS``.
    """
    p = _blade_params(overrides)
    nb = p["n_blades"]
    big_omega = p["rotor_rpm"] * math.pi / 30.0
    length = p["blade_length"]
    x_t = p["h"] / length
    rng = np.random.default_rng([int(seed), 2])      # chosen: stream 2 of the seed (tower 1, semisub 3)
    psi0 = math.radians(p["azimuth0"]) + 2.0 * math.pi * np.arange(nb) / nb
    f, coef, grav = _modal_coefficients(p, rng, psi0, big_omega)
    hsum = HarmonicSum(np.concatenate([2 * math.pi * f, [big_omega]]), coef)
    phi_fl, phi_ed = (float(mode_shape(BLADE_MODE_COEFFS[m], x_t)) for m in ("flap", "edge"))
    sl_fl, sl_ed = (float(mode_shape(BLADE_MODE_COEFFS[m], x_t, 1)) / length for m in ("flap", "edge"))
    r_p = p["hub_radius"]
    r_t = p["hub_radius"] + p["h"]
    hub = np.array([0.0, 0.0, p["hub_height"]])
    q_ref = [active(0, a) for a in psi0]

    def modal(t):
        q, qd, qdd = hsum(t)
        return {"flap": (q[:, :nb], qd[:, :nb], qdd[:, :nb]), "edge": (q[:, nb:], qd[:, nb:], qdd[:, nb:])}

    evaluate = _evaluator(psi0, big_omega, q_ref, r_p, r_t, (phi_fl, phi_ed), (sl_fl, sl_ed), rotations)
    desc = _description(p, seed, rotations, big_omega, r_p, x_t, length, phi_fl, phi_ed, grav, f)
    ref_orient = np.stack([q.T for q in q_ref])
    return Kinematics(name="blade", n_points=nb, t_offset=(0.0, 0.0, p["h"]), params=p, description=desc,
                      rotations=rotations, duration=duration, evaluate=evaluate, modal=modal,
                      ref_pos_p=hub + np.stack([q[:, 2] * r_p for q in q_ref]), ref_orient=ref_orient,
                      ref_pos_t=hub + np.stack([q[:, 2] * r_t for q in q_ref]))


def _blade_params(overrides):
    """BLADE_DEFAULTS with ``overrides``, checked (StcError naming blade_case)."""
    case = "blade_case"
    p = merge_params(BLADE_DEFAULTS, overrides, case)
    positive(p, case, "rotor_rpm", "hub_radius", "blade_length", "h", "f_flap", "f_edge", "zeta_flap",
              "zeta_edge", "u_hub", "f_min", "f_max")
    count(p, case, "n_blades", "n_log", "n_peak")
    if not 0 < p["h"] < p["blade_length"]:
        raise StcError(f"{case}: h must be in (0, {p['blade_length']:g}) m (the blade span), got {p['h']:g}")
    if p["turb"] not in ("ntm", "etm"):
        raise StcError(f"{case}: turb must be ntm or etm, got {p['turb']!r}")
    return p


def _modal_coefficients(p, rng, psi0, big_omega):
    """(f, coefficients, gravity amplitude): the frequencies (Hz) and the complex amplitudes of the
    flap (columns 0..nb-1) and edge (nb..2nb-1) coordinates per frequency, the 1P line last; one
    turbulence history per blade, drawn from rng after the frequencies."""
    nb = p["n_blades"]
    # dense bins over +-8 zeta of each resonance (chosen, as in the tower case)
    dense = [(p["f_flap"] * (1 - 8 * p["zeta_flap"]), p["f_flap"] * (1 + 8 * p["zeta_flap"]), p["n_peak"]),
             (p["f_edge"] * (1 - 8 * p["zeta_edge"]), p["f_edge"] * (1 + 8 * p["zeta_edge"]), p["n_peak"])]
    f, df = components(rng, bins(p["f_min"], p["f_max"], p["n_log"], dense))
    a_u = np.sqrt(2.0 * kaimal(f, u_hub=p["u_hub"], comp="x", turb=p["turb"]) * df)        # Eq. B.1
    h_fl = sdof(f, p["f_flap"], p["zeta_flap"])
    h_ed = sdof(f, p["f_edge"], p["zeta_edge"])
    # 1P edgewise gravity: gravity along local y is -g sin(psi) = Re(i g e^{i psi}); the mode's
    # static response per unit acceleration is int(mu phi) / (m w^2)
    w_e = 2 * math.pi * p["f_edge"]
    grav = (G * BLADE_MODAL_LOAD["edge"] / (BLADE_MODAL_MASS["edge"] * w_e ** 2)
            * complex(sdof(big_omega / (2 * math.pi), p["f_edge"], p["zeta_edge"]))) if p["edge_gravity"] else 0j
    coef = np.zeros((len(f) + 1, 2 * nb), dtype=complex)
    for k in range(nb):
        ph = phasors(rng, len(f))                       # one turbulence history per blade
        cf, ce = h_fl * a_u * ph, h_ed * a_u * ph
        coef[:-1, k] = cf * p["std_flap_tip"] / math.sqrt(0.5 * np.sum(np.abs(cf) ** 2))
        coef[:-1, nb + k] = ce * p["std_edge_tip"] / math.sqrt(0.5 * np.sum(np.abs(ce) ** 2))
        coef[-1, nb + k] = 1j * grav * np.exp(1j * psi0[k])
    return f, coef, grav


def _evaluator(psi0, big_omega, q_ref, r_p, r_t, phis, slopes, rotations):
    """The Kinematics' evaluate(t, want, modal coordinates, points): the motion of each blade's P
    (root, rigid) and T (deflected by the flap and edge shapes ``phis`` and tilted by ``slopes`` at
    T) on the rotor turning at big_omega from the azimuths psi0."""
    phi_fl, phi_ed = phis
    sl_fl, sl_ed = slopes
    wvec = np.array([big_omega, 0.0, 0.0])[:, None]

    def evaluate(t, want, mq, pts):
        n = len(t)
        out = zeros(want, n, len(pts))
        for ik, k in enumerate(pts):
            psi = psi0[k] + big_omega * t
            cb, wb, _ = chain([(0, psi, big_omega, 0.0)], n)          # Q = Rx(psi), omega = Omega e_x
            e_ref = q_ref[k][:, 2:3]                                   # span axis at the reference azimuth
            rp = cb[2] * r_p                                           # P - hub, rigid; Omega constant
            if "disp_p" in want:
                out["disp_p"][:, ik] = (rp - e_ref * r_p).T
            if "vel_p" in want:
                out["vel_p"][:, ik] = cross(wvec, rp).T
            if "acc_p" in want:
                out["acc_p"][:, ik] = cross(wvec, cross(wvec, rp)).T
            qf = [mq["flap"][o][:, k] for o in range(3)]
            qe = [mq["edge"][o][:, k] for o in range(3)]
            # T - hub = Q s, s = (phi_fl q_f, phi_ed q_e, r_t) local; its derivatives Q s', Q s''
            sg = [cb[0] * (phi_fl * qf[o]) + cb[1] * (phi_ed * qe[o]) for o in range(3)]
            sg[0] = sg[0] + cb[2] * r_t
            if "disp_t" in want:
                out["disp_t"][:, ik] = (sg[0] - e_ref * r_t).T
            if "vel_t" in want:       # w x Q s + Q s'
                out["vel_t"][:, ik] = (cross(wvec, sg[0]) + sg[1]).T
            if "acc_t" in want:       # w x (w x Q s) + 2 w x Q s' + Q s''
                out["acc_t"][:, ik] = (cross(wvec, cross(wvec, sg[0])) + 2.0 * cross(wvec, sg[1]) + sg[2]).T
            if not rotations:
                for node in ("p", "t"):
                    if f"orient_{node}" in want:
                        out[f"orient_{node}"][:, ik] = q_ref[k].T
                continue
            if "orient_p" in want:
                out["orient_p"][:, ik] = dcm_of(cb)
            if "omega_p" in want:
                out["omega_p"][:, ik] = wb.T                            # alpha_p = 0: Omega is constant
            if want & {"orient_t", "omega_t", "alpha_t"}:
                th_f = [sl_fl * qf[o] for o in range(3)]
                th_e = [-sl_ed * qe[o] for o in range(3)]
                ct, wt, at = chain([(0, psi, big_omega, 0.0), (1, *th_f), (0, *th_e)], n)
                if "orient_t" in want:
                    out["orient_t"][:, ik] = dcm_of(ct)
                if "omega_t" in want:
                    out["omega_t"][:, ik] = wt.T
                if "alpha_t" in want:
                    out["alpha_t"][:, ik] = at.T
        return out

    return evaluate


def _description(p, seed, rotations, big_omega, r_p, x_t, length, phi_fl, phi_ed, grav, f):
    """The case's description: its sources, assumptions and resulting amplitudes."""
    nb = p["n_blades"]
    return f"""\
blade: IEA 15 MW rotor at rated speed, one history per blade, seed {seed}, rotations={rotations}
  Rotor speed {p['rotor_rpm']:g} rpm (Omega = {big_omega:.5f} rad/s; IEA 15 MW rated, Gaertner et al. 2020), rotor axis global x,
    hub fixed at (0, 0, {p['hub_height']:g}) m (tower top), no tilt, precone or pitch; blades at azimuth {p['azimuth0']:g} + {360 / nb:g} k deg.
  P: blade root at the hub radius {r_p:g} m (ElastoDyn HubRad); T: {p['h']:g} m out along the span (paper Sec. 3),
    span fraction x_T = {x_t:.4f} of the {length:g} m blade (TipRad - HubRad).
  Frames: local z along the span, x flapwise (downwind), y edgewise; Q = Rx(psi); omega includes Omega e_x,
    gravity (0, 0, -g) rotates in the blade frame (local y component -g sin psi).
  First flap {p['f_flap']:g} Hz and first edge {p['f_edge']:g} Hz: isolated-blade frequencies of Gaertner et al. (2020, Table 2.1)
    (Rayleigh quotient of the ElastoDyn blade file's mode shapes and stiffness: 0.559 and 0.653 Hz).
  Mode shapes: ElastoDyn blade polynomials BldFl1Sh, BldEdgSh of IEA-15-240-RWT_ElastoDyn_blade.dat
    (IEAWindTask37/IEA-15-240-RWT); at T phi_flap = {phi_fl:.5f}, phi_edge = {phi_ed:.5f}.
  Damping: flap {p['zeta_flap']:g} (BldFlDmp1 3 % plus assumed aerodynamic flap damping), edge {p['zeta_edge']:g} (BldEdDmp1 3 %).
  Forcing: Kaimal S_x (Eq. B.1, U = {p['u_hub']:g} m/s, {p['turb'].upper()}), independent per blade, scaled to tip std
    flap {p['std_flap_tip']:g} m, edge {p['std_edge_tip']:g} m (assumed); plus 1P edgewise gravity, tip amplitude {abs(grav):.3f} m
    (generalized mass {BLADE_MODAL_MASS['edge']:g} kg and load {BLADE_MODAL_LOAD['edge']:g} kg of the blade file's BMassDen).
  {len(f)} sinusoids per signal, {f.min():.4f} to {f.max():.3f} Hz, plus the 1P line."""
