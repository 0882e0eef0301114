"""The C core's omni modes (DOF modes 2, XY, and 3, XYZ) against OpenFAST's equations (transcribed in
openfast_stc.py) and against first principles.
"""
import numpy as np
import pytest

import stc_tmdi as st
from tests.support.helpers import rel_err
from tests.support.openfast_stc import (G, NONLINEAR_TABLE, local_motion, omni_params, openfast_omni,
                                        random_inputs, vec)


OMNI_CASES = {
    "passive": {},
    "table": dict(Use_F_TBL=True, NKInpSt=len(NONLINEAR_TABLE), F_TBL=NONLINEAR_TABLE),
    "active-dll": dict(StC_CMODE=5, StC_CChan=[1]),
    "active-user": dict(StC_CMODE=3),
    "active-table": dict(StC_CMODE=5, StC_CChan=[1], Use_F_TBL=True, NKInpSt=len(NONLINEAR_TABLE),
                         F_TBL=NONLINEAR_TABLE),
    "preload-number": dict(StC_Z_PreLd="1234.5"),
}


@pytest.mark.parametrize("mode", [2, 3])
@pytest.mark.parametrize("case", list(OMNI_CASES))
@pytest.mark.parametrize("seed", range(6))
def test_omni_modes_are_openfast(mode, case, seed):
    rng = np.random.default_rng(100 * seed + mode)
    p = omni_params(mode, **OMNI_CASES[case])
    model = st.Model(p)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.6
    d_ref, f_ref, m_ref, f_loc = openfast_omni(p, u, x[0])
    assert rel_err(model.deriv(x, u)[0], d_ref) < 1e-12
    y = model.output(x, u)
    assert rel_err(y.force_p[0], f_ref) < 1e-12
    assert rel_err(y.moment_p[0], m_ref) < 1e-12
    assert rel_err(y.force_p_local[0], f_loc) < 1e-12
    np.testing.assert_array_equal(y.meas_disp[0], x[0, 0::2])
    assert np.all(y.force_t == 0) and model.num_nodes == 1


@pytest.mark.parametrize("mode", [2, 3])
def test_omni_direction_factors_vanish_at_the_origin(mode):
    """F_k = q / |q| is 0 at |q| = 0 (EqualRealNos): the table force of a table with F(0) != 0
    then does not act, and nothing divides by zero."""
    table = NONLINEAR_TABLE.copy()
    table[:, 1::2] += 500.0  # F(0) = 500 N on every axis
    p = omni_params(mode, Use_F_TBL=True, NKInpSt=len(table), F_TBL=table)
    model = st.Model(p, gravity=(0, 0, 0))
    x = np.zeros((1, 6))
    d = model.deriv(x, st.Inputs(1))
    assert np.all(d == 0)
    assert np.all(model.misc[0]["F_k"] == 0) and model.misc[0]["F_table"][0] == pytest.approx(500.0)
    x[0, 0] = 1e-3  # off the origin the direction factor is 1 along x
    d_ref = openfast_omni(p, st.Inputs(1), x[0], gravity=np.zeros(3))[0]
    assert rel_err(model.deriv(x, st.Inputs(1))[0], d_ref) < 1e-12
    assert model.misc[0]["F_k"][0] == 1.0


@pytest.mark.parametrize("mode", [2, 3])
@pytest.mark.parametrize("seed", range(4))
def test_omni_loads_are_the_momentum_balance_of_the_mass(mode, seed):
    """First principles: a point mass M at q (local) whose only other force is gravity loads the
    structure with F = M (a_G - a_abs), a_abs = rdd_P + al x q + w x (w x q) + 2 w x qd + qdd, at
    the mass: about P the moment is q x F.  In mode 2 the mass is held in the xy plane (zdd = 0):
    OpenFAST's F_P(3) is that constraint's reaction."""
    rng = np.random.default_rng(seed)
    p = omni_params(mode, StC_Z_PreLd="none")
    model = st.Model(p)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.6
    if mode == 2:
        x[0, 4:] = 0.0
    d = model.deriv(x, u)[0]
    R, aG, rdd, w, al, *_ = local_motion(u, 0, G)
    q, v, qdd = x[0, 0::2], x[0, 1::2], d[1::2]
    a_abs = rdd + np.cross(al, q) + np.cross(w, np.cross(w, q)) + 2 * np.cross(w, v) + qdd
    F = p["StC_Omni_M"] * (aG - a_abs)
    y = model.output(x, u)
    assert rel_err(y.force_p_local[0], F) < 1e-11
    assert rel_err(y.moment_p_local[0], np.cross(q, F)) < 1e-11


