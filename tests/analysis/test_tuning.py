"""Optimal TMD(I) tuning (paper Section 4.2): Eq. 27 model, exact and quadrature objectives,
the pattern search, bounds and bad input (Table 2: test_tuning_table2.py)."""
import warnings

import numpy as np
import pytest
from scipy.integrate import quad

from stc_tmdi.analysis import tuning as T
from stc_tmdi.errors import StcError, StcWarning

M, F1, ZETA1, PHI = 3222e3, 0.179, 0.01, 0.625       # Section 4.2 (phi1(0.8 H) inferred)
KW = dict(mu=1e-4, beta=0.1, phi=PHI, zeta1=ZETA1)


def test_eq27_equals_dimensional_two_dof_model():
    # An independent build of the 2-DOF system in SI units (Eq. 25 for the device, the
    # generalized SDOF for the tower top) must give Eq. 27 with the ratios of Eq. 28.
    mu, beta, phi, nu, xi = 2e-3, 0.15, 0.4, 0.97, 0.08
    w1 = 2 * np.pi * F1
    d = T.dimensional(nu, xi, mu=mu, beta=beta, mass=M, f1=F1)
    m, b, k, c = d["m"], d["b"], d["k"], d["c"]
    K1, C1 = M * w1 ** 2, 2 * ZETA1 * M * w1
    mm = np.array([[M + b * phi ** 2, -b * phi], [-b * phi, m + b]])
    kk = np.array([[K1 + k, -k], [-k, k]])
    cc = np.array([[C1 + c, -c], [-c, c]])
    g = np.array([0.0, 0.3, 0.9, 0.97, 1.0, 1.04, 1.7, 6.0])
    h = T.frf(g, nu, xi, mu=mu, beta=beta, phi=phi, zeta1=ZETA1)
    for gi, hi in zip(g, h):
        w = gi * w1
        u = np.linalg.solve(kk - w ** 2 * mm + 1j * w * cc, [1.0, 0.0])
        assert hi == pytest.approx(u[0] * K1, rel=1e-10)       # normalised by the static F/K1
    back = T.ratios(m=m, b=b, k=k, c=c, mass=M, f1=F1)
    assert back["nu"] == pytest.approx(nu) and back["xi_d"] == pytest.approx(xi)
    assert back["mu"] == pytest.approx(mu) and back["beta"] == pytest.approx(beta)


def test_state_space_transfer_function_is_eq27():
    a, b, c = T.state_space(0.95, 0.07, **KW)
    r = T.responses(np.array([0.5, 0.99, 1.3]), 0.95, 0.07, **KW)
    for i, g in enumerate([0.5, 0.99, 1.3]):
        y = c @ np.linalg.solve(1j * g * np.eye(4) - a, b)[:, 0]
        assert y[0] == pytest.approx(r["displacement"][i], rel=1e-10)
        assert y[1] == pytest.approx(r["stroke"][i], rel=1e-10)
        assert y[2] == pytest.approx(r["inerter_stroke"][i], rel=1e-10)


def test_lyapunov_equals_quadrature_to_high_precision():
    # Both are int_0^inf |H(g)|^2 dg over the normalised frequency g.
    for kw, (nu, xi) in [(KW, (0.989, 0.059)), (dict(mu=0.01, beta=0.0, phi=1.0, zeta1=0.02), (0.9, 0.3)),
                         (dict(mu=1e-3, beta=0.3, phi=-0.2, zeta1=0.005), (1.2, 0.02))]:
        f = lambda g: abs(complex(T.frf(g, nu, xi, **kw))) ** 2
        pts = [0.5, 0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.5, 2.0]
        num = quad(f, 0, 3, points=pts, limit=500, epsabs=0, epsrel=1e-13)[0] \
            + quad(f, 3, np.inf, limit=500, epsabs=0, epsrel=1e-13)[0]
        assert T.objective(nu, xi, **kw) == pytest.approx(num, rel=1e-9)


def test_batched_objective_and_gradient():
    nus, xis = np.linspace(0.5, 1.5, 5), np.linspace(0.01, 0.5, 4)
    grid = T.objective_grid(nus[:, None], xis[None, :], **KW)
    assert grid.shape == (5, 4)
    for i, nu in enumerate(nus):
        for j, xi in enumerate(xis):
            assert grid[i, j] == pytest.approx(T.objective(nu, xi, **KW), rel=1e-10)
    v, (gn, gx) = T.objective(0.97, 0.08, gradient=True, **KW)
    h = 1e-6
    assert gn == pytest.approx((T.objective(0.97 + h, 0.08, **KW) - T.objective(0.97 - h, 0.08, **KW)) / (2 * h), rel=1e-6)
    assert gx == pytest.approx((T.objective(0.97, 0.08 + h, **KW) - T.objective(0.97, 0.08 - h, **KW)) / (2 * h), rel=1e-6)
    assert T.objective(0.0, 0.1, **KW) == np.inf                 # nu = 0: unrestrained device
    assert T.objective(1.0, 0.0, mu=0.01, beta=0.0, zeta1=0.0) == np.inf   # no damping at all


def test_quadrature_cutoff_and_grid_no_longer_change_the_result():
    chk = T.quadrature_check(0.989, 0.059, **KW)
    assert chk["rel_change_cut"] < 1e-5          # doubling g_c: only the ~1/(3 g_c^3) tail moves
    assert chk["rel_change_grid"] < 1e-9         # halving the step
    assert chk["rel_error_exact"] < 1e-7         # A(g_c) + analytic tail == Lyapunov A(inf)
    coarse = T.quadrature_check(0.989, 0.059, g_cut=2.0, **KW)
    assert coarse["rel_change_cut"] > 1e-3       # the check does detect a too-low cut-off


