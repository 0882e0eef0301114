"""stc_tmdi.io.deck: reading every real deck, byte-exact writing, in-place edits, layouts, codes."""
import importlib.util
import re
import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest

from stc_tmdi._registry import TYPES
from stc_tmdi.io.deck import DeckKeyError, new_deck, read_deck, write_deck
from stc_tmdi.errors import DeckError, StcWarning

from helpers import DATA

ROOT = Path(__file__).resolve().parents[1]
INPUTS = sorted((ROOT / "inputs").glob("*.dat"))
HAVE_CORE = importlib.util.find_spec("stc_tmdi._core") is not None

def _is_stc(path):
    return "STRUCTURAL CONTROL" in path.read_text(errors="replace").splitlines()[0].upper()


REAL_FILES = sorted(p for p in DATA.rglob("*") if p.is_file() and p.name != "README.md")
STC_DECKS = [p for p in REAL_FILES if _is_stc(p)]


def _read(path, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StcWarning)
        return read_deck(path, **kw)


def _copy_deck(src, tmp_path):
    """A writable copy of a real deck with the force files of its folder."""
    for f in src.parent.iterdir():
        shutil.copy(f, tmp_path / f.name)
    return tmp_path / src.name


def _lines_differing(a, b):
    la, lb = a.splitlines(), b.splitlines()
    assert len(la) == len(lb)
    return [i for i, (x, y) in enumerate(zip(la, lb)) if x != y]


def _desc_after_name(line, name):
    """The text after the field name on a value line."""
    m = re.search(re.escape(name) + r"\S*", line)
    return line[m.end():]


# ---------------------------------------------------------------------------------------------
# every real deck
# ---------------------------------------------------------------------------------------------
def test_data_folder_has_the_stc_decks_of_its_readme():
    """The README lists five StC decks; the test below reads each of them."""
    assert {p.relative_to(DATA).as_posix() for p in STC_DECKS} == {
        "openfast/NRELOffshrBsline5MW_StC.dat", "rosco-iea15/StC-Force-Col1.dat", "r-test/StC-Twr-TLCD.dat",
        "r-test/StC-Sub-Zdof-1.dat", "r-test/StC-Bld-PrescribedForce.dat"}


@pytest.mark.parametrize("path", REAL_FILES, ids=lambda p: p.name)
def test_every_real_file_reads_or_is_refused_cleanly(path):
    """StC decks read as they are; the other files (ElastoDyn, ServoDyn, series) are DeckErrors."""
    if _is_stc(path):
        deck = _read(path)
        assert deck.path == str(path)
        assert deck.layout == "mainline"
    else:
        with pytest.raises(DeckError) as err:
            _read(path)
        assert err.value.path == str(path) and err.value.line is not None


@pytest.mark.parametrize("path", STC_DECKS + INPUTS, ids=lambda p: p.name)
def test_unchanged_deck_is_written_byte_for_byte(path, tmp_path):
    deck = _read(path)
    out = tmp_path / "out.dat"
    write_deck(deck, out)
    assert out.read_bytes() == path.read_bytes()


def test_values_of_the_openfast_docs_deck():
    """Values as written in the file: omni mass under its older name, the glued dash, the table."""
    deck = _read(DATA / "openfast" / "NRELOffshrBsline5MW_StC.dat")
    assert deck["StC_XY_M"] == deck["StC_Omni_M"] == 20000.0
    assert deck["PrescribedForcesCoord"] == deck["PrescribedForcesCoordSys"] == 1
    assert deck["StC_X_K"] == 28000.0 and deck["StC_X_C"] == 2800.0 and deck["StC_X_KS"] == 15000.0
    assert deck["Echo"] is True and deck["StC_Z_DOF"] is False
    assert deck["StC_Z_PreLd"] == "none"
    assert deck["StC_CChan"] == [0]
    rows = np.loadtxt(DATA / "openfast" / "SpringForce.txt", skiprows=2)
    assert np.array_equal(deck.spring_table, rows)
    assert deck.line_of("StC_XY_M") == deck.line_of("StC_Omni_M") == 30
    assert deck.line_of("F_TBL") == 49 and deck.line_of("PrescribedForcesCoord") == 93
    assert deck.prescribed_forces == []        # not the prescribed mode: the file need not exist


