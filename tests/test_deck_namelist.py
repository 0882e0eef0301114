"""stc_tmdi.namelist and `stc-tmdi convert`: the Fortran namelist form round-trips every value,
and a Fortran program reads it with a native NAMELIST read."""
import shutil
import subprocess
import warnings
from pathlib import Path

import f90nml
import numpy as np
import pytest

from stc_tmdi._registry import TYPES
from stc_tmdi.cli import main
from stc_tmdi.deck import new_deck, read_deck, write_deck
from stc_tmdi.errors import DeckError, StcWarning
from stc_tmdi.namelist import GROUP, deck_from_namelist, deck_to_namelist

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "decks"
DECKS = (sorted(SHARED.glob("*/StC*.dat")) + sorted(SHARED.glob("*/NREL*.dat")) if SHARED.is_dir() else []) + \
    sorted((ROOT / "inputs").glob("*.dat"))
REGISTRY = [t[0] for t in TYPES["InputFile"]]


def _read(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StcWarning)
        return read_deck(path)


def _same_fields(a, b):
    fa, fb = a.fields(), b.fields()
    for k in REGISTRY:
        if k == "F_TBL":
            assert np.array_equal(fa[k], fb[k])
        elif k == "PrescribedForcesFile":       # resolved against different folders; compare as written
            assert a.prescribed_files == b.prescribed_files
        else:
            assert fa[k] == fb[k] and type(fa[k]) is type(fb[k]), k


AWKWARD = dict(StC_X_DOF=True, StC_X_M=0.1 + 0.2, StC_X_K=1 / 3, StC_X_C=1e-300, StC_X_b=123456789.12345679,
               StC_T_Z=-2.5e-7, StC_P_X=-0.0, StC_CChan=[1, 2, 3], StC_Z_PreLd="gravity",
               PrescribedForcesFile=["a b.dat", "c.dat", "d.dat"], F_TBL=[[-1.5, -2e5, -1, -1, -1, -1],
                                                                          [2.25, 3e5, 1, 1, 1, 1 / 7]])


@pytest.mark.parametrize("path", DECKS, ids=lambda p: p.name)
def test_namelist_round_trips_every_value(path, tmp_path):
    deck = _read(path)
    nml_path = tmp_path / "d.nml"
    nml = deck_to_namelist(deck, nml_path)
    assert list(nml) == [GROUP] and nml_path.exists()
    back = deck_from_namelist(nml_path)
    _same_fields(deck, back)
    assert back.layout == ("inline" if deck["StC_X_b"] or deck["StC_Y_b"] or deck["StC_Z_b"] else "mainline")


def test_awkward_values_round_trip(tmp_path):
    deck = new_deck(**AWKWARD)
    deck_to_namelist(deck, tmp_path / "a.nml")
    back = deck_from_namelist(tmp_path / "a.nml")
    _same_fields(deck, back)
    assert back["StC_X_M"] == 0.1 + 0.2 and back.prescribed_files == ["a b.dat", "c.dat", "d.dat"]
    assert deck_from_namelist(deck_to_namelist(deck))["StC_X_C"] == 1e-300      # an in-memory Namelist too


def test_table_orientation_is_fortran_f_tbl_of_rows_and_columns():
    nml = deck_to_namelist(new_deck(F_TBL=AWKWARD["F_TBL"]))
    text = str(nml)
    assert "f_tbl(:,1) = -1.5, 2.25" in text.replace("\n", " ")       # column 1 (X) over the rows
    assert nml[GROUP]["nkinpst"] == 2


def test_namelist_errors(tmp_path):
    bad = tmp_path / "bad.nml"
    bad.write_text("&stc_input\n stc_x_m = 'heavy'\n/\n")
    with pytest.raises(DeckError, match="StC_X_M") as err:
        deck_from_namelist(bad)
    assert err.value.path == str(bad)
    bad.write_text("&stc_input\n stc_q_m = 1.0\n/\n")
    with pytest.raises(DeckError, match="stc_q_m"):
        deck_from_namelist(bad)
    bad.write_text("&stc_input\n nkinpst = 3\n f_tbl(:,1) = 1, 2\n f_tbl(:,2) = 1, 2\n f_tbl(:,3) = 1, 2\n"
                   " f_tbl(:,4) = 1, 2\n f_tbl(:,5) = 1, 2\n f_tbl(:,6) = 1, 2\n/\n")
    with pytest.raises(DeckError, match="NKInpSt = 3 but F_TBL has 2 rows"):
        deck_from_namelist(bad)
    bad.write_text("&other\n x = 1\n/\n&more\n y = 2\n/\n")
    with pytest.raises(DeckError, match="no &stc_input group"):
        deck_from_namelist(bad)
    with pytest.raises(DeckError, match="cannot read"):
        deck_from_namelist(tmp_path / "missing.nml")


