"""The paper's optimiser (Section 4.2): a gradient-free grid pattern search with iterative
refinement of the search box."""
from dataclasses import dataclass, field

import numpy as np

from ..errors import StcError


@dataclass
class PatternSearchResult:
    """x (best point), fun (its value), n_iter, n_eval, converged, at_bound (per coordinate:
    "lower", "upper" or "") and history: one dict per iteration with ``box``, ``grids``
    (the two 1-D grids), ``values`` (n x n) and ``best`` (x, fun)."""
    x: np.ndarray
    fun: float
    n_iter: int
    n_eval: int
    converged: bool
    at_bound: tuple
    history: list = field(default_factory=list, repr=False)


def pattern_search(fun, bounds, *, n=21, keep=1, rtol=1e-2, max_iter=40, min_iter=2):
    """Gradient-free grid pattern search with iterative refinement of the search box (Sec. 4.2).

    fun(X, Y) -> values, vectorised over two broadcastable arrays; bounds ((lo, hi), (lo, hi));
    each iteration evaluates an n x n grid over the box, recentres a box +-keep grid steps wide on
    the best point (shifted to stay inside the bounds) and stops when the best value changes by
    less than rtol relative between successive iterations (after at least min_iter iterations).
    Defaults: rtol = 1e-2 and n = 21 over the [0, 2] box (steps 0.1): paper Sec. 4.2 and Fig. 11;
    keep = 1, max_iter = 40 and min_iter = 2 chosen (a tenfold shrink per iteration; a bound on a
    search that does not converge; one comparison of successive iterations at least).
    """
    (x0, x1), (y0, y1) = bounds
    n, keep = int(n), int(keep)
    if n < 3 or keep < 1 or 2 * keep >= n - 1:
        raise StcError(f"pattern search needs n >= 3 and 1 <= keep < (n-1)/2, got n={n}, keep={keep}")
    lo, hi = np.array([x0, y0], float), np.array([x1, y1], float)
    box_lo, box_hi = lo.copy(), hi.copy()
    history, prev, n_eval, converged = [], None, 0, False
    for it in range(1, int(max_iter) + 1):
        gx, gy = np.linspace(box_lo[0], box_hi[0], n), np.linspace(box_lo[1], box_hi[1], n)
        vals = np.asarray(fun(gx[:, None], gy[None, :]), float)
        n_eval += vals.size
        vals = np.where(np.isfinite(vals), vals, np.inf)
        i, j = np.unravel_index(np.argmin(vals), vals.shape)
        if prev is None or vals[i, j] <= prev:
            best, x = float(vals[i, j]), np.array([gx[i], gy[j]])
        # else: a box shifted off its centre missed the incumbent; keep it (monotone descent)
        history.append(dict(box=(tuple(box_lo), tuple(box_hi)), grids=(gx, gy), values=vals,
                            best=(x.copy(), best)))
        if prev is not None and it >= min_iter and abs(best - prev) <= rtol * abs(best):
            converged = True
            break
        prev = best
        step = (box_hi - box_lo) / (n - 1)
        half = keep * step
        box_lo, box_hi = x - half, x + half
        shift = np.maximum(lo - box_lo, 0.0) - np.maximum(box_hi - hi, 0.0)
        box_lo, box_hi = np.maximum(box_lo + shift, lo), np.minimum(box_hi + shift, hi)
    at = tuple("lower" if x[k] <= lo[k] else "upper" if x[k] >= hi[k] else "" for k in range(2))
    return PatternSearchResult(x=x, fun=best, n_iter=len(history), n_eval=n_eval,
                               converged=converged, at_bound=at, history=history)
