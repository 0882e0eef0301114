"""Modal loads of the paper's two DLCs (Appendix B, Table B.1) on a tower ``ModalStructure``.

Simplifications, chosen so that a 700 s run costs milliseconds and every load is a linear
filter of a seeded Gaussian process:

* wind: one rotor-averaged turbulence per direction, Kaimal (Eq. B.1, sigma_u of the NTM or ETM)
  times the rotor-disc admittance 1 / (1 + (2 f sqrt(A) / U)^(4/3))^2 (the spatial averaging of
  the eddies smaller than the rotor), acting at the tower top (the hub's 4 m offset and the
  tilt are ignored);
* producing power (DLC 1.2): the thrust fluctuation rho A C_T U u' (fore-aft); the torque
  fluctuation g (P / Omega) u' / U reacting on the tower top (side-side, through the modes'
  slope at the top) with g = ``torque_gain`` = 0 by default: 10.59 m/s is the IEA 15 MW's rated
  wind speed, where the controller holds the generator torque at rated and pitches (g = 2 below
  rated); a side force rho A_side U v' of the lateral turbulence on the spinning
  rotor (A_side = ``side_area_op``, an equivalent area: the in-plane loads of a yawed rotor), and the aerodynamic damping of the thrust, c_a = rho A C_T U / 2 (N s/m) on
  the fore-aft motion of the top: the quasi-steady dT/dU at fixed pitch and speed, halved for
  the rotor's induction lag and the speed's change with tip-speed ratio (the full rho A C_T U
  would give 17 % of critical on FA1, above the 5-10 % reported for 15 MW rotors);
* parked (DLC 6.1): drag fluctuations rho (C_D A) U u' fore-aft and rho (C_D A)_y U v' side-side
  (the feathered blades show their flat side to lateral wind), no aerodynamic damping;
* waves: JONSWAP (Eqs. B.2-B.4) elevation, linear (Airy) kinematics, Morison inertia force
  rho C_M (pi D^2 / 4) du/dt on the monopile from the mudline to MSL, projected on each mode's
  shape (drag and diffraction neglected: kD < 0.3 and KC < 6 for these seas), aligned with the
  wind; side-side sees ``wave_ss`` times an independent sea of the same spectrum (spreading).
"""
import math

import numpy as np

from ..errors import StcError
from ..signals.spectra import jonswap, kaimal, wavenumber

# Table B.1 (u_hub m/s, turbulence model, Hs m, Tp s, gamma) and the turbine's state
DLCS = {
    "1.2": dict(u_hub=10.59, turb="ntm", hs=0.75, tp=10.5, gamma=1.0, operating=True),
    "6.1": dict(u_hub=40.55, turb="etm", hs=9.25, tp=15.79, gamma=1.708, operating=False),
}
# the IEA 15 MW's rotor and site (Gaertner et al. 2020; TipRad of the ElastoDyn deck)
TURBINE = dict(rotor_radius=120.97, ct=0.8, rated_power=15.0e6, rotor_rpm=7.56, rho_air=1.225,
               drag_area_fa=800.0, drag_area_ss=1200.0, side_area_op=600.0, torque_gain=0.0, pile_diameter=10.0, cm=2.0, rho_water=1025.0,
               wave_ss=0.3, f_max=2.5)


def dlc(name):
    """The parameters of DLC ``name`` ("1.2" or "6.1")."""
    key = str(name)
    if key not in DLCS:
        raise StcError(f"DLC {name!r}; expected one of {', '.join(DLCS)}", field="dlc")
    return dict(DLCS[key])


def _gauss(rng, f, spectrum):
    """Complex amplitudes of a one-sided spectrum on the FFT grid f (random phases)."""
    df = f[1] - f[0]
    amp = np.sqrt(2.0 * spectrum * df)
    return amp * np.exp(2j * np.pi * rng.random(len(f)))


def _to_time(coef, n):
    """sum_k Re(coef_k exp(2 pi i f_k t)) at the n samples (inverse real FFT)."""
    return np.fft.irfft(coef, n) * n / 2.0


