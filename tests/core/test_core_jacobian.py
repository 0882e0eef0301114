"""Analytic Jacobians of the C core (StC_JacobianPInput, StC_JacobianPContState) against central
finite differences of ``deriv`` and ``output`` on random TMDI, TMD and omni cases with rotations,
and their acceleration blocks against closed forms written from Eqs. 19-24 of the paper.

Finite differences: every column is perturbed by h = 1e-4 times its scale (max(1, |value|); an
orientation by a finite rotation of 1e-4 rad, R -> exp(-[h e_k]x) R, the header's convention).
The equations are polynomials of degree at most two in any single input or state (w^2 q, the
reactions' w_a w_c q), so the central difference has no truncation error there; the rotation
columns (and the omni table's |q|) have a truncation error of h^2/6 ~ 2e-9 relative; round-off
is eps / h ~ 2e-12 of the row's size.  The tolerance 1e-6 of the row's size per unit of the
column's scale is 500 times the larger of those, while any wrong or missing term is of order one.
"""
import warnings

import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi._core import lib
from stc_tmdi.core.jacobian import NU, NY, U_NAMES, X_NAMES, Y_NAMES
from tests.support.helpers import random_rotation

AXES = "XYZ"


def quiet_model(params, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.StcWarning)
        return st.Model(params, **kw)


def skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def rotation(v):
    """exp([v]x) by Rodrigues' formula (a rotation by |v| about v)."""
    th = np.linalg.norm(v)
    if th == 0.0:
        return np.eye(3)
    K = skew(v / th)
    return np.eye(3) + np.sin(th) * K + (1.0 - np.cos(th)) * K @ K


def evaluate(model, x, u):
    """dx/dt (n, 6) and the Jacobian rows of the outputs (n, NY), by name."""
    dx = model.deriv(x, u)
    rec = model.output(x, u).records
    y = np.stack([rec[n.split()[0]][:, AXES.index(n.split()[1])] for n in Y_NAMES], axis=1)
    return dx, y


def copy_inputs(u):
    v = st.Inputs(u.n_points)
    v.struct[...] = u.struct
    return v


def perturbed(u, i, name, h):
    """u with input column `name` of mesh point i moved by h (a rotation for an orientation)."""
    v = copy_inputs(u)
    parts = name.split()
    node, field, k = (parts[0], parts[1], AXES.index(parts[2])) if len(parts) == 3 else (None, parts[0], AXES.index(parts[1]))
    rec = v.struct[node] if node else v.struct
    if field == "Orientation":
        e = np.zeros(3)
        e[k] = h
        rec[field][i] = rotation(-e) @ rec[field][i]  # R -> (I - [h e_k]x) R to first order
    else:
        rec[field][i, k] += h
    return v


def input_scale(u, i, name):
    if "Orientation" in name:
        return 1.0
    parts = name.split()
    rec = u.struct[parts[0]] if len(parts) == 3 else u.struct
    return max(1.0, abs(rec[parts[-2]][i, AXES.index(parts[-1])]))


def check_against_fd(model, x, u):
    """Compare every column of both Jacobians of every mesh point with central differences."""
    J = model.jacobian(x, u)
    dx0, y0 = evaluate(model, x, u)
    for i in range(model.n_points):
        cols = [(name, input_scale(u, i, name)) for name in U_NAMES]
        fd_du = np.empty((6 + NY, NU))
        for c, (name, s) in enumerate(cols):
            (dp, yp), (dm, ym) = (evaluate(model, x, perturbed(u, i, name, sgn * 1e-4 * s)) for sgn in (1, -1))
            fd_du[:, c] = np.concatenate([dp[i] - dm[i], yp[i] - ym[i]]) / (2e-4 * s)
        fd_dx = np.empty((6 + NY, 6))
        xs = np.maximum(1.0, np.abs(x[i]))
        for c in range(6):
            res = []
            for sgn in (1, -1):
                xp = x.copy()
                xp[i, c] += sgn * 1e-4 * xs[c]
                res.append(evaluate(model, xp, u))
            fd_dx[:, c] = np.concatenate([res[0][0][i] - res[1][0][i], res[0][1][i] - res[1][1][i]]) / (2e-4 * xs[c])
        an_du = np.concatenate([J.dxdt_du[i], J.y_du[i]])
        an_dx = np.concatenate([J.dxdt_dx[i], J.y_dx[i]])
        us = np.array([s for _, s in cols])
        f0 = np.abs(np.concatenate([dx0[i], y0[i]]))
        row = f0 + np.abs(an_du) @ us + np.abs(an_dx) @ xs + 1e-300  # the row's size
        for an, fd, sc, what in ((an_du, fd_du, us, U_NAMES), (an_dx, fd_dx, xs, X_NAMES)):
            err = np.abs(an - fd) * sc / row[:, None]
            r, c = np.unravel_index(np.argmax(err), err.shape)
            rows = X_NAMES + Y_NAMES
            assert err[r, c] < 1e-6, (f"mesh point {i}: d({rows[r]})/d({what[c]}): analytic {an[r, c]:.9g}, "
                                      f"finite difference {fd[r, c]:.9g}")


