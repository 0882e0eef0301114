"""Optimal TMD(I) tuning for the first mode of a structure (paper Section 4.2, Eqs. 27-29).

Given the first mode of the structure (natural frequency f1, damping ratio zeta1, generalized
mass M) and the device (mass ratio mu, inertance ratio beta, mode-shape value phi = phi1(chi)
at the inerter terminal T), find the frequency ratio nu and damping ratio xi_d that minimise
the area under |H|^2 of the normalised tower-top displacement FRF, and turn them into the
stiffness k and damping c of a deck.

Model
-----
The structure is a generalized SDOF with coordinate u (tower-top displacement, phi1 = 1 at the
top), generalized mass M, stiffness K1 = M w1^2 and damping C1 = 2 zeta1 M w1.  The TMDI mass m
(absolute displacement u_d) hangs at the top through the spring k and the dashpot c; the inerter
b connects it to the point T at height chi, whose displacement is phi u with phi = phi1(chi)::

    m u_d'' + c (u_d' - u') + k (u_d - u) + b (u_d'' - phi u'') = 0                 (Eq. 25)
    M u''  + C1 u' + K1 u - c (u_d' - u') - k (u_d - u) - phi b (u_d'' - phi u'') = F

Divide both by K1 = M w1^2, measure time in tau = w1 t and displacements in the static
displacement u_st = F0 / K1 (F = F0 e^{j w t}).  With the ratios of Eq. 28, k / K1 = nu^2 (mu+beta)
=: kappa and c / (M w1) = 2 nu xi_d (mu+beta) =: gamma, the model is  Mn q'' + Cn q' + Kn q = f,
q = (u, u_d) / u_st, f = (1, 0), with::

    Mn = [[1 + beta phi^2, -beta phi], [-beta phi, mu + beta]]
    Kn = [[1 + kappa, -kappa], [-kappa, kappa]]
    Cn = [[2 zeta1 + gamma, -gamma], [-gamma, gamma]]

At the normalised frequency g = w / w1 the dynamic matrix D = Kn - g^2 Mn + j g Cn has
D11 = 1 - g^2 (1 + beta phi^2) + (nu^2 + 2 j g nu xi_d)(mu + beta) + 2 j g zeta1,
D22 = (nu^2 - g^2 + 2 j g nu xi_d)(mu + beta), D12 = D21 = -[(nu^2 + 2 j g nu xi_d)(mu + beta)
- g^2 beta phi], and Cramer's rule gives u / u_st = D22 / det(D): exactly Eq. 27.  The device
response is u_d / u_st = -D21 / det(D).  Mn is positive definite whenever mu + beta > 0
(det Mn = mu + beta + mu beta phi^2), so the state-space form x = (q, q') with
A = [[0, I], [-Mn^-1 Kn, -Mn^-1 Cn]], B = [0; Mn^-1 f] is well defined; it is asymptotically
stable for nu > 0 and zeta1 + xi_d > 0.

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
"""
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..errors import StcError, StcWarning
from .._checks import real as _real

__all__ = [
    "BOUNDS", "G_CUT", "TuningResult", "PatternSearchResult", "ratios", "dimensional", "frf",
    "responses", "state_space", "objective", "objective_grid", "objective_quad",
    "quadrature_check", "pattern_search", "tune", "tune_location",
]

BOUNDS = ((0.0, 2.0), (0.0, 2.0))   # the paper's search box for (nu, xi_d)
G_CUT = 20.0                        # default cut-off g_c = w_c / w1 of Eq. 29
_NU_MIN = 1e-6                      # nu = 0 leaves the device unrestrained: A singular


# ----------------------------------------------------------------------------- checks
def _check(mu, beta, phi, zeta1):
    mu = _real("mu", mu, lo=0.0)
    beta = _real("beta", beta, lo=0.0)
    phi = _real("phi", phi, lo=-1.0, hi=1.0)
    zeta1 = _real("zeta1", zeta1, lo=0.0, hi=1.0)
    if mu + beta == 0.0:
        raise StcError("mu and beta are both zero: there is no device to tune", field="mu")
    return mu, beta, phi, zeta1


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