def test_values_in_odd_columns_and_gravity_preload():
    deck = _read(DATA / "r-test" / "StC-Sub-Zdof-1.dat")
    assert (deck["StC_Z_M"], deck["StC_Z_K"], deck["StC_Z_C"], deck["StC_Z_KS"]) == (2000.0, 2800.0, 280.0, 1500.0)
    assert deck["StC_Z_PreLd"] == "gravity" and deck.fields()["StC_Z_PreLdC"] == "gravity"
    assert deck["StC_Z_DOF"] is True and deck.dof_mode == 1 and not deck.is_tmdi


def test_prescribed_series_is_read_relative_to_the_deck():
    path = DATA / "r-test" / "StC-Bld-PrescribedForce.dat"
    deck = _read(path)
    assert deck.dof_mode == 6 and deck["PrescribedForcesCoordSys"] == 2
    want = np.loadtxt(path.parent / "Bld-TimeForceSeries.dat", comments="#")
    (series,) = deck.prescribed_forces
    assert series.shape == (5, 7) and np.array_equal(series, want)
    assert deck.fields()["PrescribedForcesFile"] == str(path.parent / "Bld-TimeForceSeries.dat")


def test_series_with_trailing_comments(tmp_path):
    """OpenFAST's example series has a comment after the 7 numbers of a row and commented rows."""
    deck = _copy_deck(DATA / "r-test" / "StC-Bld-PrescribedForce.dat", tmp_path)
    shutil.copy(DATA / "openfast" / "PrescribedForce.txt", tmp_path)
    deck.write_text(deck.read_text().replace('"Bld-TimeForceSeries.dat"', '"PrescribedForce.txt"    '))
    (series,) = _read(deck).prescribed_forces
    assert series[:, 0].tolist() == [0.0, 4.0, 40.0, 90.0]
    assert series[1, 1] == 1.0e5


# ---------------------------------------------------------------------------------------------
# mode codes
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name, file_code, current", [
    ("openfast/NRELOffshrBsline5MW_StC.dat", 2, 2), ("r-test/StC-Twr-TLCD.dat", 3, 5),
    ("r-test/StC-Bld-PrescribedForce.dat", 4, 6), ("rosco-iea15/StC-Force-Col1.dat", 5, 7)])
def test_older_codes_are_read_with_their_meaning_and_a_warning(name, file_code, current):
    path = DATA / name
    assert re.search(rf"^\s*{file_code}\s+StC_DOF_MODE", path.read_text(), re.M)
    with pytest.warns(StcWarning, match="older OpenFAST"):
        deck = read_deck(path)
    assert deck.codes == "old" and deck.dof_mode == deck["StC_DOF_MODE"] == current
    with warnings.catch_warnings():
        warnings.simplefilter("error", StcWarning)       # explicit codes: no guess, no warning
        assert read_deck(path, dof_codes="old").dof_mode == current


def test_explicit_current_codes_override_the_guess():
    if HAVE_CORE:
        # older code 3 (TLCD) read as current 3 (omni XYZ): the omni mass of the deck is 0
        with pytest.raises(DeckError, match="omni mass") as err:
            _read(DATA / "r-test" / "StC-Twr-TLCD.dat", dof_codes="current")
        assert err.value.field == "StC_Omni_M" and err.value.line == 30
    # older code 4 (prescribed) is reserved in the current codes
    with pytest.raises(DeckError, match="unknown DOF mode 4") as err:
        _read(DATA / "r-test" / "StC-Bld-PrescribedForce.dat", dof_codes="current")
    assert err.value.line == 6 and err.value.field == "StC_DOF_MODE"


def test_current_codes_without_a_warning(tmp_path):
    path = tmp_path / "d.dat"
    write_deck(new_deck(StC_DOF_MODE=5), path)
    with warnings.catch_warnings():
        warnings.simplefilter("error", StcWarning)
        deck = read_deck(path)
    assert deck.codes == "current" and deck.dof_mode == 5


