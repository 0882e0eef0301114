"""st.couple against closed forms: the paper's two-DOF structure-plus-TMD(I) (Fig. 10c) in steady
harmonic state, the energy balance, and the lagged (loose) coupling's predicted divergence."""
import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi.structure.couple import couple, linear_system
from stc_tmdi.structure.modal import ModalStructure

M1, F1, Z1 = 1.2e6, 0.18, 0.02
W1 = 2 * np.pi * F1


def _setup(m, b, phi, nu=0.95, xi=0.1):
    s = ModalStructure([F1], [Z1], [M1], ["x"], {"top": [1.0], "T": [phi]})
    k = (m + b) * (nu * W1) ** 2
    c = 2 * xi * np.sqrt((m + b) * k)
    fields = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=m, StC_X_K=k, StC_X_C=c,
                  StC_X_PSP=1e3, StC_X_NSP=-1e3)
    if b:
        fields.update(StC_X_b=b, StC_T_Z=-30.0)
    return s, st.Model(st.new_deck(**fields)), k, c


def _two_dof(w, m, b, k, c, phi):
    """Fig. 10(c) in absolute coordinates (q: top, y: mass), force 1 on the structure:
    m y'' + c (y' - q') + k (y - q) + b (y'' - phi q'') = 0,
    M1 q'' + C1 q' + K1 q - c (y' - q') - k (y - q) - phi b (y'' - phi q'') = F."""
    C1, K1 = 2 * Z1 * W1 * M1, W1 ** 2 * M1
    D = np.array([[K1 + k + 1j * w * (C1 + c) - w ** 2 * (M1 + b * phi ** 2), -k - 1j * w * c + w ** 2 * b * phi],
                  [-k - 1j * w * c + w ** 2 * b * phi, k + 1j * w * c - w ** 2 * (m + b)]])
    q, y = np.linalg.solve(D, [1.0, 0.0])
    return q, y - q        # top displacement, stroke (mass relative to P)


CASES = [("tmd", 0.01 * M1, 0.0, 1.0), ("tmdi", 0.0001 * M1, 0.1 * M1, 0.625)]


@pytest.mark.parametrize("name,m,b,phi", CASES)
def test_linear_system_frf_matches_two_dof(name, m, b, phi):
    s, model, k, c = _setup(m, b, phi)
    sysm = linear_system(s, model, terminal="T" if b else None)
    A, B = sysm["A"], sysm["B"]
    for w in W1 * np.linspace(0.8, 1.2, 12):
        z = np.linalg.solve(1j * w * np.eye(len(A)) - A, B[:, 0])
        q, u = _two_dof(w, m, b, k, c, phi)
        assert abs(z[0] - q) <= 1e-9 * abs(q)
        assert abs(z[2] - u) <= 1e-9 * abs(u)       # StC state x (relative to P)


@pytest.mark.parametrize("method", ["linear", "jacobian"])
@pytest.mark.parametrize("name,m,b,phi", CASES)
def test_harmonic_steady_state(method, name, m, b, phi):
    """Started on the closed-form steady state, the run stays on it (1e-4 of the amplitude)."""
    s, model, k, c = _setup(m, b, phi)
    w, F0 = 0.97 * W1, 1e5
    q, u = (F0 * v for v in _two_dof(w, m, b, k, c, phi))
    dt = 0.01 if method == "linear" else 0.02
    t = np.arange(0.0, 12.0, dt)
    res = couple(s, model, t, loads=(F0 * np.cos(w * t))[:, None], terminal="T" if b else None,
                 method=method, q0=[[q.real], [(1j * w * q).real]],
                 x0=[u.real, (1j * w * u).real, 0, 0, 0, 0])
    e = np.exp(1j * w * t)
    assert np.max(np.abs(res.q[:, 0] - (q * e).real)) <= 1e-4 * abs(q)
    assert np.max(np.abs(res.x[:, 0] - (u * e).real)) <= 1e-4 * abs(u)
    if b:    # inerter force b (y'' - phi q'') on the mass: its amplitude from the closed form
        fi = b * (-w ** 2) * (q + u - phi * q)
        assert np.max(np.abs(np.abs(res.inerter_force[:, 0]).max() - abs(fi))) <= 2e-3 * abs(fi)


def test_energy_balance():
    """Work of the load = stored energy of structure and device + energy dissipated."""
    m, b, phi = 0.001 * M1, 0.2 * M1, 0.5
    s, model, k, c = _setup(m, b, phi)
    t = np.arange(0.0, 40.0, 0.02)
    rng = np.random.default_rng(1)
    f = np.interp(t, np.arange(0, 41.0, 1.0), rng.normal(0, 1e5, 41))[:, None]
    r = couple(s, model, t, loads=f, terminal="T", method="jacobian")
    q, v = r.q[:, 0], r.qd[:, 0]
    u, ud = r.x[:, 0], r.x[:, 1]
    C1, K1 = 2 * Z1 * W1 * M1, W1 ** 2 * M1
    vt = phi * v                                   # velocity of T
    energy = (0.5 * M1 * v ** 2 + 0.5 * K1 * q ** 2 + 0.5 * m * (v + ud) ** 2 + 0.5 * k * u ** 2
              + 0.5 * b * (v + ud - vt) ** 2)      # the inerter stores 1/2 b (relative velocity)^2
    work = np.concatenate([[0], np.cumsum(0.5 * (f[1:, 0] * v[1:] + f[:-1, 0] * v[:-1]) * np.diff(t))])
    lost = C1 * v ** 2 + c * ud ** 2
    lost = np.concatenate([[0], np.cumsum(0.5 * (lost[1:] + lost[:-1]) * np.diff(t))])
    balance = work - energy - lost
    assert np.max(np.abs(balance)) <= 2e-3 * np.max(np.abs(work))


@pytest.mark.parametrize("phi,diverges", [(0.8, False), (1.0, True)])
def test_loose_diverges_where_predicted(phi, diverges):
    """With the StC's states held, its loads feel the accelerations only through the inerter
    terminal: from Eq. 7, (m + b) y'' = -k u - c u' + b a_T, so F_T = b (y'' - a_T) has
    dF_T/da_T = -m b / (m + b) =: -kappa0 (none from a_P).  Lagged accelerations then multiply an
    error by -kappa / M1 per evaluation with kappa = kappa0 phi_T^2: the loose coupling diverges
    once kappa > M1, which needs a device mass above the modal mass (kappa0 < m)."""
    m, b = 2.0e6, 4.0e6
    kappa = m * b / (m + b) * phi ** 2
    assert (kappa > M1) == diverges              # 1.33 M1 and 0.85 M1
    s, model, k, c = _setup(m, b, phi, nu=1.0, xi=0.1)
    t = np.arange(0.0, 6.0, 0.02)
    f = (1e5 * np.sin(W1 * t))[:, None]
    ref = couple(s, model, t, loads=f, terminal="T", method="jacobian")
    lag = couple(s, model, t, loads=f, terminal="T", method="loose")
    scale = np.max(np.abs(ref.q))
    if diverges:
        assert not np.all(np.isfinite(lag.q)) or np.max(np.abs(lag.q)) > 1e3 * scale
    else:
        assert np.max(np.abs(lag.q - ref.q)) <= 0.05 * scale