# ----------------------------------------------------------------------------- Eq. 28
def ratios(*, m, b, k, c, mass, f1):
    """The non-dimensional ratios of Eq. 28 from dimensional device properties.

    m: device mass (kg); b: inertance (kg); k: stiffness (N/m); c: damping (N s/m);
    mass: generalized mass M of the structure (kg); f1: its first natural frequency (Hz).
    Returns dict(mu, beta, nu, xi_d).
    """
    m, b = _real("m", m, lo=0.0), _real("b", b, lo=0.0)
    k, c = _real("k", k, lo=0.0, lo_open=True), _real("c", c, lo=0.0)
    mass, f1 = _real("mass", mass, lo=0.0, lo_open=True), _real("f1", f1, lo=0.0, lo_open=True)
    if m + b == 0.0:
        raise StcError("m and b are both zero", field="m")
    w1 = 2.0 * np.pi * f1
    return dict(mu=m / mass, beta=b / mass,                       # Eq. 28
                nu=np.sqrt(k / (m + b)) / w1, xi_d=c / (2.0 * np.sqrt((m + b) * k)))


def dimensional(nu, xi_d, *, mu, beta, mass, f1):
    """Device properties from the ratios (Eq. 28 inverted).

    nu, xi_d: frequency and damping ratios; mu, beta: mass and inertance ratios;
    mass: generalized mass M (kg); f1: first natural frequency (Hz).
    Returns dict(m (kg), b (kg), k (N/m), c (N s/m)).
    """
    mass, f1 = _real("mass", mass, lo=0.0, lo_open=True), _real("f1", f1, lo=0.0, lo_open=True)
    mu, beta = _real("mu", mu, lo=0.0), _real("beta", beta, lo=0.0)
    nu, xi_d = _real("nu", nu, lo=0.0), _real("xi_d", xi_d, lo=0.0)
    m, b = mu * mass, beta * mass
    w1 = 2.0 * np.pi * f1
    k = nu ** 2 * w1 ** 2 * (m + b)                                 # Eq. 28: nu = sqrt(k/(m+b))/w1
    c = 2.0 * xi_d * np.sqrt(k * (m + b))                           # Eq. 28: xi_d = c/(2 sqrt((m+b)k))
    return dict(m=m, b=b, k=k, c=c)


# ----------------------------------------------------------------------------- Eq. 27
def _dyn(g, nu, xi_d, mu, beta, phi, zeta1):
    """D11, D12 (= D21), D22 of the dynamic matrix at normalised frequency g (broadcasting)."""
    g = np.asarray(g, dtype=float)
    s = mu + beta
    kc = (nu ** 2 + 2j * g * nu * xi_d) * s                        # spring + dashpot, Eq. 27
    d11 = 1.0 - g ** 2 * (1.0 + beta * phi ** 2) + kc + 2j * g * zeta1
    d22 = (nu ** 2 - g ** 2 + 2j * g * nu * xi_d) * s
    d12 = -(kc - g ** 2 * beta * phi)
    return d11, d12, d22


def frf(g, nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01):
    """Normalised tower-top displacement FRF H(g) of Eq. 27 (complex, broadcasting).

    g: normalised frequency w / w1 (array); nu, xi_d: device frequency and damping ratios
    (Eq. 28, arrays broadcast against g); mu, beta: mass and inertance ratios; phi: phi1(chi),
    the mode shape at the inerter terminal; zeta1: damping ratio of the structure.
    H is the tower-top displacement over the static displacement; H(0) = 1.
    """
    mu, beta, phi, zeta1 = _check(mu, beta, phi, zeta1)
    d11, d12, d22 = _dyn(g, nu, xi_d, mu, beta, phi, zeta1)
    with np.errstate(invalid="ignore", divide="ignore"):
        h = d22 / (d11 * d22 - d12 ** 2)                            # Eq. 27
    # 0/0 only at g = 0 with nu = 0; the static limit is 1 for every nu
    return np.where(np.asarray(g) == 0.0, 1.0 + 0.0j, h)