def test_setting_a_mode_writes_the_code_list_of_the_file(tmp_path):
    deck = _read(_copy_deck(DATA / "r-test" / "StC-Twr-TLCD.dat", tmp_path))
    deck["StC_DOF_MODE"] = 6                       # current code of the prescribed mode
    assert re.search(r"^\s*4\s+StC_DOF_MODE", deck.text, re.M)
    assert deck.dof_mode == 6
    with pytest.raises(DeckError, match="no code in the older"):
        deck["StC_DOF_MODE"] = 3                   # omni XYZ did not exist


def test_no_code_list_but_older_omni_name_means_older_codes(tmp_path):
    text = new_deck().text
    text = re.sub(r"(StC_DOF_MODE) - .*", r"\1 - DOF mode (switch)", text).replace("StC_Omni_M  ", "StC_XY_M    ")
    path = tmp_path / "d.dat"
    path.write_text(text.replace("          1   StC_DOF_MODE", "          3   StC_DOF_MODE"))
    with pytest.warns(StcWarning, match="StC_XY_M"):
        deck = read_deck(path)
    assert deck.codes == "old" and deck.dof_mode == 5          # older 3 is the TLCD
    path.write_text(text.replace("          1   StC_DOF_MODE", "          6   StC_DOF_MODE"))
    with pytest.raises(DeckError, match="unknown DOF mode 6"):   # no 6 in the older list
        _read(path)


# ---------------------------------------------------------------------------------------------
# editing
# ---------------------------------------------------------------------------------------------
EDITS = [("StC_X_K", 12345.5), ("StC_XY_M", 7.0), ("Echo", False), ("StC_Z_DOF", True), ("StC_P_Z", -1e-07),
         ("StC_Z_PreLd", "gravity"), ("StC_Z_PreLd", 1500.0), ("StC_CChan", [1, 2, 3]), ("StC_SA_MODE", 3),
         ("PrescribedForcesCoord", 2), ("PrescribedForcesFile", "other file.dat"), ("rho_Y", 998.25)]


@pytest.mark.parametrize("name, value", EDITS)
def test_setting_a_value_rewrites_only_its_line(name, value, tmp_path):
    path = DATA / "openfast" / "NRELOffshrBsline5MW_StC.dat"
    deck = _read(path)
    before = deck.text
    line = deck.line_of(name)
    deck[name] = value
    changed = _lines_differing(before, deck.text)
    assert changed == [line - 1]
    old, new = before.splitlines()[line - 1], deck.text.splitlines()[line - 1]
    spelled = old.split()[1] if name != "StC_CChan" else "StC_CChan"
    assert _desc_after_name(new, spelled) == _desc_after_name(old, spelled)
    write_deck(deck, tmp_path / "d.dat", validate=False)
    back = _read(tmp_path / "d.dat", dof_codes="old")
    want = value if name != "PrescribedForcesFile" else value
    assert back[name] == want and deck[name] == want


def test_values_keep_their_columns():
    deck = _read(DATA / "openfast" / "NRELOffshrBsline5MW_StC.dat")
    before = deck.text.splitlines()[deck.line_of("StC_X_K") - 1]
    deck["StC_X_K"] = 1.5
    after = deck.text.splitlines()[deck.line_of("StC_X_K") - 1]
    assert after.index("StC_X_K") == before.index("StC_X_K")
    assert after.index("1.5") + 3 == before.index("28000") + 5      # right edge kept


def test_changed_table_rewrites_changed_rows_and_the_count(tmp_path):
    deck = _read(DATA / "openfast" / "NRELOffshrBsline5MW_StC.dat")
    before = deck.text
    t = deck.spring_table
    t[3, 1] = -654321.125
    deck["F_TBL"] = t
    assert _lines_differing(before, deck.text) == [deck.line_of("F_TBL") - 1 + 3]
    deck.spring_table = t[:5]
    assert deck["NKInpSt"] == 5 and deck.spring_table.shape == (5, 6)
    write_deck(deck, tmp_path / "d.dat", validate=False)
    assert np.array_equal(_read(tmp_path / "d.dat").spring_table, t[:5])
    bigger = np.vstack([t, t[-1:] + 1.0])
    deck["F_TBL"] = bigger
    assert np.array_equal(deck.spring_table, bigger) and deck["NKInpSt"] == 18


