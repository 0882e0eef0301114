"""The step counter n of UpdateStates(t, n, ...) with OpenFAST's meaning: the same n again corrects
that step, n + 1 is the next, anything else an error; a failed step changes nothing."""
import numpy as np
import pytest

import stc_tmdi as st

M, B, K, C = 322.2, 322.2e3, 399.04e3, 42.225e3  # the paper's tower-top TMDI


def x_tmdi():
    return st.Model(dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=M, StC_X_K=K, StC_X_C=C, StC_X_b=B,
                         StC_T_Z=-28.9), gravity=(0, 0, 0))


def forced(t):
    """Accelerations of P and T along x, a harmonic (m/s^2): inputs that change inside every step."""
    w = 2 * np.pi * 0.18
    u = st.Inputs(1, n_times=len(t))
    u.acc_p = np.zeros((len(t), 1, 3))
    u.acc_t = np.zeros((len(t), 1, 3))
    u.acc_p[:, 0, 0] = 0.4 * np.sin(w * t)
    u.acc_t[:, 0, 0] = 0.1 * np.cos(w * t)
    return u


def glue_loop(model, t, u, x0, method="abm4", passes=0, predicted=None):
    """A glue code's loop: step n = k, then `passes` corrections of it (x at t_k restored, the
    same n).  The first pass may see `predicted` inputs at t_{k+1} (an extrapolation), the
    corrections the true ones.  Returns the states at every t, (len(t), 6)."""
    x = np.array(x0, dtype=float).reshape(1, 6)
    out = [x[0].copy()]
    model.reset_history()
    for k in range(len(t) - 1):
        x_k = x.copy()
        for p in range(passes + 1):
            x[:] = x_k
            ahead = predicted.at(k + 1) if (predicted is not None and p == 0 and passes) else u.at(k + 1)
            model.update_states(t[k], t[1] - t[0], x, [u.at(k), ahead], t[k:k + 2], method=method, n=k)
        out.append(x[0].copy())
    return np.array(out)


def test_corrections_repeat_the_step_to_round_off():
    """One or two correction passes per step give ABM4 without corrections: the history slot of
    step n is rewritten, not pushed (pushing made the error first order)."""
    model = x_tmdi()
    t = np.arange(801) * 0.01
    u = forced(t)
    wrong = forced(t + 0.37)  # a poor prediction of the inputs at t_{k+1}
    x0 = [0.2, -0.1, 0, 0, 0, 0]
    plain = glue_loop(model, t, u, x0)
    for passes in (1, 2):
        corrected = glue_loop(model, t, u, x0, passes=passes, predicted=wrong)
        np.testing.assert_allclose(corrected, plain, rtol=1e-13, atol=1e-15)
    # and the prediction pass alone is a different answer: the corrections did the work
    assert np.abs(glue_loop(model, t, wrong, x0) - plain).max() > 1e-6


def test_abm4_with_corrections_keeps_fourth_order_against_the_closed_form():
    """A free decay of x'' = -(K x + C x') / (M + B) (the TMDI on a fixed structure, Eq. 7 with
    the structure at rest) against its closed form, one correction pass per step."""
    wn, zeta = np.sqrt(K / (M + B)), C / (2 * np.sqrt(K * (M + B)))
    wd = wn * np.sqrt(1 - zeta ** 2)
    q0, v0, t_end = 0.3, 0.0, 12.0

    def exact(t):
        a, b = q0, (v0 + zeta * wn * q0) / wd
        return np.exp(-zeta * wn * t) * (a * np.cos(wd * t) + b * np.sin(wd * t))

    errors = []
    for dt in (0.1, 0.05, 0.025):
        t = np.arange(round(t_end / dt) + 1) * dt
        x = glue_loop(x_tmdi(), t, st.Inputs(1, n_times=len(t)), [q0, v0, 0, 0, 0, 0], passes=1)
        errors.append(np.abs(x[:, 0] - exact(t)).max())  # the largest over the run: no lucky point
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    assert all(13.0 < r < 19.0 for r in ratios), (errors, ratios)


