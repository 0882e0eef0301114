"""Tower-top TMDI of the paper's Fig. 5: IEA 15 MW on monopile in DLC 1.6 (Appendix B)."""
import math

import numpy as np

from ..constants import G
from ..errors import StcError
from ..io.elastodyn import shape_polynomial as mode_shape
from ..signals.harmonic import HarmonicSum
from ..signals.rotations import chain, dcm_of
from ..signals.spectra import jonswap, kaimal, kaimal_sigma_u, wavenumber
from ._build import bins, components, count, merge_params, phasors, positive, sdof, zeros
from .iea15 import (IEA15_RNA_MASS, IEA15_TIP_RAD, IEA15_TOWER_BS_HT, IEA15_TOWER_HT,
                    TOWER_MASS_DEN, TOWER_MODE_COEFFS)
from .kinematics import Kinematics


# Sources: "Table 1" / "Table B.1" / "Sec." of the paper (docs/README.md); "ED" the ElastoDyn
# decks of tests/data/rosco-iea15 (file:line); Gaertner et al. 2020 (NREL/TP-5000-75698) Table 1.1.
TOWER_DEFAULTS = {
    "tower_height": IEA15_TOWER_HT,     # ED IEA-15-240-RWT-Monopile_ElastoDyn.dat:64 TowerHt (m)
    "tower_base": IEA15_TOWER_BS_HT,    # ED ..._ElastoDyn.dat:65 TowerBsHt (m)
    "h": 28.9,                          # inerter span (m): paper Sec. 3 (20 % of the tower height)
    "f_fa1": 0.179, "f_fa2": 1.225,     # natural frequencies (Hz): paper Table 1, OpenFAST column
    "f_ss1": 0.175, "f_ss2": 1.276,     # (same)
    "zeta_fa1": 0.05,                   # chosen: ED _tower.dat:5 TwrFADmp(1) 1 % plus aerodynamic damping at rated
    "zeta_fa2": 0.01,                   # ED _tower.dat:6 TwrFADmp(2) 1 %
    "zeta_ss1": 0.01, "zeta_ss2": 0.01,  # ED _tower.dat:7-8 TwrSSDmp(1), TwrSSDmp(2) 1 %
    "rna_mass": IEA15_RNA_MASS,         # ED _ElastoDyn.dat:74,77,79 HubMass + NacMass + YawBrMass + 3 blades
    "u_hub": 10.59,                     # m/s: paper Table B.1 DLC 1.6 (rated, Gaertner et al. 2020 Table 1.1)
    "turb": "ntm",                      # paper Table B.1 DLC 1.6: normal turbulence model
    "rotor_radius": IEA15_TIP_RAD,      # ED _ElastoDyn.dat:45 TipRad (m)
    "rho_air": 1.225,                   # kg/m^3: IEA-15-240-RWT-Monopile.fst:25 AirDens
    "ct": 0.8,                          # chosen: a thrust coefficient near rated (assumed, stated in the description)
    "rated_power": 15.0e6,              # W: Gaertner et al. 2020 Table 1.1
    "rotor_rpm": 7.56,                  # rated rotor speed: Gaertner et al. 2020 Table 1.1 (ED RotSpeed 7.55)
    "hs": 9.25, "tp": 15.79, "gamma": 1.708,   # m, s, -: paper Table B.1 DLC 1.6 (SEM-REV, 50 years)
    "water_depth": 30.0,                # m: IEA-15-240-RWT-Monopile.fst:31 WtrDpth (paper Sec. 4.1)
    "pile_diameter": 10.0,              # m: paper Sec. 4.1 (monopile outer diameter)
    "cm": 2.0,                          # Morison inertia coefficient 1 + Ca: HydroDyn.dat:83 SimplCa = 1
    "rho_water": 1025.0,                # kg/m^3: IEA-15-240-RWT-Monopile.fst:26 WtrDens
    "wave_participation": 0.03,         # chosen: a mudline-clamped first mode near the wave-load centroid
    "wave_ss_fraction": 0.3,            # chosen: side-side share of the sea (spreading and misalignment)
    "std_fa": 0.30, "std_ss": 0.15,     # chosen: tower-top standard deviations (m) realistic for DLC 1.6
    "mean_fa": 0.0, "mean_ss": 0.0,     # chosen: no mean deflection (the StC sees the motion about it)
    "f_min": 0.004, "f_max": 3.0,       # chosen: Hz, two cycles in 500 s up to over twice the 1.276 Hz mode
    "n_log": 80, "n_peak": 40, "n_wave": 30,   # chosen: bins over the band, per resonance, over the wave peak
}
TOWER_MODES = ("fa1", "fa2", "ss1", "ss2")


