"""Optimal TMD(I) tuning for the first mode of a structure (paper Section 4.2, Eqs. 27-29).

Given the first mode of the structure (natural frequency f1, damping ratio zeta1, generalized
mass M) and the device (mass ratio mu, inertance ratio beta, mode-shape value phi = phi1(chi)
at the inerter terminal T), find the frequency ratio nu and damping ratio xi_d that minimise
the area under |H|^2 of the normalised tower-top displacement FRF, and turn them into the
stiffness k and damping c of a deck.

Optimisers
----------
* ``method="exact"`` (default): A(inf) from the Lyapunov equation, with its exact gradient from
  the adjoint equation A^T Q + Q A + c^T c = 0 (dJ/dp = 2 pi tr(Q dA/dp P)), minimised by
  L-BFGS-B inside the bounds after a coarse scan for the start.  A few milliseconds.
* ``method="pattern"``: the paper's method: A(g_c) by quadrature, a gradient-free pattern search
  that evaluates an n x n grid over the search box, recentres a box +-keep grid steps wide on the
  best point and repeats until the best objective changes by less than ``rtol`` (1e-2 in the
  paper) relative between successive iterations.  The defaults n = 21, keep = 1 shrink the box
  tenfold per iteration (steps 0.1, 0.01, 0.001 from the paper's [0, 2] x [0, 2]); with rtol = 1e-2
  they stop after three iterations, like Fig. 11, and give Table 2 to its printed digits.  The
  objective is flat in xi_d near the optimum, so rtol = 1e-2 on the objective alone does not pin
  xi_d with a coarser refinement; ask for a smaller rtol for more digits.

Both report an optimum on a search bound (``result.on_bound``, with a StcWarning) instead of
returning it silently.  With a mode shape, `tune_location` also optimises the inerter location
chi.  `responses` gives the FRFs of the tower-top displacement, the device stroke and the
inerter force (the paper's trade-off between performance and inerter force).

The pieces: tuning_frf (Eqs. 27-28: ratios, FRFs, state space), tuning_h2 (the exact objective
and its start point), tuning_quad (Eq. 29 by quadrature), tuning_pattern (the pattern search),
tuning_deck (a tuning written into an StC deck); this module tunes and re-exports them.
"""
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..errors import StcError, StcWarning
from .._checks import real as _real
from .tuning_deck import deck_from_tuning, deck_values
from .tuning_frf import check_ratios, dimensional, frf, natural_g_max, ratios, responses, state_space
from .tuning_h2 import h2, minimise_exact, objective, objective_grid, on_bound_names, stable
from .tuning_pattern import PatternSearchResult, pattern_search
from .tuning_quad import G_CUT, objective_quad, quadrature_check

__all__ = [
    "BOUNDS", "G_CUT", "TuningResult", "PatternSearchResult", "ratios", "dimensional", "frf",
    "responses", "state_space", "objective", "objective_grid", "objective_quad",
    "quadrature_check", "pattern_search", "tune", "tune_location", "deck_from_tuning", "deck_values",
]

BOUNDS = ((0.0, 2.0), (0.0, 2.0))   # the paper's search box for (nu, xi_d), Section 4.2


def _check_bounds(bounds):
    try:
        (a, b), (c, d) = bounds
    except (TypeError, ValueError):
        raise StcError(f"bounds must be ((nu_min, nu_max), (xi_min, xi_max)), got {bounds!r}",
                       field="bounds") from None
    out = []
    for name, lo, hi in (("nu", a, b), ("xi_d", c, d)):
        lo = _real(f"{name} lower bound", lo, lo=0.0)
        hi = _real(f"{name} upper bound", hi, lo=0.0)
        if hi <= lo:
            raise StcError(f"{name} bounds must have lower < upper, got ({lo:g}, {hi:g})",
                           field="bounds")
        out.append((lo, hi))
    return tuple(out)


