"""The C core's semi-active control (StC_CMODE 1, every StC_SA_MODE, DOF modes 1, 2 and 3) against
OpenFAST's StC_GroundHookDamp (transcribed in openfast_stc.py), with the core's Z-brake fix.
"""
import numpy as np
import pytest

import stc_tmdi as st
from tests.support.helpers import rel_err
from tests.support.openfast_stc import (G, omni_params, openfast_ground_hook, openfast_indept,
                                        openfast_omni, random_inputs, tmd_params, vec)


@pytest.mark.parametrize("sa_mode", [1, 2, 3, 4, 5])
@pytest.mark.parametrize("dof_mode", [1, 2, 3])
@pytest.mark.parametrize("seed", range(8))
def test_semi_active_ground_hook_is_openfast(sa_mode, dof_mode, seed):
    rng = np.random.default_rng(1000 * seed + 10 * sa_mode + dof_mode)
    over = dict(StC_CMODE=1, StC_SA_MODE=sa_mode)
    p = tmd_params(**over) if dof_mode == 1 else omni_params(dof_mode, **over)
    model = st.Model(p)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.5  # within 0.2 m of the stops, beyond them and inside
    if dof_mode == 1:
        d_ref, f_ref, m_ref = openfast_indept(p, u, x[0])
    else:
        d_ref, f_ref, m_ref, _ = openfast_omni(p, u, x[0])
    assert rel_err(model.deriv(x, u)[0], d_ref) < 1e-12
    y = model.output(x, u)
    assert rel_err(y.force_p[0], f_ref) < 1e-12
    assert rel_err(y.moment_p[0], m_ref) < 1e-12


def test_semi_active_cases_are_all_reached():
    """The random states of the test above reach every branch: high and low damping, both friction
    signs, and the brake (counted here on the same draws for mode 1)."""
    seen = set()
    for seed in range(8):
        for sa in (1, 2, 3, 4, 5):
            rng = np.random.default_rng(1000 * seed + 10 * sa + 1)
            p = tmd_params(StC_CMODE=1, StC_SA_MODE=sa)
            u = random_inputs(rng)
            x = rng.normal(size=(1, 6)) * 0.5
            model = st.Model(p)
            model.deriv(x, u)
            m = model.misc[0]
            hi = vec(p, "StC_{}_C_HIGH")
            for j in range(3):
                seen.add((sa, "high" if m["C_ctrl"][j] == hi[j] or abs(m["F_fr"][j]) == hi[j] else "low"))
                if m["C_Brake"][j] > 0:
                    seen.add("brake")
                if sa == 4 and m["F_fr"][j] < 0:
                    seen.add("friction<0")
    for sa in (1, 2, 3, 4, 5):
        assert (sa, "high") in seen and (sa, "low") in seen
    assert "brake" in seen and "friction<0" in seen


def test_semi_active_z_brake_reads_z_not_y():
    """OpenFAST's SA mode 3 tests x(3) (y) for the Z negative stop; the core tests z."""
    p = tmd_params(StC_CMODE=1, StC_SA_MODE=3)
    # y = -0.45 < Z_NSP + 0.2 = -0.4 and z moving down: OpenFAST would brake z, although z = 0 is
    # 0.6 m from its stop
    x = np.array([0.0, 0.0, -0.45, 0.0, 0.0, -0.1])
    u = st.Inputs(1)
    model = st.Model(p)
    model.deriv(x[None], u)
    assert model.misc[0]["C_Brake"][2] == 0.0
    Cb_slip = openfast_ground_hook(p, x, x[1::2], np.zeros(3), np.zeros(3), z_brake_slip=True)[1]
    assert Cb_slip[2] == p["StC_Z_C_BRAKE"]  # the difference this test is about
    x[4] = -0.45
    model.deriv(x[None], u)
    assert model.misc[0]["C_Brake"][2] == p["StC_Z_C_BRAKE"]


def test_semi_active_locked_axis_gets_no_friction():
    p = tmd_params(StC_CMODE=1, StC_SA_MODE=4, StC_Y_DOF=False)
    model = st.Model(p)
    y = model.output(np.zeros((1, 6)), st.Inputs(1))
    assert model.misc[0]["F_fr"][1] == 0.0 and model.misc[0]["F_fr"][0] == p["StC_X_C_LOW"]
    assert y.force_p_local[0, 0] == pytest.approx(-p["StC_X_C_LOW"] - p["StC_Y_M"] * G[0], abs=1e-12)
