"""Module against the independent Eq. 25 reference (paper Section 3), shortened cases."""

import numpy as np
import pytest

from stc_tmdi.analysis import verify as v
from stc_tmdi.cli import main


@pytest.mark.parametrize("case, duration", [("tower", 25.0), ("blade", 25.0), ("semisub", 25.0)])
def test_case_meets_every_tolerance(case, duration):
    res = v.run_case(case, duration=duration)
    checks = v.judge(res)
    assert len(checks) == 3
    for what, value, limit, ok in checks:
        assert ok, f"{what}: {value:.3e} against {limit:g}"
    base = [r for r in res["rows"] if not r["rotations"] and r["dt"] == res["dt"]]
    assert {r["window"] for r in base} == {"transient", "transition", "steady"}
    assert max(r["nrmse"] for r in base) < 1e-12  # the same equations: agreement to round-off


def test_integrate_half_steps_is_exact_for_cubics():
    dt = 0.1
    th = np.arange(41) * dt / 2
    a = 3 * th ** 2 - th + 2.0          # exact antiderivative: th^3 - th^2/2 + 2 th + 1
    y = v.integrate_half_steps(a, dt, 1.0)
    np.testing.assert_allclose(y, th ** 3 - th ** 2 / 2 + 2 * th + 1.0, rtol=1e-13)


def test_errors_per_window():
    t = np.linspace(0, 30, 3001)
    ref = np.sin(t)
    err = v.errors(t, ref * (1 + 1e-3), ref)
    assert set(err) == {"transient", "transition", "steady"}
    for nrmse, peak in err.values():
        assert nrmse == pytest.approx(1e-3, rel=1e-9) and peak == pytest.approx(1e-3, rel=1e-9)


def test_verify_command_writes_figures_and_tables_and_fails_on_a_tolerance(tmp_path, monkeypatch):
    out = tmp_path / "v"
    assert main(["verify", "--case", "semisub", "--duration", "22", "--out", str(out), "-q"]) == 0
    for name in ("verify_semisub.png", "verify_errors.csv", "verify_errors.md"):
        assert (out / name).stat().st_size > 100
    table = (out / "verify_errors.md").read_text()
    assert "| semisub | off | 0.0001 | 1 | heave | transient |" in table and "pass" in table
    monkeypatch.setattr(v, "TOL_NO_ROT", 1e-30)  # a tolerance nothing meets: exit status 1
    assert main(["verify", "--case", "semisub", "--duration", "22", "--out", str(out), "-q"]) == 1
    assert main(["verify", "--case", "hub", "--out", str(out)]) == 2


@pytest.mark.parametrize("extra, message", [
    (["--duration", "nan"], "--duration nan: expected a finite time of 1 to 3600 s"),
    (["--duration", "inf"], "--duration inf: expected a finite time of 1 to 3600 s"),
    (["--duration", "0.001"], "--duration 0.001: expected a finite time"),
    (["--duration", "1e12"], "--duration 1e+12: expected a finite time"),
    (["--duration", "-3"], "--duration -3"),
    (["--seed", "-1"], "--seed -1: expected an integer >= 0"),
])
def test_bad_duration_or_seed_is_a_one_line_error(tmp_path, capsys, extra, message):
    out = tmp_path / "v"
    assert main(["verify", "--case", "semisub", "--out", str(out), "-q"] + extra) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not out.exists()                                     # refused before any work
    with pytest.raises(v.StcError):
        v.run_case("semisub", duration=float(extra[1]) if extra[0] == "--duration" else 2.0,
                   seed=int(extra[1]) if extra[0] == "--seed" else 0)


def test_semisub_rotation_check_says_it_is_heave_only():
    rows = [dict(rotations=rot, dt=1e-4, nrmse=1e-9, whole=1e-9, point=1, direction="heave",
                 window="steady") for rot in (False, True)]
    for name in ("semisub", "tower"):
        checks = v.judge(dict(name=name, rows=rows, dt=1e-4))
        whats = [w for w, *_ in checks]
        assert len(checks) == 2 and all(ok for *_, ok in checks)
        heave = [w for w in whats if "heave only: the column kinematics have no rotations" in w]
        assert len(heave) == (name == "semisub")
        assert any("with the realistic rotations" in w for w in whats)