# ----------------------------------------------------------------------------- tuning
@dataclass
class TuningResult:
    """An optimal tuning.  Ratios (Eq. 28): mu, beta, phi (= phi1(chi)), zeta1, nu, xi_d;
    objective: A(inf) (exact) or A(g_c) (pattern) of Eq. 29 over g = w / w1; method;
    on_bound: names of the bounds the optimum sits on (e.g. ("nu upper",)), empty when interior;
    converged; n_eval; elapsed (s).  With mass and f1: m, b (kg), k (N/m), c (N s/m).
    With a mode shape: chi (height of T) and span (top - chi), in the mode shape's units.
    peaks: maxima over g of |H|, |stroke| and |inerter force| (see `responses`); h2_stroke:
    int_0^inf |stroke|^2 dg.  search: the PatternSearchResult (pattern method);
    quad_check: `quadrature_check` at the optimum (pattern method)."""
    mu: float
    beta: float
    phi: float
    zeta1: float
    nu: float
    xi_d: float
    objective: float
    method: str
    on_bound: tuple = ()
    converged: bool = True
    n_eval: int = 0
    elapsed: float = 0.0
    mass: float = None
    f1: float = None
    m: float = None
    b: float = None
    k: float = None
    c: float = None
    chi: float = None
    span: float = None
    peaks: dict = field(default_factory=dict)
    h2_stroke: float = None
    search: object = field(default=None, repr=False)
    quad_check: dict = field(default=None, repr=False)

    def responses(self, g):
        """FRFs at the optimum (see the module function `responses`)."""
        return responses(g, self.nu, self.xi_d, mu=self.mu, beta=self.beta, phi=self.phi,
                         zeta1=self.zeta1)

    def as_dict(self):
        """JSON-ready summary (floats, strings, lists; None where not known)."""
        keys = ("mu", "beta", "phi", "zeta1", "nu", "xi_d", "k", "c", "m", "b", "mass", "f1",
                "objective", "method", "converged", "n_eval", "elapsed", "chi", "span", "h2_stroke")
        out = {key: getattr(self, key) for key in keys}
        out["on_bound"] = list(self.on_bound)
        out["peaks"] = dict(self.peaks)
        if self.quad_check is not None:
            out["quad_check"] = dict(self.quad_check)
        return out


def _peaks(nu, xi_d, mu, beta, phi, zeta1):
    """Maxima over g of |H|, |stroke| and |inerter force|: a coarse grid, then a fine one
    around each coarse maximum."""
    # chosen: past every resonance (1.5 x the highest, at least g = 3), 3001 nodes, then 401 nodes
    # over +-2 coarse steps: the peaks to ~1e-7 relative
    gmax = max(3.0, 1.5 * natural_g_max(np.array([nu]), mu, beta, phi))
    g = np.linspace(0.0, gmax, 3001)
    r = responses(g, nu, xi_d, mu=mu, beta=beta, phi=phi, zeta1=zeta1)
    out, step = {}, g[1] - g[0]
    for key in ("displacement", "stroke", "inerter_force"):
        i = int(np.argmax(np.abs(r[key])))
        gf = np.linspace(max(g[i] - 2 * step, 0.0), g[i] + 2 * step, 401)
        mag = np.abs(responses(gf, nu, xi_d, mu=mu, beta=beta, phi=phi, zeta1=zeta1)[key])
        k = int(np.argmax(mag))
        out[key], out[f"{key}_g"] = float(mag[k]), float(gf[k])
    return out


def _details(res):
    """Fill res.peaks and res.h2_stroke (the trade-off between performance and inerter force)."""
    args = (res.nu, res.xi_d, res.mu, res.beta, res.phi, res.zeta1)
    if res.nu > 0:
        res.peaks = _peaks(*args)
    if stable(*args):
        a, b, c = state_space(res.nu, res.xi_d, mu=res.mu, beta=res.beta, phi=res.phi, zeta1=res.zeta1)
        res.h2_stroke = h2(a, b, c[1:2])[0]


