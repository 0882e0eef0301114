"""The integrators' stability on a deck's own modes: the ABM4 limit of stc_tmdi.core.stability
(the roots of its predictor-corrector polynomial) against the C integrator itself on undamped and
lightly damped oscillators, and the warnings of simulate and the driver."""
import warnings

import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi.cli import main
from stc_tmdi.core import stability

OMEGA = 2.0  # rad/s: an X-only TMD of unit mass, k = omega^2, no stops, no gravity


def oscillator(zeta):
    return st.Model(dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=1.0, StC_X_K=OMEGA ** 2,
                         StC_X_C=2 * zeta * OMEGA, StC_X_PSP=1e3, StC_X_NSP=-1e3),
                    gravity=(0, 0, 0))


def amplitude_growth_per_step(zeta, wdt, n_steps):
    """Free decay by the C core's ABM4: the amplitude's growth factor per step, from the energy
    at the end of the run against that after the start-up (parasitic roots decayed)."""
    model = oscillator(zeta)
    dt = wdt / OMEGA
    t = np.arange(n_steps + 1) * dt
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.StcWarning)
        res = model.simulate(t, st.Inputs(1, n_times=len(t)), x0=[[1.0, 0, 0, 0, 0, 0]],
                             method="abm4")
    q, v = res.x[:, 0, 0], res.x[:, 0, 1]
    # the energy of the damped oscillator's mode at the states: q^2 + ((v + zeta w q) / w_d)^2
    wd = OMEGA * np.sqrt(1 - zeta ** 2)
    amp = np.sqrt(q ** 2 + ((v + zeta * OMEGA * q) / wd) ** 2)
    k0 = 50
    return (amp[-1] / amp[k0]) ** (1.0 / (n_steps - k0)) * np.exp(zeta * wdt)  # the physical decay taken out


@pytest.mark.parametrize("wdt", [0.3, 0.5, 0.8])
def test_abm4_gains_energy_on_an_undamped_axis_as_its_polynomial_says(wdt):
    measured = amplitude_growth_per_step(0.0, wdt, 4000)
    predicted = stability.abm4_growth(1j * wdt)
    assert measured > 1.0  # energy the oscillator does not have
    assert measured - 1 == pytest.approx(predicted - 1, rel=0.02)
    # and near the origin the edge of the region is Re z = -0.159 (Im z)^6 (the docstring)
    assert stability.abm4_growth(0.1j) - 1 == pytest.approx(0.159 * 0.1 ** 6, rel=0.01)


@pytest.mark.parametrize("zeta, n_steps", [(0.001, 20000), (0.01, 20000), (0.1, 2000)])
def test_the_abm4_limit_separates_decay_from_growth_in_the_c_integrator(zeta, n_steps):
    """3 % either side of the limit the growth is 5e-5 (zeta 0.001) to 0.04 (zeta 0.1) per step:
    enough steps to see it, not so many that it overflows."""
    limit = stability.abm4_limit(zeta, 3.0)
    assert 0.3 < limit < 1.3
    for wdt, grows in [(0.97 * limit, False), (1.03 * limit, True)]:
        model = oscillator(zeta)
        dt = wdt / OMEGA
        t = np.arange(n_steps + 1) * dt
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", st.StcWarning)
            res = model.simulate(t, st.Inputs(1, n_times=len(t)), x0=[[1.0, 0, 0, 0, 0, 0]],
                                 method="abm4", every=n_steps // 200)
        late = np.abs(res.x[-20:, 0, 0]).max()
        assert (late > 1.0) == grows, (zeta, wdt, late)


def test_the_limit_of_a_lightly_damped_pole_follows_the_sixth_power_edge():
    """omega dt ~ (zeta / 0.159)^(1/5) for small zeta (the docstring's estimate)."""
    for zeta in (1e-5, 1e-4):
        assert stability.abm4_limit(zeta, 3.0) == pytest.approx((zeta / 0.159) ** 0.2, rel=0.05)


def test_simulate_warns_past_the_abm4_limit_and_not_below():
    model = oscillator(0.01)
    limit = stability.abm4_limit(0.01, 3.0) / OMEGA
    for dt, warned in [(0.9 * limit, False), (1.03 * limit, True)]:
        t = np.arange(11) * dt
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            model.simulate(t, st.Inputs(1, n_times=11), method="abm4")
        texts = [str(w.message) for w in caught if issubclass(w.category, st.StcWarning)]
        assert bool(texts) == warned, texts
        if warned:
            assert "past ABM4's stability limit" in texts[0] and "axis X" in texts[0]
            assert f"dt < {limit:.3g} s" in texts[0]
    with warnings.catch_warnings():  # RK4 at the same step is well inside its region
        warnings.simplefilter("error", st.StcWarning)
        model.simulate(np.arange(11) * 1.03 * limit, st.Inputs(1, n_times=11), method="rk4")
        # a continued run does not warn again
        model.simulate(np.arange(11) * 1.03 * limit, st.Inputs(1, n_times=11), method="abm4",
                       resume=True)


def test_semi_active_damping_is_its_low_one():
    p = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=1.0, StC_X_K=4.0, StC_X_C=4.0, StC_CMODE=1,
             StC_SA_MODE=1, StC_X_C_HIGH=2.0, StC_X_C_LOW=0.004)
    axes, omega, zeta = stability.axis_modes(st.Model(p))
    assert axes == ["X"] and omega[0] == 2.0 and zeta[0] == pytest.approx(0.001)


def test_the_driver_warns_an_abm4_run_past_its_limit(tmp_path, capsys):
    deck = tmp_path / "osc.dat"
    st.write_deck(st.new_deck(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=False, StC_Z_DOF=False,
                              StC_X_M=1.0, StC_X_K=4.0, StC_X_C=0.04, StC_X_PSP=1e3,
                              StC_X_NSP=-1e3), str(deck))
    rc = main(["run", str(deck), "--motion", "harmonic:f=0.1,ax=0.01", "--tmax", "20", "--dt", "0.5",
               "--method", "abm4", "-o", str(tmp_path / "x"), "-q"])
    err = capsys.readouterr().err
    assert rc == 0 and "warning: dt = 0.5 s is past ABM4's stability limit" in err
    assert err.count("stability limit") == 1  # once for the run, not once per chunk
