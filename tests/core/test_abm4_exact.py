"""ABM4 against exact solutions: a free damped TMDI and a harmonically driven one, with the order.

The paper's tower-top TMDI along x (m 322.2 kg, b 322.2 Mg, k 399.04 kN/m, c 42.225 kN s/m), P and
T prescribed, no gravity: (m + b) q'' + c q' + k q = -m a_P - b (a_P - a_T) (Eqs. 7 and 25), whose
solution is closed form.  Errors are the largest over the run of |q - q_exact| and
|v - v_exact| / omega_n (one length scale for both states).

Why the bands.  A fourth-order method's global error is e(h) = C h^4 (1 + O(omega h)), so halving h
divides it by 16 (1 + O(omega h)); with omega h <= 0.1 here the correction is a few per cent
(measured: about 2 % from h = 0.05 to 0.025, under 1 % from 0.025 to 0.0125), while third or fifth order
would give 8 or 32.  The band 15 to 17.5 therefore tells fourth order from its neighbours with
room for the O(omega h) term.  The errors (>= 2e-8 of a 0.3 m motion) are far above round-off
(~1e-16 per step, 1600 steps).
"""
import numpy as np
import pytest

import stc_tmdi as st

M, B, K, C = 322.2, 322.2e3, 399.04e3, 42.225e3
WN = np.sqrt(K / (M + B))
ZETA = C / (2 * np.sqrt(K * (M + B)))
WD = WN * np.sqrt(1 - ZETA ** 2)
T_END = 20.0
STEPS = (0.05, 0.025, 0.0125)                 # omega_n h = 0.056, 0.028, 0.014
AM4_ERROR_CONSTANT = 19 / 720                 # Adams-Moulton, 3 steps, order 4: LTE -19/720 h^5 y^(5)


def model():
    return st.Model(dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=M, StC_X_K=K, StC_X_C=C, StC_X_b=B,
                         StC_T_Z=-28.9), gravity=(0, 0, 0))


def free_exact(t, q0, v0):
    """Underdamped free vibration from q(0) = q0, q'(0) = v0 (m, m/s)."""
    c1, c2 = q0, (v0 + ZETA * WN * q0) / WD
    e = np.exp(-ZETA * WN * t)
    q = e * (c1 * np.cos(WD * t) + c2 * np.sin(WD * t))
    v = -ZETA * WN * q + e * WD * (-c1 * np.sin(WD * t) + c2 * np.cos(WD * t))
    return q, v


def forced_exact(t, q0, v0, w, a1, a2, phase):
    """a_P = -w^2 a1 sin(w t), a_T = -w^2 a2 sin(w t + phase) (P and T moving harmonically):
    the steady state by complex amplitude, plus the free vibration that meets the initial state."""
    AP, AT = -w ** 2 * a1 / 1j, -w ** 2 * a2 * np.exp(1j * phase) / 1j   # a(t) = Re(A e^{iwt})
    Q = (-M * AP - B * (AP - AT)) / (K - (M + B) * w ** 2 + 1j * C * w)
    qp, vp = np.real(Q * np.exp(1j * w * t)), np.real(1j * w * Q * np.exp(1j * w * t))
    qh, vh = free_exact(t, q0 - Q.real, v0 - (1j * w * Q).real)
    return qp + qh, vp + vh


def error(res, q, v):
    return max(np.abs(res.x[:, 0, 0] - q).max(), np.abs(res.x[:, 0, 1] - v).max() / WN)


def run_free(h, q0, v0):
    t = np.arange(0, T_END + h / 2, h)
    res = model().simulate(t, st.Inputs(1, n_times=len(t)), x0=[[q0, v0, 0, 0, 0, 0]], method="abm4")
    return error(res, *free_exact(res.t, q0, v0))


def run_forced(h, samples_per_step, interp_order, q0=0.2, v0=0.0, w=2 * np.pi * 0.3, a1=0.5, a2=0.2,
               phase=0.4):
    t = np.arange(0, T_END + h / (2 * samples_per_step), h / samples_per_step)
    u = st.Inputs(1, n_times=len(t))
    ap, at = np.zeros((len(t), 1, 3)), np.zeros((len(t), 1, 3))
    ap[:, 0, 0] = -w ** 2 * a1 * np.sin(w * t)
    at[:, 0, 0] = -w ** 2 * a2 * np.sin(w * t + phase)
    u.acc_p, u.acc_t = ap, at
    res = model().simulate(t, u, x0=[[q0, v0, 0, 0, 0, 0]], method="abm4", samples_per_step=samples_per_step,
                           interp_order=interp_order)
    assert np.abs(res.x[:, 0, 0]).max() > 0.1                       # a real motion, not a near-zero one
    return error(res, *forced_exact(res.t, q0, v0, w, a1, a2, phase))


def test_free_decay_error_is_fourth_order():
    errors = [run_free(h, 0.3, -0.1) for h in STEPS]
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    assert all(15.0 < r < 17.5 for r in ratios), ratios


def test_free_decay_error_is_the_adams_moulton_leading_term():
    """The size of the error, not only its rate, from the corrector's error constant.

    In PECE mode ABM4's local error is the corrector's, (19/720) h^5 y^(5).  For a mode e^{lambda t}
    (|lambda| = omega_n) each step is off by the relative (19/720) |lambda h|^5, so after t/h steps
    the error is (19/720) omega_n^5 h^4 t A e^{-zeta omega_n t}, A the amplitude; its largest value
    over [0, T] is at t = min(T, 1 / (zeta omega_n)).  Higher terms are relative O(omega_n h): the band
    2 omega_n h holds them with a factor of 2-3 to spare (measured 1.0 % and 0.3 %)."""
    q0, v0 = 0.3, -0.1
    amplitude = np.hypot(q0, (v0 + ZETA * WN * q0) / WD)
    t_max = min(T_END, 1 / (ZETA * WN))
    for h in STEPS[1:]:
        predicted = AM4_ERROR_CONSTANT * WN ** 5 * h ** 4 * t_max * amplitude * np.exp(-ZETA * WN * t_max)
        assert abs(run_free(h, q0, v0) / predicted - 1) < 2 * WN * h, h


@pytest.mark.parametrize("samples_per_step, interp_order", [(2, 1), (1, 2)],
                         ids=["stage-inputs-sampled", "quadratic-interpolation"])
def test_harmonically_forced_error_is_fourth_order(samples_per_step, interp_order):
    """P and T driven at 0.3 Hz (w h <= 0.094) with different amplitudes and phases, from rest
    off-centre: transient and steady state.  The RK4 start-up steps read inputs between samples:
    sampled there, or quadratically interpolated (an O(h^3) input error, O(h^4) in the states);
    linear interpolation (O(h^2)) makes the start-up third order, so it is not used here."""
    errors = [run_forced(h, samples_per_step, interp_order) for h in STEPS]
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    assert all(15.0 < r < 17.5 for r in ratios), ratios
