"""The C core's equations (paper Eqs. 19-24): TMD limit, TMDI structure, rotations, frames."""
import numpy as np
import pytest

import stc_tmdi as st
from tests.support.helpers import random_rotation, rel_err

G = np.array([0.0, 0.0, -9.80665])


def tmdi_params(**over):
    p = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_Z_DOF=True,
             StC_X_M=322.2, StC_Y_M=250.0, StC_Z_M=180.0,
             StC_X_K=399.04e3, StC_Y_K=3.1e5, StC_Z_K=2.2e5,
             StC_X_C=42.225e3, StC_Y_C=3.0e4, StC_Z_C=2.0e4,
             StC_X_b=322.2e3, StC_Y_b=1.5e5, StC_Z_b=9.0e4,
             StC_T_X=0.5, StC_T_Y=-0.3, StC_T_Z=-28.9, StC_Z_PreLd="gravity")
    p.update(over)
    for a in "XYZ":  # no inertance on a disabled axis unless asked (it would warn)
        if not p[f"StC_{a}_DOF"] and f"StC_{a}_b" not in over:
            p[f"StC_{a}_b"] = 0.0
    return p



def random_inputs(rng, n=1, scale=1.0):
    u = st.Inputs(n)
    for name in ("acc_p", "acc_t", "omega_p", "alpha_p", "vel_p", "disp_p"):
        setattr(u, name, scale * rng.normal(size=(n, 3)))
    u.orient_p = np.stack([random_rotation(rng) for _ in range(n)])
    u.orient_t = u.orient_p
    return u


def openfast_tmd(p, u, x, gravity=G):
    """OpenFAST's mode-1 TMD (StrucCtrl.f90, b = 0), transcribed independently of the core.

    Returns (dxdt, F_P global, M_P global) for one mesh point.
    """
    R = u.orient_p[0]
    aG, rdd, w, al = R @ gravity, R @ u.acc_p[0], R @ u.omega_p[0], R @ u.alpha_p[0]
    M = np.array([p["StC_X_M"], p["StC_Y_M"], p["StC_Z_M"]])
    K = np.array([p["StC_X_K"], p["StC_Y_K"], p["StC_Z_K"]])
    C = np.array([p["StC_X_C"], p["StC_Y_C"], p["StC_Z_C"]])
    pre = -gravity[2] * M[2] if p.get("StC_Z_PreLd") == "gravity" else 0.0
    acc = -rdd + aG
    acc[2] += pre / M[2]
    d = np.zeros(6)
    d[0], d[2], d[4] = x[1], x[3], x[5]
    d[1] = (w[1] ** 2 + w[2] ** 2 - K[0] / M[0]) * x[0] - C[0] / M[0] * x[1] + acc[0]
    d[3] = (w[0] ** 2 + w[2] ** 2 - K[1] / M[1]) * x[2] - C[1] / M[1] * x[3] + acc[1]
    d[5] = (w[0] ** 2 + w[1] ** 2 - K[2] / M[2]) * x[4] - C[2] / M[2] * x[5] + acc[2]
    FXy = -M[0] * (aG[1] - rdd[1] - (al[2] + w[0] * w[1]) * x[0] - 2 * w[2] * x[1])
    FXz = -M[0] * (aG[2] - rdd[2] + (al[1] - w[0] * w[2]) * x[0] + 2 * w[1] * x[1])
    FYx = -M[1] * (aG[0] - rdd[0] + (al[2] - w[0] * w[1]) * x[2] + 2 * w[2] * x[3])
    FYz = -M[1] * (aG[2] - rdd[2] - (al[0] + w[1] * w[2]) * x[2] - 2 * w[0] * x[3])
    FZx = -M[2] * (aG[0] - rdd[0] - (al[1] + w[0] * w[2]) * x[4] - 2 * w[1] * x[5])
    FZy = -M[2] * (aG[1] - rdd[1] + (al[0] - w[1] * w[2]) * x[4] + 2 * w[0] * x[5])
    F = np.array([K[0] * x[0] + C[0] * x[1] - FYx - FZx,
                  K[1] * x[2] + C[1] * x[3] - FXy - FZy,
                  K[2] * x[4] + C[2] * x[5] - FXz - FYz - pre])
    Mo = np.array([-FYz * x[2] + FZy * x[4], FXz * x[0] - FZx * x[4], -FXy * x[0] + FYx * x[2]])
    return d, R.T @ F, R.T @ Mo



@pytest.mark.parametrize("seed", range(8))
def test_zero_inertance_is_openfast_tmd(seed):
    rng = np.random.default_rng(seed)
    p = tmdi_params(StC_X_b=0.0, StC_Y_b=0.0, StC_Z_b=0.0)
    model = st.Model(p)
    assert not model.is_tmdi and model.num_nodes == 1
    u = random_inputs(rng)
    u.acc_t = np.full((1, 3), np.nan)  # no node T: nothing may read it
    x = rng.normal(size=(1, 6)) * 0.3
    d_ref, f_ref, m_ref = openfast_tmd(p, u, x[0])
    assert rel_err(model.deriv(x, u)[0], d_ref) < 1e-12
    y = model.output(x, u)
    assert rel_err(y.force_p[0], f_ref) < 1e-12
    assert rel_err(y.moment_p[0], m_ref) < 1e-12
    assert np.all(y.force_t == 0) and np.all(y.inerter_force == 0)


