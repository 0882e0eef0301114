"""Spectra of the paper's Appendix B (Kaimal B.1, JONSWAP B.2-B.4) and the linear-wave dispersion."""
import math

import numpy as np

from ..constants import G

# Eq. B.1: component -> (integral length scale (m), sigma_k / sigma_u); the lengths are IEC
# 61400-1's 8.1, 2.7 and 0.66 Lambda_1 with Lambda_1 = 42 m.
KAIMAL_LENGTH = {"x": (340.2, 1.0), "y": (113.4, 0.8), "z": (27.72, 0.5)}


def kaimal_sigma_u(u_hub, turb="ntm"):
    """Standard deviation sigma_u (m/s) of the fore-aft turbulence at hub height (paper, below Eq. B.1).

    ``turb`` "ntm": 0.096 (0.75 U + 5.6 m/s), the normal turbulence model with low turbulence
    characteristics; "etm": 0.11 U, the extreme turbulence model (both per IEC 61400-1).
    """
    return 0.096 * (0.75 * u_hub + 5.6) if turb == "ntm" else 0.11 * u_hub


def jonswap(f, *, hs, tp, gamma=None):
    """One-sided JONSWAP spectrum S_w(f) (m^2/Hz) of the paper, Eqs. B.2-B.4; f in Hz (> 0)."""
    f = np.asarray(f, dtype=float)
    fp = 1.0 / tp
    if gamma is None:  # Eq. B.3 (DNV-RP-C205's peak enhancement factor)
        x = tp / math.sqrt(hs)
        gamma = 5.0 if x <= 3.6 else (math.exp(5.75 - 1.15 * x) if x <= 5.0 else 1.0)
    sigma = np.where(f <= fp, 0.07, 0.09)
    a = np.exp(-(f - fp) ** 2 / (2.0 * sigma ** 2 * fp ** 2))           # Eq. B.4
    return (5.0 / 16.0 * hs ** 2 * fp ** 4 / f ** 5 * np.exp(-1.25 * (fp / f) ** 4)
            * (1.0 - 0.287 * math.log(gamma)) * gamma ** a)              # Eq. B.2


def kaimal(f, *, u_hub, comp="x", turb="ntm"):
    """One-sided Kaimal spectrum S_k(f) ((m/s)^2/Hz) of the paper, Eq. B.1, of component x, y or z."""
    f = np.asarray(f, dtype=float)
    sigma_u = kaimal_sigma_u(u_hub, turb)
    length, ratio = KAIMAL_LENGTH[comp]
    lu = length / u_hub
    return 4.0 * (ratio * sigma_u) ** 2 * lu / (1.0 + 6.0 * f * lu) ** (5.0 / 3.0)  # Eq. B.1


def wavenumber(f, depth, g=G):
    """Linear-wave number k (rad/m) of frequency f (Hz) in water of ``depth`` (m): w^2 = g k tanh(k d)."""
    w2 = (2.0 * math.pi * np.asarray(f, dtype=float)) ** 2
    k = w2 / g / np.sqrt(np.tanh(w2 * depth / g))      # Eckart's approximation, then Newton
    for _ in range(4):                  # chosen: from Eckart, Newton is at round-off after 3 steps (one spare)
        th = np.tanh(k * depth)
        k = k - (g * k * th - w2) / (g * th + g * k * depth * (1.0 - th * th))
    return k
