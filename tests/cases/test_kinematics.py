"""Prescribed kinematics (stc_tmdi.cases.kinematics): exact derivatives, frames, mode shapes, seeds."""
import math

import numpy as np
import pytest

from stc_tmdi import Inputs
from stc_tmdi.errors import StcError
from stc_tmdi.cases import (BLADE_MODE_COEFFS, IEA15_HUB_RAD, IEA15_TIP_RAD, IEA15_TOWER_BS_HT,
                            IEA15_TOWER_HT, KIN_FIELDS, TOWER_MASS_DEN, TOWER_MODE_COEFFS,
                            blade_case, semisub_case, tower_case)
from stc_tmdi.constants import G
from stc_tmdi.io.elastodyn import read_elastodyn_values, shape_polynomial as mode_shape
from stc_tmdi.signals.harmonic import HarmonicSum
from stc_tmdi.signals.rotations import rotation_chain
from stc_tmdi.signals.spectra import wavenumber
from stc_tmdi.analysis.reference import half_step_times, simulate_network

from tests.support.helpers import DATA

DECKS = DATA / "rosco-iea15"
ED_MAIN = DECKS / "IEA-15-240-RWT-Monopile_ElastoDyn.dat"
ED_TOWER = DECKS / "IEA-15-240-RWT-Monopile_ElastoDyn_tower.dat"

CASES = {
    "tower": lambda **kw: tower_case(duration=20.0, **kw),
    "blade": lambda **kw: blade_case(duration=20.0, **kw),
    "semisub": lambda **kw: semisub_case(duration=20.0, **kw),
}
T0 = np.linspace(30.0, 32.0, 41)         # some times away from t = 0


def skew_vec(m):
    """Axial vector of the skew part of (..., 3, 3)."""
    return 0.5 * np.stack([m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]], -1)


def central(kin, field, t, h):
    return (kin.kin(t + h, field)[field] - kin.kin(t - h, field)[field]) / (2 * h)


@pytest.fixture(scope="module", params=sorted(CASES))
def kin(request):
    return CASES[request.param]()


def test_fields_and_shapes(kin):
    d = kin.kin(T0)
    assert set(d) == set(KIN_FIELDS)
    for name, arr in d.items():
        shape = (len(T0), kin.n_points, 3, 3) if name.startswith("orient") else (len(T0), kin.n_points, 3)
        assert arr.shape == shape, name
        assert np.all(np.isfinite(arr)), name
    assert kin.t_offset.shape == (3,) and kin.gravity.shape == (3,)
    np.testing.assert_array_equal(kin.gravity, [0.0, 0.0, -G])
    assert kin.name in kin.description and len(kin.description.splitlines()) > 4


@pytest.mark.parametrize("node", ["p", "t"])
def test_derivatives_are_exact(kin, node):
    """Finite differences of disp give vel, of vel give acc; the DCM's rate gives omega; omega's gives alpha."""
    h = 1e-4
    d = kin.kin(T0)
    for lo, hi in (("disp", "vel"), ("vel", "acc"), ("omega", "alpha")):
        fd = central(kin, f"{lo}_{node}", T0, h)
        ref = d[f"{hi}_{node}"]
        scale = max(np.max(np.abs(ref)), 1e-3 * max(np.max(np.abs(d[f"{lo}_{node}"])), 1e-9))
        assert np.max(np.abs(fd - ref)) < 2e-6 * scale + 1e-12, (lo, hi)
    # skew(omega) = Q' Q^T with Q = R^T: R' = -R skew(omega)... use Q directly
    q_dot = np.swapaxes(central(kin, f"orient_{node}", T0, h), -1, -2)
    q = np.swapaxes(d[f"orient_{node}"], -1, -2)
    w_fd = skew_vec(q_dot @ np.swapaxes(q, -1, -2))
    w = d[f"omega_{node}"]
    assert np.max(np.abs(w_fd - w)) < 2e-6 * max(np.max(np.abs(w)), 1e-6)


