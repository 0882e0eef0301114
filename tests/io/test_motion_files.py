"""Motion files: round trips, every reading error with its line and column, the writer's checks."""
import math

import numpy as np
import pytest

from stc_tmdi import Inputs
from stc_tmdi.errors import DeckError, StcError
from stc_tmdi.io.motion import node_columns, read_motion, write_motion
from stc_tmdi.signals.rotations import euler_to_dcm
from stc_tmdi.signals.spec import generate_motion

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


def test_write_motion_rejects_bad_arguments(tmp_path):
    t, u = _history(commands=False)
    with pytest.raises(StcError):
        write_motion(tmp_path / "x.out", t[:-1], u)
    with pytest.raises(StcError):
        write_motion(tmp_path / "x.out", t, Inputs(2))
    with pytest.raises(StcError):
        write_motion(tmp_path / "x.out", t, u, orientation="quaternion")
