"""Integrators and the batch simulate of the C core: decay, forced response (Eq. 25), order, energy."""
import numpy as np
import pytest

import stc_tmdi as st

M, B, K, C = 322.2, 322.2e3, 399.04e3, 42.225e3  # the paper's tower-top TMDI


def x_tmdi(**over):
    p = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=M, StC_X_K=K, StC_X_C=C, StC_X_b=B,
             StC_T_Z=-28.9)
    p.update(over)
    return st.Model(p, gravity=(0, 0, 0))


def decay(model, x0, dt, n):
    t = np.arange(n) * dt
    u = st.Inputs(1, n_times=n)  # P and T fixed: every field zero
    return model.simulate(t, u, x0=x0)


def test_free_decay_recovers_frequency_and_damping_ratio():
    model = x_tmdi()
    dt, n = 0.01, 6001
    res = decay(model, [[0.5, 0, 0, 0, 0, 0]], dt, n)
    q = res.x[:, 0, 0]
    # A damped linear oscillator sampled at dt obeys q[k+1] = a1 q[k] + a2 q[k-1] exactly; the roots
    # of z^2 - a1 z - a2 are exp(lambda dt) (up to RK4's O((lambda dt)^5) amplification error).
    A = np.column_stack([q[1:-1], q[:-2]])
    a1, a2 = np.linalg.lstsq(A, q[2:], rcond=None)[0]
    z = np.roots([1.0, -a1, -a2])[0]
    lam = np.log(complex(z)) / dt
    wn = abs(lam)
    zeta = -lam.real / wn
    assert wn == pytest.approx(np.sqrt(K / (M + B)), rel=1e-6)
    assert zeta == pytest.approx(C / (2 * np.sqrt(K * (M + B))), rel=1e-6)


def test_energy_never_increases_and_its_loss_is_the_damper_work():
    model = x_tmdi()
    dt, n = 0.002, 20001
    res = decay(model, [[0.3, -0.1, 0, 0, 0, 0]], dt, n)
    q, v = res.x[:, 0, 0], res.x[:, 0, 1]
    energy = 0.5 * (M + B) * v ** 2 + 0.5 * K * q ** 2
    assert np.all(np.diff(energy) <= 1e-12 * energy[0])
    power = C * v ** 2
    # Simpson's rule over pairs of steps
    work = dt / 3 * (power[0:-2:2] + 4 * power[1:-1:2] + power[2::2]).sum()
    assert energy[0] - energy[-1] == pytest.approx(work, rel=1e-6)


def harmonic_series(t, a1, a2, phase, w):
    u = st.Inputs(1, n_times=len(t))
    ap = np.zeros((len(t), 1, 3))
    at = np.zeros((len(t), 1, 3))
    ap[:, 0, 0] = -w ** 2 * a1 * np.sin(w * t)
    at[:, 0, 0] = -w ** 2 * a2 * np.sin(w * t + phase)
    u.acc_p, u.acc_t = ap, at
    return u


def test_harmonic_terminal_motion_matches_the_closed_form_of_eq25():
    """P and T move harmonically with different amplitudes and phases: steady state of Eq. 25."""
    model = x_tmdi(StC_X_C=4 * C)  # more damping: the transient dies within the run
    w = 2 * np.pi * 0.2
    a1, a2, phase = 0.3, 0.1, 0.7
    dt = 0.005
    t = np.arange(0, 400.0 + dt / 2, dt)
    res = model.simulate(t, harmonic_series(t, a1, a2, phase, w), samples_per_step=1,
                         interp_order=2)
    # Eq. 25 in the relative coordinate q = u_m - u_1, complex amplitudes of exp(i w t)
    A1 = -w ** 2 * a1 / 1j  # acceleration amplitudes of a sin(w t): a sin = Im(a e^{iwt})
    A2 = -w ** 2 * a2 * np.exp(1j * phase) / 1j
    Q = (-M * A1 - B * (A1 - A2)) / (K - (M + B) * w ** 2 + 1j * 4 * C * w)
    F = B * (-w ** 2 * Q + A1 - A2)
    last = t > 300.0
    tt = t[last]
    q_exact = np.real(Q * np.exp(1j * w * tt))
    f_exact = np.real(F * np.exp(1j * w * tt))
    q = res.x[last, 0, 0]
    f = res.inerter_force[last, 0, 0]
    assert np.max(np.abs(q - q_exact)) / np.max(np.abs(q_exact)) < 1e-4
    assert np.max(np.abs(f - f_exact)) / np.max(np.abs(f_exact)) < 1e-4
    assert np.max(np.abs(res.force_t[last, 0, 0] - f_exact)) / np.abs(F) < 1e-4


@pytest.mark.parametrize("method", ["rk4", "abm4"])
def test_fourth_order_convergence(method):
    """Error at t = 20 s against a fine solution: the ratio is near 16 when dt halves.

    Two samples per step put every stage time on a sample, so input interpolation adds nothing."""
    model = x_tmdi()
    w = 2 * np.pi * 0.3
    T_end = 20.0

    def run(dt):
        t = np.arange(0, T_end + dt / 4, dt / 2)
        res = model.simulate(t, harmonic_series(t, 0.5, 0.2, 0.4, w), method=method,
                             samples_per_step=2, x0=[[0.2, 0, 0, 0, 0, 0]])
        return res.x[-1, 0, :2]

    ref = run(0.05 / 64)
    errors = [np.abs(run(dt) - ref).max() for dt in (0.2, 0.1, 0.05)]
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    assert all(13.0 < r < 19.0 for r in ratios), ratios