def test_orientations_are_rotations(kin):
    d = kin.kin(np.linspace(0.0, 50.0, 501))
    for node in "pt":
        r = d[f"orient_{node}"]
        assert np.max(np.abs(r @ np.swapaxes(r, -1, -2) - np.eye(3))) < 1e-13
        assert np.max(np.abs(np.linalg.det(r) - 1.0)) < 1e-13


def test_reproducible_with_a_seed(kin):
    make = CASES[kin.name]
    a = make(seed=7).kin(T0)
    b = make(seed=7).kin(T0)
    c = make(seed=8).kin(T0)
    for name in KIN_FIELDS:
        np.testing.assert_array_equal(a[name], b[name])
    dyn = a["disp_t"] - a["disp_t"].mean(axis=0)             # (blade roots move rigidly)
    assert np.max(np.abs(a["disp_t"] - c["disp_t"])) > 1e-3 * np.max(np.abs(dyn))


def test_rotations_off_keeps_translations(kin):
    make = CASES[kin.name]
    on, off = make(seed=3).kin(T0), make(seed=3, rotations=False).kin(T0)
    ref = make(seed=3, rotations=False).ref_orient
    for node in "pt":
        for name in ("disp", "vel", "acc"):
            np.testing.assert_array_equal(on[f"{name}_{node}"], off[f"{name}_{node}"])
        np.testing.assert_array_equal(off[f"orient_{node}"], np.broadcast_to(ref, off[f"orient_{node}"].shape))
        assert not off[f"omega_{node}"].any() and not off[f"alpha_{node}"].any()


def test_fast_path_equals_direct_sum():
    kin = tower_case()
    hs = HarmonicSum(2 * np.pi * np.array([0.1, 0.17, 1.2]), np.array([[1 + 2j], [0.3j], [-0.1]]))
    t = half_step_times(np.arange(20001) * 5e-4) + 100.0
    for a, b in zip(hs(t), hs(t, fast=False)):
        assert np.max(np.abs(a - b)) < 1e-11 * np.max(np.abs(b))
    d_fast = kin.kin(t[:9000], "acc_t")["acc_t"]
    d_slow = np.concatenate([kin.kin(t[i:i + 1000], "acc_t")["acc_t"] for i in range(0, 9000, 1000)])
    assert np.max(np.abs(d_fast - d_slow)) < 1e-10 * np.max(np.abs(d_slow))


def test_rotation_chain_matches_matrix_product():
    rng = np.random.default_rng(1)
    th = rng.normal(size=(3, 5))
    r, w, a = rotation_chain([(0, th[0], 0.0, 0.0), (1, th[1], 0.0, 0.0), (2, th[2], 0.0, 0.0)], 5)

    def act(axis, x):
        c, s = math.cos(x), math.sin(x)
        m = np.eye(3)
        i, j = ((1, 2), (2, 0), (0, 1))[axis]
        m[i, i] = m[j, j] = c
        m[i, j], m[j, i] = -s, s
        return m
    for n in range(5):
        q = act(0, th[0, n]) @ act(1, th[1, n]) @ act(2, th[2, n])
        np.testing.assert_allclose(r[n], q.T, atol=1e-15)
    assert not w.any() and not a.any()


# -- tower ---------------------------------------------------------------------------------------
def test_tower_constants_are_the_decks():
    tw = read_elastodyn_values(ED_TOWER)
    main = read_elastodyn_values(ED_MAIN)
    for mode, stem in (("fa1", "TwFAM1Sh"), ("fa2", "TwFAM2Sh"), ("ss1", "TwSSM1Sh"), ("ss2", "TwSSM2Sh")):
        assert TOWER_MODE_COEFFS[mode] == tuple(float(tw[f"{stem}({i})"]) for i in range(2, 7))
    assert float(main["TowerHt"]) == IEA15_TOWER_HT and float(main["TowerBsHt"]) == IEA15_TOWER_BS_HT
    assert float(main["HubRad"]) == IEA15_HUB_RAD and float(main["TipRad"]) == IEA15_TIP_RAD
    rows = [line.split() for line in ED_TOWER.read_text().splitlines()]
    table = np.array([[float(r[0]), float(r[1])] for r in rows if len(r) == 4 and r[0][0].isdigit()])
    np.testing.assert_array_equal(table, TOWER_MASS_DEN)