@pytest.mark.parametrize("seed", range(3))
def test_omni_xy_equals_mode1_with_equal_masses_without_rotation(seed):
    """Without rotation the omni mass's x and y motions decouple into mode 1's X and Y TMDs with
    the same mass: the same states under the same base motion, stops included."""
    rng = np.random.default_rng(seed)
    omni = st.Model(omni_params(2))
    p1 = omni_params(1, StC_X_DOF=True, StC_Y_DOF=True, StC_Z_DOF=False, StC_X_M=2.0e4, StC_Y_M=2.0e4,
                     StC_Z_M=0.0, StC_Z_PreLd="none")
    indep = st.Model(p1)
    t = np.arange(0, 4.0001, 0.01)
    u = st.Inputs(1, n_times=len(t))
    f = rng.uniform(0.2, 0.8, size=3)
    u.acc_p = (np.sin(2 * np.pi * f[None, :] * t[:, None]) * rng.uniform(1, 3, size=3))[:, None, :]
    a, b = omni.simulate(t, u), indep.simulate(t, u)
    assert np.abs(a.x).max() > 0.5  # the stops at 0.5-0.8 m are reached
    np.testing.assert_allclose(a.x[..., :4], b.x[..., :4], rtol=0, atol=1e-12 * np.abs(b.x).max())
    # the in-plane loads are the spring-damper-stop forces of both; mode 1 adds the reactions of
    # its two separate masses (F_Y_P(1), F_X_P(2)), the single omni mass has none
    m = 2.0e4
    acc_rel = G[:2] - u.acc_p[:, 0, :2]
    np.testing.assert_allclose(a.force_p[:, 0, :2], b.force_p[:, 0, :2] - m * acc_rel,
                               rtol=0, atol=1e-9 * np.abs(b.force_p).max())


@pytest.mark.parametrize("mode", [2, 3])
@pytest.mark.parametrize("seed", range(3))
def test_omni_with_a_linear_spring_table_is_the_linear_spring(mode, seed):
    """The table is read at |q| and applied along q / |q| (F_k): a linear table F = k r gives
    k q on every axis, i.e. the deck's linear spring (with the stops off, as the table turns them off)."""
    rng = np.random.default_rng(seed)
    k = 3.0e4
    r = np.array([0.0, 0.5, 1.0, 2.0, 3.0])
    table = np.column_stack([r, k * r] * 3)
    lin = omni_params(mode, StC_X_K=k, StC_Y_K=k, StC_Z_K=k, StC_X_KS=0, StC_Y_KS=0, StC_Z_KS=0,
                      StC_X_CS=0, StC_Y_CS=0, StC_Z_CS=0)
    tab = dict(lin, Use_F_TBL=True, NKInpSt=len(table), F_TBL=table)
    a, b = st.Model(lin), st.Model(tab)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.8
    np.testing.assert_allclose(b.deriv(x, u), a.deriv(x, u), rtol=1e-12, atol=1e-12 * np.abs(a.deriv(x, u)).max())
    ya, yb = a.output(x, u), b.output(x, u)
    for name in ("force_p", "moment_p"):
        ref = getattr(ya, name)
        np.testing.assert_allclose(getattr(yb, name), ref, rtol=0, atol=1e-11 * np.abs(ref).max())


@pytest.mark.parametrize("mode", [2, 3])
def test_undamped_omni_keeps_its_jacobi_integral_under_constant_spin(mode):
    """First principles for the rotation terms: with constant w, no base translation, no gravity,
    no damping and no stops, E = M |qd|^2 / 2 + sum k q^2 / 2 - M |w x q|^2 / 2 is conserved
    (Coriolis forces do no work); mode 2 holds the mass in the plane, which keeps it too."""
    p = omni_params(mode, StC_X_C=0, StC_Y_C=0, StC_Z_C=0, StC_X_KS=0, StC_Y_KS=0, StC_Z_KS=0,
                    StC_X_CS=0, StC_Y_CS=0, StC_Z_CS=0, StC_Z_PreLd="none")
    model = st.Model(p, gravity=(0, 0, 0))
    t = np.arange(0, 20.0001, 0.002)
    u = st.Inputs(1, n_times=len(t))
    w = np.array([0.13, -0.21, 0.37])
    u.omega_p = np.broadcast_to(w, (len(t), 1, 3)).copy()
    res = model.simulate(t, u, x0=np.array([[0.4, 0.0, -0.3, 0.1, 0.2 if mode == 3 else 0, 0.0]]), every=50)
    q, v = res.x[:, 0, 0::2], res.x[:, 0, 1::2]
    K, M = vec(p, "StC_{}_K"), p["StC_Omni_M"]
    E = 0.5 * M * np.sum(v ** 2, 1) + 0.5 * np.sum(K * q ** 2, 1) - 0.5 * M * np.sum(np.cross(w, q) ** 2, 1)
    assert np.ptp(q[:, 0]) > 0.5  # it moves
    assert np.ptp(E) < 1e-8 * E[0]
