"""The C core's force modes: the prescribed force and moment series (DOF mode 6) against OpenFAST's
InterpStp (transcribed in openfast_stc.py), and the external controller's force (DOF mode 7).
"""
import numpy as np
import pytest

import stc_tmdi as st
from tests.support.helpers import rel_err
from tests.support.openfast_stc import interp_stp, random_inputs


# ------------------------------------------------------------------------------------------------
# DOF mode 6: prescribed force and moment series
# ------------------------------------------------------------------------------------------------
def random_series(rng, n_rows):
    t = np.sort(rng.uniform(0, 10, size=n_rows))
    t[n_rows // 2] = t[n_rows // 2 - 1]  # a repeated time: a step
    return np.column_stack([t, rng.normal(size=(n_rows, 6)) * [1e5, 1e5, 1e5, 1e6, 1e6, 1e6]])


@pytest.mark.parametrize("coords", [1, 2])
def test_prescribed_forces_are_openfast(coords):
    rng = np.random.default_rng(coords)
    n = 3
    series = [random_series(rng, k) for k in (5, 9, 2)]  # one per mesh point (blades)
    p = dict(StC_DOF_MODE=6, PrescribedForcesCoordSys=coords, PrescribedForces=series)
    model = st.Model(p, n_points=n)
    u = random_inputs(rng, n)
    x = rng.normal(size=(n, 6))
    assert np.all(model.deriv(x, u) == 0)  # no states to advance
    times = np.concatenate([[-1.0, 0.0, 11.0], rng.uniform(-1, 11, size=40)] +
                           [s[:, 0] for s in series])  # before, after, at every sample time
    for t in times:
        y = model.output(x, u, t=t)
        for i, s in enumerate(series):
            loads = np.array([interp_stp(t, s[:, 0], s[:, c], ind=len(s) // 2) for c in range(1, 7)])
            R = u.orient_p[i]
            F, Mo = loads[:3], loads[3:]
            if coords == 2:
                F, Mo = R.T @ F, R.T @ Mo
            assert rel_err(y.force_p[i], F) < 1e-12 or np.all(F == 0)
            assert rel_err(y.moment_p[i], Mo) < 1e-12 or np.all(Mo == 0)
            assert rel_err(y.force_p_local[i], R @ y.force_p[i]) < 1e-12 or np.all(F == 0)
        assert np.all(y.meas_disp == 0) and np.all(y.force_t == 0)


def test_prescribed_series_is_held_outside_its_range_and_steps_at_a_repeated_time():
    s = np.array([[1.0, 10, 0, 0, 0, 0, 0], [2.0, 20, 0, 0, 0, 0, 0], [2.0, 50, 0, 0, 0, 0, 0],
                  [4.0, 70, 0, 0, 0, 0, -1]])
    model = st.Model(dict(StC_DOF_MODE=6, PrescribedForces=s))
    x, u = np.zeros((1, 6)), st.Inputs(1)
    got = [model.output(x, u, t=t).force_p[0, 0] for t in (0.0, 1.0, 1.5, 1.999, 2.0, 3.0, 4.0, 9.0)]
    np.testing.assert_allclose(got, [10, 10, 15, 19.99, 50, 60, 70, 70], rtol=1e-12)
    # simulate writes the series into its outputs at the record times
    t = np.arange(0, 5.0001, 0.5)
    res = model.simulate(t, st.Inputs(1, n_times=len(t)))
    np.testing.assert_allclose(res.force_p[:, 0, 0], [interp_stp(tt, s[:, 0], s[:, 1]) for tt in t], rtol=1e-12)
    assert np.all(res.x == 0)


def test_prescribed_mode_needs_its_series():
    with pytest.raises(st.StcError, match="needs its time series") as exc:
        st.Model(dict(StC_DOF_MODE=6))
    assert exc.value.field == "PrescribedForcesFile"
    with pytest.raises(st.StcError, match="2 prescribed force series for 3 mesh points"):
        st.Model(dict(StC_DOF_MODE=6, PrescribedForces=[np.zeros((2, 7))] * 2), n_points=3)
    with pytest.raises(st.StcError, match=r"shape \(4, 6\)"):
        st.Model(dict(StC_DOF_MODE=6, PrescribedForces=np.zeros((4, 6))))
    bad = np.zeros((3, 7))
    bad[:, 0] = [0.0, 2.0, 1.0]
    with pytest.raises(st.StcError, match="row 3: time 1 s after 2 s"):
        st.Model(dict(StC_DOF_MODE=6, PrescribedForces=bad))
    bad[:, 0] = [0.0, 1.0, 2.0]
    bad[1, 4] = np.nan
    with pytest.raises(st.StcError, match="row 2, column 5 is not finite"):
        st.Model(dict(StC_DOF_MODE=6, PrescribedForces=bad))


# ------------------------------------------------------------------------------------------------
# DOF mode 7: force from an external controller
# ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("cmode", [3, 5])
def test_external_force_is_the_command_at_p_in_global_coordinates(cmode):
    rng = np.random.default_rng(cmode)
    n = 2
    p = dict(StC_DOF_MODE=7, StC_CMODE=cmode, StC_CChan=[1, 2], PrescribedForcesCoordSys=1)
    model = st.Model(p, n_points=n)
    u = random_inputs(rng, n)
    x = rng.normal(size=(n, 6))
    assert np.all(model.deriv(x, u) == 0)
    y = model.output(x, u)
    np.testing.assert_array_equal(y.force_p, u.cmd_force)  # StC_CalcOutput: y = F_ext, M_ext
    np.testing.assert_array_equal(y.moment_p, u.cmd_moment)
    for i in range(n):
        np.testing.assert_allclose(y.force_p_local[i], u.orient_p[i] @ u.cmd_force[i], rtol=1e-14)
    u.cmd_moment[1, 2] = np.nan
    with pytest.raises(st.StcError, match="mesh point 2: CmdMoment is not finite"):
        model.output(x, u)
