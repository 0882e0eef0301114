"""The exact H2 objective of the tuning, int_0^inf |H(g)|^2 dg, from the Lyapunov equation, and
its gradient-based minimiser (tune(method="exact")).

Objective: which integral, in which variable
-------------------------------------------
Everything here integrates over the *normalised* frequency g (dimensionless)::

    A(g_c) = int_0^{g_c} |H(g)|^2 dg                         (Eq. 29, the paper's cut-off form)
    A(inf) = int_0^inf |H(g)|^2 dg = pi * c P c^T              (exact, this module's default)

where P solves the Lyapunov equation A P + P A^T + B B^T = 0 and c = (1, 0, 0, 0) picks u.  The
second equality holds because H(-g) = conj(H(g)) (a real system), so the integral over
positive frequencies is half of int_{-inf}^{inf} |H|^2 dg = 2 pi ||H||_2^2 with
||H||_2^2 = c P c^T (Parseval, in the time tau).  In dimensional frequency
int_0^{w_c} |H|^2 dw = w1 * A(w_c / w1): the same minimiser, the value scaled by w1.
|H| ~ (mu+beta) / (det Mn g^2) for g >> 1, so A(inf) - A(g_c) ~ 1 / (3 g_c^3): about 4e-5
(2e-6 relative) for the default g_c = 20.  `quadrature_check` documents, at any point, that
doubling the cut-off and halving the grid step no longer change A(g_c), and compares A(g_c)
plus the analytic tail with the exact A(inf).
"""
import numpy as np

from ..errors import StcError
from .tuning_frf import check_ratios, matrices, state_space

NU_MIN = 1e-6                       # chosen: nu = 0 leaves the device unrestrained (A singular)


def h2(a, b, c, grad_mats=()):
    """pi * c P c^T (= int_0^inf |G(g)|^2 dg) and, for each dA/dp given, its derivative."""
    from scipy.linalg import solve_continuous_lyapunov
    p = solve_continuous_lyapunov(a, -b @ b.T)                      # A P + P A^T + B B^T = 0
    j = np.pi * float((c @ p @ c.T)[0, 0])
    if not grad_mats:
        return j, ()
    q = solve_continuous_lyapunov(a.T, -c.T @ c)                    # adjoint: A^T Q + Q A + c^T c = 0
    return j, tuple(2.0 * np.pi * float(np.trace(q @ da @ p)) for da in grad_mats)


def stable(nu, xi_d, mu, beta, phi, zeta1):
    """Asymptotic stability (Routh-Hurwitz with a small margin; see `_state_batch`)."""
    return bool(_state_batch(nu, xi_d, mu, beta, phi, zeta1)[2][0])


def objective(nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01, gradient=False):
    """Exact objective int_0^inf |H(g)|^2 dg (g = w / w1) from the Lyapunov equation.

    This is Eq. 29 with the cut-off taken to infinity, in the normalised frequency (the
    integral in w is w1 times it).  Returns a float, or (value, (dJ/dnu, dJ/dxi_d)) with
    ``gradient=True``; inf when the system is not asymptotically stable (nu = 0, or no damping).
    """
    mu, beta, phi, zeta1 = check_ratios(mu, beta, phi, zeta1)
    nu, xi_d = float(nu), float(xi_d)
    a, b, c = state_space(nu, xi_d, mu=mu, beta=beta, phi=phi, zeta1=zeta1)
    if not stable(nu, xi_d, mu, beta, phi, zeta1):
        return (np.inf, (np.nan, np.nan)) if gradient else np.inf
    if not gradient:
        return h2(a, b, c[:1])[0]
    mn, _, _ = matrices(nu, xi_d, mu, beta, phi, zeta1)
    mi, s = np.linalg.inv(mn), mu + beta
    e = np.array([[1.0, -1.0], [-1.0, 1.0]])

    def da(dk, dc):                                                  # dA for dKn = dk E, dCn = dc E
        out = np.zeros((4, 4))
        out[2:, :2], out[2:, 2:] = -mi @ (dk * e), -mi @ (dc * e)
        return out

    j, grad = h2(a, b, c[:1], (da(2 * nu * s, 2 * xi_d * s), da(0.0, 2 * nu * s)))
    return j, grad


