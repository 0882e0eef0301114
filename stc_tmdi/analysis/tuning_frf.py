"""The 2-DOF model of the tuning (paper Section 4.2): the ratios of Eq. 28, the FRFs of Eq. 27
and their state-space form.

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
"""
import numpy as np

from ..errors import StcError
from .._checks import real as _real


def check_ratios(mu, beta, phi, zeta1):
    """The ratios (mu, beta, phi, zeta1) checked: mu, beta >= 0 not both zero, phi in [-1, 1],
    zeta1 in [0, 1]."""
    mu = _real("mu", mu, lo=0.0)
    beta = _real("beta", beta, lo=0.0)
    phi = _real("phi", phi, lo=-1.0, hi=1.0)
    zeta1 = _real("zeta1", zeta1, lo=0.0, hi=1.0)
    if mu + beta == 0.0:
        raise StcError("mu and beta are both zero: there is no device to tune", field="mu")
    return mu, beta, phi, zeta1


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
    mu, beta, phi, zeta1 = check_ratios(mu, beta, phi, zeta1)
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
    mu, beta, phi, zeta1 = check_ratios(mu, beta, phi, zeta1)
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
def matrices(nu, xi_d, mu, beta, phi, zeta1):
    """Mn, Kn, Cn of the normalised model (module doc)."""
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
    mu, beta, phi, zeta1 = check_ratios(mu, beta, phi, zeta1)
    mn, kn, cn = matrices(float(nu), float(xi_d), mu, beta, phi, zeta1)
    mi = np.linalg.inv(mn)
    a = np.block([[np.zeros((2, 2)), np.eye(2)], [-mi @ kn, -mi @ cn]])
    b = np.concatenate([np.zeros(2), mi @ np.array([1.0, 0.0])])[:, None]
    c = np.array([[1.0, 0.0, 0.0, 0.0], [-1.0, 1.0, 0.0, 0.0], [-phi, 1.0, 0.0, 0.0]])
    return a, b, c


def natural_g_max(nu, mu, beta, phi):
    """Largest undamped natural frequency (in g) of the 2-DOF model over an array of nu."""
    s = mu + beta
    kap = np.asarray(nu, float) ** 2 * s
    a, p = 1.0 + beta * phi ** 2, beta * phi
    detm = a * s - p ** 2
    bb = (1.0 + kap) * s + kap * (a - 2.0 * p)
    lam = (bb + np.sqrt(np.maximum(bb ** 2 - 4.0 * detm * kap, 0.0))) / (2.0 * detm)
    return float(np.sqrt(np.max(lam)))