def test_tmdi_with_t_at_p_is_tmd_of_mass_m_plus_b_except_gravity_and_rotation():
    """T at P, no rotation: inertia m + b, while gravity and the base motion drive m only (Eqs. 7-17).

    The inerter resists the mass's acceleration relative to T; with T moving with P that is q_dd,
    so it adds b to the inertia of the relative motion and nothing to the forcing."""
    rng = np.random.default_rng(1)
    p = tmdi_params(StC_T_X=0, StC_T_Y=0, StC_T_Z=0, StC_Z_PreLd="none")
    model = st.Model(p)
    u = st.Inputs(1)
    u.acc_p = rng.normal(size=(1, 3))
    u.acc_t = u.acc_p
    x = rng.normal(size=(1, 6))
    d = model.deriv(x, u)[0]
    m = np.array([p["StC_X_M"], p["StC_Y_M"], p["StC_Z_M"]])
    b = np.array([p["StC_X_b"], p["StC_Y_b"], p["StC_Z_b"]])
    k = np.array([p["StC_X_K"], p["StC_Y_K"], p["StC_Z_K"]])
    c = np.array([p["StC_X_C"], p["StC_Y_C"], p["StC_Z_C"]])
    q, v = x[0, 0::2], x[0, 1::2]
    expected = (-k * q - c * v - m * u.acc_p[0] + m * G) / (m + b)
    np.testing.assert_allclose(d[1::2], expected, rtol=1e-14, atol=1e-14 * np.abs(expected).max())
    np.testing.assert_array_equal(d[0::2], v)
    # the inerter force is then b (qdd + a_P - a_T) = b qdd
    y = model.output(x, u)
    np.testing.assert_allclose(y.inerter_force[0], b * d[1::2], rtol=1e-13)


def test_constant_spin_about_local_z_gives_the_centripetal_term_of_eq7():
    p = tmdi_params(StC_Y_DOF=False, StC_Z_DOF=False, StC_Z_PreLd="none")
    model = st.Model(p, gravity=(0, 0, 0))
    spin = 0.79  # rad/s about local z (the rated rotor speed of the paper's blade case)
    u = st.Inputs(1)
    u.omega_p = [0, 0, spin]
    x = np.array([[0.2, 0.05, 0, 0, 0, 0]])
    m, b, k, c = p["StC_X_M"], p["StC_X_b"], p["StC_X_K"], p["StC_X_C"]
    expected = ((m * spin ** 2 - k) * 0.2 - c * 0.05) / (m + b)  # Eq. 7
    assert model.deriv(x, u)[0, 1] == pytest.approx(expected, rel=1e-15)
    # and the Coriolis reaction of Eq. 8 (2 psi_dot x_dot m) loads P along y
    y = model.output(x, u)
    FYx = m * (spin * 0 + 2 * spin * 0.05)  # F_Y,TMDI_X with alpha = 0 and theta_dot = 0
    assert y.force_p_local[0, 1] == pytest.approx(-FYx, rel=1e-14)


def test_frame_invariance_rotates_loads_and_keeps_local_states():
    rng = np.random.default_rng(7)
    p = tmdi_params(StC_Z_PreLd="none")  # "gravity" reads the global g_z: not frame invariant
    u = random_inputs(rng)
    Q = random_rotation(rng)
    u2 = st.Inputs(1)
    for name in ("acc_p", "acc_t", "omega_p", "alpha_p", "vel_p", "disp_p"):
        setattr(u2, name, getattr(u, name) @ Q.T)
    u2.orient_p = u.orient_p @ Q.T
    u2.orient_t = u2.orient_p
    x = rng.normal(size=(1, 6)) * 0.2
    a, b = st.Model(p, gravity=G), st.Model(p, gravity=Q @ G)
    np.testing.assert_allclose(b.deriv(x, u2), a.deriv(x, u), rtol=1e-12, atol=1e-12)
    ya, yb = a.output(x, u), b.output(x, u2)
    for name in ("force_p", "moment_p", "force_t"):
        np.testing.assert_allclose(getattr(yb, name)[0], Q @ getattr(ya, name)[0], rtol=1e-11,
                                   atol=1e-9 * np.abs(getattr(ya, name)).max())
    for name in ("force_p_local", "moment_p_local", "inerter_force"):
        np.testing.assert_allclose(getattr(yb, name), getattr(ya, name), rtol=1e-11,
                                   atol=1e-9 * np.abs(getattr(ya, name)).max())


def test_node_t_position_from_the_local_offset():
    p = tmdi_params()
    R0 = random_rotation(np.random.default_rng(5))
    model = st.Model(p, ref_pos=[[1.0, 2.0, 3.0]], ref_orient=[R0])
    assert model.is_tmdi
    np.testing.assert_allclose(model.ref_pos_t[0] - model.ref_pos_p[0],
                               R0.T @ np.array([0.5, -0.3, -28.9]), rtol=1e-14)