@pytest.mark.parametrize("method, steps_before", [("abm4", 6), ("abm4", 1), ("rk4", 6)])
def test_a_failed_step_leaves_x_and_other_as_they_were(method, steps_before):
    """A NaN in the inputs at t + dt fails the step after the derivative at t entered the history
    (ABM4 after its start-up, and during it): x and the other states stay bit for bit."""
    model = x_tmdi()
    t = np.arange(20) * 0.01
    u = forced(t)
    x = np.array([[0.2, -0.1, 0, 0, 0, 0]])
    for k in range(steps_before):
        model.update_states(t[k], 0.01, x, [u.at(k), u.at(k + 1)], t[k:k + 2], method=method, n=k)
    k = steps_before
    bad = u.at(k + 1)
    bad.acc_p = np.full((1, 3), np.nan)
    x_before, other_before = x.copy(), model.other.copy()
    with pytest.raises(st.StcError, match="not finite"):
        model.update_states(t[k], 0.01, x, [u.at(k), bad], t[k:k + 2], method=method, n=k)
    assert x.tobytes() == x_before.tobytes()
    assert model.other.tobytes() == other_before.tobytes()
    # the same step again, with good inputs, is the step of a run that never failed
    model.update_states(t[k], 0.01, x, [u.at(k), u.at(k + 1)], t[k:k + 2], method=method, n=k)
    clean = x_tmdi()
    y = np.array([[0.2, -0.1, 0, 0, 0, 0]])
    for j in range(k + 1):
        clean.update_states(t[j], 0.01, y, [u.at(j), u.at(j + 1)], t[j:j + 2], method=method, n=j)
    assert x.tobytes() == y.tobytes()


@pytest.mark.parametrize("n_next", [5, 2, -1])
def test_a_step_counter_that_jumps_or_goes_back_is_an_error_naming_both(n_next):
    model = x_tmdi()
    t = np.arange(4) * 0.01
    u = forced(t)
    x = np.zeros((1, 6))
    for n in (2, 3):  # the first call after construction may take any n
        model.update_states(t[n - 2], 0.01, x, [u.at(n - 2), u.at(n - 1)], t[n - 2:n], method="abm4", n=n)
    x_before, other_before = x.copy(), model.other.copy()
    with pytest.raises(st.StcError, match=rf"step n = {n_next} after n = 3; expected 3 .* or 4"):
        model.update_states(t[2], 0.01, x, [u.at(2), u.at(3)], t[2:4], method="abm4", n=n_next)
    assert x.tobytes() == x_before.tobytes() and model.other.tobytes() == other_before.tobytes()
    model.reset_history()  # forgets the counter: any n again
    model.update_states(t[2], 0.01, x, [u.at(2), u.at(3)], t[2:4], method="abm4", n=n_next)


def test_default_n_is_the_next_step_and_simulate_counts_its_own_steps():
    model = x_tmdi()
    t = np.arange(11) * 0.01
    u = forced(t)
    res = model.simulate(t, u, method="abm4")
    assert model.other["n_step"].tolist() == [9]  # steps 0 to 9 of a fresh history
    resumed = model.simulate(t + t[-1], forced(t + t[-1]), x0=res.x_last, method="abm4", resume=True)
    assert model.other["n_step"].tolist() == [19]  # a continued run continues the count
    x = resumed.x_last.copy()
    with pytest.raises(st.StcError, match="n = 21 after n = 19"):
        model.update_states(0.2, 0.01, x, [u.at(0), u.at(1)], [0.2, 0.21], method="abm4", n=21)
    model.update_states(0.2, 0.01, x, [u.at(0), u.at(1)], [0.2, 0.21], method="abm4")  # n = 20
    assert model.other["n_step"].tolist() == [20]


@pytest.mark.parametrize("n, words", [(2 ** 31, "step counter is a C int"), ("a", "n must be a whole number"),
                                      (1.5, "n must be a whole number")])
def test_a_step_counter_that_is_not_a_c_int_is_an_error(n, words):
    u = st.Inputs(1)
    with pytest.raises(st.StcError, match=words):
        x_tmdi().update_states(0.0, 0.01, np.zeros((1, 6)), [u, u], [0.0, 0.01], n=n)