def tower_modal_mass(coeffs, length, rna_mass, n=2001):
    """Generalized mass (kg) of a tower mode: int mu phi^2 dz over the deck's TMassDen plus the RNA.

    n: trapezoid nodes (chosen: 2001 resolves the 20 TMassDen stations, kinks included).
    """
    x = np.linspace(0.0, 1.0, n)
    mu = np.interp(x, TOWER_MASS_DEN[:, 0], TOWER_MASS_DEN[:, 1])
    phi = mode_shape(coeffs, x)
    return float(np.trapezoid(mu * phi ** 2, x * length) + rna_mass * mode_shape(coeffs, 1.0) ** 2)


def tower_case(seed=0, duration=500.0, rotations=True, **overrides):    # 500 s: Fig. 5 (paper Sec. 3)
    """Tower-top TMDI of the paper's Fig. 5: IEA 15 MW on monopile in DLC 1.6.

    P is the tower top (TowerHt above MSL), T is ``h`` = 28.9 m below it; local axes = global
    (x fore-aft, y side-side, z up) at rest.  Loads shaped by the Appendix B spectra drive the
    first two fore-aft (FA) and side-side (SS) tower modes:

    * rotor: thrust dT = rho A C_T U u' (FA) and aerodynamic torque dQ = 2 (P/Omega) u'/U
      (SS, through the mode-shape slope at the top), with u' the rotor-averaged longitudinal
      turbulence: Kaimal S_x of Eq. B.1 (normal turbulence) times the admittance
      1/(1 + (2 f sqrt(A)/U)^(4/3))^2 of the rotor disc of area A;
    * waves: JONSWAP (Eqs. B.2-B.4) elevation through the linear-wave inertia (Morison) force
      on the monopile, rho_w C_M (pi D^2/4) g tanh(k d) per metre of elevation, times the
      participation ``wave_participation`` in each mode; SS sees ``wave_ss_fraction`` of it
      from an independent sea (spreading and misalignment);
    * each mode q_j = F_j / (m_j w_j^2 (1 - r^2 + 2 i zeta_j r)), m_j from the deck's mass
      distribution and the RNA mass; the FA and SS sums are then scaled to the tower-top
      standard deviations ``std_fa`` and ``std_ss``.

    The displacement at height fraction x of the flexible tower is sum_j phi_j(x) q_j (phi_j(1)
    = 1); rotations from the slopes: the frame at P or T is Ry(theta_FA) Rx(-theta_SS) with
    theta = sum_j phi_j'(x) q_j / L.  ``overrides``: any key of ``TOWER_DEFAULTS``.
    """
    p = _tower_params(overrides)
    length = p["tower_height"] - p["tower_base"]
    x_t = 1.0 - p["h"] / length
    rng = np.random.default_rng([int(seed), 1])      # chosen: stream 1 of the seed (blade 2, semisub 3)
    f, df, phases = _frequencies(p, rng)
    coef, stats = _modal_coefficients(p, f, df, phases, length)
    hsum = HarmonicSum(2 * math.pi * f, np.stack([coef[j] for j in TOWER_MODES], axis=1))
    phi = {"p": {j: 1.0 for j in TOWER_MODES},
           "t": {j: float(mode_shape(TOWER_MODE_COEFFS[j], x_t)) for j in TOWER_MODES}}
    slope = {"p": {j: float(mode_shape(TOWER_MODE_COEFFS[j], 1.0, 1)) / length for j in TOWER_MODES},
             "t": {j: float(mode_shape(TOWER_MODE_COEFFS[j], x_t, 1)) / length for j in TOWER_MODES}}
    mean = {"fa1": p["mean_fa"], "fa2": 0.0, "ss1": p["mean_ss"], "ss2": 0.0}

    def modal(t):
        q, qd, qdd = hsum(t)
        return {j: (q[:, i] + mean[j], qd[:, i], qdd[:, i]) for i, j in enumerate(TOWER_MODES)}

    top = np.array([0.0, 0.0, p["tower_height"]])
    desc = _description(p, seed, rotations, length, x_t, f, coef, stats, phi)
    return Kinematics(name="tower", n_points=1, t_offset=(0.0, 0.0, -p["h"]), params=p,
                      description=desc, rotations=rotations, duration=duration,
                      evaluate=_evaluator(phi, slope, rotations), modal=modal, ref_pos_p=top[None],
                      ref_orient=np.eye(3)[None], ref_pos_t=(top - [0.0, 0.0, p["h"]])[None])


