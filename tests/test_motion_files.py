"""Motion files (round trips, every error with its line and column) and the generators."""
import math

import numpy as np
import pytest

from stc_tmdi import Inputs
from stc_tmdi.errors import DeckError, StcError
from stc_tmdi.io.motion import node_columns, read_motion, write_motion
from stc_tmdi.signals.rotations import dcm_to_euler, euler_rates, euler_to_dcm
from stc_tmdi.signals.spec import generate_motion, motion_help
from stc_tmdi.signals.spectra import jonswap, kaimal

MOTION_FIELDS = ["disp_p", "vel_p", "acc_p", "orient_p", "omega_p", "alpha_p",
                 "disp_t", "vel_t", "acc_t", "orient_t", "omega_t", "alpha_t"]


def _history(n_points=2, nt=41, dt=0.05, commands=True):
    t = 3.0 + dt * np.arange(nt)
    u = generate_motion("harmonic:f=0.7,ax=0.3,ay=-0.2,az=0.05,rx=0.1,ry=-0.2,rz=0.3,tr=0.4,dphase=1.1",
                        t=t, n_points=n_points)
    if commands:
        rng = np.random.default_rng(7)
        u.cmd_force = rng.normal(size=(nt, n_points, 3)) * 1e3
        u.cmd_stiff = rng.uniform(1e3, 1e5, size=(nt, n_points, 3))
    return t, u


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


# -- round trips --------------------------------------------------------------------------------
@pytest.mark.parametrize("fmt", ["out", "csv"])
@pytest.mark.parametrize("orientation", ["dcm", "angles"])
def test_round_trip(tmp_path, fmt, orientation):
    t, u = _history()
    path = tmp_path / f"motion.{fmt}"
    write_motion(path, t, u, fmt=fmt, orientation=orientation, description="round trip")
    t2, u2 = read_motion(path, n_points=2, dt=0.05)
    np.testing.assert_allclose(t2, t, rtol=0, atol=1e-13)
    tol = 0.0 if orientation == "dcm" else 1e-14   # repr() values are exact; angles pass atan2
    for name in MOTION_FIELDS + ["cmd_force", "cmd_stiff"]:
        np.testing.assert_allclose(getattr(u2, name), getattr(u, name), rtol=0, atol=tol, err_msg=name)
    assert "cmd_damp" not in u2.given()
    # the reader infers n_points when not told
    t3, u3 = read_motion(path)
    assert u3.n_points == 2


def test_text_format_layout_and_degrees(tmp_path):
    p = tmp_path / "m.txt"
    cols = ["Time"] + [c for c, _ in node_columns("P", 1, "angles")] + ["T1_TDx", "T1_TDy", "T1_TDz",
                                                                         "T1_TVx", "T1_TVy", "T1_TVz",
                                                                         "T1_TAx", "T1_TAy", "T1_TAz"]
    units = ["(s)"] + ["(m)"] * 3 + ["(m/s)"] * 3 + ["(m/s^2)"] * 3 + ["(deg)"] * 3 + ["(deg/s)"] * 3 \
        + ["(deg/s^2)"] * 3 + ["(m)"] * 3 + ["(m/s)"] * 3 + ["(m/s2)"] * 3
    rows = []
    for k in range(3):
        rows.append([0.1 * k] + [1.0] * 9 + [90.0, 0.0, 0.0] + [180.0] * 3 + [360.0] * 3 + [2.0] * 9)
    text = "Time histories: a free header line\nanother one\n" + "  ".join(cols) + "\n" + "  ".join(units) + "\n"
    text += "\n".join(" ".join(str(v) for v in r) for r in rows) + "\n\n"
    p.write_text(text)
    t, u = read_motion(p)
    np.testing.assert_allclose(u.orient_p[0, 0], euler_to_dcm([math.pi / 2, 0, 0]), atol=1e-15)
    np.testing.assert_allclose(u.omega_p[:, 0], math.pi)
    np.testing.assert_allclose(u.alpha_p[:, 0], 2 * math.pi)
    # T's orientation and rates default to P's
    np.testing.assert_allclose(u.orient_t, u.orient_p)
    np.testing.assert_allclose(u.omega_t, u.omega_p)
    np.testing.assert_allclose(u.acc_t, 2.0)


