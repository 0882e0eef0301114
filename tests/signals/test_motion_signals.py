"""The motion conventions (Euler angles, their rates) and the motion generators (harmonic, spectra)."""
import math

import numpy as np
import pytest

from stc_tmdi.errors import StcError
from stc_tmdi.signals.rotations import dcm_to_euler, euler_rates, euler_to_dcm
from stc_tmdi.signals.spec import generate_motion, motion_help
from stc_tmdi.signals.spectra import jonswap, kaimal


# -- conventions --------------------------------------------------------------------------------
def _passive(axis, a):
    c, s = math.cos(a), math.sin(a)
    if axis == 0:
        return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])
    if axis == 1:
        return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def test_euler_convention_is_rz_ry_rx_and_inverts():
    rng = np.random.default_rng(1)
    ang = rng.uniform(-1.2, 1.2, size=(20, 3))
    r = euler_to_dcm(ang)
    for a, m in zip(ang, r):
        ref = _passive(2, a[2]) @ _passive(1, a[1]) @ _passive(0, a[0])
        np.testing.assert_allclose(m, ref, atol=1e-15)
        np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-14)
    np.testing.assert_allclose(dcm_to_euler(r), ang, atol=1e-13)
    # small angles: R ~ I - skew(theta)  (a body rotated by +theta; v_L = R v_G)
    th = np.array([1e-6, -2e-6, 3e-6])
    skew = np.array([[0, -th[2], th[1]], [th[2], 0, -th[0]], [-th[1], th[0], 0]])
    np.testing.assert_allclose(euler_to_dcm(th), np.eye(3) - skew, atol=1e-11)


def test_euler_rates_match_finite_differences_of_the_dcm():
    t = np.linspace(0.0, 2.0, 11)
    h = 1e-5
    f = lambda tt: np.stack([0.3 * np.sin(tt), -0.5 * np.cos(0.7 * tt), 0.2 * tt ** 2], axis=-1)  # noqa: E731
    d1 = lambda tt: np.stack([0.3 * np.cos(tt), 0.35 * np.sin(0.7 * tt), 0.4 * tt], axis=-1)  # noqa: E731
    d2 = lambda tt: np.stack([-0.3 * np.sin(tt), 0.245 * np.cos(0.7 * tt), 0.4 + 0 * tt], axis=-1)  # noqa: E731
    omega, alpha = euler_rates(f(t), d1(t), d2(t))
    r = euler_to_dcm(f(t))
    rdot = (euler_to_dcm(f(t + h)) - euler_to_dcm(f(t - h))) / (2 * h)
    w = -np.swapaxes(r, 1, 2) @ rdot                   # [omega]x = -R^T Rdot
    np.testing.assert_allclose(w, -np.swapaxes(w, 1, 2), atol=1e-8)
    np.testing.assert_allclose(np.stack([w[:, 2, 1], w[:, 0, 2], w[:, 1, 0]], -1), omega, atol=1e-8)
    om_p, _ = euler_rates(f(t + h), d1(t + h), d2(t + h))
    om_m, _ = euler_rates(f(t - h), d1(t - h), d2(t - h))
    np.testing.assert_allclose((om_p - om_m) / (2 * h), alpha, atol=1e-8)


# -- generators ---------------------------------------------------------------------------------
def _fd_check(spec, t, h, rtol, n_points=1):
    u = generate_motion(spec, t=t, n_points=n_points)
    up = generate_motion(spec, t=t + h, n_points=n_points)
    um = generate_motion(spec, t=t - h, n_points=n_points)
    for node in "pt":
        d, v, a = (getattr(x, f"{f}_{node}") for x in (u,) for f in ("disp", "vel", "acc"))
        dp, vp = getattr(up, f"disp_{node}"), getattr(up, f"vel_{node}")
        dm, vm = getattr(um, f"disp_{node}"), getattr(um, f"vel_{node}")
        scale_v = max(np.abs(v).max(), 1e-300)
        scale_a = max(np.abs(a).max(), 1e-300)
        np.testing.assert_allclose((dp - dm) / (2 * h), v, atol=rtol * scale_v)
        np.testing.assert_allclose((vp - vm) / (2 * h), a, atol=rtol * scale_a)
    return u