def test_set_refuses_bad_values():
    deck = new_deck()
    for name, value in [("StC_X_K", "abc"), ("StC_X_K", float("inf")), ("Echo", "yes"), ("StC_SA_MODE", 1.5),
                        ("StC_CChan", ["a"]), ("StC_DOF_MODE", 4), ("NKInpSt", 3), ("F_TBL", np.zeros((2, 5))),
                        ("StC_Z_PreLd", 'say "hi"'), ("PrescribedForcesFile", 'a"b')]:
        with pytest.raises(DeckError):
            deck[name] = value
    with pytest.raises(DeckKeyError):
        deck["StC_Q_K"] = 1.0
    with pytest.raises(KeyError):
        deck["StC_Q_K"]
    assert "StC_XY_M" in deck and "StC_Q_K" not in deck and deck.get("nope", 3) == 3


def test_extra_prescribed_files_and_channels(tmp_path):
    series = "0 0 0 0 0 0 0\n10 {f} 0 0 0 0 0\n"
    for k in (1, 2, 3):
        (tmp_path / f"F{k}.dat").write_text(series.format(f=1000 * k))
    deck = new_deck(StC_DOF_MODE=6, PrescribedForcesCoordSys=2, PrescribedForcesFile=["F1.dat", "F2.dat", "F3.dat"],
                    StC_CChan=[1, 2, 3])
    path = tmp_path / "blade.dat"
    write_deck(deck, path)
    text = path.read_text()
    assert text.count("PrescribedForcesFile") == 3 and re.search(r"^\s*1 2 3\s+StC_CChan", text, re.M)
    back = _read(path)
    assert back.n_points == 3 and back["StC_CChan"] == [1, 2, 3]
    assert [s[1, 1] for s in back.prescribed_forces] == [1000.0, 2000.0, 3000.0]
    one = _read(path, n_points=3)
    one["PrescribedForcesFile"] = "F2.dat"
    assert one.prescribed_files == ["F2.dat"] and len(one.prescribed_forces) == 3
    with pytest.raises(DeckError, match="3 control channels for 2 mesh points"):
        _read(path, n_points=2)
    assert new_deck(StC_CChan=4).fields(n_points=3)["StC_CChan"] == [4, 4, 4]


# ---------------------------------------------------------------------------------------------
# TMDI layouts
# ---------------------------------------------------------------------------------------------
TMDI = dict(StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=322.2, StC_Y_M=322.2, StC_X_K=399040.0, StC_Y_K=399040.0,
            StC_X_C=42225.0, StC_Y_C=42225.0, StC_X_b=322200.0, StC_Y_b=322200.0, StC_T_Z=-28.9, StC_T_X=0.25)


def _hand_layouts():
    """The same TMDI in the three layouts, written by hand (not by write_deck)."""
    base = new_deck(**{k: v for k, v in TMDI.items() if k[-2:] != "_b" and not k.startswith("StC_T")}).text
    lines = base.splitlines(True)
    pz = next(i for i, ln in enumerate(lines) if "StC_P_Z" in ln)
    zc = next(i for i, ln in enumerate(lines) if " StC_Z_C " in ln)
    pf = next(i for i, ln in enumerate(lines) if "PrescribedForcesFile" in ln)
    t = ["       0.25   StC_T_X      - X of T\n", "          0   StC_T_Y      - Y of T\n",
         "      -28.9   StC_T_Z      - Z of T\n"]
    b = ["     322200   StC_X_b      - X inertance\n", "   3.222E+5   StC_Y_b      - Y inertance\n",
         "          0   StC_Z_b      - Z inertance\n"]
    inline = lines[:pz + 1] + t + lines[pz + 1:zc + 1] + b + lines[zc + 1:]
    trailing = lines[:pf + 1] + ["---------------------- StC INERTER (TMDI) ----------\n"] + t + b + lines[pf + 1:]
    return "".join(lines), "".join(inline), "".join(trailing)