def responses(g, nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01):
    """FRFs of the tuned system at normalised frequencies g (dict of complex arrays).

    Keys: ``displacement`` (tower top, H of Eq. 27), ``device`` (absolute device displacement),
    ``stroke`` (device relative to the tower top, the spring/damper stroke), ``inerter_stroke``
    (device relative to T), all over the static displacement u_st = F0 / (M w1^2); and
    ``inerter_force`` b (u_d'' - phi u'') over the generalized force amplitude F0.
    Arguments as in `frf`.
    """
    mu, beta, phi, zeta1 = _check(mu, beta, phi, zeta1)
    g = np.asarray(g, dtype=float)
    d11, d12, d22 = _dyn(g, nu, xi_d, mu, beta, phi, zeta1)
    with np.errstate(invalid="ignore", divide="ignore"):
        det = d11 * d22 - d12 ** 2
        u = d22 / det                                               # Eq. 27
        ud = -d12 / det                                             # Cramer's rule, 2nd row
    static = g == 0.0
    u = np.where(static, 1.0 + 0j, u)
    ud = np.where(static, 1.0 + 0j, ud)                             # statically the device follows
    rel_t = ud - phi * u
    return dict(displacement=u, device=ud, stroke=ud - u, inerter_stroke=rel_t,
                inerter_force=-(g ** 2) * beta * rel_t)             # b (u_d - phi u)'' / F0


# ----------------------------------------------------------------------------- state space
def _matrices(nu, xi_d, mu, beta, phi, zeta1):
    s = mu + beta
    kap, gam = nu ** 2 * s, 2.0 * nu * xi_d * s
    mn = np.array([[1.0 + beta * phi ** 2, -beta * phi], [-beta * phi, s]])
    kn = np.array([[1.0 + kap, -kap], [-kap, kap]])
    cn = np.array([[2.0 * zeta1 + gam, -gam], [-gam, gam]])
    return mn, kn, cn


def state_space(nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01):
    """The 2-DOF model of Eq. 27 in state-space form, in normalised time tau = w1 t.

    State x = (u, u_d, u', u_d') / u_st, input the generalized force over F0.
    Returns (A (4x4), B (4x1), C (3x4)); the rows of C give the tower-top displacement (the H
    of Eq. 27), the stroke u_d - u and the inerter stroke u_d - phi u.
    """
    mu, beta, phi, zeta1 = _check(mu, beta, phi, zeta1)
    mn, kn, cn = _matrices(float(nu), float(xi_d), mu, beta, phi, zeta1)
    mi = np.linalg.inv(mn)
    a = np.block([[np.zeros((2, 2)), np.eye(2)], [-mi @ kn, -mi @ cn]])
    b = np.concatenate([np.zeros(2), mi @ np.array([1.0, 0.0])])[:, None]
    c = np.array([[1.0, 0.0, 0.0, 0.0], [-1.0, 1.0, 0.0, 0.0], [-phi, 1.0, 0.0, 0.0]])
    return a, b, c


def _h2(a, b, c, grad_mats=()):
    """pi * c P c^T (= int_0^inf |G(g)|^2 dg) and, for each dA/dp given, its derivative."""
    from scipy.linalg import solve_continuous_lyapunov
    p = solve_continuous_lyapunov(a, -b @ b.T)                      # A P + P A^T + B B^T = 0
    j = np.pi * float((c @ p @ c.T)[0, 0])
    if not grad_mats:
        return j, ()
    q = solve_continuous_lyapunov(a.T, -c.T @ c)                    # adjoint: A^T Q + Q A + c^T c = 0
    return j, tuple(2.0 * np.pi * float(np.trace(q @ da @ p)) for da in grad_mats)