def _tower_params(overrides):
    """TOWER_DEFAULTS with ``overrides``, checked (StcError naming tower_case)."""
    case = "tower_case"
    p = merge_params(TOWER_DEFAULTS, overrides, case)
    positive(p, case, "tower_height", "h", "f_fa1", "f_fa2", "f_ss1", "f_ss2", "zeta_fa1", "zeta_fa2",
              "zeta_ss1", "zeta_ss2", "u_hub", "rotor_radius", "hs", "tp", "gamma", "water_depth",
              "pile_diameter", "std_fa", "std_ss", "f_min", "f_max")
    count(p, case, "n_log", "n_peak", "n_wave")
    length = p["tower_height"] - p["tower_base"]
    if not 0 < p["h"] < length:
        raise StcError(f"{case}: h must be in (0, {length:g}) m (the flexible tower), got {p['h']:g}")
    if p["turb"] not in ("ntm", "etm"):
        raise StcError(f"{case}: turb must be ntm or etm, got {p['turb']!r}")
    return p


def _frequencies(p, rng):
    """(f, df, (wind, wave, side-side wave phasors)): the sinusoids' frequencies (Hz), their bins'
    widths and random phases, drawn from rng in this order."""
    fn = {j: p[f"f_{j}"] for j in TOWER_MODES}
    zeta = {j: p[f"zeta_{j}"] for j in TOWER_MODES}
    # frequencies: log bins, plus dense bins over +-8 zeta of each resonance (chosen: down to 1/65 of
    # the peak's power) and over 0.5-3 f_p of the wave peak (chosen: JONSWAP is below 1 % of its peak outside)
    dense = [(fn[j] * (1 - 8 * zeta[j]), fn[j] * (1 + 8 * zeta[j]), p["n_peak"]) for j in TOWER_MODES]
    fp = 1.0 / p["tp"]
    dense.append((0.5 * fp, 3.0 * fp, p["n_wave"]))
    f, df = components(rng, bins(p["f_min"], p["f_max"], p["n_log"], dense))
    return f, df, (phasors(rng, len(f)), phasors(rng, len(f)), phasors(rng, len(f)))