def test_three_layouts_read_the_same(tmp_path):
    mainline, inline, trailing = _hand_layouts()
    decks = {}
    for name, text in (("mainline", mainline), ("inline", inline), ("trailing", trailing)):
        (tmp_path / f"{name}.dat").write_text(text)
        decks[name] = _read(tmp_path / f"{name}.dat")
        assert decks[name].layout == name
    fi, ft = decks["inline"].fields(), decks["trailing"].fields()
    assert set(fi) == set(ft)
    for k in fi:
        assert np.array_equal(fi[k], ft[k]) if k == "F_TBL" else fi[k] == ft[k], k
    assert (fi["StC_X_b"], fi["StC_Y_b"], fi["StC_T_X"], fi["StC_T_Z"]) == (322200.0, 322200.0, 0.25, -28.9)
    fm = decks["mainline"].fields()
    assert all(fm[n] == 0.0 for n in ("StC_T_X", "StC_T_Y", "StC_T_Z", "StC_X_b", "StC_Y_b", "StC_Z_b"))
    assert decks["inline"].is_tmdi and not decks["mainline"].is_tmdi
    assert decks["inline"].line_of("StC_T_X") == decks["mainline"].line_of("StC_P_Z") + 1
    assert decks["mainline"].line_of("StC_X_b") is None


def test_writer_layouts_follow_the_design(tmp_path):
    tmd = new_deck(**{k: v for k, v in TMDI.items() if k[-2:] != "_b"})
    assert tmd.layout == "mainline" and "StC_X_b" not in tmd.text and "StC_T_Z" not in tmd.text
    tmdi = new_deck(**TMDI)
    assert tmdi.layout == "inline"
    lines = tmdi.text.splitlines()
    pz = next(i for i, ln in enumerate(lines) if "StC_P_Z" in ln)
    assert [ln.split()[1] for ln in lines[pz + 1:pz + 4]] == ["StC_T_X", "StC_T_Y", "StC_T_Z"]
    zc = next(i for i, ln in enumerate(lines) if " StC_Z_C " in ln)
    assert [ln.split()[1] for ln in lines[zc + 1:zc + 4]] == ["StC_X_b", "StC_Y_b", "StC_Z_b"]
    for layout in ("inline", "trailing"):
        write_deck(tmdi, tmp_path / f"{layout}.dat", layout=layout)
        back = _read(tmp_path / f"{layout}.dat")
        assert back.layout == layout and all(back[k] == tmdi[k] for k in TMDI)
    out = (tmp_path / "trailing.dat").read_text().splitlines()
    pf = next(i for i, ln in enumerate(out) if "PrescribedForcesFile" in ln)
    assert "INERTER" in out[pf + 1] and out[pf + 2].split()[1] == "StC_T_X"
    with pytest.raises(DeckError, match="inertance"):
        write_deck(tmdi, tmp_path / "m.dat", layout="mainline")
    assert tmdi.layout == "inline"                  # writing another layout does not change the deck
    assert new_deck(layout="trailing", **TMDI).layout == "trailing"


def test_setting_inertance_on_a_tmd_adds_the_inline_lines():
    deck = new_deck()
    deck["StC_Z_b"] = 10.0
    assert deck.layout == "inline" and deck["StC_Z_b"] == 10.0 and deck["StC_T_X"] == 0.0
    deck2 = new_deck()
    deck2["StC_Z_b"] = 0.0
    assert deck2.layout == "mainline"