def _stable(nu, xi_d, mu, beta, phi, zeta1):
    """Asymptotic stability (Routh-Hurwitz with a small margin; see `_state_batch`)."""
    return bool(_state_batch(nu, xi_d, mu, beta, phi, zeta1)[2][0])


def objective(nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01, gradient=False):
    """Exact objective int_0^inf |H(g)|^2 dg (g = w / w1) from the Lyapunov equation.

    This is Eq. 29 with the cut-off taken to infinity, in the normalised frequency (the
    integral in w is w1 times it).  Returns a float, or (value, (dJ/dnu, dJ/dxi_d)) with
    ``gradient=True``; inf when the system is not asymptotically stable (nu = 0, or no damping).
    """
    mu, beta, phi, zeta1 = _check(mu, beta, phi, zeta1)
    nu, xi_d = float(nu), float(xi_d)
    a, b, c = state_space(nu, xi_d, mu=mu, beta=beta, phi=phi, zeta1=zeta1)
    if not _stable(nu, xi_d, mu, beta, phi, zeta1):
        return (np.inf, (np.nan, np.nan)) if gradient else np.inf
    if not gradient:
        return _h2(a, b, c[:1])[0]
    mn, _, _ = _matrices(nu, xi_d, mu, beta, phi, zeta1)
    mi, s = np.linalg.inv(mn), mu + beta
    e = np.array([[1.0, -1.0], [-1.0, 1.0]])

    def da(dk, dc):                                                  # dA for dKn = dk E, dCn = dc E
        out = np.zeros((4, 4))
        out[2:, :2], out[2:, 2:] = -mi @ (dk * e), -mi @ (dc * e)
        return out

    j, grad = _h2(a, b, c[:1], (da(2 * nu * s, 2 * xi_d * s), da(0.0, 2 * nu * s)))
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
              & (a3 * a2 * a1 > (a1 ** 2 * a4 + a3 ** 2 * a0) * (1.0 + 1e-10)))
    return a, b, stable


def objective_grid(nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01):
    """`objective` for arrays of nu and xi_d at once (broadcast; same shape out).

    Solves the Lyapunov equations as one batch of Kronecker systems
    (I (x) A + A (x) I) vec P = -vec(B B^T); unstable points (nu = 0, no damping) give inf.
    """
    mu, beta, phi, zeta1 = _check(mu, beta, phi, zeta1)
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


# ----------------------------------------------------------------------------- Eq. 29 by quadrature
def _natural_g_max(nu, mu, beta, phi):
    """Largest undamped natural frequency (in g) of the 2-DOF model over an array of nu."""
    s = mu + beta
    kap = np.asarray(nu, float) ** 2 * s
    a, p = 1.0 + beta * phi ** 2, beta * phi
    detm = a * s - p ** 2
    bb = (1.0 + kap) * s + kap * (a - 2.0 * p)
    lam = (bb + np.sqrt(np.maximum(bb ** 2 - 4.0 * detm * kap, 0.0))) / (2.0 * detm)
    return float(np.sqrt(np.max(lam)))


def _g_grid(g_cut, dg, g_fine):
    """Quadrature nodes: uniform step dg up to g_fine (all resonances), geometric beyond."""
    g_fine = min(g_fine, g_cut)
    n = int(np.ceil(g_fine / dg))
    n += n % 2                                                       # even intervals for Simpson
    fine = np.linspace(0.0, g_fine, n + 1)
    if g_cut <= g_fine:
        return fine
    ratio = 1.0 + dg / max(g_fine, 1.0) * 4.0                       # steps grow with g in the tail
    m = int(np.ceil(np.log(g_cut / g_fine) / np.log(ratio)))
    m += m % 2
    tail = g_fine * np.exp(np.linspace(0.0, np.log(g_cut / g_fine), m + 1))
    return np.concatenate([fine, tail[1:]])


def _default_dg(zeta1):
    # resolve half-power widths ~ 2 zeta g: at least ten nodes across the narrowest structural peak
    return float(np.clip(zeta1 / 10.0, 1e-5, 1e-3)) if zeta1 > 0 else 1e-4


