"""The Eq. 25 reference model (stc_tmdi.analysis.reference): closed forms, energy, order, conventions."""
import math

import numpy as np
import pytest

from stc_tmdi.errors import StcError
from stc_tmdi.analysis.reference import (half_step_times, read_reference_output, simulate_network,
                                simulate_network_sampled, steady_state_harmonic,
                                write_reference_input)

G = 9.80665
TOWER = dict(m=322.2, b=322.2e3, k=399.04e3, c=42.225e3)       # paper Sec. 3, tower TMDI
COLUMN = dict(m=137.23, b=137.23e3, k=23.0e3, c=1.72e3)        # paper Sec. 3, column TMDI


def fixed(times):
    z = np.zeros_like(times)
    return z, z, z


def harmonic(amp, omega):
    """Terminal u = Re(amp e^{i omega t}) with exact derivatives."""
    def term(times):
        e = amp * np.exp(1j * omega * times)
        return e.real, (1j * omega * e).real, (-omega ** 2 * e).real
    return term


def test_half_step_times():
    t = np.arange(5) * 0.1
    th = half_step_times(t)
    assert len(th) == 9
    np.testing.assert_array_equal(th[0::2], t)
    np.testing.assert_allclose(th[1::2], t[:-1] + 0.05, rtol=0, atol=1e-15)


def test_free_decay_matches_closed_form():
    p = TOWER
    t = np.arange(20001) * 1e-3
    u0 = 0.02
    r = simulate_network(t, **p, terminal1=fixed, terminal2=fixed, um0=u0, vm0=0.0)
    mb = p["m"] + p["b"]
    wn = math.sqrt(p["k"] / mb)                       # inertance adds to the mass: sqrt(k/(m+b))
    zeta = p["c"] / (2.0 * math.sqrt(p["k"] * mb))
    wd = wn * math.sqrt(1.0 - zeta ** 2)
    exact = np.exp(-zeta * wn * t) * (u0 * np.cos(wd * t) + zeta * wn * u0 / wd * np.sin(wd * t))
    assert np.max(np.abs(r["u_m"] - exact)) < 1e-10 * u0
    # fixed terminals: the inerter force is b times the mass acceleration
    np.testing.assert_allclose(r["inerter_force"], p["b"] * r["a_m"], rtol=1e-12, atol=0)
    np.testing.assert_array_equal(r["stroke"], r["u_m"])


def test_decay_frequency_is_sqrt_k_over_m_plus_b():
    p = dict(TOWER, c=0.0)
    dt = 1e-3
    t = np.arange(60001) * dt
    r = simulate_network(t, **p, terminal1=fixed, terminal2=fixed, um0=0.01, vm0=0.0)
    u = r["u_m"]
    i = np.nonzero((u[:-1] > 0) & (u[1:] <= 0))[0]           # downward zero crossings
    tc = t[i] + dt * u[i] / (u[i] - u[i + 1])
    period = np.mean(np.diff(tc))
    expected = 2 * math.pi * math.sqrt((p["m"] + p["b"]) / p["k"])
    assert abs(period / expected - 1.0) < 1e-6
    assert abs(period / (2 * math.pi * math.sqrt(p["m"] / p["k"])) - 1.0) > 0.5


def test_energy_conserved_without_damping():
    p = dict(COLUMN, c=0.0)
    t = np.arange(50001) * 2e-3
    r = simulate_network(t, **p, terminal1=fixed, terminal2=fixed, um0=0.05, vm0=0.01)
    e = 0.5 * (p["m"] + p["b"]) * r["v_m"] ** 2 + 0.5 * p["k"] * r["u_m"] ** 2
    assert np.max(np.abs(e / e[0] - 1.0)) < 1e-9


def test_energy_dissipated_by_the_dashpot():
    p = TOWER
    dt = 1e-3
    t = np.arange(10001) * dt
    r = simulate_network(t, **p, terminal1=fixed, terminal2=fixed, um0=0.05, vm0=0.0)
    e = 0.5 * (p["m"] + p["b"]) * r["v_m"] ** 2 + 0.5 * p["k"] * r["u_m"] ** 2
    assert np.all(np.diff(e) <= 1e-12 * e[0])                 # never gains energy
    power = p["c"] * r["v_m"] ** 2
    lost = np.concatenate([[0.0], np.cumsum(0.5 * dt * (power[1:] + power[:-1]))])
    # E(t) - E(0) = -int c v^2 dt (trapezoid error ~ dt^2)
    assert np.max(np.abs(e - e[0] + lost)) < 1e-6 * e[0]
    assert e[-1] < 0.4 * e[0]                                 # ~exp(-2 zeta wn t) = 0.27