def test_tmdi_layout_errors(tmp_path):
    mainline, inline, trailing = _hand_layouts()
    cases = [
        (inline.replace("StC_T_Y      - Y of T\n", "StC_T_Q      - Y of T\n"), "StC_T_Y", "wrong field name"),
        (inline.replace("     322200   StC_X_b      - X inertance\n", ""), "StC_X_b", "found StC_Y_b"),
        (trailing.replace("      -28.9   StC_T_Z      - Z of T\n", ""), "StC_T_Z", "lacks StC_T_Z"),
        (inline.replace("          0   StC_P_Z", "1 StC_T_X\n2 StC_T_Y\n3 StC_T_Z\n          0   StC_P_Z")
         .replace("lines", "lines"), "StC_P_Z", "found StC_T_X"),
    ]
    both = trailing.replace("          0   StC_P_Z      - At rest Z position of StC (m)\n",
                            "          0   StC_P_Z      - At rest Z position of StC (m)\n 1 StC_T_X\n 0 StC_T_Y\n 0 StC_T_Z\n")
    both = both.replace(" StC_Z_C      - StC Z damping (N/(m/s)) [used only when StC_DOF_MODE=1 and StC_Z_DOF=TRUE, or "
                        "StC_DOF_MODE=3]\n", " StC_Z_C - z\n 5 StC_X_b\n 0 StC_Y_b\n 0 StC_Z_b\n")
    cases.append((both, "StC_T_X", "given twice"))
    for text, field, message in cases:
        path = tmp_path / "bad.dat"
        path.write_text(text)
        with pytest.raises(DeckError, match=message) as err:
            _read(path)
        assert err.value.field == field, (message, str(err.value))


# ---------------------------------------------------------------------------------------------
# fields() for the model
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("path", STC_DECKS + INPUTS, ids=lambda p: p.name)
def test_fields_are_the_registry_input_file(path):
    deck = _read(path)
    f = deck.fields()
    assert list(f) == [t[0] for t in TYPES["InputFile"]]
    assert f["F_TBL"].shape == (deck["NKInpSt"], 6) and f["F_TBL"].dtype == np.float64
    assert isinstance(f["StC_Z_PreLdC"], str) and isinstance(f["StC_CChan"], list)
    assert f["StC_DOF_MODE"] == deck.dof_mode and f["StC_CMODE"] == deck.cmode
    assert f["StC_Omni_M"] == deck["StC_XY_M"]
    for name, ftype, *_ in TYPES["InputFile"]:
        if ftype == "LOGICAL":
            assert isinstance(f[name], bool), name
        elif ftype == "ReKi" and name != "F_TBL":
            assert isinstance(f[name], float), name


# ---------------------------------------------------------------------------------------------
# errors: file, line, field and what was expected
# ---------------------------------------------------------------------------------------------
def _mut(old, new):
    return lambda text: text.replace(old, new, 1)


def _drop(pattern):
    return lambda text: "".join(ln for ln in text.splitlines(True) if not re.search(pattern, ln))


PARSE_ERRORS = [
    ("wrong name", _mut("   StC_Y_K      -", "   StC_Y_Q      -"), "StC_Y_K", 32, "wrong field name 'StC_Y_Q'"),
    ("no name", _mut("          0   StC_Y_DSP    - StC Y initial displacement (m) [relative to at rest position]",
                     "          0"), "StC_Y_DSP", 16, "no field name"),
    ("no value", _mut("          0   StC_Y_DSP", "   StC_Y_DSP"), "StC_Y_DSP", 16, "no value"),
    ("missing line", _drop(r"\bStC_Y_K\b"), "StC_Y_K", 32, "found StC_Z_K"),
    ("missing separator", _drop(r"StC LOCATION"), "StC_P_X", 10, "separator line before StC_P_X is missing"),
    ("missing header", _drop(r"^------- STRUCTURAL"), "Echo", 3, "only 2 header lines"),
    ("text for a number", _mut("         10   StC_Y_PSP", "        ten   StC_Y_PSP"), "StC_Y_PSP", 22, "'ten'"),
    ("fortran double", _mut("         10   StC_Y_PSP", "     1.0D+1   StC_Y_PSP"), None, None, None),
    ("bad boolean", _mut("false         StC_Y_DOF", "maybe         StC_Y_DOF"), "StC_Y_DOF", 8, "not a flag"),
    ("integer with a point", _mut("          1   StC_SA_MODE", "         1.   StC_SA_MODE"), "StC_SA_MODE", 69,
     "not an integer"),
    ("short table", _drop(r"^ 6\.0000000E\+00"), "F_TBL", 65, "has 16 rows"),
    ("long table", _mut("         17   NKInpSt", "         16   NKInpSt"), "F_TBL", 65, "more than NKInpSt"),
    ("bad row", _mut("-4.5000000E+00  -1.2000000E+06", "-4.5000000E+00  oops"), "F_TBL", 51, "row 3: 'oops'"),
    ("table header", _drop(r"^\s+\(m\)\s+\(N\)"), "F_TBL", 48, "a table row where"),
    ("unknown dof mode", _mut("          1   StC_DOF_MODE", "          4   StC_DOF_MODE"), "StC_DOF_MODE", 6,
     "unknown DOF mode 4"),
    ("unknown control mode", _mut("          0   StC_CMODE", "          2   StC_CMODE"), "StC_CMODE", 67,
     "unknown control mode 2"),
    ("missing prescribed file", _mut("          1   StC_DOF_MODE", "          6   StC_DOF_MODE"),
     "PrescribedForcesFile", 94, "'unused' not found"),
    ("unterminated quote", _mut('"none"        StC_Z_PreLd', '"none         StC_Z_PreLd'), "StC_Z_PreLd", 18,
     "unterminated quote"),
    ("quoted number", _mut("          0   StC_X_DSP", '        "0"   StC_X_DSP'), "StC_X_DSP", 15, "quoted"),
    ("too many channels", _mut("          0   StC_CChan", " " + "1 " * 17 + "StC_CChan"), "StC_CChan", 68,
     "more than 16"),
    ("huge integer", _mut("          1   StC_SA_MODE", " 99999999999 StC_SA_MODE"), "StC_SA_MODE", 69,
     "not an integer"),
    ("overflowing real", _mut("          0   StC_X_K ", "      1e999   StC_X_K "), "StC_X_K", 31, "finite"),
    ("truncated file", lambda t: "".join(t.splitlines(True)[:40]), "StC_Y_CS", 40, "ends before"),
    ("empty file", lambda t: "", "Echo", None, "ends before"),
]


