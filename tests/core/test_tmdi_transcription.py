"""The C core against an independent transcription of the paper's Eqs. 19-24 (tmdi_transcription.py).

Random TMDIs (b > 0 on every axis) under random motion: P's orientation a random rotation, non-zero
angular velocity and acceleration, a_T != a_P, a random gravity direction, every pre-load kind,
states inside and beyond the stops.  Node T's own orientation and the other inputs the equations do
not use (velocities, displacements, T's rotation, the controller's force in passive mode) are random
too: they must change nothing.  Replaces the former check of Eq. 24 against the model's own
derivative.
"""
import numpy as np
import pytest

import stc_tmdi as st
from tests.support.helpers import random_rotation, rel_err
from tests.support import tmdi_transcription as paper

N_CASES = 240
RTOL = 1e-12
PRELOADS = ("gravity", "none", "1234.5", "-8.75e3")


def random_case(rng):
    p = dict(StC_DOF_MODE=1, StC_CMODE=0, StC_X_DOF=True, StC_Y_DOF=True, StC_Z_DOF=True,
             StC_Z_PreLd=PRELOADS[rng.integers(len(PRELOADS))],
             StC_T_X=rng.normal(), StC_T_Y=rng.normal(), StC_T_Z=-30 * rng.random())
    for a in "XYZ":
        m = 10 ** rng.uniform(1, 4)
        b = m * 10 ** rng.uniform(-1, 3)                          # inertance 0.1 to 1000 masses
        omega = 2 * np.pi * 10 ** rng.uniform(-1.5, 0.5)
        p.update({f"StC_{a}_M": m, f"StC_{a}_b": b, f"StC_{a}_K": (m + b) * omega ** 2,
                  f"StC_{a}_C": 2 * rng.uniform(0.005, 0.2) * (m + b) * omega,
                  f"StC_{a}_PSP": rng.uniform(0.2, 0.6), f"StC_{a}_NSP": -rng.uniform(0.2, 0.6),
                  f"StC_{a}_KS": 10 ** rng.uniform(3, 6), f"StC_{a}_CS": 10 ** rng.uniform(2, 4)})
    gravity = 9.80665 * random_rotation(rng)[:, 2]                 # any direction, OpenFAST's magnitude
    u = st.Inputs(1)
    for name, scale in (("acc_p", 2.0), ("acc_t", 2.0), ("omega_p", 0.5), ("alpha_p", 0.5),
                        ("vel_p", 1.0), ("disp_p", 1.0), ("vel_t", 1.0), ("disp_t", 1.0), ("omega_t", 0.5),
                        ("alpha_t", 0.5), ("cmd_force", 1e3), ("cmd_stiff", 1e3), ("cmd_damp", 1e3)):
        setattr(u, name, scale * rng.normal(size=(1, 3)))
    u.orient_p = random_rotation(rng)[None]
    u.orient_t = random_rotation(rng)[None]                        # not P's: it must not be used
    x = rng.uniform(-0.8, 0.8, size=6)                             # about half the axes beyond a stop
    return p, gravity, u, x


def _cases():
    rng = np.random.default_rng(20240919)
    return [random_case(rng) for _ in range(N_CASES)]


CASES = _cases()


def test_cases_cover_what_they_claim():
    """The random cases exercise every term: rotations, a_T != a_P, each pre-load, both stops."""
    beyond = [(x[2 * i] > p[f"StC_{a}_PSP"], x[2 * i] < p[f"StC_{a}_NSP"])
              for p, _, _, x in CASES for i, a in enumerate("XYZ")]
    assert sum(pos for pos, _ in beyond) > 50 and sum(neg for _, neg in beyond) > 50
    assert sum(not pos and not neg for pos, neg in beyond) > 50
    assert {p["StC_Z_PreLd"] for p, _, _, _ in CASES} == set(PRELOADS)
    for _, _, u, _ in CASES:
        assert np.linalg.norm(u.omega_p) > 0 and np.linalg.norm(u.alpha_p) > 0
        assert np.linalg.norm(u.acc_t - u.acc_p) > 0
        assert np.abs(u.orient_p[0] - np.eye(3)).max() > 0.1


@pytest.mark.parametrize("k", range(N_CASES))
def test_core_equals_the_transcription_of_eqs_19_to_24(k):
    p, gravity, u, x = CASES[k]
    model = st.Model(p, gravity=gravity)
    assert model.is_tmdi
    want = paper.tmdi(p, x, u.acc_p[0], u.omega_p[0], u.alpha_p[0], u.acc_t[0], u.orient_p[0], gravity)
    d = model.deriv(x[None], u)[0]
    assert rel_err(d, want["dxdt"]) < RTOL
    y = model.output(x[None], u)
    for name in ("force_p", "moment_p", "force_p_local", "moment_p_local", "force_t", "inerter_force",
                 "inerter_rel_acc"):
        assert rel_err(getattr(y, name)[0], want[name]) < RTOL, name
    assert not np.any(y.moment_t)                                   # Eq. 24: no moment at T


def test_transcription_reduces_to_a_hand_solved_case():
    """A check of the transcription itself, by hand: x axis only moving, no rotation, T fixed.

    m xdd = -k x - c xd - b (xdd + a_P - a_T) + m g_x with a_T = 0, a_P = 0:
    xdd = (-k x - c xd + m g_x) / (m + b); the inerter force b xdd; P gets k x + c xd along x
    and the weight of the mass across it."""
    m, b, k, c = 2.0, 6.0, 80.0, 4.0
    p = {f"StC_{a}_{f}": v for a in "XYZ" for f, v in (("M", m), ("b", b), ("K", k), ("C", c), ("KS", 0.0),
                                                          ("CS", 0.0), ("PSP", 1.0), ("NSP", -1.0))}
    p["StC_Z_PreLd"] = "none"
    g = np.array([1.0, 0.0, -9.0])
    x = np.array([0.1, 0.5, 0.0, 0.0, 0.0, 0.0])
    r = paper.tmdi(p, x, np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), np.eye(3), g)
    xdd = (-k * 0.1 - c * 0.5 + m * 1.0) / (m + b)
    np.testing.assert_allclose(r["dxdt"], [0.5, xdd, 0, g[1] * m / (m + b), 0, g[2] * m / (m + b)], rtol=1e-15)
    np.testing.assert_allclose(r["inerter_force"], b * r["dxdt"][1::2], rtol=1e-15)
    # at P: the springs and dampers, plus minus the constraint reactions (m g across each axis)
    np.testing.assert_allclose(r["force_p"], [k * 0.1 + c * 0.5 + 2 * m * g[0], 2 * m * g[1], 2 * m * g[2]],
                               rtol=1e-15)
    # r x F about P of each mass's weight, carried by P: only the x mass is off P, at (0.1, 0, 0)
    np.testing.assert_allclose(r["moment_p"], [0.0, -m * g[2] * 0.1, m * g[1] * 0.1], atol=1e-15)
