"""`stc-tmdi run`: the standalone driver on the paper's decks, its outputs, summary and errors."""
import os

import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi.cli import main
from stc_tmdi.io.motion import write_motion
from stc_tmdi.signals.spec import generate_motion
from stc_tmdi.io.outfile import read_out
from stc_tmdi.driver.run import run_deck

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOWER = os.path.join(ROOT, "inputs", "TMDI-Twr-FA-SS.dat")
BLADE = os.path.join(ROOT, "inputs", "TMDI-Bld-Flap-Edge.dat")
ofio = pytest.importorskip("openfast_io.FAST_output_reader")


def motion_file(tmp_path, n_points=1, dt=0.01, tmax=20.0, spec="harmonic:f=0.18,ax=0.3,ay=0.1,tr=0.6"):
    t = np.arange(int(round(tmax / dt)) + 1) * dt
    u = generate_motion(spec, t=t, n_points=n_points)
    path = tmp_path / "motion.out"
    write_motion(str(path), t, u, description="test motion")
    return str(path), t, u


@pytest.mark.parametrize("fmt", ["out", "outb"])
def test_run_writes_servodyn_channels_equal_to_the_model(tmp_path, fmt):
    motion, t, u = motion_file(tmp_path)
    out = tmp_path / f"tower.{fmt}"
    rc = main(["run", TOWER, "--motion", motion, "-o", str(out), "--every", "2", "-q"])
    assert rc == 0
    f = ofio.FASTOutputFile(str(out))
    names = list(f.info["attribute_names"])
    data = np.asarray(f.data)
    assert names[:3] == ["Time", "TStC1_XQ", "TStC1_XQD"] and "TStC1_XFIn" in names
    assert "TStC1_FxiT" in names and "TStC1_XAIn" in names
    # the same run through the API, channel by channel
    res = st.Model(st.read_deck(TOWER)).simulate(t, u, every=2)
    col = {n: i for i, n in enumerate(names)}
    tol = 5e-9 if fmt == "out" else 0.0
    for name, ref in (("TStC1_XQ", res.x[:, 0, 0]), ("TStC1_YQD", res.x[:, 0, 3]),
                      ("TStC1_Fxi", 1e-3 * res.force_p[:, 0, 0]),
                      ("TStC1_Myi", 1e-3 * res.moment_p[:, 0, 1]),
                      ("TStC1_XFIn", 1e-3 * res.inerter_force[:, 0, 0]),
                      ("TStC1_FyiT", 1e-3 * res.force_t[:, 0, 1])):
        np.testing.assert_allclose(data[:, col[name]], ref, rtol=tol, atol=tol * np.abs(ref).max(),
                                   err_msg=name)
    np.testing.assert_allclose(data[:, 0], t[::2], atol=1e-9)
    summary = open(tmp_path / "tower.sum").read()
    assert "0.17703" in summary  # f = sqrt(k / (m + b)) / 2 pi of the deck
    assert "TMDI (two-node mesh" in summary and "(0, 0, -28.9)" in summary
    assert "peak" in summary.lower() and "complete" in summary


def test_blade_run_names_a_channel_per_blade_and_echoes(tmp_path):
    motion, t, u = motion_file(tmp_path, n_points=3)
    deck = st.read_deck(BLADE)
    deck["Echo"] = True
    deck_path = tmp_path / "blade.dat"
    st.write_deck(deck, str(deck_path))
    rc = main(["run", str(deck_path), "--motion", motion, "--component", "blade", "--format", "out",
               "-q"])
    assert rc == 0
    names, units, data = read_out(str(tmp_path / "blade.out"))
    assert "BStC1_B3_YFIn" in names and units[names.index("BStC1_B2_Fxi")] == "kN"
    assert os.path.exists(tmp_path / "blade.ech")
    assert "StC_Y_b" in open(tmp_path / "blade.ech").read()


def test_generator_motion_and_abm4(tmp_path):
    r = run_deck(TOWER, "harmonic:f=0.18,ax=0.2", tmax=30.0, dt=0.005, method="abm4", every=4,
                 out=str(tmp_path / "gen"), quiet=True)
    assert r.out_path.endswith("gen.outb") and r.rows == int(30.0 / 0.005) // 4 + 1
    names, _, data = read_out(r.out_path)
    assert len(data) == r.rows and np.all(np.diff(data[:, 0]) > 0)
    assert r.peak_stroke[0, 0] > 0.01 and r.peak_inerter[0, 0] > 1e3


def test_ctrl_c_keeps_what_was_written_with_a_complete_header(tmp_path, monkeypatch):
    calls = {"n": 0}
    real = st.Model.simulate

    def interrupted(self, *a, **kw):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return real(self, *a, **kw)

    monkeypatch.setattr(st.Model, "simulate", interrupted)
    monkeypatch.setattr("stc_tmdi.driver.run.CHUNK_STEPS", 1000)
    out = tmp_path / "cut.outb"
    rc = main(["run", TOWER, "--motion", "harmonic:f=0.18,ax=0.2", "--tmax", "60", "--dt", "0.01",
               "-o", str(out), "-q"])
    assert rc == 130
    f = ofio.FASTOutputFile(str(out))  # readable: the header is complete
    data = np.asarray(f.data)
    assert len(data) == 2001 and data[-1, 0] == pytest.approx(20.0)
    names, units, data2, info = read_out(str(out), info=True)
    assert "INCOMPLETE" in info["status"]
    assert "interrupted at t = 20" in open(tmp_path / "cut.sum").read()


