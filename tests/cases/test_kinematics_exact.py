"""Exact checks of what the kinematics generator fixes exactly (no statistical bands).

A sum of sinusoids with given amplitudes has an exactly known variance over a whole number of
periods; the cases' standard-deviation parameters scale their signals exactly; the blade case's
1P edgewise gravity line is a closed-form forced response of the edge mode.
"""
import math

import numpy as np
import pytest

import stc_tmdi as st


def test_harmonic_sum_variance_over_whole_periods():
    """Frequencies n / T0 (distinct integers n), N uniform samples of [0, T0) with N > 2 max n:
    the discrete mean of q^2 is sum |C|^2 / 2 exactly (discrete orthogonality), the mean is 0,
    and the derivatives' variances are sum |w C|^2 / 2 and sum |w^2 C|^2 / 2."""
    rng = np.random.default_rng(5)
    t0, n = 40.0, np.array([1, 3, 4, 9, 17, 30])
    w = 2 * np.pi * n / t0
    coef = rng.normal(size=(len(n), 2)) + 1j * rng.normal(size=(len(n), 2))
    hs = st.kinematics.HarmonicSum(w, coef)
    t = np.arange(256) * (t0 / 256)
    q, qd, qdd = hs(t, fast=False)
    want = [0.5 * np.sum(np.abs(c) ** 2, axis=0) for c in (coef, w[:, None] * coef, w[:, None] ** 2 * coef)]
    np.testing.assert_allclose(hs.variance(), want[0], rtol=1e-15)
    for series, var in zip((q, qd, qdd), want):
        np.testing.assert_allclose(np.mean(series, axis=0), 0.0, atol=1e-13 * np.sqrt(var.max()))
        np.testing.assert_allclose(np.mean(series ** 2, axis=0), var, rtol=1e-13)


@pytest.mark.parametrize("name, axis, other", [("std_fa", 0, 1), ("std_ss", 1, 0)])
def test_tower_std_parameters_scale_their_direction_exactly(name, axis, other):
    """The generator scales each direction's modal sum to its std parameter: doubling std_fa
    doubles the FA tower-top motion (mean 0) at every time and leaves SS untouched."""
    t = np.linspace(0.0, 600.0, 3001)
    base = st.kinematics.tower_case(seed=4).kin(t, "disp_p")["disp_p"][:, 0]
    std = st.kinematics.tower_case(seed=4).params[name]
    twice = st.kinematics.tower_case(seed=4, **{name: 2 * std}).kin(t, "disp_p")["disp_p"][:, 0]
    np.testing.assert_allclose(twice[:, axis], 2 * base[:, axis], rtol=1e-12, atol=1e-14)
    np.testing.assert_array_equal(twice[:, other], base[:, other])


@pytest.mark.parametrize("name, mode", [("std_flap_tip", "flap"), ("std_edge_tip", "edge")])
def test_blade_std_parameters_scale_the_turbulent_part_exactly(name, mode):
    t = np.linspace(0.0, 200.0, 2001)
    kw = dict(seed=2, edge_gravity=False)
    std = st.kinematics.blade_case(**kw).params[name]
    base = st.kinematics.blade_case(**kw).modal(t)
    twice = st.kinematics.blade_case(**{name: 2 * std}, **kw).modal(t)
    other = "edge" if mode == "flap" else "flap"
    for o in range(3):                                  # displacement, velocity, acceleration
        np.testing.assert_allclose(twice[mode][o], 2 * base[mode][o], rtol=1e-12,
                                   atol=1e-13 * np.abs(base[mode][o]).max())
        np.testing.assert_array_equal(twice[other][o], base[other][o])


def test_blade_edge_gravity_line_is_the_forced_response_of_the_edge_mode():
    """Gravity along the edgewise axis is -g sin(psi), psi = psi0_k + Omega t: a 1P force on the
    edge mode (generalized load L, mass M, frequency w_e, damping zeta).  Its steady response is
    q = Re(i A H e^{i psi}) with the static A = g L / (M w_e^2) and H = 1 / (1 - r^2 + 2 i zeta r),
    r = Omega / w_e, and it is all that edge_gravity adds."""
    kin = st.kinematics.blade_case(seed=3, edge_gravity=True)
    p = kin.params
    t = np.linspace(0.0, 120.0, 1201)
    with_g = kin.modal(t)["edge"]
    without = st.kinematics.blade_case(seed=3, edge_gravity=False).modal(t)["edge"]
    big_omega = p["rotor_rpm"] * math.pi / 30
    w_e = 2 * math.pi * p["f_edge"]
    r = big_omega / w_e
    amp = st.kinematics.G * st.kinematics.BLADE_MODAL_LOAD["edge"] / (st.kinematics.BLADE_MODAL_MASS["edge"] * w_e ** 2)
    h = 1.0 / (1 - r ** 2 + 2j * p["zeta_edge"] * r)
    for k in range(p["n_blades"]):
        psi = math.radians(p["azimuth0"]) + 2 * math.pi * k / p["n_blades"] + big_omega * t
        z = 1j * amp * h * np.exp(1j * psi)
        for o, exact in enumerate((z.real, (1j * big_omega * z).real, (-big_omega ** 2 * z).real)):
            scale = np.abs(with_g[o][:, k]).max()
            np.testing.assert_allclose(with_g[o][:, k] - without[o][:, k], exact, rtol=0, atol=1e-13 * scale)
    assert f"tip amplitude {amp * abs(h):.3f} m" in kin.description