def _wave_transfer(structure, f, depth, p):
    """Modal force per metre of elevation (n_modes, n_f), Morison inertia on the monopile."""
    prof = structure.profile
    if prof is None:
        return np.zeros((structure.n_modes, len(f)))
    z = np.asarray(prof["z"])
    wet = (z >= -depth) & (z <= 0.0)
    if wet.sum() < 2:
        return np.zeros((structure.n_modes, len(f)))
    zw, shapes = z[wet], prof["disp"][:, wet]
    k = wavenumber(f, depth)
    w = 2 * np.pi * f
    # d(du/dt)/d(elevation): w^2 cosh(k (z + d)) / sinh(k d), in the ratio form that never overflows
    kin = w[:, None] ** 2 * np.exp(k[:, None] * (zw[None, :])) * (1 + np.exp(-2 * k[:, None] * (zw + depth))) \
        / (1 - np.exp(-2 * k[:, None] * depth))
    per_m = p["rho_water"] * p["cm"] * math.pi * p["pile_diameter"] ** 2 / 4
    return per_m * np.trapezoid(kin[None, :, :] * shapes[:, None, :], zw, axis=2)


def dlc_loads(structure, name, t, *, seed=0, **overrides):
    """Modal forces (n_t, n_modes) (N) of DLC ``name`` on ``structure`` at the samples t, and the
    extra (aerodynamic) damping ratios (n_modes,).

    The structure's fore-aft modes are those along global x, side-side along y; the point "top"
    is where the rotor loads act; waves need its ``profile`` (a structure from files).  Seeded:
    the same seed gives the same loads.  ``overrides`` replace DLC or TURBINE values.
    """
    p = {**TURBINE, **dlc(name)}
    for key, v in overrides.items():
        if key not in p:
            raise StcError(f"unknown load parameter {key!r}; known: {', '.join(sorted(p))}", field=key)
        p[key] = v
    t = np.asarray(t, dtype=float)
    n, dt = len(t), (t[-1] - t[0]) / (len(t) - 1)
    f = np.fft.rfftfreq(n, dt)
    f[0] = f[1] * 1e-3                                 # the mean is not a fluctuation: zeroed below
    on = (f > 0) & (f <= p["f_max"])
    rng = np.random.default_rng(seed)
    area = math.pi * p["rotor_radius"] ** 2
    u = p["u_hub"]
    admit = 1.0 / (1.0 + (2 * f * math.sqrt(area) / u) ** (4.0 / 3.0)) ** 2
    ux = _gauss(rng, f, kaimal(f, u_hub=u, comp="x", turb=p["turb"]) * admit) * on
    uy = _gauss(rng, f, kaimal(f, u_hub=u, comp="y", turb=p["turb"]) * admit) * on
    eta = _gauss(rng, f, jonswap(f, hs=p["hs"], tp=p["tp"], gamma=p["gamma"])) * on
    eta_ss = _gauss(rng, f, jonswap(f, hs=p["hs"], tp=p["tp"], gamma=p["gamma"])) * on * p["wave_ss"]
    top = structure.shapes["top"]
    d = structure.direction
    fa, ss = np.abs(d[:, 0]) > 0.5, np.abs(d[:, 1]) > 0.5
    slope = np.zeros(structure.n_modes)
    if structure.profile is not None:
        slope = structure.profile["slope"][:, -1]
    forces = np.zeros((structure.n_modes, len(f)), dtype=complex)
    extra = np.zeros(structure.n_modes)
    rho = p["rho_air"]
    if p["operating"]:
        forces += np.outer(fa * top, rho * area * p["ct"] * u * ux)
        torque = p["rated_power"] / (p["rotor_rpm"] * 2 * math.pi / 60)
        forces += np.outer(ss * slope, p["torque_gain"] * torque * ux / u)
        forces += np.outer(ss * top, rho * p["side_area_op"] * u * uy)
        c_aero = 0.5 * rho * area * p["ct"] * u
        extra = fa * c_aero * top ** 2 / (2 * structure.mass * structure.omega)
    else:
        forces += np.outer(fa * top, rho * p["drag_area_fa"] * u * ux)
        forces += np.outer(ss * top, rho * p["drag_area_ss"] * u * uy)
    depth = -structure.heights.get("base", 0.0)
    if depth > 0:
        tw = _wave_transfer(structure, f, depth, p)
        forces += fa[:, None] * tw * eta + ss[:, None] * tw * eta_ss
    forces[:, 0] = 0.0
    return np.stack([_to_time(c, n) for c in forces], axis=1), extra