def random_inputs(rng, n):
    u = st.Inputs(n)
    for name in ("acc_p", "omega_p", "alpha_p", "vel_p", "disp_p", "acc_t", "vel_t", "disp_t",
                 "omega_t", "alpha_t", "cmd_moment"):
        setattr(u, name, rng.normal(size=(n, 3)))
    u.cmd_stiff = rng.uniform(1e3, 1e5, size=(n, 3))
    u.cmd_damp = rng.uniform(1e2, 1e4, size=(n, 3))
    u.cmd_brake = rng.uniform(0.0, 1e3, size=(n, 3))
    u.cmd_force = 1e3 * rng.normal(size=(n, 3))
    u.orient_p = np.stack([random_rotation(rng) for _ in range(n)])
    u.orient_t = np.stack([random_rotation(rng) for _ in range(n)])
    return u


TABLE = np.array([[-2.0, -6.5e4, -2.0, -5e4, -2.0, -4e4], [-0.5, -9e3, -0.4, -8e3, -0.3, -6e3],
                  [0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.25, 5e3, 0.3, 7e3, 0.2, 3e3],
                  [0.6, 2.2e4, 0.7, 2.5e4, 0.5, 1.4e4], [1.5, 9e4, 1.2, 6e4, 1.0, 4e4]])


def control(rng, params):
    """A random control mode (passive, semi-active 1-5, active user or DLL), spring table or not."""
    cmode = int(rng.choice([0, 1, 3, 5]))
    params.update(StC_CMODE=cmode, StC_SA_MODE=int(rng.integers(1, 6)))
    if cmode == 5:
        params["StC_CChan"] = [1, 2]
    if rng.random() < 0.25:
        params.update(Use_F_TBL=True, NKInpSt=len(TABLE), F_TBL=TABLE)
    for a in AXES:
        params.update({f"StC_{a}_PSP": rng.uniform(0.3, 1.0), f"StC_{a}_NSP": -rng.uniform(0.3, 1.0),
                       f"StC_{a}_KS": rng.uniform(1e4, 1e5), f"StC_{a}_CS": rng.uniform(1e2, 1e4),
                       f"StC_{a}_C_HIGH": rng.uniform(1e3, 1e4), f"StC_{a}_C_LOW": rng.uniform(1e2, 1e3),
                       f"StC_{a}_C_BRAKE": rng.uniform(1e3, 1e4)})
    return params


def tmdi_case(seed):
    rng = np.random.default_rng(seed)
    p = dict(StC_DOF_MODE=1, StC_Z_PreLd="gravity", StC_T_Z=-12.0)
    dof = rng.random(3) < 0.85
    dof[int(rng.integers(3))] = True
    for j, a in enumerate(AXES):
        p.update({f"StC_{a}_DOF": bool(dof[j]), f"StC_{a}_M": rng.uniform(100.0, 1e3),
                  f"StC_{a}_K": rng.uniform(1e3, 1e5), f"StC_{a}_C": rng.uniform(1e2, 1e4),
                  f"StC_{a}_b": rng.uniform(0.0, 1e5) if rng.random() < 0.8 else 0.0})
    n = 2 if seed % 10 == 0 else 1
    model = quiet_model(control(rng, p), n_points=n)
    return model, 0.7 * rng.normal(size=(n, 6)), random_inputs(rng, n)


