"""st.simulate_many (StC_SimulateBatch): many devices on one input history in one call.

Against the closed-form free decay of a damped oscillator, and against each device run alone
through Model.simulate (the scalar path, a different code from the batch's structure-of-arrays
kernel): states and loads equal to 1e-12.
"""
import re
import warnings

import numpy as np
import pytest

import stc_tmdi as st
from tests.support.make_ref_states import rotation

M, B, K, C, H = 322.2, 322.2e3, 399.04e3, 42.225e3, 28.9


def tmdi(f=1.0, **extra):
    """The tower-top TMDI of the paper, stiffness scaled by f, stops at 5 cm on x."""
    return {**dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=M, StC_Y_M=M, StC_X_K=K * f,
                   StC_Y_K=K * f, StC_X_C=C, StC_Y_C=C, StC_X_b=B, StC_Y_b=B, StC_T_Z=-H,
                   StC_X_PSP=0.05, StC_X_NSP=-0.05, StC_X_KS=1e6, StC_X_CS=1e4), **extra}


def motion(n, dt=0.01, n_points=1, rotate=True):
    t = np.arange(n) * dt
    u = st.Inputs(n_points, n_times=n)
    acc = np.stack([np.sin(t), 0.5 * np.cos(1.3 * t), 0.1 * np.sin(0.7 * t)], -1)[:, None, :]
    u.acc_p = np.repeat(acc, n_points, axis=1)
    u.acc_t = 0.68 * u.acc_p
    u.omega_p = 0.01 * np.repeat(np.cos(t)[:, None, None] * [1.0, 0.5, 0.2], n_points, axis=1)
    if rotate:
        u.orient_p = rotation(0.02 * np.repeat(np.sin(np.outer(t, [0.9, 1.7, 0.4]) + 0.3)[:, None, :],
                                               n_points, axis=1))
    return t, u


def alone(decks, t, u, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return [st.Model(d, n_points=u.n_points).simulate(t, u, **kw) for d in decks]


def rel(a, b):
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


def test_free_decay_of_every_device_is_the_damped_oscillation():
    """x'' = -(k x + c x') / (m + b) from x(0) = x0 with no base motion: the closed form, per device."""
    f = np.linspace(0.7, 1.3, 70)  # more than one block of devices
    decks = [tmdi(fk, StC_X_PSP=10.0, StC_X_NSP=-10.0, StC_X_DSP=0.1) for fk in f]
    t = np.arange(2001) * 0.002
    res = st.simulate_many(decks, t, st.Inputs(1, n_times=len(t)), every=100)
    for d, fk in enumerate(f):
        wn = np.sqrt(K * fk / (M + B))
        z = C / (2 * (M + B) * wn)
        wd = wn * np.sqrt(1 - z ** 2)
        x = 0.1 * np.exp(-z * wn * res.t) * (np.cos(wd * res.t) + z * wn / wd * np.sin(wd * res.t))
        assert np.max(np.abs(res.x[d, :, 0, 0] - x)) < 1e-9
    assert res.x.shape == (70, 21, 1, 6) and res.force_p.shape == (70, 21, 1, 3)


@pytest.mark.parametrize("interp, sps", [(1, 1), (2, 1), (2, 2)])
@pytest.mark.parametrize("threads", [1, 3])
def test_passive_devices_equal_each_run_alone(interp, sps, threads):
    decks = [tmdi(fk) for fk in np.linspace(0.8, 1.2, 70)]
    decks[3] = tmdi(1.0, StC_Z_DOF=True, StC_Z_M=M, StC_Z_K=K, StC_Z_C=C, StC_Z_PreLd="gravity")
    t, u = motion(1201)
    res = st.simulate_many(decks, t, u, interp_order=interp, samples_per_step=sps, every=7,
                           threads=threads)
    ref = alone(decks, t, u, interp_order=interp, samples_per_step=sps, every=7)
    np.testing.assert_array_equal(res.t, ref[0].t)
    assert np.abs(np.stack([r.x for r in ref])[:, :, 0, 0]).max() > 0.05  # the stops are reached
    assert rel(res.x, np.stack([r.x for r in ref])) < 1e-12
    assert rel(res.x_last, np.stack([r.x_last for r in ref])) < 1e-12
    for name in ("force_p", "moment_p", "force_t", "inerter_force"):
        assert rel(getattr(res, name), np.stack([getattr(r, name) for r in ref])) < 1e-12


def test_initial_states_and_states_only():
    decks = [tmdi(fk) for fk in (0.9, 1.0, 1.1)]
    t, u = motion(301)
    x0 = np.random.default_rng(1).normal(scale=0.02, size=(3, 1, 6))
    res = st.simulate_many(decks, t, u, x0=x0, outputs=False)
    assert res.force_p is None and res.records is None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ref = [st.Model(d).simulate(t, u, x0=x0[k]) for k, d in enumerate(decks)]
    assert rel(res.x, np.stack([r.x for r in ref])) < 1e-12
    np.testing.assert_array_equal(res.x[:, 0], x0)


@pytest.mark.parametrize("method", ["rk4", "abm4"])
def test_other_modes_and_control_run_device_by_device_as_alone(method):
    """Semi-active and active control, omni and TLCD devices, three mesh points, ABM4: the scalar
    path of StC_Simulate, device by device, in the same call."""
    decks = [tmdi(1.0, StC_CMODE=1, StC_SA_MODE=1, StC_X_C_HIGH=5e4, StC_X_C_LOW=1e4,
                  StC_Y_C_HIGH=5e4, StC_Y_C_LOW=1e4), tmdi(0.9), tmdi(1.1, StC_CMODE=3)]
    t, u = motion(401, n_points=3)
    u.cmd_stiff = np.full((401, 3, 3), 3e5)
    u.cmd_damp = np.full((401, 3, 3), 2e4)
    res = st.simulate_many(decks, t, u, method=method, every=3, threads=2)
    ref = alone(decks, t, u, method=method, every=3)
    assert res.x.shape == (3, 134, 3, 6)
    assert rel(res.x, np.stack([r.x for r in ref])) < 1e-12
    assert rel(res.force_p, np.stack([r.force_p for r in ref])) < 1e-12


def test_errors_name_the_device():
    t, u = motion(101)
    with pytest.raises(st.StcError, match="same number of mesh points"):
        st.simulate_many([st.Model(tmdi()), st.Model(tmdi(), n_points=2)], t, u)
    with pytest.raises(st.StcError, match="at least one deck"):
        st.simulate_many([], t, u)
    models = [st.Model(tmdi()) for _ in range(3)]
    models[1].p[0]["K"][0] = np.nan
    with pytest.raises(st.StcError, match="device 2: StC_Simulate: parameter K 1 is not finite"):
        st.simulate_many(models, t, u)
    # an unstable step: the states overflow on device 3, which StC_Simulate then names
    decks = [tmdi(), tmdi(), tmdi(1e5, StC_X_PSP=1e300, StC_X_NSP=-1e300)]
    t2, u2 = motion(20001)
    with pytest.raises(st.StcError) as alone_err, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        st.Model(decks[2]).simulate(t2, u2)
    why = str(alone_err.value).removeprefix("simulate: ")
    assert "is not finite" in why
    with pytest.raises(st.StcError, match="device 3: " + re.escape(why)):
        st.simulate_many(decks, t2, u2, threads=2)
    with pytest.raises(st.StcError, match="threads"):
        st.simulate_many(decks, t, u, threads=0)