def objective_quad(nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01, g_cut=G_CUT, dg=None, chunk=128):
    """The objective of Eq. 29: int_0^{g_c} |H(g)|^2 dg by composite Simpson quadrature.

    nu, xi_d: arrays (broadcast; same shape out); g_cut: cut-off g_c = w_c / w1 (the paper's
    w_c in units of w1); dg: grid step up to just beyond the highest natural frequency
    (default zeta1/10, at most 1e-3), geometric steps beyond it.  See `quadrature_check`.
    """
    from scipy.integrate import simpson
    mu, beta, phi, zeta1 = _check(mu, beta, phi, zeta1)
    g_cut = _real("g_cut", g_cut, lo=0.0, lo_open=True)
    dg = _default_dg(zeta1) if dg is None else _real("dg", dg, lo=0.0, lo_open=True)
    nu_b, xi_b = np.broadcast_arrays(np.asarray(nu, float), np.asarray(xi_d, float))
    shape = nu_b.shape
    nu_f, xi_f = nu_b.ravel(), xi_b.ravel()
    g = _g_grid(g_cut, dg, max(3.0, 1.3 * _natural_g_max(nu_f, mu, beta, phi)))
    out = np.empty(nu_f.size)
    for i in range(0, nu_f.size, chunk):                             # bounded memory
        h = frf(g[None, :], nu_f[i:i + chunk, None], xi_f[i:i + chunk, None],
                mu=mu, beta=beta, phi=phi, zeta1=zeta1)
        out[i:i + chunk] = simpson(np.abs(h) ** 2, x=g, axis=-1)      # Eq. 29
    return out.reshape(shape)


def quadrature_check(nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01, g_cut=G_CUT, dg=None):
    """Evidence that the cut-off and the grid of `objective_quad` no longer change the result.

    Evaluates A(g_c) at (nu, xi_d) as given, with the cut-off doubled and with the step halved,
    and compares A(g_c) + tail (the analytic 1/(3 g_c^3) asymptote) with the exact A(inf).
    Returns a dict: value, value_cut2, value_dg2, rel_change_cut, rel_change_grid,
    exact, tail, rel_error_exact (|A(g_c) + tail - A(inf)| / A(inf)).
    """
    mu, beta, phi, zeta1 = _check(mu, beta, phi, zeta1)
    dg = _default_dg(zeta1) if dg is None else float(dg)
    kw = dict(mu=mu, beta=beta, phi=phi, zeta1=zeta1)
    v = float(objective_quad(nu, xi_d, g_cut=g_cut, dg=dg, **kw))
    v_cut = float(objective_quad(nu, xi_d, g_cut=2 * g_cut, dg=dg, **kw))
    v_dg = float(objective_quad(nu, xi_d, g_cut=g_cut, dg=dg / 2, **kw))
    ex = objective(nu, xi_d, **kw)
    amp = (mu + beta) / (mu + beta + mu * beta * phi ** 2)          # |H| ~ amp / g^2 for g >> 1
    tail = amp ** 2 / (3.0 * g_cut ** 3)
    return dict(value=v, value_cut2=v_cut, value_dg2=v_dg,
                rel_change_cut=abs(v_cut - v) / abs(v), rel_change_grid=abs(v_dg - v) / abs(v),
                exact=ex, tail=tail, rel_error_exact=abs(v + tail - ex) / ex,
                g_cut=float(g_cut), dg=dg)


# ----------------------------------------------------------------------------- pattern search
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
    gmax = max(3.0, 1.5 * _natural_g_max(np.array([nu]), mu, beta, phi))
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
    if _stable(*args):
        a, b, c = state_space(res.nu, res.xi_d, mu=res.mu, beta=res.beta, phi=res.phi, zeta1=res.zeta1)
        res.h2_stroke = _h2(a, b, c[1:2])[0]


