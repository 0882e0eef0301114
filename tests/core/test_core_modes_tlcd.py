"""The C core's TLCD (DOF mode 5) against OpenFAST's equations (transcribed in openfast_stc.py) and
against the small-amplitude natural frequency of a U-tube.
"""
import numpy as np
import pytest

import stc_tmdi as st
from tests.support.helpers import rel_err
from tests.support.openfast_stc import G, openfast_tlcd, random_inputs, tlcd_params


@pytest.mark.parametrize("seed", range(10))
def test_tlcd_is_openfast(seed):
    rng = np.random.default_rng(seed)
    p = tlcd_params()
    model = st.Model(p)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.3
    x[0, 4:] = 0.0
    d_ref, f_ref, m_ref = openfast_tlcd(p, u, x[0])
    d = model.deriv(x, u)[0]
    assert rel_err(d, d_ref) < 1e-12
    y = model.output(x, u)
    assert rel_err(y.force_p[0], f_ref) < 1e-12
    assert rel_err(y.moment_p[0], m_ref) < 1e-12
    assert np.all(y.meas_disp == 0)  # OpenFAST measures the states in modes 1 and 2 only


def test_tlcd_small_amplitude_natural_frequency():
    """OpenFAST's TLCD at rest in gravity g, no head loss: s_dd = 2 rho A s a_G,z / (rho A L_eff)
    = -2 g s / L_eff, L_eff = L - B + r B (the vertical columns' length L - B at area A plus the
    horizontal length B whose liquid moves r times faster, r = area ratio vertical/horizontal, so
    its kinetic energy counts r B).  Hence omega = sqrt(2 g / L_eff)."""
    p = tlcd_params(headLossCoeff_X=0.0, headLossCoeff_Y=0.0)
    model = st.Model(p)
    g = -G[2]
    Leff = np.array([p["L_X"] - p["B_X"] + p["area_ratio_X"] * p["B_X"],
                     p["L_Y"] - p["B_Y"] + p["area_ratio_Y"] * p["B_Y"]])
    omega = np.sqrt(2 * g / Leff)
    x = np.array([[0.01, 0.0, -0.02, 0.0, 0.0, 0.0]])
    d = model.deriv(x, st.Inputs(1))[0]
    np.testing.assert_allclose(d[[1, 3]], -omega ** 2 * x[0, [0, 2]], rtol=1e-14)
    # and a free oscillation at that frequency
    t = np.arange(0, 20.0001, 0.005)
    res = model.simulate(t, st.Inputs(1, n_times=len(t)), x0=x)
    np.testing.assert_allclose(res.x[:, 0, 0], 0.01 * np.cos(omega[0] * t), rtol=0, atol=1e-9)
    np.testing.assert_allclose(res.x[:, 0, 2], -0.02 * np.cos(omega[1] * t), rtol=0, atol=1e-9)
    # the head loss (quadratic in the velocity) dissipates: a 0.3 m oscillation decays
    lossy = st.Model(tlcd_params()).simulate(t, st.Inputs(1, n_times=len(t)), x0=30 * x)
    assert np.abs(lossy.x[-400:, 0, 0]).max() < 0.7 * 0.3


@pytest.mark.parametrize("change, field", [
    (dict(area_ratio_X=0.0), "area_ratio_X"), (dict(area_Y=-1.0), "area_Y"), (dict(rho_Y=0.0), "rho_Y"),
    (dict(L_X=5.0), "L_X"), (dict(B_Y=-1.0), "B_Y"), (dict(headLossCoeff_X=-0.1), "headLossCoeff_X"),
])
def test_tlcd_rules_name_the_field(change, field):
    with pytest.raises(st.StcError) as exc:
        st.validate_fields(tlcd_params(**change))
    assert exc.value.field == field