def test_undamped_primary_tmd_matches_warburton_closed_form():
    # H2-optimal TMD on an undamped primary under force excitation (Warburton 1982).
    mu = 0.02
    r = T.tune(mu=mu, beta=0.0, zeta1=0.0)
    assert r.nu == pytest.approx(np.sqrt(1 + mu / 2) / (1 + mu), rel=1e-6)
    assert r.xi_d == pytest.approx(np.sqrt(mu * (1 + 3 * mu / 4) / (4 * (1 + mu) * (1 + mu / 2))), rel=1e-5)


def test_pattern_and_exact_agree_with_a_tight_tolerance():
    ex = T.tune(**KW)
    pa = T.tune(method="pattern", rtol=1e-9, **KW)
    assert pa.nu == pytest.approx(ex.nu, abs=2e-4)
    assert pa.xi_d == pytest.approx(ex.xi_d, abs=2e-4)
    # objectives differ only by the tail beyond g_c and the grid
    assert pa.objective == pytest.approx(ex.objective, rel=1e-5)
    assert pa.objective >= T.objective(pa.nu, pa.xi_d, **KW) - 1e-3
    assert ex.objective <= T.objective(pa.nu, pa.xi_d, **KW) + 1e-12


def test_optimum_on_bound_is_reported():
    for method in ("exact", "pattern"):
        with pytest.warns(StcWarning, match="search bound"):
            r = T.tune(bounds=((0.0, 0.9), (0.0, 2.0)), method=method, **KW)
        assert "nu upper" in r.on_bound
        assert r.nu == pytest.approx(0.9)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r = T.tune(**KW)                         # an interior optimum gives no warning
    assert r.on_bound == ()


def test_responses_force_balance_and_stroke_h2():
    r = T.tune(**KW)
    g = np.linspace(0.0, 3.0, 301)
    resp = r.responses(g)
    # device equation (Eq. 25, normalised): -g^2 mu Ud + (nu^2 + 2j g nu xi)(mu+beta)(Ud - U) + Fb = 0
    kc = (r.nu ** 2 + 2j * g * r.nu * r.xi_d) * (r.mu + r.beta)
    res = -g ** 2 * r.mu * resp["device"] + kc * resp["stroke"] + resp["inerter_force"]
    assert np.max(np.abs(res)) < 1e-9
    assert resp["inerter_force"][0] == 0 and resp["displacement"][0] == 1
    assert r.peaks["inerter_force"] > 0 and 0.9 < r.peaks["displacement_g"] < 1.1
    f = lambda x: abs(complex(r.responses(x)["stroke"])) ** 2
    num = quad(f, 0, 3, points=[0.9, 1.0, 1.1], limit=400, epsrel=1e-12)[0] + quad(f, 3, np.inf, epsrel=1e-12)[0]
    assert r.h2_stroke == pytest.approx(num, rel=1e-8)


def test_more_inertance_means_lower_objective_but_larger_inerter_force():
    rs = [T.tune(mu=1e-4, beta=b, phi=PHI) for b in (0.05, 0.1, 0.2, 0.4)]
    objs = [r.objective for r in rs]
    forces = [r.peaks["inerter_force"] for r in rs]
    assert objs == sorted(objs, reverse=True)
    assert forces == sorted(forces)


@pytest.mark.parametrize("kw,field", [
    (dict(mu=-1e-4), "mu"), (dict(beta=-0.1), "beta"), (dict(phi=1.2), "phi"), (dict(phi=-1.01), "phi"),
    (dict(zeta1=-0.01), "zeta1"), (dict(mu=0.0, beta=0.0), "mu"), (dict(mu=float("nan")), "mu"),
    (dict(f1=0.0, mass=M), "f1"), (dict(f1=-0.2, mass=M), "f1"), (dict(f1=F1, mass=0.0), "mass"),
    (dict(method="newton"), "method"), (dict(bounds=((0, 2), (1, 0.5))), "bounds"),
    (dict(bounds=((-1, 2), (0, 2))), "nu lower bound"), (dict(mu="x"), "mu"),
])
def test_bad_input_is_a_clear_error(kw, field):
    args = dict(KW)
    args.update(kw)
    with pytest.raises(StcError) as err:
        T.tune(**args)
    assert err.value.field == field
    assert field.split()[0] in str(err.value)


def test_bad_input_in_helpers():
    with pytest.raises(StcError, match="f1"):
        T.dimensional(1.0, 0.1, mu=1e-4, beta=0.1, mass=M, f1=0.0)
    with pytest.raises(StcError, match="phi"):
        T.frf([1.0], 1.0, 0.1, mu=1e-4, beta=0.1, phi=2.0)
    with pytest.raises(StcError, match="k"):
        T.ratios(m=1.0, b=1.0, k=-1.0, c=1.0, mass=M, f1=F1)
    with pytest.raises(StcError, match="undamped"):
        T.tune(mu=0.0, beta=0.1, phi=1.0, zeta1=0.0)   # the mode (1, 1) has no damping at all


def test_unresolved_quadrature_is_flagged():
    # phi = 1 with a tiny mass makes the device useless: the pattern search runs into xi_d = 0,
    # where the undamped peak is too sharp for the grid; the check says so instead of staying silent.
    with pytest.warns(StcWarning) as rec:
        r = T.tune(method="pattern", mu=1e-4, beta=0.1, phi=1.0)
    text = " ".join(str(w.message) for w in rec)
    assert "not converged" in text and "xi_d lower" in text
    assert r.quad_check["rel_change_grid"] > 1e-4
    ex = T.tune(mu=1e-4, beta=0.1, phi=1.0, warn=False)
    assert ex.objective == pytest.approx(np.pi / (4 * 0.01), rel=1e-3)   # the bare structure's A