def tune(*, mu, beta, phi=1.0, zeta1=0.01, method="exact", bounds=BOUNDS, rtol=None,
         mass=None, f1=None, g_cut=G_CUT, dg=None, n_grid=21, keep=1, warn=True, details=True,
         x0=None):
    """Optimal nu and xi_d of a TMD(I) for the first mode (Eq. 29), and k, c if mass and f1 given.

    mu, beta: mass and inertance ratios (Eq. 28, >= 0, not both zero); phi: phi1(chi) in [-1, 1]
    (irrelevant when beta = 0); zeta1: damping ratio of the structure; method: "exact"
    (Lyapunov + L-BFGS-B, default) or "pattern" (the paper's quadrature + pattern search);
    bounds: search box ((nu_min, nu_max), (xi_min, xi_max)), the paper's [0, 2] x [0, 2] by default;
    rtol: relative tolerance (pattern: change of the objective between iterations, default the
    paper's 1e-2; exact: the optimiser's ftol, default 1e-13); mass: generalized mass M (kg);
    f1: natural frequency (Hz); g_cut, dg: quadrature of the pattern method (see
    `objective_quad`); n_grid, keep: pattern grid size and box half-width in grid steps.
    An optimum on a bound is listed in ``on_bound`` and warned about (StcWarning) when warn.
    details: also compute ``peaks`` and ``h2_stroke`` (the performance / inerter-force trade-off).
    x0: (nu, xi_d) start of the exact optimiser instead of its coarse scan of the box (a warm
    start, e.g. from a neighbouring tuning).
    """
    t0 = time.perf_counter()
    mu, beta, phi, zeta1 = check_ratios(mu, beta, phi, zeta1)
    bounds = _check_bounds(bounds)
    if mass is not None:
        mass = _real("mass", mass, lo=0.0, lo_open=True)
    if f1 is not None:
        f1 = _real("f1", f1, lo=0.0, lo_open=True)
    kw = dict(mu=mu, beta=beta, phi=phi, zeta1=zeta1)
    search, qcheck, converged = None, None, True
    if method == "exact":
        ftol = 1e-13 if rtol is None else _real("rtol", rtol, lo=0.0, lo_open=True)   # chosen: near round-off
        x, value, n_eval, converged = minimise_exact(bounds, ftol=ftol, x0=x0, **kw)
        on_bound = on_bound_names(x, bounds, 1e-7)        # chosen: within round-off of the optimiser
    elif method == "pattern":
        rtol = 1e-2 if rtol is None else _real("rtol", rtol, lo=0.0, lo_open=True)

        def fun(nu_, xi_):
            return objective_quad(nu_, xi_, g_cut=g_cut, dg=dg, **kw)

        search = pattern_search(fun, bounds, n=n_grid, keep=keep, rtol=rtol)
        if not np.isfinite(search.fun):
            raise StcError(f"the objective is infinite over the whole search box (mu={mu:g}, "
                           f"beta={beta:g}, phi={phi:g}, zeta1={zeta1:g}): a mode stays undamped",
                           field="zeta1")
        x, value, n_eval, converged = search.x, search.fun, search.n_eval, search.converged
        on_bound = tuple(f"{name} {side}" for name, side in zip(("nu", "xi_d"), search.at_bound) if side)
        qcheck = quadrature_check(x[0], x[1], g_cut=g_cut, dg=dg, **kw)
    else:
        raise StcError(f"method must be 'exact' or 'pattern', got {method!r}", field="method")
    nu, xi_d = float(x[0]), float(x[1])
    out = TuningResult(mu=mu, beta=beta, phi=phi, zeta1=zeta1, nu=nu, xi_d=xi_d, objective=value,
                       method=method, on_bound=on_bound, converged=converged, n_eval=n_eval,
                       mass=mass, f1=f1, search=search, quad_check=qcheck)
    if mass is not None and f1 is not None:
        d = dimensional(nu, xi_d, mu=mu, beta=beta, mass=mass, f1=f1)
        out.m, out.b, out.k, out.c = d["m"], d["b"], d["k"], d["c"]
    if details:
        _details(out)
    out.elapsed = time.perf_counter() - t0
    if warn and on_bound:
        warnings.warn(f"optimum on the search bound ({', '.join(on_bound)}): nu = {nu:.6g}, "
                      f"xi_d = {xi_d:.6g}, bounds {bounds}; the true optimum may lie outside",
                      StcWarning, stacklevel=2)
    # chosen: 1e-4 relative, well below the paper's 1e-2 stopping tolerance
    if warn and qcheck is not None and max(qcheck["rel_change_cut"], qcheck["rel_change_grid"]) > 1e-4:
        warnings.warn(f"the quadrature of Eq. 29 is not converged at the optimum (relative change "
                      f"{qcheck['rel_change_cut']:.2g} doubling g_cut, {qcheck['rel_change_grid']:.2g} "
                      f"halving dg); pass a larger g_cut or a smaller dg, or use method='exact'",
                      StcWarning, stacklevel=2)
    if warn and not converged:
        warnings.warn(f"{method} tuning did not converge (mu={mu:g}, beta={beta:g}, phi={phi:g})",
                      StcWarning, stacklevel=2)
    return out