def _start(mu, beta, phi, zeta1, bounds, n=21):
    """Coarse exact scans of the box (n x n nodes, then n x n within +-1 node of the best):
    the start for the gradient optimiser and the length scales of its variables."""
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
        nus = np.linspace(max(x0[0] - hx, a, _NU_MIN), min(x0[0] + hx, b), n)
        xis = np.linspace(max(x0[1] - hy, c), min(x0[1] + hy, d), n)
    return x0, np.array([hx, hy]), n_eval


def _on_bound(x, bounds, tol):
    names = []
    for name, v, (lo, hi) in zip(("nu", "xi_d"), x, bounds):
        span = hi - lo
        if v <= lo + tol * span:
            names.append(f"{name} lower")
        elif v >= hi - tol * span:
            names.append(f"{name} upper")
    return tuple(names)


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
    mu, beta, phi, zeta1 = _check(mu, beta, phi, zeta1)
    bounds = _check_bounds(bounds)
    if mass is not None:
        mass = _real("mass", mass, lo=0.0, lo_open=True)
    if f1 is not None:
        f1 = _real("f1", f1, lo=0.0, lo_open=True)
    kw = dict(mu=mu, beta=beta, phi=phi, zeta1=zeta1)
    search, qcheck, converged = None, None, True
    if method == "exact":
        from scipy.optimize import minimize
        ftol = 1e-13 if rtol is None else _real("rtol", rtol, lo=0.0, lo_open=True)
        if x0 is None:
            x0, scale, n_eval = _start(mu, beta, phi, zeta1, bounds)
        else:
            x0 = np.clip(np.asarray(x0, float), [max(bounds[0][0], _NU_MIN), bounds[1][0]],
                         [bounds[0][1], bounds[1][1]])
            scale, n_eval = 0.0025 * np.array([b - a for a, b in bounds]), 0
            if not np.isfinite(objective(x0[0], x0[1], **kw)):
                x0, scale, n_eval = _start(mu, beta, phi, zeta1, bounds)
        # optimise in variables scaled by the scan step: a well-conditioned problem for L-BFGS-B
        lb = [(max(bounds[0][0], _NU_MIN), bounds[0][1]), bounds[1]]
        zb = [((lo - x0[k]) / scale[k], (hi - x0[k]) / scale[k]) for k, (lo, hi) in enumerate(lb)]

        def f(z):
            v, gr = objective(x0[0] + scale[0] * z[0], x0[1] + scale[1] * z[1], gradient=True, **kw)
            return (v, np.array(gr) * scale) if np.isfinite(v) else (1e300, np.zeros(2))

        z, value, converged = np.zeros(2), None, False
        for _ in range(3):                       # restart where L-BFGS-B stopped, if it stopped early
            res = minimize(f, z, jac=True, method="L-BFGS-B", bounds=zb,
                           options=dict(ftol=ftol, gtol=1e-10, maxiter=500))
            n_eval += int(res.nfev)
            z, value = res.x, float(res.fun)
            pg = np.where(((z <= [lo for lo, _ in zb]) & (res.jac > 0))
                          | ((z >= [hi for _, hi in zb]) & (res.jac < 0)), 0.0, res.jac)
            if np.max(np.abs(pg)) <= 1e-6 * max(1.0, abs(value)):
                converged = True
                break
        x = x0 + scale * z
        on_bound = _on_bound(x, bounds, 1e-7)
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
    n_scan: heights scanned before a bounded scalar refinement to xtol (relative to the range);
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
            if abs(phi) > 1.0 + 1e-6:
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
    tol = 10 * xtol * (hi - lo)
    extra = ("chi lower",) if chi <= lo + tol else ("chi upper",) if chi >= hi - tol else ()
    best.on_bound = tuple(best.on_bound) + extra
    if warn and best.on_bound:
        warnings.warn(f"optimum on the search bound ({', '.join(best.on_bound)}): chi = {chi:.6g} "
                      f"in [{lo:g}, {hi:g}], nu = {best.nu:.6g}, xi_d = {best.xi_d:.6g}",
                      StcWarning, stacklevel=2)
    return best