def test_steady_state_harmonic_closed_form():
    p = TOWER
    omega = 2 * math.pi * 0.17
    u1a, u2a = 0.3 + 0.1j, 0.18 * np.exp(0.4j)
    ss = steady_state_harmonic(np.zeros(1), **p, omega=omega, U1=u1a, U2=u2a, g=-G)
    t = np.arange(40001) * 5e-4
    r = simulate_network(t, **p, terminal1=harmonic(u1a, omega), terminal2=harmonic(u2a, omega),
                         g=-G, um0=ss["u_m"][0], vm0=ss["v_m"][0])
    exact = steady_state_harmonic(t, **p, omega=omega, U1=u1a, U2=u2a, g=-G)
    scale = abs(exact["X"])
    assert np.max(np.abs(r["u_m"] - exact["u_m"])) < 1e-9 * scale
    assert np.max(np.abs(r["v_m"] - exact["v_m"])) < 1e-9 * scale * omega
    f_scale = np.max(np.abs(exact["inerter_force"]))
    assert np.max(np.abs(r["inerter_force"] - exact["inerter_force"])) < 1e-8 * f_scale


def test_transient_decays_to_steady_state():
    p = TOWER
    omega = 2 * math.pi * 0.2
    t = np.arange(30001) * 5e-3                                # 150 s, zeta*wn*150 ~ 10
    r = simulate_network(t, **p, terminal1=harmonic(0.2, omega), terminal2=harmonic(0.12, omega))
    exact = steady_state_harmonic(t, **p, omega=omega, U1=0.2, U2=0.12)
    tail = t > 140
    assert np.max(np.abs(r["u_m"][tail] - exact["u_m"][tail])) < 1e-3 * abs(exact["X"])
    assert np.max(np.abs(r["u_m"][:200] - exact["u_m"][:200])) > 1e-2 * abs(exact["X"])


def test_newton_third_law_sign_of_the_inerter_force():
    """m a_m = -k (u_m - u_1) - c (v_m - v_1) - F_T + m g: the mass feels minus the force on T (Eq. 24)."""
    p = COLUMN
    t = np.arange(4001) * 1e-3
    r = simulate_network(t, **p, terminal1=harmonic(0.1, 1.1), terminal2=harmonic(0.3j, 0.7), g=-G)
    lhs = p["m"] * r["a_m"]
    rhs = -p["k"] * r["stroke"] - p["c"] * r["rel_vel"] - r["inerter_force"] + p["m"] * (-G)
    assert np.max(np.abs(lhs - rhs)) < 1e-9 * np.max(np.abs(r["inerter_force"]))
    # and F_T = b (a_m - a_2): pulls T towards the mass' acceleration
    np.testing.assert_allclose(r["inerter_force"], p["b"] * (r["a_m"] - r["a_2"]), rtol=1e-12, atol=1e-9)


def test_gravity_start_up_and_static_offset():
    """Released at rest under gravity (Fig. 7): F_T(0+) = b m g / (m + b); settles at m g / k."""
    p = COLUMN
    t = np.arange(200001) * 1e-2                               # 2000 s, zeta*wn*t ~ 12
    r = simulate_network(t, **p, terminal1=fixed, terminal2=fixed, g=-G)
    mb = p["m"] + p["b"]
    assert r["inerter_force"][0] == pytest.approx(-p["b"] * p["m"] * G / mb, rel=1e-12)
    assert r["stroke"][-1] == pytest.approx(-p["m"] * G / p["k"], rel=1e-4)
    # a pre-load m g on the mass cancels it exactly
    r0 = simulate_network(t[:1000], **p, terminal1=fixed, terminal2=fixed, g=-G, f_ext=p["m"] * G)
    assert np.max(np.abs(r0["stroke"])) < 1e-15