# -- errors: each with its line and column ------------------------------------------------------
def _write_table(path, names, units, rows, header=("motion for a test",)):
    lines = list(header) + ["\t".join(names), "\t".join(f"({u})" for u in units)]
    lines += ["\t".join(r) if isinstance(r, (list, tuple)) else r for r in rows]
    path.write_text("\n".join(lines) + "\n")


def _good(n_rows=6, dt=0.01, nodes="P"):
    cols = [("Time", "s")]
    for node in nodes:
        cols += node_columns(node, 1)
    names = [c for c, _ in cols]
    units = [u for _, u in cols]
    rows = []
    for k in range(n_rows):
        vals = [f"{k * dt:.4f}"]
        for c in names[1:]:
            vals.append("1" if c[-3:] in ("R11", "R22", "R33") else "0.5" if c.startswith("T1_T") else "0")
        rows.append(vals)
    return names, units, rows


def _error(path, **kw):
    with pytest.raises(DeckError) as e:
        read_motion(path, **kw)
    return e.value


def test_missing_columns_are_listed_or_filled(tmp_path):
    names, units, rows = _good()
    drop = {"P1_TAx", "P1_TAy", "P1_RVz"}
    keep = [i for i, n in enumerate(names) if n not in drop]
    p = tmp_path / "m.out"
    _write_table(p, [names[i] for i in keep], [units[i] for i in keep], [[r[i] for i in keep] for r in rows])
    err = _error(p, nodes="P")
    msg = str(err)
    assert err.line == 2 and err.field == "P1_TAx"
    for c in drop:
        assert c in msg
    assert "--fill-zeros" in msg
    t, u = read_motion(p, nodes="P", fill_zeros=True)
    assert np.all(u.acc_p[:, 0, :2] == 0) and np.all(u.acc_p[:, 0, 2] == 0)
    assert np.all(u.disp_p == 0) and np.all(u.orient_p == np.eye(3))


def test_node_t_required_for_a_tmdi(tmp_path):
    names, units, rows = _good()
    p = tmp_path / "m.out"
    _write_table(p, names, units, rows)
    err = _error(p)                       # default nodes="PT"
    assert "T1_TDx" in str(err) and "T1_TAz" in str(err)
    read_motion(p, nodes="P")             # a plain TMD needs P only


@pytest.mark.parametrize("bad,what", [("nan", "not a finite"), ("inf", "not a finite"), ("-Inf", "not a finite")])
def test_non_finite_value_names_line_and_column(tmp_path, bad, what):
    names, units, rows = _good()
    rows[3][names.index("P1_TVy")] = bad
    p = tmp_path / "m.out"
    _write_table(p, names, units, rows)
    err = _error(p, nodes="P")
    assert err.line == 3 + 3 + 1 and err.field == "P1_TVy" and what in str(err)
    assert f"{p}:7: P1_TVy" in str(err)


def test_not_a_number_and_wrong_field_count(tmp_path):
    names, units, rows = _good()
    rows[2][names.index("P1_TDz")] = "1.0.0"
    p = tmp_path / "m.out"
    _write_table(p, names, units, rows)
    err = _error(p, nodes="P")
    assert err.line == 6 and err.field == "P1_TDz" and "'1.0.0'" in str(err)
    names, units, rows = _good()
    rows[4] = rows[4][:-2]
    _write_table(p, names, units, rows)
    err = _error(p, nodes="P")
    assert err.line == 8 and "fields" in str(err)


def test_time_not_increasing(tmp_path):
    names, units, rows = _good()
    rows[4][0] = rows[2][0]
    p = tmp_path / "m.out"
    _write_table(p, names, units, rows)
    err = _error(p, nodes="P")
    assert err.line == 8 and err.field == "Time" and "increase" in str(err)


def test_time_not_uniform(tmp_path):
    names, units, rows = _good()
    rows[5][0] = "0.0600"                  # 0.04 -> 0.06: a dropped row
    p = tmp_path / "m.out"
    _write_table(p, names, units, rows)
    err = _error(p, nodes="P")
    assert err.line == 9 and "uniform" in str(err)