def test_interp_orders_and_every():
    model = x_tmdi()
    w = 2 * np.pi * 0.18
    t = np.arange(0, 50.0 + 1e-9, 0.01)
    u = harmonic_series(t, 0.4, 0.1, 0.3, w)
    full = model.simulate(t, u)
    tenth = model.simulate(t, u, every=10)
    assert len(tenth.t) == (len(t) - 1) // 10 + 1
    np.testing.assert_array_equal(tenth.x, full.x[::10])
    np.testing.assert_array_equal(tenth.force_p, full.force_p[::10])
    quad = model.simulate(t, u, interp_order=2)
    # quadratic interpolation of the input is closer to the exact stage inputs than linear
    t2 = np.arange(0, 50.0 + 1e-9, 0.005)
    exact = model.simulate(t2, harmonic_series(t2, 0.4, 0.1, 0.3, w), samples_per_step=2)
    e_lin = np.abs(full.x[:, 0, 0] - exact.x[:, 0, 0]).max()
    e_quad = np.abs(quad.x[:, 0, 0] - exact.x[:, 0, 0]).max()
    assert e_quad < e_lin / 10


def test_simulate_equals_the_per_step_routines():
    """The batch run is the glue-code loop: UpdateStates then CalcOutput, step after step."""
    rng = np.random.default_rng(2)
    model = x_tmdi(StC_Y_DOF=True, StC_Y_M=100.0, StC_Y_K=2e5, StC_Y_C=1e4, StC_Y_b=5e4)
    n, dt = 40, 0.01
    t = np.arange(n) * dt
    u = st.Inputs(1, n_times=n)
    u.acc_p = rng.normal(size=(n, 1, 3))
    u.acc_t = rng.normal(size=(n, 1, 3))
    u.omega_p = 0.1 * rng.normal(size=(n, 1, 3))
    for method in ("rk4", "abm4"):
        res = model.simulate(t, u, method=method)
        x = model.x0.copy()
        model.reset_history()
        for k in range(n - 1):
            np.testing.assert_allclose(x, res.x[k], rtol=1e-13, atol=1e-15)
            y = model.output(x, u.at(k), t=t[k])
            np.testing.assert_allclose(y.inerter_force, res.inerter_force[k], rtol=1e-13, atol=1e-9)
            model.update_states(t[k], dt, x, [u.at(k), u.at(k + 1)], [t[k], t[k + 1]], method=method)
        np.testing.assert_allclose(x, res.x[-1], rtol=1e-13, atol=1e-15)


def spinning(t, spin):
    """A frame spinning at a constant rate about x: orientation and rotational velocity."""
    u = st.Inputs(1, n_times=len(t))
    c, s = np.cos(spin * t), np.sin(spin * t)
    R = np.zeros((len(t), 1, 3, 3))
    R[:, 0, 0, 0] = 1
    R[:, 0, 1, 1], R[:, 0, 1, 2], R[:, 0, 2, 1], R[:, 0, 2, 2] = c, s, -s, c
    u.orient_p = R
    u.omega_p = np.broadcast_to([spin, 0, 0], (len(t), 1, 3)).copy()
    return u


def test_rotating_orientation_is_interpolated_as_a_rotation():
    """A blade frame spinning at constant rate: the inputs between samples stay rotations."""
    p = dict(StC_DOF_MODE=1, StC_Z_DOF=True, StC_Z_M=6.84, StC_Z_K=7.518e4, StC_Z_C=5.65e3,
             StC_Z_b=6.84e3)  # the paper's blade TMDI along the span
    model = st.Model(p)
    spin, dt = 0.79, 0.05
    t = np.arange(0, 20 + dt / 2, dt)
    lin = model.simulate(t, spinning(t, spin), interp_order=1)
    th = np.arange(0, 20 + dt / 4, dt / 2)  # reference: samples at the half steps, no interpolation
    exact = model.simulate(th, spinning(th, spin), samples_per_step=2)
    scale = np.abs(exact.x[:, 0, 4]).max()
    assert scale > 1e-3  # gravity swings round in the blade frame and drives the z mass
    # a rotation about a fixed axis at constant rate is interpolated exactly by the log map
    np.testing.assert_allclose(lin.x[:, 0, 4], exact.x[:, 0, 4], atol=1e-9 * scale)


@pytest.mark.parametrize("method", ["rk4", "abm4"])
def test_a_run_in_chunks_equals_one_run(method):
    model = x_tmdi()
    w = 2 * np.pi * 0.18
    t = np.arange(0, 30.0 + 1e-9, 0.01)
    u = harmonic_series(t, 0.4, 0.1, 0.3, w)
    whole = model.simulate(t, u, method=method, every=5)
    parts, x0, resume = [], None, False
    for a, b in ((0, 1000), (1000, 2000), (2000, len(t) - 1)):
        piece = st.Inputs(1, n_times=b - a + 1)
        for name, arr in u.series_arrays().items():
            setattr(piece, name, arr[a:b + 1])
        res = model.simulate(t[a:b + 1], piece, x0=x0, method=method, every=5, resume=resume)
        parts.append(res.x if not parts else res.x[1:])
        x0, resume = res.x[-1], True
    np.testing.assert_allclose(np.concatenate(parts), whole.x, rtol=1e-12, atol=1e-14)