def test_tower_t_is_the_mode_shape_28_9_m_below_the_top():
    tw = read_elastodyn_values(ED_TOWER)
    main = read_elastodyn_values(ED_MAIN)
    length = float(main["TowerHt"]) - float(main["TowerBsHt"])
    x_t = (float(main["TowerHt"]) - 28.9 - float(main["TowerBsHt"])) / length
    coeffs = {m: [float(tw[f"{s}({i})"]) for i in range(2, 7)] for m, s in
              (("fa1", "TwFAM1Sh"), ("fa2", "TwFAM2Sh"), ("ss1", "TwSSM1Sh"), ("ss2", "TwSSM2Sh"))}
    phi = {m: sum(a * x_t ** (i + 2) for i, a in enumerate(c)) for m, c in coeffs.items()}
    dphi = {m: sum(a * (i + 2) * x_t ** (i + 1) for i, a in enumerate(c)) / length for m, c in coeffs.items()}
    dphi1 = {m: sum(a * (i + 2) for i, a in enumerate(c)) / length for m, c in coeffs.items()}
    kin = tower_case()
    assert kin.t_offset.tolist() == [0.0, 0.0, -28.9]
    np.testing.assert_allclose(kin.ref_pos_p[0], [0, 0, float(main["TowerHt"])])
    np.testing.assert_allclose(kin.ref_pos_t[0], [0, 0, float(main["TowerHt"]) - 28.9])
    d, q = kin.kin(T0), kin.modal(T0)
    for o, name in enumerate(("disp", "vel", "acc")):
        fa = phi["fa1"] * q["fa1"][o] + phi["fa2"] * q["fa2"][o]
        ss = phi["ss1"] * q["ss1"][o] + phi["ss2"] * q["ss2"][o]
        np.testing.assert_allclose(d[f"{name}_t"][:, 0, 0], fa, rtol=1e-12, atol=0)
        np.testing.assert_allclose(d[f"{name}_t"][:, 0, 1], ss, rtol=1e-12, atol=0)
        np.testing.assert_allclose(d[f"{name}_p"][:, 0, 0], q["fa1"][o] + q["fa2"][o], rtol=1e-12)
        assert not d[f"{name}_t"][:, 0, 2].any()
    # tilt of the local z axis = slope of the deflected tower, at P and at T
    for node, slope in (("p", dphi1), ("t", dphi)):
        ez = d[f"orient_{node}"][:, 0, 2, :]                   # local z in global coordinates
        np.testing.assert_allclose(np.arctan2(ez[:, 0], ez[:, 2]),
                                   slope["fa1"] * q["fa1"][0] + slope["fa2"] * q["fa2"][0], rtol=1e-10)
        np.testing.assert_allclose(np.arcsin(ez[:, 1]), slope["ss1"] * q["ss1"][0] + slope["ss2"] * q["ss2"][0],
                                   rtol=1e-10)


def test_tower_displacement_is_realistic():
    kin = tower_case()
    t = np.arange(0.0, 3000.0, 0.1)
    d = kin.kin(t, ["disp_p", "acc_p", "disp_t"])
    std = d["disp_p"][:, 0, :2].std(axis=0)
    # std_fa, std_ss fix the infinite-time average exactly (their exact scaling: test_kinematics_exact);
    # over a 3000 s record the slow components' unfinished periods leave a band
    assert abs(std[0] / 0.30 - 1) < 0.15 and abs(std[1] / 0.15 - 1) < 0.15, std
    assert 0.02 < d["acc_p"][:, 0, 0].std() < 1.0
    # T moves less than P in the first mode (phi_1 = 0.60 there)
    ratio = d["disp_t"][:, 0, :2].std(axis=0) / std
    assert np.all((0.5 < ratio) & (ratio < 0.7)), ratio
    # the fundamental resonance (0.175-0.179 Hz) shows in the side-side spectrum
    y = d["disp_p"][:, 0, 1]
    f = np.fft.rfftfreq(len(y), 0.1)
    p = np.abs(np.fft.rfft(y)) ** 2
    band = (f > 0.15) & (f < 0.2)
    assert p[band].sum() > 0.4 * p[f > 0.005].sum()
    with pytest.raises(StcError, match="unknown parameter"):
        tower_case(std_fx=1.0)
    with pytest.raises(StcError, match="h must be"):
        tower_case(h=200.0)