def test_dt_mismatch(tmp_path):
    names, units, rows = _good(dt=0.01)
    p = tmp_path / "m.out"
    _write_table(p, names, units, rows)
    err = _error(p, nodes="P", dt=0.005)
    assert err.field == "Time" and "0.01" in str(err) and "0.005" in str(err)
    t, _ = read_motion(p, nodes="P", dt=0.01)
    np.testing.assert_array_equal(t, 0.01 * np.arange(6))


def test_mesh_point_mismatch(tmp_path):
    t, u = _history(n_points=2, commands=False)
    p = tmp_path / "m.out"
    write_motion(p, t, u)
    err = _error(p, n_points=1)
    assert err.line == 4 and err.field.startswith("P2_") and "1 mesh point" in str(err)
    err = _error(p, n_points=3)
    assert "P3_TDx" in str(err) and "mesh point(s) 3" in str(err)


def test_units_names_and_orientation_errors(tmp_path):
    p = tmp_path / "m.out"
    names, units, rows = _good()
    u2 = list(units)
    u2[names.index("P1_TVx")] = "m/s^2"
    _write_table(p, names, u2, rows)
    err = _error(p, nodes="P")
    assert err.field == "P1_TVx" and err.line == 3 and "(m/s)" in str(err)

    n2 = list(names)
    n2[names.index("P1_TAz")] = "P1_TAq"
    _write_table(p, n2, units, rows)
    err = _error(p, nodes="P")
    assert err.field == "P1_TAq" and "unknown column" in str(err) and "P1_TAz" in str(err)

    n2 = list(names)
    n2[names.index("P1_TAz")] = "p1_tdx"   # names are case-insensitive: a duplicate
    _write_table(p, n2, units, rows)
    assert "duplicate" in str(_error(p, nodes="P"))

    # a units line is required in the text format
    p.write_text("\t".join(names) + "\n" + "\n".join("\t".join(r) for r in rows) + "\n")
    err = _error(p, nodes="P")
    assert err.field == "units" and err.line == 2

    # part of a DCM
    i = names.index("P1_R23")
    _write_table(p, names[:i] + names[i + 1:], units[:i] + units[i + 1:], [r[:i] + r[i + 1:] for r in rows])
    err = _error(p, nodes="P", fill_zeros=True)      # never zero-filled: not a rotation
    assert err.field == "P1_R23"

    # a DCM that is not a rotation, on its line
    names, units, rows = _good()
    rows[3][names.index("P1_R12")] = "0.5"
    _write_table(p, names, units, rows)
    err = _error(p, nodes="P")
    assert err.line == 7 and "orthonormal" in str(err)


def test_csv_with_and_without_units(tmp_path):
    names, units, rows = _good(nodes="PT")
    p = tmp_path / "m.csv"
    p.write_text("# comment\n" + ",".join(names) + "\n" + "\n".join(",".join(r) for r in rows) + "\n")
    t, u = read_motion(p)
    np.testing.assert_allclose(u.disp_t, 0.5)
    rows[2][names.index("T1_TAy")] = "nan"
    p.write_text(",".join(names) + "\n" + ",".join(units) + "\n" + "\n".join(",".join(r) for r in rows) + "\n")
    err = _error(p)
    assert err.line == 5 and err.field == "T1_TAy"


def test_not_a_motion_file(tmp_path):
    p = tmp_path / "m.out"
    p.write_text("just\nsome text\n")
    assert "names line" in str(_error(p))
    assert "cannot read" in str(_error(tmp_path / "absent.out"))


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


def test_write_motion_rejects_bad_arguments(tmp_path):
    t, u = _history(commands=False)
    with pytest.raises(StcError):
        write_motion(tmp_path / "x.out", t[:-1], u)
    with pytest.raises(StcError):
        write_motion(tmp_path / "x.out", t, Inputs(2))
    with pytest.raises(StcError):
        write_motion(tmp_path / "x.out", t, u, orientation="quaternion")