def test_harmonic_exact_derivatives():
    t = np.linspace(0.0, 12.0, 97)
    spec = "harmonic:f=0.18,ax=1.0,ay=0.3,az=-0.2,phase=0.4,tx=0.5,ty=0,tz=0.1,rx=0.05,ry=0.1,rz=-0.2"
    u = _fd_check(spec, t, 1e-4, 1e-7)
    w = 2 * math.pi * 0.18
    np.testing.assert_allclose(u.disp_p[:, 0, 0], np.sin(w * t + 0.4), atol=1e-15)
    np.testing.assert_allclose(u.disp_t[:, 0, 2], 0.1 * np.sin(w * t + 0.4), atol=1e-15)
    # rotation: omega and alpha from the DCM by finite differences
    h = 1e-5
    up = generate_motion(spec, t=t + h)
    um = generate_motion(spec, t=t - h)
    r = u.orient_p[:, 0]
    rdot = (up.orient_p[:, 0] - um.orient_p[:, 0]) / (2 * h)
    wx = -np.swapaxes(r, 1, 2) @ rdot
    np.testing.assert_allclose(np.stack([wx[:, 2, 1], wx[:, 0, 2], wx[:, 1, 0]], -1), u.omega_p[:, 0], atol=1e-9)
    np.testing.assert_allclose((up.omega_p - um.omega_p) / (2 * h), u.alpha_p, atol=1e-9)
    np.testing.assert_array_equal(u.orient_t, u.orient_p)
    np.testing.assert_array_equal(u.alpha_t, u.alpha_p)


def test_harmonic_ratio_points_and_default_t_at_rest():
    t = np.linspace(0.0, 5.0, 51)
    u = generate_motion("harmonic:f=0.5,ax=2,tr=0.25,dphase=2.0944", t=t, n_points=3)
    np.testing.assert_allclose(u.disp_t, 0.25 * u.disp_p, atol=1e-15)
    np.testing.assert_allclose(u.disp_p[:, 1, 0], 2 * np.sin(math.pi * t + 2.0944), atol=1e-14)
    u0 = generate_motion("harmonic:f=0.5,ax=2", t=t)
    assert np.all(u0.disp_t == 0) and np.abs(u0.disp_p).max() > 1.9


def test_spectrum_exact_derivatives_seed_and_std():
    dt = 0.05
    t = dt * np.arange(4001)
    spec = "spectrum:kind=jonswap,hs=1.79,tp=10,gamma=1,seed=4,dir=xz,tr=0.5,nf=64"
    u = _fd_check(spec, t[:200], 1e-4, 1e-6)
    again = generate_motion(spec, t=t[:200])
    np.testing.assert_array_equal(again.disp_p, u.disp_p)
    other = generate_motion(spec.replace("seed=4", "seed=5"), t=t[:200])
    assert np.abs(other.disp_p - u.disp_p).max() > 1e-3
    assert np.all(u.disp_p[:, :, 1] == 0)                      # dir=xz: y at rest
    np.testing.assert_allclose(u.disp_t, 0.5 * u.disp_p)

    # std scaling (sample std over a record much longer than 1/df, within 3 %)
    long_t = dt * np.arange(40001)
    for s in ("spectrum:kind=jonswap,hs=2,tp=8,std=0.7,nf=128",
              "spectrum:kind=kaimal,u=12,std=0.3,nf=128"):
        d = generate_motion(s, t=long_t).disp_p[:, 0, 0]
        assert abs(d.std() / float(s.split("std=")[1].split(",")[0]) - 1) < 0.03, s
    # without std, JONSWAP gives the wave elevation itself: std ~ Hs/4
    d = generate_motion("spectrum:kind=jonswap,hs=2,tp=8,gamma=3.3,nf=256", t=long_t).disp_p[:, 0, 0]
    assert abs(d.std() / 0.5 - 1) < 0.06