@pytest.mark.parametrize("what, mutate, field, line, message", PARSE_ERRORS, ids=[c[0] for c in PARSE_ERRORS])
def test_parse_errors_name_file_line_field(what, mutate, field, line, message, tmp_path):
    path = tmp_path / "bad.dat"
    path.write_text(mutate(new_deck().text))
    if field is None:                     # a valid variant
        assert _read(path)["StC_Y_PSP"] == 10.0
        return
    with pytest.raises(DeckError) as err:
        _read(path)
    e = err.value
    assert (e.path, e.line, e.field) == (str(path), line, field), str(e)
    assert message in str(e)
    assert str(e).startswith(f"{path}:{line}: {field}: " if line else f"{path}: {field}: ")
    assert "expected" in str(e)


ON = {"StC_X_DOF": True, "StC_X_M": 100.0, "StC_X_K": 1000.0}
RULES = [
    ("mass on an enabled axis", {**ON, "StC_X_M": 0.0}, "StC_X_M"),
    ("stiffness on an enabled axis", {**ON, "StC_X_K": 0.0}, "StC_X_K"),
    ("negative inertance", {**ON, "StC_X_b": -1.0}, "StC_X_b"),
    ("omni mass", {"StC_DOF_MODE": 2, "StC_X_K": 1.0, "StC_Y_K": 1.0}, "StC_Omni_M"),
    ("omni XYZ stiffness", {"StC_DOF_MODE": 3, "StC_Omni_M": 5.0, "StC_X_K": 1.0, "StC_Y_K": 1.0}, "StC_Z_K"),
    ("pre-load text", {"StC_Z_PreLd": "heavy"}, "StC_Z_PreLd"),
    ("active control with a TLCD", {"StC_DOF_MODE": 5, "StC_CMODE": 5}, "StC_CMODE"),
    ("external force needs active control", {"StC_DOF_MODE": 7}, "StC_CMODE"),
    ("control channel range", {**ON, "StC_CMODE": 5, "StC_CChan": 11}, "StC_CChan"),
    ("semi-active mode", {**ON, "StC_CMODE": 1, "StC_SA_MODE": 9}, "StC_SA_MODE"),
]