def _modal_coefficients(p, f, df, phases, length):
    """({mode: complex amplitude of q_j per frequency}, variance shares per direction): the rotor
    and wave loads through each mode's response, the FA and SS sums scaled to std_fa and std_ss."""
    ph_u, ph_w, ph_ws = phases
    fn = {j: p[f"f_{j}"] for j in TOWER_MODES}
    zeta = {j: p[f"zeta_{j}"] for j in TOWER_MODES}
    # source amplitudes (one-sided spectra: a = sqrt(2 S df)) and their gains
    area = math.pi * p["rotor_radius"] ** 2
    # chosen: a rotor-disc admittance of the Vickery type (gusts smaller than sqrt(A) average out)
    chi = 1.0 / (1.0 + (2.0 * f * math.sqrt(area) / p["u_hub"]) ** (4.0 / 3.0))
    a_u = np.sqrt(2.0 * kaimal(f, u_hub=p["u_hub"], comp="x", turb=p["turb"]) * df) * chi   # Eq. B.1
    a_eta = np.sqrt(2.0 * jonswap(f, hs=p["hs"], tp=p["tp"], gamma=p["gamma"]) * df)      # Eqs. B.2-B.4
    thrust_gain = p["rho_air"] * area * p["ct"] * p["u_hub"]                                # N per m/s
    torque_gain = 2.0 * p["rated_power"] / (p["rotor_rpm"] * math.pi / 30.0) / p["u_hub"]   # N m per m/s
    kd = wavenumber(f, p["water_depth"]) * p["water_depth"]
    wave_gain = p["rho_water"] * p["cm"] * math.pi * p["pile_diameter"] ** 2 / 4.0 * G * np.tanh(kd)

    coef, wind_part = {}, {}
    for j in TOWER_MODES:
        cj = TOWER_MODE_COEFFS[j]
        hj = sdof(f, fn[j], zeta[j]) / (tower_modal_mass(cj, length, p["rna_mass"]) * (2 * math.pi * fn[j]) ** 2)
        if j.startswith("fa"):
            wind = mode_shape(cj, 1.0) * thrust_gain * a_u * ph_u
            wave = p["wave_participation"] * wave_gain * a_eta * ph_w
        else:
            wind = mode_shape(cj, 1.0, 1) / length * torque_gain * a_u * ph_u
            wave = p["wave_participation"] * p["wave_ss_fraction"] * wave_gain * a_eta * ph_ws
        wind_part[j] = hj * wind
        coef[j] = hj * (wind + wave)
    stats = {}
    for d in ("fa", "ss"):
        j1, j2 = d + "1", d + "2"
        scale = p[f"std_{d}"] / math.sqrt(0.5 * np.sum(np.abs(coef[j1] + coef[j2]) ** 2))   # phi_j(1) = 1
        coef[j1], coef[j2] = coef[j1] * scale, coef[j2] * scale
        stats[d] = {"wind": 0.5 * np.sum(np.abs(scale * (wind_part[j1] + wind_part[j2])) ** 2) / p[f"std_{d}"] ** 2,
                    "mode2": 0.5 * np.sum(np.abs(coef[j2]) ** 2) / p[f"std_{d}"] ** 2}
    return coef, stats


def _evaluator(phi, slope, rotations):
    """The Kinematics' evaluate(t, want, modal coordinates, points): the motion of P and T from the
    mode shapes ``phi`` and slopes ``slope`` at each node; the frame Ry(theta_FA) Rx(-theta_SS)
    (identity without ``rotations``)."""
    def evaluate(t, want, mq, pts):
        n = len(t)
        out = zeros(want, n, 1)
        for node in ("p", "t"):
            ph, sl = phi[node], slope[node]
            for o, name in enumerate(("disp", "vel", "acc")):
                if f"{name}_{node}" in want:
                    out[f"{name}_{node}"][:, 0, 0] = ph["fa1"] * mq["fa1"][o] + ph["fa2"] * mq["fa2"][o]
                    out[f"{name}_{node}"][:, 0, 1] = ph["ss1"] * mq["ss1"][o] + ph["ss2"] * mq["ss2"][o]
            if not rotations:
                if f"orient_{node}" in want:
                    out[f"orient_{node}"][:] = np.eye(3)
                continue
            if want & {f"orient_{node}", f"omega_{node}", f"alpha_{node}"}:
                th_fa = [sl["fa1"] * mq["fa1"][o] + sl["fa2"] * mq["fa2"][o] for o in range(3)]
                th_ss = [-(sl["ss1"] * mq["ss1"][o] + sl["ss2"] * mq["ss2"][o]) for o in range(3)]
                cols, w, a = chain([(1, *th_fa), (0, *th_ss)], n)
                if f"orient_{node}" in want:
                    out[f"orient_{node}"][:, 0] = dcm_of(cols)
                if f"omega_{node}" in want:
                    out[f"omega_{node}"][:, 0] = w.T
                if f"alpha_{node}" in want:
                    out[f"alpha_{node}"][:, 0] = a.T
        return out
    return evaluate


