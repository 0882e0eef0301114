"""`stc-tmdi validate`: one line per deck, the error of a bad deck, non-zero exit on failure."""
import math
import re
from pathlib import Path

import pytest

from stc_tmdi.cli import main
from stc_tmdi.io.deck import new_deck, write_deck

from tests.support.helpers import DATA

ROOT = Path(__file__).resolve().parents[2]


def _lines(capsys):
    return capsys.readouterr().out.splitlines()


def test_validate_summarises_a_tmdi(tmp_path, capsys):
    m, b, k, c = 322.2, 322200.0, 399040.0, 42225.0
    path = tmp_path / "tmdi.dat"
    write_deck(new_deck(StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=m, StC_Y_M=m, StC_X_b=b, StC_Y_b=b, StC_X_K=k,
                        StC_Y_K=k, StC_X_C=c, StC_Y_C=c), path)
    assert main(["validate", str(path)]) == 0
    (line,) = _lines(capsys)
    assert line.startswith(f"OK    {path}: mode 1 (independent), axes X Y, TMDI")
    omega, zeta = math.sqrt(k / (m + b)), c / (2 * math.sqrt((m + b) * k))
    for axis in "XY":
        part = re.search(rf"{axis}: m (\S+) kg, b (\S+) kg, omega (\S+) rad/s \(([^ )]+) Hz\), zeta ([^;]+)", line)
        assert part, line
        assert float(part[1]) == m and float(part[2]) == b
        assert float(part[3]) == pytest.approx(omega, rel=1e-5)
        assert float(part[4]) == pytest.approx(omega / (2 * math.pi), rel=1e-5)
        assert float(part[5]) == pytest.approx(zeta, rel=1e-3)
    assert "axes Z" not in line and "Z:" not in line


def test_validate_a_tmd_and_modes_without_mass(tmp_path, capsys):
    tmd, tlcd = tmp_path / "tmd.dat", tmp_path / "tlcd.dat"
    write_deck(new_deck(StC_Z_DOF=True, StC_Z_M=2000.0, StC_Z_K=2800.0, StC_Z_C=280.0), tmd)
    write_deck(new_deck(StC_DOF_MODE=5), tlcd)
    assert main(["validate", str(tmd), str(tlcd)]) == 0
    a, b = _lines(capsys)
    assert "mode 1 (independent), axes Z, TMD; Z: m 2000 kg, b 0 kg" in a
    assert f"omega {math.sqrt(2800 / 2000):.6g} rad/s" in a
    assert b == f"OK    {tlcd}: mode 5 (TLCD), axes none"


def test_validate_reports_errors_and_exits_non_zero(tmp_path, capsys):
    good, bad = tmp_path / "good.dat", tmp_path / "bad.dat"
    write_deck(new_deck(), good)
    bad.write_text(new_deck().text.replace("          0   StC_X_K ", "        abc   StC_X_K "))
    assert main(["validate", str(good), str(bad)]) == 1
    ok, err = _lines(capsys)
    assert ok.startswith("OK    ")
    assert err.startswith(f"ERROR {bad}:31: StC_X_K: 'abc' is not a finite number")
    assert main(["validate", str(tmp_path / "missing.dat")]) == 1
    assert "cannot read" in _lines(capsys)[0]


def test_validate_real_decks_with_the_older_codes(capsys):
    decks = sorted(DATA.glob("*/StC*.dat"))
    assert main(["validate"] + [str(d) for d in decks]) == 0
    out = capsys.readouterr()
    lines = out.out.splitlines()
    assert len(lines) == len(decks) and all(ln.startswith("OK    ") for ln in lines)
    assert any("mode 6 (prescribed force)" in ln and "older OpenFAST codes" in ln for ln in lines)
    assert "older OpenFAST mode codes" in out.err                   # the warnings, on stderr
    assert "dof_codes='current' (--dof-codes current on the command line)" in out.err
    assert main(["validate", "--dof-codes", "current", str(DATA / "r-test" / "StC-Bld-PrescribedForce.dat")]) == 1
    assert "unknown DOF mode 4" in capsys.readouterr().out


def test_validate_and_run_on_a_namelist_say_convert_it_first(tmp_path, capsys):
    from stc_tmdi.io.deck import read_deck
    from stc_tmdi.errors import DeckError
    from stc_tmdi.io.namelist import deck_to_namelist
    nml = tmp_path / "tmd.nml"
    deck_to_namelist(new_deck(StC_X_DOF=True, StC_X_M=10.0, StC_X_K=40.0), nml)
    hint = f"looks like a Fortran namelist; convert it first with stc-tmdi convert {nml} --to deck"
    assert main(["validate", str(nml)]) == 1
    out = capsys.readouterr().out
    assert hint in out and "wrong field name" not in out
    with pytest.raises(DeckError, match="looks like a Fortran namelist"):
        read_deck(nml)
    short = tmp_path / "short.nml"                       # a short one: no "deck ends before Echo"
    short.write_text("! parameters\n&stc_input\n stc_x_m = 1.0\n/\n")
    assert main(["validate", str(short)]) == 1
    assert "looks like a Fortran namelist" in capsys.readouterr().out
    bad = tmp_path / "bad.dat"                           # a broken deck keeps its own message
    bad.write_text(new_deck().text.replace("          0   StC_X_K ", "        abc   StC_X_K "))
    with pytest.raises(DeckError, match="StC_X_K: 'abc' is not a finite number"):
        read_deck(bad)
