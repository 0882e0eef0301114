"""The modes of OpenFAST linear models (stc_tmdi.analysis.linear_modes) and `stc-tmdi openfast-modes`, on .lin
files OpenFAST wrote (tests/openfast-lin: the tower case without StC and with the Table 2 TMDI) and on a case
folder prepared without running OpenFAST (tests/openfast/test_openfast_linear.py runs it)."""
from pathlib import Path

import numpy as np
import pytest

from stc_tmdi.analysis.linear_modes import DEVICE, mode_table, modes, read_lin
from stc_tmdi.cli import main
from stc_tmdi.cli.openfast_modes import get_key, prepare
from stc_tmdi.errors import StcError

TESTS = Path(__file__).resolve().parents[1]
LIN = TESTS / "openfast-lin"
BARE, TMDI = LIN / "tower_bare.1.lin", LIN / "tower_tmdi.1.lin"
CASE = TESTS / "openfast-ref"


def test_bare_tower_has_elastodyns_four_tower_modes():
    model = read_lin(BARE)
    assert model.A.shape == (8, 8) and model.time == 0.0
    ms = modes(model)
    assert [m["label"] for m in ms] == ["SS1", "FA1", "SS2", "FA2"]   # by frequency
    assert all(m["device"] == 0.0 for m in ms)
    assert all(0.0 < m["zeta"] < 0.02 for m in ms)   # ElastoDyn's structural damping, about 0.3-0.7 %
    lam = np.linalg.eigvals(model.A)
    f = np.sort(np.abs(lam[lam.imag > 0])) / (2 * np.pi)
    assert np.allclose([m["f"] for m in ms], f, rtol=1e-12)


def test_tmdi_splits_the_first_modes_and_is_coupled_both_ways():
    model = read_lin(TMDI)
    assert model.A.shape == (14, 14)
    dev = np.array([bool(DEVICE.search(n)) for n in model.x_names])
    assert dev.sum() == 6
    # the damper's rows see the structure and the structure's rows the damper (ServoDyn's linearization fix)
    assert np.abs(model.A[np.ix_(dev, ~dev)]).max() > 1e-3 * np.abs(model.A).max()
    assert np.abs(model.A[np.ix_(~dev, dev)]).max() > 1e-6 * np.abs(model.A).max()
    ms = {m["label"]: m for m in modes(model)}
    assert set(ms) == {"FA1-1", "FA1-2", "SS1-1", "SS1-2", "FA2", "SS2"}   # the Z states' zero poles left out
    assert ms["FA1-1"]["f"] < ms["FA1-2"]["f"] < ms["FA2"]["f"]
    assert ms["FA1-1"]["device"] > 0.9 and 0.2 < ms["FA1-2"]["device"] < 0.8
    bare = {m["label"]: m for m in modes(read_lin(BARE))}
    # the tuned damper adds damping to both first-mode pairs: each is damped far more than the bare mode
    assert min(ms["FA1-1"]["zeta"], ms["FA1-2"]["zeta"]) > 2 * bare["FA1"]["zeta"]


def test_mode_table_side_by_side():
    text = mode_table({"no StC": modes(read_lin(BARE)), "TMDI": modes(read_lin(TMDI))})
    lines = text.splitlines()
    assert "no StC" in lines[0] and "TMDI" in lines[0]
    rows = {ln.split()[0]: ln for ln in lines[3:]}
    assert list(rows) == ["FA1", "FA1-1", "FA1-2", "FA2", "SS1", "SS1-1", "SS1-2", "SS2"]
    bare_fa1 = next(m for m in modes(read_lin(BARE)) if m["label"] == "FA1")
    assert f"{bare_fa1['f']:10.5f}" in rows["FA1"] and rows["FA1"].rstrip().endswith("-")


def test_cli_reads_lin_files_and_plots_the_poles(tmp_path, capsys):
    png = tmp_path / "poles.png"
    assert main(["openfast-modes", "--lin", str(BARE), str(TMDI), "-o", str(png)]) == 0
    out = capsys.readouterr().out
    assert "tower_bare.1.lin" in out and "tower_tmdi.1.lin" in out and "FA1-2" in out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cli_errors(tmp_path, capsys, monkeypatch):
    assert main(["openfast-modes"]) == 2
    assert "give the case" in capsys.readouterr().err
    assert main(["openfast-modes", str(CASE / "TStC_case.fst"), "--lin", str(BARE)]) == 2
    bad = tmp_path / "x.lin"
    bad.write_text("not a linearization file\n")
    assert main(["openfast-modes", "--lin", str(bad)]) == 2
    assert "not an OpenFAST linearization file" in capsys.readouterr().err
    monkeypatch.setenv("STC_OPENFAST", str(tmp_path / "nothing"))
    monkeypatch.setenv("PATH", str(tmp_path))
    assert main(["openfast-modes", str(CASE / "TStC_case.fst")]) == 2
    assert "no openfast executable" in capsys.readouterr().err


def test_prepare_sets_up_the_linearization(tmp_path):
    fst = CASE / "TStC_case.fst"
    bare = prepare(fst, tmp_path / "bare", bare=True, lin_time=5.0)
    assert get_key(bare, "Linearize") == "True" and get_key(bare, "LinTimes") == "5"
    assert float(get_key(bare, "TMax")) > 5.0 and get_key(bare, "LinOutputs") == "0"
    assert get_key(tmp_path / "bare" / "SrvD.dat", "NumTStC") == "0"
    deck = TESTS.parent / "inputs" / "TMDI-Twr-Table2-beta10.dat"
    case = prepare(fst, tmp_path / "tmdi", deck=deck)
    srvd = tmp_path / "tmdi" / "SrvD.dat"
    assert get_key(srvd, "NumTStC") == "1" and get_key(srvd, "TStCfiles") == deck.name
    assert (tmp_path / "tmdi" / deck.name).read_bytes() == deck.read_bytes()
    assert (CASE / "SrvD.dat").read_text() != srvd.read_text()   # the case itself is untouched
    assert get_key(fst, "Linearize") == "False" and get_key(case, "Linearize") == "True"
    with pytest.raises(StcError, match="no line for NoSuchKey"):
        from stc_tmdi.cli.openfast_modes import set_keys
        set_keys(case, {"NoSuchKey": "1"})