def test_rk4_is_fourth_order():
    p = TOWER
    omega = 2.0
    errs = []
    for dt in (0.04, 0.02):
        t = np.arange(int(round(10 / dt)) + 1) * dt
        ss = steady_state_harmonic(t, **p, omega=omega, U1=0.1, U2=0.05j)
        r = simulate_network(t, **p, terminal1=harmonic(0.1, omega), terminal2=harmonic(0.05j, omega),
                             um0=ss["u_m"][0], vm0=ss["v_m"][0])
        errs.append(abs(r["u_m"][-1] - ss["u_m"][-1]))
    ratio = errs[0] / errs[1]
    assert 12.0 < ratio < 20.0, ratio


def test_callable_and_sampled_forms_agree():
    p = TOWER
    t = np.arange(2001) * 5e-4
    th = half_step_times(t)
    t1, t2 = harmonic(0.1, 1.3), harmonic(0.07 - 0.02j, 2.1)
    r1 = simulate_network(t, **p, terminal1=t1, terminal2=t2, g=-1.0)
    u1, v1, _ = t1(th)
    _, _, a2 = t2(th)
    r2 = simulate_network_sampled(t, **p, u1=u1, v1=v1, a2=a2, g=-1.0)
    for key in ("u_m", "v_m", "a_m", "stroke", "inerter_force"):
        np.testing.assert_array_equal(r1[key], r2[key])
    # the half-step samples are used: perturbing only the mid-step values changes the answer
    a2x = a2.copy()
    a2x[1::2] += 1e-3
    r3 = simulate_network_sampled(t, **p, u1=u1, v1=v1, a2=a2x, g=-1.0)
    assert np.max(np.abs(r3["u_m"] - r2["u_m"])) > 0


def test_gravity_as_function_of_time():
    p = COLUMN
    t = np.arange(101) * 1e-2
    r1 = simulate_network(t, **p, terminal1=fixed, terminal2=fixed, g=lambda tt: -G * np.ones_like(tt))
    r2 = simulate_network(t, **p, terminal1=fixed, terminal2=fixed, g=-G)
    np.testing.assert_array_equal(r1["u_m"], r2["u_m"])


@pytest.mark.parametrize("kwargs, match", [
    (dict(t=np.array([0.0, 0.1, 0.3])), "uniform"),
    (dict(t=np.array([0.0])), "at least two"),
    (dict(m=0.0, b=0.0), "m \\+ b"),
    (dict(k=-1.0), "k must be"),
    (dict(c=float("nan")), "c must be"),
])
def test_bad_arguments_raise_stc_error(kwargs, match):
    args = dict(t=np.arange(11) * 0.1, **TOWER)
    args.update(kwargs)
    with pytest.raises(StcError, match=match):
        simulate_network(args.pop("t"), terminal1=fixed, terminal2=fixed, **args)


def test_bad_samples_and_terminals():
    t = np.arange(11) * 0.1
    with pytest.raises(StcError, match="21 half-step samples"):
        simulate_network_sampled(t, **TOWER, u1=np.zeros(11), v1=np.zeros(21), a2=np.zeros(21))
    with pytest.raises(StcError, match="terminal2"):
        simulate_network(t, **TOWER, terminal1=fixed, terminal2=lambda tt: (tt,))
    with pytest.raises(StcError, match="shape"):
        simulate_network(t, **TOWER, terminal1=lambda tt: (tt[:3], tt[:3], tt[:3]), terminal2=fixed)


def test_reference_file_format(tmp_path):
    t = np.arange(4) * 0.5
    th = half_step_times(t)
    path = tmp_path / "in.csv"
    write_reference_input(path, t, **TOWER, u1=np.sin(th) / 3, v1=np.cos(th) / 7, a2=-np.sin(th), g=-G)
    lines = path.read_text().splitlines()
    assert lines[0] == "m,b,k,c,um0,vm0"
    assert [float(x) for x in lines[1].split(",")[:4]] == [TOWER[k] for k in "mbkc"]
    assert lines[2] == "t,u1,v1,a2,g,f_ext"
    data = np.loadtxt(lines[3:], delimiter=",")
    assert data.shape == (7, 6)
    np.testing.assert_array_equal(data[:, 1], np.sin(th) / 3)     # exact round trip
    out = tmp_path / "out.csv"
    out.write_text("t,u_m\n0,1\n")
    with pytest.raises(StcError, match="expected columns"):
        read_reference_output(out)