def test_inertance_on_a_disabled_axis_warns_and_does_nothing():
    p = tmdi_params(StC_Y_DOF=False, StC_Z_DOF=False, StC_X_b=0.0, StC_Y_b=1.5e5, StC_Z_b=9e4)
    with pytest.warns(st.StcWarning) as record:
        model = st.Model(p)
    messages = [str(w.message) for w in record]
    assert any("StC_Y_b" in m and "no effect" in m for m in messages)
    assert any("StC_Z_b" in m and "no effect" in m for m in messages)
    assert model.num_nodes == 1 and np.all(model.inertance == 0)


def test_several_mesh_points_equal_separate_models():
    rng = np.random.default_rng(11)
    p = tmdi_params()
    n = 3
    u = random_inputs(rng, n)
    x = rng.normal(size=(n, 6)) * 0.1
    both = st.Model(p, n_points=n)
    d, y = both.deriv(x, u), both.output(x, u)
    one = st.Model(p)
    for i in range(n):
        ui = st.Inputs(1)
        for name in st.INPUT_FIELDS:
            setattr(ui, name, getattr(u, name)[i:i + 1])
        np.testing.assert_array_equal(one.deriv(x[i:i + 1], ui)[0], d[i])
        np.testing.assert_array_equal(one.output(x[i:i + 1], ui).force_p[0], y.force_p[i])


def test_stop_springs_and_preload():
    p = tmdi_params(StC_Y_DOF=False, StC_X_DOF=False, StC_Z_b=0.0, StC_Z_PSP=0.5, StC_Z_NSP=-0.5,
                    StC_Z_KS=1e6, StC_Z_CS=1e4, StC_Z_PreLd="gravity")
    model = st.Model(p)
    u = st.Inputs(1)
    m, k, c = p["StC_Z_M"], p["StC_Z_K"], p["StC_Z_C"]
    # at rest at q = 0: gravity and pre-load cancel
    assert model.deriv(np.zeros((1, 6)), u)[0, 5] == pytest.approx(0.0, abs=1e-12)
    # beyond the positive stop and moving out: spring and damper of the stop
    x = np.array([[0, 0, 0, 0, 0.7, 0.3]])
    stop = 1e6 * (0.5 - 0.7) - 1e4 * 0.3
    expected = (-k * 0.7 - c * 0.3 + m * G[2] + stop + m * 9.80665) / m
    assert model.deriv(x, u)[0, 5] == pytest.approx(expected, rel=1e-13)
    # beyond the stop but moving back: no stop damping
    x[0, 5] = -0.3
    stop = 1e6 * (0.5 - 0.7)
    expected = (-k * 0.7 + c * 0.3 + m * G[2] + stop + m * 9.80665) / m
    assert model.deriv(x, u)[0, 5] == pytest.approx(expected, rel=1e-13)
    # a numeric pre-load is a force in N
    model2 = st.Model(dict(p, StC_Z_PreLd="1234.5"))
    x0 = np.zeros((1, 6))
    assert model2.deriv(x0, u)[0, 5] == pytest.approx((m * G[2] + 1234.5) / m, rel=1e-14)


def test_spring_table_replaces_the_linear_spring_without_double_count():
    table = np.array([[-2, -4e5, -2, -4e5, -2, -4e5], [0, 0, 0, 0, 0, 0], [1, 1e5, 1, 1e5, 1, 1e5],
                      [2, 5e5, 2, 5e5, 2, 5e5]], float)
    p = tmdi_params(StC_Y_DOF=False, StC_Z_DOF=False, StC_X_b=0.0, Use_F_TBL=True, NKInpSt=4,
                    F_TBL=table)
    model = st.Model(p, gravity=(0, 0, 0))
    u = st.Inputs(1)
    for q, f in ((0.5, 0.5e5), (1.5, 3e5), (3.0, 9e5), (-3.0, -6e5)):  # inside and extrapolated
        x = np.array([[q, 0, 0, 0, 0, 0]])
        assert model.deriv(x, u)[0, 1] == pytest.approx(-f / p["StC_X_M"], rel=1e-13)
        assert model.output(x, u).force_p_local[0, 0] == pytest.approx(f, rel=1e-13)


def test_active_control_uses_the_commands():
    p = tmdi_params(StC_CMODE=5, StC_CChan=[1], StC_Y_DOF=False, StC_Z_DOF=False)
    model = st.Model(p, gravity=(0, 0, 0))
    u = st.Inputs(1)
    u.cmd_stiff = [2e5, 0, 0]
    u.cmd_damp = [1e4, 0, 0]
    u.cmd_force = [300.0, 0, 0]
    x = np.array([[0.1, 0.2, 0, 0, 0, 0]])
    m, b = p["StC_X_M"], p["StC_X_b"]
    expected = (-2e5 * 0.1 - 1e4 * 0.2 + 300.0) / (m + b)
    assert model.deriv(x, u)[0, 1] == pytest.approx(expected, rel=1e-14)
    assert model.output(x, u).force_p_local[0, 0] == pytest.approx(2e5 * 0.1 + 1e4 * 0.2 - 300.0)