def omni_case(mode, seed):
    rng = np.random.default_rng(1000 + seed)
    p = dict(StC_DOF_MODE=mode, StC_Omni_M=rng.uniform(1e2, 1e3), StC_Z_PreLd="gravity")
    for a in AXES:
        p.update({f"StC_{a}_K": rng.uniform(1e3, 1e5), f"StC_{a}_C": rng.uniform(1e2, 1e4)})
    model = quiet_model(control(rng, p))
    return model, 0.7 * rng.normal(size=(1, 6)), random_inputs(rng, 1)


@pytest.mark.parametrize("chunk", range(10))
def test_tmdi_jacobians_are_the_finite_differences(chunk):
    """200 random mode-1 cases (TMDI and TMD axes, locked axes, stops, table, every control mode)."""
    for seed in range(20 * chunk, 20 * chunk + 20):
        check_against_fd(*tmdi_case(seed))


@pytest.mark.parametrize("mode", [2, 3])
def test_omni_jacobians_are_the_finite_differences(mode):
    for seed in range(40):
        check_against_fd(*omni_case(mode, seed))


def paper_tmdi(**over):
    """The tower TMDI of the paper on three axes (m = 322.2 kg, b = 322.2 Mg on x)."""
    p = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_Z_DOF=True, StC_T_Z=-28.9,
             StC_X_M=322.2, StC_Y_M=250.0, StC_Z_M=180.0, StC_X_K=3.99e5, StC_Y_K=3.1e5,
             StC_Z_K=2.2e5, StC_X_C=4.2e4, StC_Y_C=3e4, StC_Z_C=2e4, StC_X_b=322.2e3,
             StC_Y_b=1e5, StC_Z_b=5e4, StC_Z_PreLd="none")
    p.update(over)
    return p


def test_acceleration_blocks_are_the_closed_forms():
    """Eqs. 20-24 written out: the mass equation (Eq. 22's B) has -(m + b) rdd_P + b rdd_T over
    m + b, so d(qdd_j)/da_P = -R_j and d(qdd_j)/da_T = b_j / (m_j + b_j) R_j (rows of P's DCM);
    the load at T, b (qdd + rdd_P - rdd_T) (Eq. 24), has d/da_T = -m b / (m + b) in the local frame
    and d/da_P = 0; at P (Eq. 23) only the other axes' masses follow P's acceleration through the
    reactions (Eqs. 8, 13, 18): dF_P/da_P = -diag(m_y + m_z, m_x + m_z, m_x + m_y) locally."""
    rng = np.random.default_rng(7)
    p = paper_tmdi()
    model = st.Model(p)
    m = np.array([p["StC_X_M"], p["StC_Y_M"], p["StC_Z_M"]])
    b = np.array([p["StC_X_b"], p["StC_Y_b"], p["StC_Z_b"]])
    for _ in range(20):
        u = random_inputs(rng, 1)
        R = u.orient_p[0]
        J = model.jacobian(rng.normal(size=(1, 6)), u)
        aP = [J.column(f"P TranslationAcc {a}") for a in AXES]
        aT = [J.column(f"T TranslationAcc {a}") for a in AXES]
        FP = [J.row(f"ForceP {a}") for a in AXES]
        FT = [J.row(f"ForceT {a}") for a in AXES]
        close = dict(rtol=1e-13, atol=1e-13 * b.max())
        np.testing.assert_allclose(J.y_du[0][np.ix_(FT, aT)], R.T @ np.diag(-m * b / (m + b)) @ R, **close)
        np.testing.assert_allclose(J.y_du[0][np.ix_(FT, aP)], 0.0, **close)
        transverse = np.array([m[1] + m[2], m[0] + m[2], m[0] + m[1]])
        np.testing.assert_allclose(J.y_du[0][np.ix_(FP, aP)], -R.T @ np.diag(transverse) @ R, **close)
        np.testing.assert_allclose(J.y_du[0][np.ix_(FP, aT)], 0.0, **close)
        np.testing.assert_allclose(J.dxdt_du[0][1::2][:, aP], -R, rtol=1e-14, atol=1e-14)
        np.testing.assert_allclose(J.dxdt_du[0][1::2][:, aT], np.diag(b / (m + b)) @ R, rtol=1e-14, atol=1e-14)
        assert not J.dxdt_du[0][0::2][:, aP + aT].any()  # Eq. 20: rows 1, 3, 5 are the velocities
    # the number of the issue: -m b / (m + b) = -321.9 kg for the paper's tower TMDI
    assert -322.2 * 322.2e3 / (322.2 + 322.2e3) == pytest.approx(-321.878, abs=1e-3)