@pytest.mark.skipif(not HAVE_CORE, reason="stc_tmdi.core (the C core) is not built: validation is its job")
@pytest.mark.parametrize("what, values, field", RULES, ids=[r[0] for r in RULES])
def test_validation_rules_point_at_the_field_line(what, values, field, tmp_path):
    path = tmp_path / "bad.dat"
    write_deck(new_deck(), path)
    deck = _read(path)
    for k, v in values.items():
        deck[k] = v
    deck_text = deck.text
    path.write_text(deck_text)
    with pytest.raises(DeckError) as err:
        _read(path)
    e = err.value
    assert e.field == field and e.line == deck.line_of(field) and e.path == str(path), str(e)
    assert str(e).startswith(f"{path}:{e.line}: {field}: ")
    with pytest.raises(DeckError):
        write_deck(deck, tmp_path / "out.dat")         # the writer refuses it too


@pytest.mark.skipif(not HAVE_CORE, reason="stc_tmdi.core (the C core) is not built: validation is its job")
def test_core_warnings_carry_the_line(tmp_path):
    path = tmp_path / "w.dat"
    write_deck(new_deck(StC_Y_b=5.0), path, validate=False)     # inertance on a disabled axis
    with pytest.warns(StcWarning, match=r"w\.dat:\d+: StC_Y_b: .*disabled axis") as rec:
        deck = read_deck(path)
    line = int(re.search(r"w\.dat:(\d+):", str(rec[0].message)).group(1))
    assert line == deck.line_of("StC_Y_b")


def test_dof_codes_option_is_checked(tmp_path):
    from stc_tmdi.errors import StcError
    write_deck(new_deck(), tmp_path / "d.dat")
    with pytest.raises(StcError, match="dof_codes"):
        read_deck(tmp_path / "d.dat", dof_codes="newest")


def test_unreadable_path(tmp_path):
    with pytest.raises(DeckError, match="cannot read") as err:
        read_deck(tmp_path / "missing.dat")
    assert err.value.line is None
    with pytest.raises(DeckError, match="cannot read"):
        read_deck(tmp_path)


def test_setting_an_equal_value_keeps_the_text(tmp_path):
    text = new_deck().text.replace("          0   StC_X_K ", "      0.0E0   StC_X_K ").replace(
        "false         StC_X_DOF", "F             StC_X_DOF")
    (tmp_path / "d.dat").write_text(text)
    deck = _read(tmp_path / "d.dat")
    deck["StC_X_K"] = 0
    deck["StC_X_DOF"] = False
    deck["StC_CChan"] = 0
    deck["StC_Z_PreLd"] = "none"
    deck["PrescribedForcesFile"] = "unused"
    deck.spring_table = deck.spring_table
    assert deck.text == text
    deck["StC_X_DOF"] = True
    assert "T             StC_X_DOF" in deck.text           # the flag keeps its style


def test_lines_after_the_known_ones_are_kept_verbatim(tmp_path):
    extra = "! notes of the user\nanything at all: 1 2 3 \"quoted\n\n   \t\nlast line without newline"
    for base in (new_deck().text, new_deck(layout="trailing", StC_X_b=1.0).text):
        path = tmp_path / "d.dat"
        path.write_bytes((base + extra).encode())
        deck = _read(path)
        assert deck.text.endswith(extra)
        deck["StC_X_K"] = 5.0
        write_deck(deck, tmp_path / "o.dat", validate=False)
        assert (tmp_path / "o.dat").read_text().endswith(extra)


def test_crlf_and_comment_lines_are_kept(tmp_path):
    text = new_deck().text.replace("\n", "\r\n")
    lines = text.splitlines(True)
    lines.insert(10, "! a comment line OpenFAST skips\r\n")
    lines.insert(11, "\r\n")
    path = tmp_path / "d.dat"
    path.write_bytes("".join(lines).encode())
    deck = _read(path)
    assert deck.line_of("StC_P_X") == 13
    deck["StC_P_X"] = 2.5
    write_deck(deck, tmp_path / "o.dat", validate=False)
    out = (tmp_path / "o.dat").read_bytes()
    assert out.count(b"\r\n") == len(lines) and b"! a comment line" in out
    assert _read(tmp_path / "o.dat")["StC_P_X"] == 2.5
