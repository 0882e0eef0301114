"""Pieces shared by the case builders: frequency bins, random phasors, modal gains, parameters."""
import math

import numpy as np

from .._checks import real
from ..errors import StcError


def bins(f_lo, f_hi, n_log, dense):
    """Frequency bin edges (Hz): log-spaced over [f_lo, f_hi] plus linear ones over dense ranges."""
    edges = [np.geomspace(f_lo, f_hi, n_log + 1)]
    for a, b, n in dense:
        a, b = max(a, f_lo), min(b, f_hi)
        if b > a and n > 0:
            edges.append(np.linspace(a, b, n + 1))
    e = np.unique(np.concatenate(edges))
    keep = np.concatenate([[True], np.diff(e) > 1e-9 * e[1:]])     # chosen: merge edges equal to round-off
    return e[keep]


def components(rng, edges):
    """One frequency per bin, uniform within it (no two sums share a period); returns f, df (Hz)."""
    lo, hi = edges[:-1], edges[1:]
    return lo + rng.random(len(lo)) * (hi - lo), hi - lo


def phasors(rng, n):
    return np.exp(1j * rng.uniform(0.0, 2.0 * math.pi, n))


def sdof(f, fn, zeta):
    """Dynamic amplification 1 / (1 - r^2 + 2 i zeta r) of a mode for forcing e^{i w t}."""
    r = np.asarray(f) / fn
    return 1.0 / (1.0 - r * r + 2j * zeta * r)


def merge_params(defaults, overrides, case):
    bad = sorted(set(overrides) - set(defaults))
    if bad:
        raise StcError(f"{case}: unknown parameter(s) {', '.join(bad)}; parameters: {', '.join(defaults)}")
    p = dict(defaults)
    for k, v in overrides.items():
        if isinstance(defaults[k], (bool, str, tuple)):
            p[k] = v
            continue
        p[k] = real(k, v, where=f"{case}: parameter ")
    return p


def positive(p, case, *names):
    for k in names:
        if not p[k] > 0:
            raise StcError(f"{case}: parameter {k} must be > 0, got {p[k]!r}")


def count(p, case, *names):
    for k in names:
        if not (p[k] == int(p[k]) and p[k] >= 1):
            raise StcError(f"{case}: parameter {k} must be a positive integer, got {p[k]!r}")
        p[k] = int(p[k])


def zeros(want, n, npt):
    return {k: np.zeros((n, npt, 3, 3) if k.startswith("orient") else (n, npt, 3)) for k in want}