# -- blades --------------------------------------------------------------------------------------
def test_blade_frames_rotate_with_the_rotor():
    kin = blade_case()
    big_omega = 7.56 * math.pi / 30
    t = np.linspace(0.0, 20.0, 801)
    d = kin.kin(t)
    hub = np.array([0.0, 0.0, IEA15_TOWER_HT])
    assert kin.n_points == 3 and kin.t_offset.tolist() == [0.0, 0.0, 28.9]
    pos_p = kin.ref_pos_p[None] + d["disp_p"]
    np.testing.assert_allclose(np.linalg.norm(pos_p - hub, axis=-1), IEA15_HUB_RAD, rtol=1e-12)
    np.testing.assert_allclose(d["omega_p"], np.broadcast_to([big_omega, 0, 0], d["omega_p"].shape), atol=1e-15)
    assert not d["alpha_p"].any()
    for k in range(3):
        psi = 2 * math.pi * k / 3 + big_omega * t
        g_local = d["orient_p"][:, k] @ kin.gravity            # gravity rotates in the blade frame
        np.testing.assert_allclose(g_local[:, 1], -G * np.sin(psi), atol=1e-12)
        np.testing.assert_allclose(g_local[:, 2], -G * np.cos(psi), atol=1e-12)
        assert not np.abs(g_local[:, 0]).max() > 1e-12
        # T seen from P in P's frame: 28.9 m out along z, plus small flap (x) and edge (y) deflections
        rel = np.einsum("nij,nj->ni", d["orient_p"][:, k], kin.ref_pos_t[k] + d["disp_t"][:, k] - pos_p[:, k])
        assert np.max(np.abs(rel[:, 2] - 28.9)) < 1e-12
        assert 0.005 < rel[:, 0].std() < 0.1 and 0.005 < rel[:, 1].std() < 0.2
    # centripetal acceleration of the root, Omega^2 r towards the hub
    np.testing.assert_allclose(np.linalg.norm(d["acc_p"], axis=-1), big_omega ** 2 * IEA15_HUB_RAD, rtol=1e-12)
    assert kin.gravity_along("y", 1) == pytest.approx(-G * math.sin(2 * math.pi / 3))


