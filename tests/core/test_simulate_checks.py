"""The checks ``Model.simulate`` and ``simulate_many`` make of t and the input history before the
core runs, wherever the bad sample sits (first, middle, last; one of several mesh points), the
finite histories at the edge of the float range that they must let through, and that every array a
run returns is written by the core (none left as it was allocated)."""
import re

import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi.core.inputs import FIELDS
from stc_tmdi.core.series import STEP_BLOCK, input_series
from tests.core.test_core_nonfinite import DECKS

N = 21
T0, DT = 2.0, 0.01


def times(n=N):
    return T0 + np.arange(n) * DT


def runs(deck, n_points):
    """simulate and simulate_many of one deck, each as a function of (t, u)."""
    model = st.Model(deck, n_points=n_points)
    return {"simulate": model.simulate,
            "simulate_many": lambda t, u: st.simulate_many([deck], t, u, n_points=n_points)}


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("k", [0, 9, N - 1])
@pytest.mark.parametrize("name", list(FIELDS))
def test_a_non_finite_sample_of_any_field_is_named_with_its_sample(name, k, value):
    t = times()
    u = st.Inputs(2, n_times=N)
    arr = getattr(u, name).copy()
    arr[k, 1].flat[-1] = value  # the second mesh point's last component: the sample is k still
    arr[N - 1, 0].flat[0] = np.nan  # a later bad sample: the first one is named
    setattr(u, name, arr)
    words = rf"u\.{name}: sample {k} \(t = {T0 + k * DT:.9g} s\) is not finite"
    for what, run in runs(DECKS["tmdi"], 2).items():
        with pytest.raises(st.StcError, match=words):
            run(t, u)
            pytest.fail(f"{what} accepted {value} in {name}[{k}]")


@pytest.mark.parametrize("k", [0, 9, N - 1])
def test_infinities_of_both_signs_are_named_at_the_first(k):
    """+Inf and -Inf in one array sum to NaN; the first of them is named."""
    u = st.Inputs(1, n_times=N)
    acc = np.zeros((N, 1, 3))
    acc[k, 0, 2], acc[N - 1, 0, 0] = np.inf, -np.inf
    u.acc_p = acc
    with pytest.raises(st.StcError, match=rf"u\.acc_p: sample {k} "):
        st.Model(DECKS["tmd"]).simulate(times(), u)


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("k", [0, 9, N - 1])
def test_a_non_finite_time_is_named_with_its_sample(k, value):
    t = times()
    t[k] = value
    for what, run in runs(DECKS["tmd"], 1).items():
        with pytest.raises(st.StcError, match=rf"^t: sample {k} is not finite"):
            run(t, st.Inputs(1, n_times=N))
            pytest.fail(f"{what} accepted t[{k}] = {value}")


@pytest.mark.parametrize("k", [1, 10, N - 1])
def test_one_uneven_step_is_named(k):
    """Step k 5e-6 relative long (the later samples shifted with it): the mean step moves by a
    twentieth of that, within the 1e-6 tolerance of the others, and step k alone is named."""
    t = times()
    t[k:] += 5e-6 * DT
    words = (f"t: samples must be uniform and increasing; t[{k}] - t[{k - 1}] = "
             f"{t[k] - t[k - 1]:.9g} s, expected {(t[-1] - t[0]) / (N - 1):.9g} s")
    for run in runs(DECKS["tmd"], 1).values():
        with pytest.raises(st.StcError, match="^" + re.escape(words) + "$"):
            run(t, st.Inputs(1, n_times=N))


LONG = 3 * STEP_BLOCK + 7  # the bulk test of t takes its steps in blocks: a few, the last short


@pytest.mark.parametrize("k", [STEP_BLOCK, STEP_BLOCK + 1, 2 * STEP_BLOCK + 5, LONG - 1])
def test_a_bad_time_in_a_later_block_is_named(k):
    """NaN, Inf or an uneven step past the first block of steps, at a block's edge or the end."""
    model = st.Model(DECKS["tmd"])
    u = st.Inputs(1, n_times=LONG)
    for value in (np.nan, np.inf, -np.inf):
        t = times(LONG)
        t[k] = value
        with pytest.raises(st.StcError, match=rf"^t: sample {k} is not finite"):
            model.simulate(t, u, every=LONG)
    t = times(LONG)
    t[k:] += 5e-6 * DT
    with pytest.raises(st.StcError, match=rf"^t: samples must be uniform and increasing; "
                                          rf"t\[{k}\] - t\[{k - 1}\]"):
        model.simulate(t, u, every=LONG)