def _state_batch(nu, xi_d, mu, beta, phi, zeta1):
    """Stacked A (n,4,4) and B (n,4) for arrays of nu, xi_d."""
    nu, xi_d = (v.ravel() for v in np.broadcast_arrays(np.asarray(nu, float), np.asarray(xi_d, float)))
    s = mu + beta
    kap, gam = nu ** 2 * s, 2.0 * nu * xi_d * s
    mi = np.linalg.inv(np.array([[1.0 + beta * phi ** 2, -beta * phi], [-beta * phi, s]]))
    n = nu.size
    kn = np.empty((n, 2, 2))
    kn[:, 0, 0], kn[:, 0, 1], kn[:, 1, 0], kn[:, 1, 1] = 1.0 + kap, -kap, -kap, kap
    cn = np.empty((n, 2, 2))
    cn[:, 0, 0], cn[:, 0, 1], cn[:, 1, 0], cn[:, 1, 1] = 2.0 * zeta1 + gam, -gam, -gam, gam
    a = np.zeros((n, 4, 4))
    a[:, :2, 2:] = np.eye(2)
    a[:, 2:, :2], a[:, 2:, 2:] = -mi @ kn, -mi @ cn
    b = np.zeros((n, 4))
    b[:, 2:] = mi @ np.array([1.0, 0.0])
    # Routh-Hurwitz on det(Mn s^2 + Cn s + Kn) = a4 s^4 + ... + a0: asymptotic stability per point
    m11, m12, m22 = 1.0 + beta * phi ** 2, -beta * phi, s
    c11, c12, c22 = 2.0 * zeta1 + gam, -gam, gam
    k11, k12, k22 = 1.0 + kap, -kap, kap
    a4 = m11 * m22 - m12 ** 2
    a3 = m11 * c22 + c11 * m22 - 2 * m12 * c12
    a2 = m11 * k22 + c11 * c22 + k11 * m22 - c12 ** 2 - 2 * m12 * k12
    a1 = c11 * k22 + k11 * c22 - 2 * c12 * k12
    a0 = k11 * k22 - k12 ** 2
    stable = ((a4 > 0) & (a3 > 0) & (a2 > 0) & (a1 > 0) & (a0 > 0)
              & (a3 * a2 * a1 > (a1 ** 2 * a4 + a3 ** 2 * a0) * (1.0 + 1e-10)))     # chosen margin: round-off
    return a, b, stable


def objective_grid(nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01):
    """`objective` for arrays of nu and xi_d at once (broadcast; same shape out).

    Solves the Lyapunov equations as one batch of Kronecker systems
    (I (x) A + A (x) I) vec P = -vec(B B^T); unstable points (nu = 0, no damping) give inf.
    """
    mu, beta, phi, zeta1 = check_ratios(mu, beta, phi, zeta1)
    shape = np.broadcast(np.asarray(nu), np.asarray(xi_d)).shape
    a, b, ok = _state_batch(nu, xi_d, mu, beta, phi, zeta1)
    out = np.full(a.shape[0], np.inf)
    if ok.any():
        aa = a[ok]
        eye = np.eye(4)
        lhs = np.einsum("ij,nkl->nikjl", eye, aa) + np.einsum("nij,kl->nikjl", aa, eye)
        lhs = lhs.reshape(-1, 16, 16)
        rhs = -np.einsum("ni,nj->nij", b[ok], b[ok]).reshape(-1, 16)
        try:
            p00 = np.linalg.solve(lhs, rhs[..., None])[:, 0, 0]
        except np.linalg.LinAlgError:                                # a marginal point: one by one
            p00 = np.full(lhs.shape[0], np.inf)
            for i in range(lhs.shape[0]):
                try:
                    p00[i] = np.linalg.solve(lhs[i], rhs[i])[0]
                except np.linalg.LinAlgError:
                    pass
        val = np.pi * p00                                            # P[0, 0]: the tower top
        out[ok] = np.where(np.isfinite(val) & (val > 0), val, np.inf)
    return out.reshape(shape)