def test_bad_motion_leaves_no_output_claiming_to_be_complete(tmp_path):
    motion, t, u = motion_file(tmp_path)
    out = tmp_path / "bad.outb"
    # a motion step that does not match --dt
    assert main(["run", TOWER, "--motion", motion, "--dt", "0.02", "-o", str(out), "-q"]) == 2
    assert not out.exists()
    # NaN in the motion
    lines = open(motion).read().splitlines()
    row = next(i for i, l in enumerate(lines) if l.startswith("0.5") or l.split()[:1] == ["0.5"])
    parts = lines[row].split()
    parts[3] = "NaN"
    lines[row] = "\t".join(parts)
    bad = tmp_path / "nan.out"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(st.StcError, match=f"nan.out:{row + 1}: P1_TDz"):
        run_deck(TOWER, str(bad), out=str(out), quiet=True)
    assert not out.exists()
    # three mesh points for a tower StC
    motion3, _, _ = motion_file(tmp_path, n_points=3)
    with pytest.raises(st.StcError, match="3 mesh points"):
        run_deck(TOWER, motion3, out=str(out), quiet=True)
    assert not out.exists()
    # a generator without --tmax, an unknown component
    with pytest.raises(st.StcError, match="--tmax"):
        run_deck(TOWER, "harmonic:f=0.2,ax=1", out=str(out), quiet=True)
    with pytest.raises(st.StcError, match="--component"):
        run_deck(TOWER, motion, component="hub", out=str(out), quiet=True)


def test_failure_during_the_run_marks_the_file_incomplete(tmp_path, monkeypatch):
    real = st.Model.simulate
    calls = {"n": 0}

    def failing(self, *a, **kw):
        calls["n"] += 1
        if calls["n"] == 2:
            raise st.StcError("simulated failure")
        return real(self, *a, **kw)

    monkeypatch.setattr(st.Model, "simulate", failing)
    monkeypatch.setattr("stc_tmdi.driver.run.CHUNK_STEPS", 500)
    out = tmp_path / "fail.out"
    with pytest.raises(st.StcError, match="simulated failure"):
        run_deck(TOWER, "harmonic:f=0.18,ax=0.2", tmax=20.0, dt=0.01, out=str(out), quiet=True)
    names, units, data, info = read_out(str(out), info=True)
    assert "INCOMPLETE" in info["status"] and len(data) == 501


def test_progress_bar_only_on_a_terminal(tmp_path, capsys):
    run_deck(TOWER, "harmonic:f=0.18,ax=0.2", tmax=5.0, dt=0.01, out=str(tmp_path / "q"), quiet=False)
    assert capsys.readouterr().err == ""  # stderr is not a terminal under pytest


def test_run_refuses_to_overwrite_its_inputs(tmp_path, capsys):
    motion, t, u = motion_file(tmp_path)
    deck = tmp_path / "tw.dat"
    deck.write_text(open(TOWER).read())
    assert main(["run", str(deck), "--motion", motion, "-o", motion, "-q"]) == 2
    assert "would overwrite the input" in capsys.readouterr().err
    # the default root: a motion file named like the deck with .out
    same = tmp_path / "tw.out"
    same.write_text(open(motion).read())
    assert main(["run", str(deck), "--motion", str(same), "--format", "out", "-q"]) == 2
    assert open(same).read() == open(motion).read()


def test_output_folder_and_unwritable_paths(tmp_path, capsys):
    folder = tmp_path / "results"
    folder.mkdir()
    args = ["run", TOWER, "--motion", "harmonic:f=0.18,ax=0.2", "--tmax", "2", "--dt", "0.01", "-q"]
    assert main(args + ["-o", str(folder) + os.sep]) == 0
    assert (folder / "TMDI-Twr-FA-SS.outb").exists() and (folder / "TMDI-Twr-FA-SS.sum").exists()
    assert main(args + ["-o", str(tmp_path / "nosuchdir" / "x")]) == 2
    assert "No such file or directory" in capsys.readouterr().err


def test_peaks_are_over_every_step_whatever_is_written(tmp_path):
    spec = "harmonic:f=0.18,ax=0.3,ay=0.1,tr=0.6"
    one = run_deck(TOWER, spec, tmax=20.0, dt=0.01, out=str(tmp_path / "a"), quiet=True)
    sparse = run_deck(TOWER, spec, tmax=20.0, dt=0.01, every=1000, out=str(tmp_path / "b"), quiet=True)
    assert sparse.rows == 3
    np.testing.assert_array_equal(sparse.peak_stroke, one.peak_stroke)
    np.testing.assert_array_equal(sparse.peak_inerter, one.peak_inerter)


@pytest.mark.parametrize("extra, words", [
    (["--tmax", "nan"], "--tmax nan: expected a finite time"),
    (["--tmax", "0.025", "--dt", "0.01"], "not a whole number of steps"),
    (["--tmax", "1e12", "--dt", "0.01"], "samples of generated motion"),
    (["--tmax", "1", "--dt", "0"], "--dt 0.0: expected a finite time"),
    (["--tmax", "1", "--n-points", "0"], "--n-points 0"),
])
def test_bad_times_are_named(tmp_path, capsys, extra, words):
    rc = main(["run", TOWER, "--motion", "harmonic:f=0.18,ax=0.2", "-o", str(tmp_path / "x"), "-q"]
              + extra)
    assert rc == 2 and words in capsys.readouterr().err


def test_a_step_too_large_for_rk4_is_warned_and_explained(tmp_path, capsys):
    rc = main(["run", TOWER, "--motion", "harmonic:f=0.18,ax=1", "--tmax", "10000", "--dt", "5",
               "-o", str(tmp_path / "x"), "-q"])
    err = capsys.readouterr().err
    assert "warning: dt = 5 s is large for this deck" in err
    assert rc == 2 and "RK4 is unstable" in err.splitlines()[-1]
