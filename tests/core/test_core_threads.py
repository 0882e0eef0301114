"""Threads: one Model shared by several threads gives the results of the same calls one after
another (the GIL is released inside every C call, so shared scratch would be a data race)."""
import threading

import numpy as np
import pytest

import stc_tmdi as st

M, B, K, C, H = 322.2, 322.2e3, 399.04e3, 42.225e3, 28.9
TMDI = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=M, StC_Y_M=M, StC_X_K=K,
            StC_Y_K=K, StC_X_C=C, StC_Y_C=C, StC_X_b=B, StC_Y_b=B, StC_T_Z=-H)
# semi-active ground hook (velocity based): the damping switches on the signs of the mass and P
# velocities, so a torn misc record changes the branch taken, not only a rounding digit
SEMI = dict(TMDI, StC_X_b=0.0, StC_Y_b=0.0, StC_CMODE=1, StC_SA_MODE=1, StC_X_C_HIGH=8e4,
            StC_X_C_LOW=2e3, StC_Y_C_HIGH=8e4, StC_Y_C_LOW=2e3, StC_X_PSP=5, StC_X_NSP=-5,
            StC_Y_PSP=5, StC_Y_NSP=-5)


def _motion(n, dt, f, phase):
    t = np.arange(n) * dt
    w = 2 * np.pi * f
    u = st.Inputs(1, n_times=n)
    ax = -w ** 2 * 0.4 * np.sin(w * t + phase)
    u.acc_p = np.stack([ax, 0.5 * ax, 0 * t], -1)[:, None, :]
    u.vel_p = np.stack([0.4 * w * np.cos(w * t + phase), 0.2 * w * np.cos(w * t + phase), 0 * t],
                       -1)[:, None, :]
    u.acc_t = 0.7 * u.acc_p
    return t, u


def _in_threads(fn, args):
    """fn(*a) for every a in args, all threads released together; results in args' order.  An
    exception in a thread is raised here once all have ended (the first in args' order): a
    thread's own exception would only be printed, and the test pass."""
    out, errors = [None] * len(args), [None] * len(args)
    go = threading.Barrier(len(args))

    def work(k):
        try:
            go.wait()
            out[k] = fn(*args[k])
        except BaseException as exc:  # noqa: BLE001 (re-raised in the calling thread)
            errors[k] = exc

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(args))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for exc in errors:
        if exc is not None:
            raise exc
    return out


def test_a_failing_thread_fails_the_caller():
    def work(k):
        if k == 2:
            raise ValueError(f"thread {k} failed")
        return k

    assert _in_threads(work, [(0,), (1,), (3,)]) == [0, 1, 3]
    with pytest.raises(ValueError, match="thread 2 failed"):
        _in_threads(work, [(0,), (1,), (2,), (3,)])


@pytest.mark.parametrize("params, method", [(TMDI, "rk4"), (SEMI, "rk4"), (SEMI, "abm4")],
                         ids=["tmdi-rk4", "semi-rk4", "semi-abm4"])
def test_one_model_simulated_from_several_threads_gives_the_serial_results(params, method):
    model = st.Model(params)
    cases = [_motion(100_001, 1e-3, f, ph) for f, ph in [(0.18, 0), (0.9, 1), (0.5, 2), (1.3, 3)]]
    serial = [model.simulate(t, u, method=method, every=50) for t, u in cases]
    for _ in range(2):
        shared = _in_threads(lambda t, u: model.simulate(t, u, method=method, every=50), cases)
        for a, b in zip(serial, shared):
            np.testing.assert_array_equal(b.x, a.x)
            np.testing.assert_array_equal(b.force_p, a.force_p)


def test_one_model_stepped_and_evaluated_from_several_threads():
    """deriv, output and RK4 update_states from four threads at once: each thread's own answers."""
    model = st.Model(SEMI)
    rng = np.random.default_rng(3)
    work = []
    for k in range(4):
        u = st.Inputs(1)
        u.acc_p = rng.normal(size=(1, 3))
        u.vel_p = rng.normal(size=(1, 3))
        work.append((rng.normal(size=(1, 6)) * 0.3, u))

    def steps(x, u):
        x, out = x.copy(), []
        for _ in range(3000):
            out.append(model.deriv(x, u)[0, 1])
            out.append(model.output(x, u).force_p[0, 0])
            model.update_states(0.0, 1e-3, x, [u, u], [0.0, 1e-3])
        return np.array(out), x

    serial = [steps(*w) for w in work]
    shared = _in_threads(steps, work)
    for (a, xa), (b, xb) in zip(serial, shared):
        np.testing.assert_array_equal(b, a)
        np.testing.assert_array_equal(xb, xa)


def test_an_error_message_belongs_to_the_call_that_failed():
    """Two threads, one failing on a NaN input and one succeeding: the error names its own field."""
    model = st.Model(TMDI)
    bad = st.Inputs(1)
    bad.acc_p = [[np.nan, 0, 0]]
    good = st.Inputs(1)
    errors = []

    def fail():
        for _ in range(2000):
            try:
                model.deriv(np.zeros((1, 6)), bad)
            except st.StcError as exc:
                errors.append(str(exc))

    def succeed():
        for _ in range(2000):
            model.deriv(np.zeros((1, 6)), good)

    _in_threads(lambda f: f(), [(fail,), (succeed,)])
    assert len(errors) == 2000 and all("P TranslationAcc is not finite" in e for e in errors)
