"""The objective of Eq. 29 by quadrature: int_0^{g_c} |H(g)|^2 dg over the normalised frequency
g = w / w1 up to the paper's cut-off g_c (tune(method="pattern")); `quadrature_check` compares it
with the exact objective of stc_tmdi.analysis.tuning_h2.
"""
import numpy as np

from .._checks import real as _real
from .tuning_frf import check_ratios, frf, natural_g_max
from .tuning_h2 import objective

G_CUT = 20.0                        # default cut-off g_c = w_c / w1 of Eq. 29 (chosen: tail ~1/(3 g_c^3) = 4e-5)


def _g_grid(g_cut, dg, g_fine):
    """Quadrature nodes: uniform step dg up to g_fine (all resonances), geometric beyond."""
    g_fine = min(g_fine, g_cut)
    n = int(np.ceil(g_fine / dg))
    n += n % 2                                                       # even intervals for Simpson
    fine = np.linspace(0.0, g_fine, n + 1)
    if g_cut <= g_fine:
        return fine
    ratio = 1.0 + dg / max(g_fine, 1.0) * 4.0       # chosen: steps grow with g in the smooth 1/g^4 tail
    m = int(np.ceil(np.log(g_cut / g_fine) / np.log(ratio)))
    m += m % 2
    tail = g_fine * np.exp(np.linspace(0.0, np.log(g_cut / g_fine), m + 1))
    return np.concatenate([fine, tail[1:]])


def _default_dg(zeta1):
    # resolve half-power widths ~ 2 zeta g: at least ten nodes across the narrowest structural peak
    # (chosen: the clip keeps the grid between 1e3 and 1e5 nodes per unit g; 1e-4 for an undamped mode)
    return float(np.clip(zeta1 / 10.0, 1e-5, 1e-3)) if zeta1 > 0 else 1e-4


def objective_quad(nu, xi_d, *, mu, beta, phi=1.0, zeta1=0.01, g_cut=G_CUT, dg=None, chunk=128):
    """The objective of Eq. 29: int_0^{g_c} |H(g)|^2 dg by composite Simpson quadrature.

    nu, xi_d: arrays (broadcast; same shape out; evaluated ``chunk`` points at a time, chosen for
    bounded memory); g_cut: cut-off g_c = w_c / w1 (the paper's
    w_c in units of w1); dg: grid step up to just beyond the highest natural frequency
    (default zeta1/10, at most 1e-3), geometric steps beyond it.  See `quadrature_check`.
    """
    from scipy.integrate import simpson
    mu, beta, phi, zeta1 = check_ratios(mu, beta, phi, zeta1)
    g_cut = _real("g_cut", g_cut, lo=0.0, lo_open=True)
    dg = _default_dg(zeta1) if dg is None else _real("dg", dg, lo=0.0, lo_open=True)
    nu_b, xi_b = np.broadcast_arrays(np.asarray(nu, float), np.asarray(xi_d, float))
    shape = nu_b.shape
    nu_f, xi_f = nu_b.ravel(), xi_b.ravel()
    # uniform steps to 1.3 x the highest resonance, at least g = 3 (chosen: past every peak)
    g = _g_grid(g_cut, dg, max(3.0, 1.3 * natural_g_max(nu_f, mu, beta, phi)))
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
    mu, beta, phi, zeta1 = check_ratios(mu, beta, phi, zeta1)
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
