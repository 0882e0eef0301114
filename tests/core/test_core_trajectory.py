"""One model, one trajectory: what update_states and simulate do to the step counter and ABM4
history they share, sequentially and when a fresh simulate overlaps stepping (a fresh run that
finishes after a step must not undo that step)."""
import numpy as np
import pytest

import stc_tmdi as st
import stc_tmdi.core.model as model_module

DECK = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=322.2, StC_X_K=399.04e3, StC_X_C=42.225e3,
            StC_X_b=322.2e3, StC_T_Z=-28.9)


def _levels(k, dt=0.01):
    u0, u1 = st.Inputs(1), st.Inputs(1)
    u0.acc_p = [[np.sin(k * dt), 0, 0]]
    u1.acc_p = [[np.sin((k + 1) * dt), 0, 0]]
    return [u0, u1], [k * dt, (k + 1) * dt]


def _step(model, x, k, **kw):
    levels, times = _levels(k)
    model.update_states(times[0], 0.01, x, levels, times, method="abm4", **kw)


class _SteppingDuringSimulate:
    """Stands in for the compiled library: its StC_Simulate first takes one update_states step of
    the same model (as another thread would while the fresh run computes), then runs."""

    def __init__(self, lib, model, x):
        self._lib, self._model, self._x, self.steps = lib, model, x, 0

    def __getattr__(self, name):
        return getattr(self._lib, name)

    def StC_Simulate(self, *args):
        _step(self._model, self._x, 5)
        self.steps += 1
        return self._lib.StC_Simulate(*args)


def test_a_fresh_simulate_does_not_undo_a_step_taken_during_it(monkeypatch):
    model, x = st.Model(DECK), np.zeros((1, 6))
    for k in range(5):
        _step(model, x, k, n=k)
    proxy = _SteppingDuringSimulate(model_module.lib, model, x)
    monkeypatch.setattr(model_module, "lib", proxy)
    model.simulate(np.arange(11) * 0.01, st.Inputs(1, n_times=11), method="abm4")
    monkeypatch.undo()
    assert proxy.steps == 1
    assert int(model.other[0]["n_step"]) == 5   # the step, not the fresh run's 9
    _step(model, x, 6, n=6)                      # and the stepping goes on from it


def test_stepping_after_an_unrelated_fresh_simulate_continues_that_run_and_an_explicit_n_says_so():
    model, x = st.Model(DECK), np.zeros((1, 6))
    for k in range(3):
        _step(model, x, k, n=k)
    model.simulate(np.arange(11) * 0.01, st.Inputs(1, n_times=11), method="abm4")
    assert int(model.other[0]["n_step"]) == 9    # the fresh run became the model's trajectory
    with pytest.raises(st.StcError, match="step n = 3 after n = 9"):
        _step(model, x, 3, n=3)


def test_a_continued_simulate_is_one_step_sequence_with_update_states():
    t = np.arange(21) * 0.01
    u = st.Inputs(1, n_times=21)
    u.acc_p = np.sin(t)[:, None, None] * [1.0, 0, 0]
    whole = st.Model(DECK).simulate(t, u, method="abm4")
    model, x = st.Model(DECK), np.zeros((1, 6))
    for k in range(10):
        _step(model, x, k)
    rest = st.Inputs(1, n_times=11)
    rest.acc_p = u.acc_p[10:]
    res = model.simulate(t[10:], rest, x0=x, method="abm4", resume=True)
    np.testing.assert_allclose(res.x_last, whole.x_last, rtol=1e-13, atol=1e-18)
    assert int(model.other[0]["n_step"]) == 19


@pytest.mark.parametrize("t", ["a", None, np.nan, np.inf])
def test_jacobian_time_is_checked(t):
    with pytest.raises(st.StcError, match="t"):
        st.Model(DECK).jacobian(np.zeros((1, 6)), st.Inputs(1), t=t)


@pytest.mark.parametrize("resume", ["no", 1, None])
def test_resume_is_a_bool(resume):
    with pytest.raises(st.StcError, match="resume must be True or False"):
        st.Model(DECK).simulate(np.arange(3) * 0.01, st.Inputs(1, n_times=3), resume=resume)