def _description(p, seed, rotations, length, x_t, f, coef, stats, phi):
    """The case's description: its sources, assumptions and resulting statistics."""
    fn = {j: p[f"f_{j}"] for j in TOWER_MODES}
    zeta = {j: p[f"zeta_{j}"] for j in TOWER_MODES}
    w2 = (2 * math.pi * f) ** 2
    acc_std = {d: math.sqrt(0.5 * np.sum(np.abs(w2 * (coef[d + "1"] + coef[d + "2"])) ** 2)) for d in ("fa", "ss")}
    t_std = {d: math.sqrt(0.5 * np.sum(np.abs(phi["t"][d + "1"] * coef[d + "1"] + phi["t"][d + "2"] * coef[d + "2"]) ** 2))
             for d in ("fa", "ss")}
    sig_u = kaimal_sigma_u(p["u_hub"], p["turb"])
    pt = phi["t"]
    return f"""\
tower: IEA 15 MW on monopile, DLC 1.6 (paper Appendix B, Table B.1), seed {seed}, rotations={rotations}
  P: tower top, {p['tower_height']:g} m above MSL (ElastoDyn TowerHt; TowerBsHt {p['tower_base']:g} m, flexible length L = {length:g} m);
  T: h = {p['h']:g} m below P (paper Sec. 3), height fraction x_T = {x_t:.4f}; local axes = global (x FA, y SS, z up).
  Mode shapes: ElastoDyn tower polynomials TwFAM1Sh, TwFAM2Sh, TwSSM1Sh, TwSSM2Sh (decks/rosco-iea15);
    phi at T: FA1 {pt['fa1']:.4f}, FA2 {pt['fa2']:.4f}, SS1 {pt['ss1']:.4f}, SS2 {pt['ss2']:.4f}.
  Frequencies (paper Table 1, OpenFAST column): FA1 {fn['fa1']:g} Hz, FA2 {fn['fa2']:g} Hz, SS1 {fn['ss1']:g} Hz, SS2 {fn['ss2']:g} Hz.
  Damping ratios: FA1 {zeta['fa1']:g} (deck TwrFADmp 1 % plus assumed aerodynamic damping at rated), FA2 {zeta['fa2']:g},
    SS1 {zeta['ss1']:g}, SS2 {zeta['ss2']:g} (deck TwrFADmp/TwrSSDmp 1 %).
  Generalized masses: deck TMassDen with the mode shapes plus the RNA mass {p['rna_mass']:.0f} kg at the top
    (HubMass + NacMass + YawBrMass of the deck + 3 blades of 68.4 Mg, paper Sec. 3).
  Wind: U = {p['u_hub']:g} m/s (rated), {p['turb'].upper()} sigma_u = {sig_u:.3f} m/s, Kaimal S_x (Eq. B.1),
    rotor-disc admittance 1/(1+(2 f sqrt(A)/U)^(4/3))^2, R = {p['rotor_radius']:g} m (TipRad); thrust rho A C_T U u' (C_T = {p['ct']:g}, assumed);
    SS from the torque 2 (P/Omega) u'/U (P = {p['rated_power'] / 1e6:g} MW, {p['rotor_rpm']:g} rpm) through the slope at the top.
  Waves: JONSWAP Hs = {p['hs']:g} m, Tp = {p['tp']:g} s, gamma = {p['gamma']:g} (Eqs. B.2-B.4); linear-wave inertia force on the
    {p['pile_diameter']:g} m monopile in {p['water_depth']:g} m of water (paper Sec. 4.1), C_M = {p['cm']:g}; modal participation
    {p['wave_participation']:g} (assumed: a mudline-clamped first mode near the wave-load centroid); SS: {p['wave_ss_fraction']:g} of it, independent sea.
  Scaled to tower-top std FA {p['std_fa']:g} m, SS {p['std_ss']:g} m (assumed realistic for DLC 1.6; mean FA {p['mean_fa']:g} m, SS {p['mean_ss']:g} m);
    variance shares: FA wind {stats['fa']['wind']:.2f}, 2nd mode {stats['fa']['mode2']:.4f}; SS wind {stats['ss']['wind']:.2f}, 2nd mode {stats['ss']['mode2']:.4f}.
  Result: P acceleration std FA {acc_std['fa']:.3f} m/s^2, SS {acc_std['ss']:.3f} m/s^2; T displacement std FA {t_std['fa']:.3f} m, SS {t_std['ss']:.3f} m.
  {len(f)} sinusoids, {f.min():.4f} to {f.max():.3f} Hz (log bins plus dense bins over each resonance and the wave peak)."""