def test_blade_modes_at_the_first_flap_and_edge_frequencies():
    kin = blade_case(edge_gravity=False)
    t = np.arange(0.0, 1600.0, 0.05)
    q = kin.modal(t)
    f = np.fft.rfftfreq(2048, 0.05)
    for name, f0 in (("flap", 0.555), ("edge", 0.642)):
        x = q[name][0][:, 0]
        segs = x[: len(x) // 2048 * 2048].reshape(-1, 2048)
        psd = (np.abs(np.fft.rfft(segs * np.hanning(2048), axis=1)) ** 2).mean(axis=0)
        sel = f > 0.3
        peak = f[sel][np.argmax(psd[sel])]
        assert abs(peak / f0 - 1) < 0.1, (name, peak)
        assert x.std() == pytest.approx(kin.params[f"std_{name}_tip"], rel=0.15)
    # the three blades have their own histories
    assert np.corrcoef(q["flap"][0][:, 0], q["flap"][0][:, 1])[0, 1] < 0.3
    # edge gravity adds a 1P line: exactly the forced edge response (test_kinematics_exact)


def test_blade_mode_shapes_are_normalised():
    for c in BLADE_MODE_COEFFS.values():
        assert mode_shape(c, 1.0) == pytest.approx(1.0, abs=1e-12)
    for c in TOWER_MODE_COEFFS.values():
        assert mode_shape(c, 1.0) == pytest.approx(1.0, abs=1e-12)
        assert mode_shape(c, 0.0) == 0.0 and mode_shape(c, 0.0, 1) == 0.0


# -- semi-submersible ----------------------------------------------------------------------------
def test_semisub_heave_columns():
    kin = semisub_case()
    t = np.arange(0.0, 3000.0, 0.25)
    d = kin.kin(t)
    assert kin.n_points == 3 and not kin.t_offset.any() and not kin.rotations
    for name in ("disp", "vel", "acc"):
        np.testing.assert_array_equal(d[f"{name}_p"], d[f"{name}_t"])
        assert not d[f"{name}_p"][:, :, :2].any()
    np.testing.assert_array_equal(d["orient_p"], np.broadcast_to(np.eye(3), d["orient_p"].shape))
    z = d["disp_p"][:, 0, 2]
    assert 0.05 < z.std() < 0.3                                # Hs = 1.79 m through the heave response
    np.testing.assert_allclose(np.linalg.norm(kin.ref_pos_p[:, :2], axis=1), 28.87)
    assert kin.gravity_along("z", 2) == -G
    one = semisub_case(columns=(2,))
    assert one.n_points == 1
    np.testing.assert_allclose(one.kin(t[:50], "disp_p")["disp_p"][:, 0], d["disp_p"][:50, 1], rtol=1e-12, atol=1e-15)
    with pytest.raises(StcError, match="columns"):
        semisub_case(columns=(4,))


def test_wavenumber_dispersion():
    f = np.array([0.05, 0.1, 0.3])
    for depth in (30.0, 200.0):
        k = wavenumber(f, depth)
        np.testing.assert_allclose(G * k * np.tanh(k * depth), (2 * np.pi * f) ** 2, rtol=1e-12)


# -- interfaces ------------------------------------------------------------------------------------
def test_inputs_history(kin):
    u = kin.inputs(T0[:5])
    assert isinstance(u, Inputs) and u.n_times == 5 and u.n_points == kin.n_points
    d = kin.kin(T0[:5])
    for name in KIN_FIELDS:
        np.testing.assert_array_equal(getattr(u, name), d[name])
    assert set(u.given()) == set(KIN_FIELDS)


def test_axis_samples_and_terminals_drive_the_reference():
    kin = tower_case(rotations=False)
    t = np.arange(2001) * 5e-4 + 40.0
    th = half_step_times(t)
    s = kin.axis_samples(th, "x")
    d = kin.kin(th)
    np.testing.assert_array_equal(s["u1"], d["disp_p"][:, 0, 0])
    np.testing.assert_array_equal(s["a2"], d["acc_t"][:, 0, 0])
    assert not s["g"].any()
    t1, t2 = kin.terminals("x")
    r = simulate_network(t, m=322.2, b=322.2e3, k=399.04e3, c=42.225e3, terminal1=t1, terminal2=t2,
                         g=kin.gravity_along("x"))
    assert np.max(np.abs(r["inerter_force"])) > 10.0
    # rotating frames: the axis follows P's orientation
    rot = blade_case()
    s = rot.axis_samples(th, "y", point=1)
    d = rot.kin(th)
    e = d["orient_p"][:, 1, 1, :]
    np.testing.assert_allclose(s["a1"], np.einsum("ij,ij->i", e, d["acc_p"][:, 1]), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(s["g"], e @ rot.gravity, atol=1e-14)
    with pytest.raises(StcError, match="axis"):
        rot.axis_samples(th, "w")
    with pytest.raises(StcError, match="point"):
        rot.axis_samples(th, 0, point=3)


def test_write_motion_round_trip(tmp_path):
    from stc_tmdi.io.motion import read_motion
    kin = blade_case()
    t = np.arange(21) * 0.01
    path = tmp_path / "blade.csv"
    kin.write_motion(path, t)
    t2, u = read_motion(path, n_points=3)
    np.testing.assert_allclose(t2, t, rtol=0, atol=1e-12)
    d = kin.kin(t)
    for name in ("disp_p", "orient_p", "acc_t", "omega_p"):
        np.testing.assert_allclose(getattr(u, name), d[name], rtol=1e-14, atol=1e-14)


def test_bad_times_and_fields():
    kin = semisub_case()
    with pytest.raises(StcError, match="unknown field"):
        kin.kin([0.0], "disp_q")
    with pytest.raises(StcError, match="non-finite"):
        kin.kin([0.0, np.nan])
    with pytest.raises(StcError, match="1-D"):
        kin.kin(np.zeros((2, 2)))