def start_point(mu, beta, phi, zeta1, bounds, n=21):
    """Coarse exact scans of the box (n x n nodes, then n x n within +-1 node of the best):
    the start for the gradient optimiser and the length scales of its variables.  The first scan
    starts at 2 % of the nu range and 0.5 % of the xi_d range (chosen: nu = 0 and xi_d = 0 are
    unstable, the objective infinite)."""
    (a, b), (c, d) = bounds
    nus = np.linspace(max(a, 0.02 * (b - a)), b, n)
    xis = np.linspace(max(c, 0.005 * (d - c)), d, n)
    n_eval = 0
    for _ in range(2):
        vals = objective_grid(nus[:, None], xis[None, :], mu=mu, beta=beta, phi=phi, zeta1=zeta1)
        n_eval += vals.size
        if not np.isfinite(vals).any():
            raise StcError(f"the objective is infinite over the whole search box (mu={mu:g}, "
                           f"beta={beta:g}, phi={phi:g}, zeta1={zeta1:g}): a mode stays undamped",
                           field="zeta1")
        i, j = np.unravel_index(np.argmin(vals), vals.shape)
        hx, hy = nus[1] - nus[0], xis[1] - xis[0]
        x0 = np.array([nus[i], xis[j]])
        nus = np.linspace(max(x0[0] - hx, a, NU_MIN), min(x0[0] + hx, b), n)
        xis = np.linspace(max(x0[1] - hy, c), min(x0[1] + hy, d), n)
    return x0, np.array([hx, hy]), n_eval


def on_bound_names(x, bounds, tol):
    """Names ("nu lower", ...) of the bounds x = (nu, xi_d) is within tol of the box width of."""
    names = []
    for name, v, (lo, hi) in zip(("nu", "xi_d"), x, bounds):
        span = hi - lo
        if v <= lo + tol * span:
            names.append(f"{name} lower")
        elif v >= hi - tol * span:
            names.append(f"{name} upper")
    return tuple(names)


def minimise_exact(bounds, *, mu, beta, phi, zeta1, ftol=1e-13, x0=None):
    """(x = (nu, xi_d), objective, n_eval, converged) minimising `objective` inside the checked
    ``bounds`` by L-BFGS-B with its exact gradient, from ``x0`` or from `start_point`."""
    from scipy.optimize import minimize
    kw = dict(mu=mu, beta=beta, phi=phi, zeta1=zeta1)
    if x0 is None:
        x0, scale, n_eval = start_point(mu, beta, phi, zeta1, bounds)
    else:
        x0 = np.clip(np.asarray(x0, float), [max(bounds[0][0], NU_MIN), bounds[1][0]],
                     [bounds[0][1], bounds[1][1]])
        # chosen: the step of the start scan, 1/400 of the box (21 nodes, then +-1 node refined by 21)
        scale, n_eval = 0.0025 * np.array([b - a for a, b in bounds]), 0
        if not np.isfinite(objective(x0[0], x0[1], **kw)):
            x0, scale, n_eval = start_point(mu, beta, phi, zeta1, bounds)
    # optimise in variables scaled by the scan step: a well-conditioned problem for L-BFGS-B
    lb = [(max(bounds[0][0], NU_MIN), bounds[0][1]), bounds[1]]
    zb = [((lo - x0[k]) / scale[k], (hi - x0[k]) / scale[k]) for k, (lo, hi) in enumerate(lb)]

    def f(z):
        v, gr = objective(x0[0] + scale[0] * z[0], x0[1] + scale[1] * z[1], gradient=True, **kw)
        # an unstable point: a huge finite value (chosen: L-BFGS-B needs finite numbers) turns it back
        return (v, np.array(gr) * scale) if np.isfinite(v) else (1e300, np.zeros(2))

    z, value, converged = np.zeros(2), None, False
    # restart where L-BFGS-B stopped, if it stopped early; tolerances chosen near round-off
    for _ in range(3):
        res = minimize(f, z, jac=True, method="L-BFGS-B", bounds=zb,
                       options=dict(ftol=ftol, gtol=1e-10, maxiter=500))
        n_eval += int(res.nfev)
        z, value = res.x, float(res.fun)
        pg = np.where(((z <= [lo for lo, _ in zb]) & (res.jac > 0))
                      | ((z >= [hi for _, hi in zb]) & (res.jac < 0)), 0.0, res.jac)
        if np.max(np.abs(pg)) <= 1e-6 * max(1.0, abs(value)):      # chosen: a stationary point
            converged = True
            break
    x = x0 + scale * z
    return x, value, n_eval, converged