def test_state_blocks_are_eq_21():
    """Without rotation, dxdt/dx is Eq. 21's A: 1 above the diagonal, -k/(m+b) and -c/(m+b)."""
    p = paper_tmdi()
    J = st.Model(p).jacobian(np.full((1, 6), 0.01), st.Inputs(1))
    A = np.zeros((6, 6))
    for j, a in enumerate(AXES):
        meff = p[f"StC_{a}_M"] + p[f"StC_{a}_b"]
        A[2 * j, 2 * j + 1] = 1.0
        A[2 * j + 1, 2 * j] = -p[f"StC_{a}_K"] / meff
        A[2 * j + 1, 2 * j + 1] = -p[f"StC_{a}_C"] / meff
    np.testing.assert_allclose(J.dxdt_dx[0], A, rtol=1e-15, atol=0.0)


def test_names_follow_the_registry():
    assert (NU, NY, len(X_NAMES)) == (51, 24, 6)
    assert U_NAMES[lib.STC_JAC_U_T_TRANSLATIONACC] == "T TranslationAcc X"
    assert U_NAMES[lib.STC_JAC_U_P_ORIENTATION + 2] == "P Orientation Z"
    assert U_NAMES[lib.STC_JAC_U_CMDFORCE] == "CmdForce X"
    assert Y_NAMES[lib.STC_JAC_Y_INERTERFORCE + 1] == "InerterForce Y"
    assert Y_NAMES[:3] == ("ForceP X", "ForceP Y", "ForceP Z") and X_NAMES[0] == "StC_x 1"
    from stc_tmdi._core import ffi
    name, msg = ffi.new("const char **"), ffi.new("char[]", lib.STC_MSG_LEN)
    assert lib.StC_JacobianName(lib.STC_JAC_TABLE_U, NU, name, msg) == lib.STC_SEVERE
    assert name[0] == ffi.NULL and b"entries 0 to 50" in ffi.string(msg)
    assert lib.StC_JacobianName(99, 0, name, msg) == lib.STC_SEVERE


@pytest.mark.parametrize("params, mode_text", [
    (dict(StC_DOF_MODE=0), "StC_DOF_MODE 0 (none)"),
    (dict(StC_DOF_MODE=5, L_X=7.9, B_X=6.6, area_X=2.0, area_ratio_X=0.9, headLossCoeff_X=2.5,
          rho_X=1000.0, L_Y=3.6, B_Y=2.2, area_Y=1.2, area_ratio_Y=2.7, headLossCoeff_Y=0.6,
          rho_Y=1000.0), "StC_DOF_MODE 5 (TLCD)"),
    (dict(StC_DOF_MODE=6, PrescribedForces=np.array([[0.0, 1, 2, 3, 4, 5, 6], [1.0, 1, 2, 3, 4, 5, 6]])),
     "StC_DOF_MODE 6 (prescribed force)"),
    (dict(StC_DOF_MODE=7, StC_CMODE=3), "StC_DOF_MODE 7 (external force)"),
])
def test_other_modes_say_the_jacobian_is_not_available(params, mode_text):
    model = quiet_model(params)
    with pytest.raises(st.StcError, match=mode_text.replace("(", r"\(").replace(")", r"\)")) as e:
        model.jacobian(np.zeros((1, 6)), st.Inputs(1))
    assert e.value.status == lib.STC_SEVERE