def tune_location(*, mu, beta, mode_shape, zeta1=0.01, chi_bounds=None, n_scan=21, xtol=1e-4,
                  warn=True, **kwargs):
    """Optimal inerter location chi together with nu and xi_d (exact objective by default).

    mode_shape: a `stc_tmdi.modeshape.ModeShape` (callable on heights, with ``base``, ``top``);
    chi_bounds: (lo, hi) heights of T allowed (default the whole shape, (base, top]);
    n_scan: heights scanned before a bounded scalar refinement to xtol (relative to the range;
    chosen defaults: 21 heights, 1e-4);
    other keyword arguments go to `tune` (method, bounds, mass, f1, ...).
    Returns the TuningResult at the best chi, with ``chi``, ``span`` (= top - chi) and
    "chi lower"/"chi upper" in ``on_bound`` when the best location is an end of chi_bounds.
    """
    from scipy.optimize import minimize_scalar
    t0 = time.perf_counter()
    base, top = float(mode_shape.base), float(mode_shape.top)
    lo, hi = (base, top) if chi_bounds is None else (float(chi_bounds[0]), float(chi_bounds[1]))
    if not (base <= lo < hi <= top):
        raise StcError(f"chi bounds ({lo:g}, {hi:g}) must satisfy {base:g} <= lo < hi <= {top:g} "
                       f"(the mode shape's range)", field="chi")
    kwargs.setdefault("method", "exact")
    if beta == 0:
        raise StcError("beta = 0: a TMD has no inerter, so there is no location chi to optimise",
                       field="beta")
    cache, warm = {}, {}

    def j(chi):
        chi = float(np.clip(chi, lo, hi))
        if chi not in cache:
            phi = float(mode_shape(chi))
            if abs(phi) > 1.0 + 1e-6:                   # chosen: round-off of a tabulated shape
                raise StcError(f"mode shape {phi:.6g} at chi = {chi:g} is outside [-1, 1]: the "
                               f"shape must be normalised to 1 at the top and peak there",
                               field="phi")
            phi = float(np.clip(phi, -1.0, 1.0))
            start = warm.get("x0") if kwargs["method"] == "exact" else None
            cache[chi] = tune(mu=mu, beta=beta, phi=phi, zeta1=zeta1, warn=False, details=False,
                              x0=start, **kwargs)
            warm["x0"] = (cache[chi].nu, cache[chi].xi_d)     # warm start for the next height
        return cache[chi].objective

    chis = np.linspace(lo, hi, int(n_scan))
    vals = np.array([j(z) for z in chis])
    i = int(np.argmin(vals))
    a, b = chis[max(i - 1, 0)], chis[min(i + 1, len(chis) - 1)]
    if b > a:
        res = minimize_scalar(j, bounds=(a, b), method="bounded",
                              options=dict(xatol=xtol * (hi - lo)))
        cands = [float(np.clip(res.x, lo, hi)), float(chis[i])]
    else:
        cands = [float(chis[i])]
    chi = min(cands, key=j)
    best = cache[float(np.clip(chi, lo, hi))]
    best.chi, best.span = chi, top - chi
    best.n_eval = sum(r.n_eval for r in cache.values())
    _details(best)
    best.elapsed = time.perf_counter() - t0
    tol = 10 * xtol * (hi - lo)              # chosen: ten times the refinement's tolerance
    extra = ("chi lower",) if chi <= lo + tol else ("chi upper",) if chi >= hi - tol else ()
    best.on_bound = tuple(best.on_bound) + extra
    if warn and best.on_bound:
        warnings.warn(f"optimum on the search bound ({', '.join(best.on_bound)}): chi = {chi:.6g} "
                      f"in [{lo:g}, {hi:g}], nu = {best.nu:.6g}, xi_d = {best.xi_d:.6g}",
                      StcWarning, stacklevel=2)
    return best
