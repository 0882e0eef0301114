"""stc_tmdi.io.namelist and `stc-tmdi convert`: the Fortran namelist form round-trips every value,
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
from stc_tmdi.io.deck import new_deck, read_deck, write_deck
from stc_tmdi.errors import DeckError, StcWarning
from stc_tmdi.io.namelist import GROUP, deck_from_namelist, deck_to_namelist

from tests.support.helpers import DATA

ROOT = Path(__file__).resolve().parents[2]
DECKS = sorted(DATA.glob("*/StC*.dat")) + sorted(DATA.glob("*/NREL*.dat")) + \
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


def _full_namelist(path, drop=(), **changes):
    """A complete namelist (the built-in deck's), with keys dropped or changed; returns path."""
    nml = deck_to_namelist(new_deck())
    for key in drop:
        del nml[GROUP][key.lower()]
    for key, value in changes.items():
        nml[GROUP][key.lower()] = value
    nml.write(str(path), force=True)
    return path


def test_namelist_errors(tmp_path):
    bad = _full_namelist(tmp_path / "bad.nml", StC_X_M="heavy")
    with pytest.raises(DeckError, match="StC_X_M") as err:
        deck_from_namelist(bad)
    assert err.value.path == str(bad)
    _full_namelist(bad, stc_q_m=1.0)
    with pytest.raises(DeckError, match="stc_q_m"):
        deck_from_namelist(bad)
    _full_namelist(bad, NKInpSt=3, F_TBL=[[1, 2]] * 6)
    with pytest.raises(DeckError, match="NKInpSt = 3 but F_TBL has 2 rows"):
        deck_from_namelist(bad)
    bad.write_text("&other\n x = 1\n/\n&more\n y = 2\n/\n")
    with pytest.raises(DeckError, match="no &stc_input group"):
        deck_from_namelist(bad)
    with pytest.raises(DeckError, match="cannot read"):
        deck_from_namelist(tmp_path / "missing.nml")


def test_a_group_of_another_name_is_refused(tmp_path):
    nml = _full_namelist(tmp_path / "other.nml")
    nml.write_text(nml.read_text().replace("&stc_input", "&tmd_params"))
    with pytest.raises(DeckError) as err:
        deck_from_namelist(nml)
    assert str(err.value).startswith(f"{nml}: no &stc_input group (groups found: &tmd_params)")


def test_missing_fields_are_an_error_naming_the_namelist(tmp_path, capsys):
    empty = tmp_path / "empty.nml"
    empty.write_text("&stc_input /\n")
    with pytest.raises(DeckError) as err:
        deck_from_namelist(empty)
    msg = str(err.value)
    assert msg.startswith(f"{empty}: &stc_input lacks {len(REGISTRY) - 1} fields: Echo, StC_DOF_MODE")
    assert "in all" in msg and "template" in msg
    one = _full_namelist(tmp_path / "one.nml", drop=["StC_X_K"])
    with pytest.raises(DeckError) as err:
        deck_from_namelist(one)
    assert str(err.value).startswith(f"{one}: &stc_input lacks 1 field: StC_X_K;")
    assert "<new deck>" not in str(err.value)
    assert main(["convert", str(one), "--to", "deck"]) == 2
    assert "lacks 1 field: StC_X_K" in capsys.readouterr().err
    assert not (tmp_path / "one.dat").exists()


def test_a_template_fills_the_missing_fields(tmp_path, capsys):
    tpl = tmp_path / "tpl.dat"
    write_deck(new_deck(StC_X_DOF=True, StC_X_M=5.0, StC_X_K=7.0, StC_X_C=0.5), tpl)
    part = tmp_path / "part.nml"
    part.write_text("&stc_input\n stc_x_k = 9.5\n/\n")
    d = deck_from_namelist(part, template=str(tpl))
    assert d["StC_X_K"] == 9.5 and d["StC_X_M"] == 5.0 and d["StC_X_DOF"]
    out = tmp_path / "part.dat"
    assert main(["convert", str(part), "--to", "deck", "--template", str(tpl)]) == 0
    back = _read(out)
    assert back["StC_X_K"] == 9.5 and back["StC_X_C"] == 0.5
    assert main(["convert", str(tpl), "--to", "namelist", "--template", str(tpl),
                 "-o", str(tmp_path / "t.nml")]) == 2
    assert "--template applies only to a namelist" in capsys.readouterr().err


def test_convert_does_not_replace_an_existing_file_without_force(tmp_path, capsys):
    nml = _full_namelist(tmp_path / "a.nml", StC_X_M=3.0)
    existing = tmp_path / "a.dat"
    existing.write_text("keep me\n")
    assert main(["convert", str(nml), "--to", "deck"]) == 2
    err = capsys.readouterr().err
    assert f"{existing}: the output file exists already; expected --force" in err
    assert existing.read_text() == "keep me\n"
    assert main(["convert", str(nml), "--to", "deck", "--force"]) == 0
    assert _read(existing)["StC_X_M"] == 3.0
    assert main(["convert", str(existing), "--to", "namelist"]) == 2        # a.nml is there
    assert "exists already" in capsys.readouterr().err
    assert main(["convert", str(existing), "--to", "namelist", "-f"]) == 0
    assert f90nml.read(nml)[GROUP]["stc_x_m"] == 3.0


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