def _fortran_program(nml_file):
    decl, names = [], []
    for name, ftype, dims, *_ in TYPES["InputFile"]:
        names.append(name)
        if name == "F_TBL":
            decl.append("real(8) :: F_TBL(50, 6) = -999")
        elif name == "PrescribedForcesFile":
            decl.append("character(1024) :: PrescribedForcesFile(16) = ''")
        elif ftype.startswith("CHARACTER"):
            decl.append(f"character({ftype[10:-1]}) :: {name} = ''")
        elif ftype == "LOGICAL":
            decl.append(f"logical :: {name}")
        elif ftype == "IntKi":
            decl.append(f"integer :: {name}" + (f"({dims[0]}) = -1" if dims else " = -1"))
        else:
            decl.append(f"real(8) :: {name} = -999")
    nml = "\n".join(f"namelist /stc_input/ {n}" for n in names)
    out = []
    for name, ftype, dims, *_ in TYPES["InputFile"]:
        if name == "F_TBL":
            out.append("do i = 1, NKInpSt\n do j = 1, 6\n"
                       "  write(*, '(A,I0,A,I0,1X,ES26.17E3)') 'F_TBL ', i, ' ', j, F_TBL(i, j)\n end do\nend do")
        elif name == "PrescribedForcesFile":
            out.append("do i = 1, 16\n if (len_trim(PrescribedForcesFile(i)) > 0) "
                       "write(*, '(A,A)') 'PrescribedForcesFile ', trim(PrescribedForcesFile(i))\nend do")
        elif ftype.startswith("CHARACTER"):
            out.append(f"write(*, '(A,A)') '{name} ', trim({name})")
        elif ftype == "LOGICAL":
            out.append(f"write(*, '(A,L1)') '{name} ', {name}")
        elif ftype == "IntKi" and dims:
            out.append(f"do i = 1, {dims[0]}\n if ({name}(i) /= -1) write(*, '(A,I0)') '{name} ', {name}(i)\nend do")
        elif ftype == "IntKi":
            out.append(f"write(*, '(A,I0)') '{name} ', {name}")
        else:
            out.append(f"write(*, '(A,ES26.17E3)') '{name} ', {name}")
    return ("program read_stc\nimplicit none\ninteger :: i, j, u\n" + "\n".join(decl) + "\n" + nml +
            f"\nopen(newunit=u, file='{nml_file}', status='old')\nread(u, nml=stc_input)\nclose(u)\n" +
            "\n".join(out) + "\nend program read_stc\n")


@pytest.mark.skipif(shutil.which("gfortran") is None, reason="gfortran is not installed")
def test_a_fortran_namelist_read_gets_every_value(tmp_path):
    deck = new_deck(**AWKWARD)
    deck_to_namelist(deck, tmp_path / "stc.nml")
    (tmp_path / "read_stc.f90").write_text(_fortran_program("stc.nml"))
    subprocess.run(["gfortran", "-ffree-line-length-none", "-o", "read_stc", "read_stc.f90"], cwd=tmp_path,
                   check=True, capture_output=True, timeout=120)
    run = subprocess.run(["./read_stc"], cwd=tmp_path, check=True, capture_output=True, text=True, timeout=60)
    got = {}
    for line in run.stdout.splitlines():
        key, _, value = line.partition(" ")
        got.setdefault(key, []).append(value)
    f = deck.fields()
    for name, ftype, dims, *_ in TYPES["InputFile"]:
        if name == "F_TBL":
            vals = {tuple(map(int, v.split()[:2])): float(v.split()[2]) for v in got[name]}
            assert vals == {(i + 1, j + 1): f[name][i, j] for i in range(len(f[name])) for j in range(6)}
        elif name == "PrescribedForcesFile":
            assert got[name] == deck.prescribed_files
        elif name == "StC_CChan":
            assert [int(v) for v in got[name]] == f[name]
        elif ftype.startswith("CHARACTER"):
            assert got[name] == [f[name]], name
        elif ftype == "LOGICAL":
            assert got[name] == ["T" if f[name] else "F"], name
        elif ftype == "IntKi":
            assert [int(v) for v in got[name]] == [f[name]], name
        else:
            assert float(got[name][0]) == f[name], name


def test_cli_convert_both_ways(tmp_path, capsys):
    deck = new_deck(**{k: v for k, v in AWKWARD.items() if k != "PrescribedForcesFile"})
    src = tmp_path / "tmdi.dat"
    write_deck(deck, src)
    assert main(["convert", str(src), "--to", "namelist"]) == 0
    nml = tmp_path / "tmdi.nml"
    assert f90nml.read(nml)[GROUP]["stc_x_b"] == AWKWARD["StC_X_b"]
    out = tmp_path / "back.dat"
    assert main(["convert", str(nml), "--to", "deck", "-o", str(out), "--layout", "trailing"]) == 0
    back = _read(out)
    assert back.layout == "trailing"
    _same_fields(deck, back)
    assert main(["convert", str(out), "--to", "deck", "-o", str(tmp_path / "inline.dat")]) == 0   # deck to deck
    assert _read(tmp_path / "inline.dat").layout == "trailing"
    assert main(["convert", str(out), "--to", "deck", "-o", str(out)]) == 2                       # never the input
    assert "overwrite the input" in capsys.readouterr().err
    assert main(["convert", str(tmp_path / "nope.dat"), "--to", "namelist"]) == 2