def test_spectrum_same_on_uniform_and_nonuniform_times():
    t = 0.02 * np.arange(3000)
    pick = np.array([0, 1, 5, 17, 1000, 2999])
    spec = "spectrum:kind=kaimal,std=0.4,dir=y,seed=9"
    full = generate_motion(spec, t=t)           # phasor recurrence on a uniform grid
    some = generate_motion(spec, t=t[pick])     # direct cosines
    for f in ("disp_p", "vel_p", "acc_p"):
        np.testing.assert_allclose(getattr(some, f), getattr(full, f)[pick], rtol=0, atol=1e-12)


def test_jonswap_and_kaimal_spectra():
    # Eq. B.2 is normalised so that m0 = integral S df ~ Hs^2/16 (within a few %, all gamma)
    f = np.linspace(0.01, 3.0, 300001)
    for gamma in (1.0, 3.3, 5.0):
        m0 = np.trapezoid(jonswap(f, hs=2.0, tp=9.0, gamma=gamma), f)
        assert abs(m0 / (2.0 ** 2 / 16) - 1) < 0.06, gamma
    # Eq. B.3 picks gamma from Tp / sqrt(Hs)
    assert jonswap([0.1], hs=4.0, tp=7.0)[0] == pytest.approx(jonswap([0.1], hs=4.0, tp=7.0, gamma=5.0)[0])
    g = math.exp(5.75 - 1.15 * 4.0)
    assert jonswap([0.1], hs=4.0, tp=8.0)[0] == pytest.approx(jonswap([0.1], hs=4.0, tp=8.0, gamma=g)[0])
    # Eq. B.1: the integral to F is (c sigma_u)^2 (1 - (1 + 6 F L/U)^(-2/3))
    u_hub, big = 10.59, 50.0
    sigma_u = 0.096 * (0.75 * u_hub + 5.6)
    f = np.geomspace(1e-7, big, 400001)
    for comp, length, c in (("x", 340.2, 1.0), ("y", 113.4, 0.8), ("z", 27.72, 0.5)):
        num = np.trapezoid(kaimal(f, u_hub=u_hub, comp=comp), f)
        exact = (c * sigma_u) ** 2 * (1 - (1 + 6 * big * length / u_hub) ** (-2 / 3))
        assert num == pytest.approx(exact, rel=1e-4), comp
    assert kaimal([0.0], u_hub=40.55, turb="etm")[0] == pytest.approx(4 * (0.11 * 40.55) ** 2 * 340.2 / 40.55)


@pytest.mark.parametrize("spec,key", [
    ("harmonic:f=0.18,ax=1.0,bx=2", "bx"),
    ("harmonic:f=0.18,ax=one", "ax"),
    ("harmonic:ax=1.0", "f"),
    ("harmonic:f=-1", "f"),
    ("harmonic:f=0.2,ax=1,tr=0.5,tx=1", "tr"),
    ("harmonic:f=0.2,ax", "ax"),
    ("harmonic:f=0.2,f=0.3", "f"),
    ("spectrum:hs=1,tp=10", "kind"),
    ("spectrum:kind=pm,hs=1,tp=10", "kind"),
    ("spectrum:kind=jonswap,tp=10", "hs"),
    ("spectrum:kind=jonswap,hs=1,tp=10,fmax=20", "fmax"),
    ("spectrum:kind=jonswap,hs=1,tp=10,nf=2.5", "nf"),
    ("spectrum:kind=jonswap,hs=1,tp=10,dir=w", "dir"),
    ("spectrum:kind=kaimal,u=10", "std"),
    ("spectrum:kind=kaimal,std=1,hs=2", "hs"),
    ("spectrum:kind=kaimal,std=1,turb=xtm", "turb"),
])
def test_bad_spec_names_the_key(spec, key):
    with pytest.raises(StcError) as e:
        generate_motion(spec, t=np.arange(0, 10, 0.05))
    assert e.value.field == key
    assert key in str(e.value)


def test_unknown_generator_and_help():
    with pytest.raises(StcError, match="unknown generator"):
        generate_motion("sine:f=1", t=np.arange(3.0))
    text = motion_help()
    for word in ("harmonic:f=0.18,ax=1.0", "spectrum:kind=jonswap", "--fill-zeros", "N{k}_TDx",
                 "R11", "Rz(rz) Ry(ry) Rx(rx)", "dphase", "seed"):
        assert word in text, word