def test_a_non_finite_sample_late_in_a_long_history_is_named():
    model = st.Model(DECKS["tmd"])
    u = st.Inputs(1, n_times=LONG)
    for k in (LONG // 2, LONG - 1):
        acc = np.zeros((LONG, 1, 3))
        acc[k, 0, 1] = np.nan
        u.acc_p = acc
        with pytest.raises(st.StcError, match=rf"^u\.acc_p: sample {k} "):
            model.simulate(times(LONG), u, every=LONG)


@pytest.mark.parametrize("t", [np.zeros(N), T0 - np.arange(N) * DT])
def test_constant_or_decreasing_times_are_refused(t):
    with pytest.raises(st.StcError, match=r"uniform and increasing; t\[1\] - t\[0\]"):
        st.Model(DECKS["tmd"]).simulate(t, st.Inputs(1, n_times=N))


def test_the_tolerance_on_even_steps():
    """A step 1e-7 relative off even is rounding and passes; 1e-5 off is refused, at the end too."""
    model = st.Model(DECKS["tmd"])
    for off, ok in ((1e-7, True), (1e-5, False)):
        t = times()
        t[-1] += off * DT
        if ok:
            model.simulate(t, st.Inputs(1, n_times=N))
        else:
            with pytest.raises(st.StcError, match=rf"t\[{N - 1}\] - t\[{N - 2}\]"):
                model.simulate(t, st.Inputs(1, n_times=N))


def test_late_times_pass_on_the_tolerance_that_grows_with_t():
    """At t = 1e9 s the samples are 1.2e-7 s apart in float64: steps of 1e-4 s are uneven by
    about 1e-3 relative, which the 1e-12 |t| part of the tolerance takes."""
    t = 1e9 + np.arange(N) * 1e-4
    assert np.ptp(np.diff(t)) > 1e-6 * 1e-4  # uneven beyond the relative part alone
    res = st.Model(DECKS["tmd"]).simulate(t, st.Inputs(1, n_times=N))
    np.testing.assert_array_equal(res.t, t[0] + np.arange(N) * ((t[-1] - t[0]) / (N - 1)))


def test_finite_histories_whose_sums_overflow_pass():
    """Values near the float range are finite: their sum overflows, the check must not."""
    n = 1500
    t = np.arange(n) * 1e305  # up to 1.5e308 s; the sum of t is far past the range
    u = st.Inputs(1, n_times=n)
    u.acc_p = np.full((n, 1, 3), 1.5e308) * np.where(np.arange(n) % 3, 1.0, -1.0)[:, None, None]
    u.orient_t = np.full((n, 1, 3, 3), -1.7e308)
    t_back, dt, series, arrays = input_series(t, u, 1)
    assert dt == 1e305 and t_back is t
    assert arrays["acc_p"] is u.acc_p and arrays["orient_t"] is u.orient_t


def test_a_model_runs_on_a_history_whose_unread_field_sums_past_the_range():
    """A TMD never reads node T: 1e308 there passes the checks and changes nothing."""
    t = times()
    u = st.Inputs(1, n_times=N)
    u.acc_p = np.sin(np.arange(N * 3.0)).reshape(N, 1, 3)
    clean = st.Model(DECKS["tmd"]).simulate(t, u)
    u.acc_t = np.full((N, 1, 3), 1e308)
    res = st.Model(DECKS["tmd"]).simulate(t, u)
    np.testing.assert_array_equal(res.x, clean.x)
    np.testing.assert_array_equal(res.records, clean.records)


def test_an_array_is_passed_to_the_core_without_a_copy():
    t = times()
    u = st.Inputs(1, n_times=N)
    u.acc_p = np.ones((N, 1, 3))
    t_back, _dt, _series, arrays = input_series(t, u, 1)
    assert t_back is t and arrays["acc_p"] is u.acc_p


def _poisoned(empty):
    """np.empty whose arrays start as all-ones bytes (NaN doubles), not as whatever was there."""
    def poisoned(*args, **kwargs):
        a = empty(*args, **kwargs)
        a.view(np.uint8)[...] = 0xFF
        return a
    return poisoned


def _zeroed(*args, **kwargs):
    return np.zeros(*args, **kwargs)


def _raw(res):
    return [np.ascontiguousarray(a).view(np.uint8) for a in (res.records, res.t, res.x, res.x_last)]


@pytest.mark.parametrize("method, interp_order, samples_per_step",
                         [("rk4", 1, 1), ("abm4", 2, 1), ("rk4", 2, 2)])
@pytest.mark.parametrize("deck", DECKS)
def test_every_returned_array_is_written_by_the_core(deck, method, interp_order, samples_per_step,
                                                    monkeypatch):
    """Runs with every np.empty array starting as NaN and as zeros return the same bytes: no byte
    of the records, times or states is left as allocated."""
    t = times()
    u = st.Inputs(2, n_times=N)
    u.acc_p = 0.3 * np.sin(np.arange(N * 6.0)).reshape(N, 2, 3)
    u.acc_t = 0.2 * np.cos(np.arange(N * 6.0)).reshape(N, 2, 3)
    u.cmd_force = np.ones((N, 2, 3))
    kw = dict(method=method, interp_order=interp_order, samples_per_step=samples_per_step, every=3)
    got = {}
    for start, empty in (("nan", _poisoned(np.empty)), ("zeros", _zeroed)):
        with monkeypatch.context() as m:
            m.setattr(np, "empty", empty)
            got[start] = [_raw(st.Model(DECKS[deck], n_points=2).simulate(t, u, **kw)),
                          _raw(st.simulate_many([DECKS[deck]] * 2, t, u, n_points=2, **kw))]
    for nan_run, zero_run in zip(got["nan"], got["zeros"]):
        for a, b in zip(nan_run, zero_run):
            np.testing.assert_array_equal(a, b)
