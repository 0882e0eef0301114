"""stc_tmdi.io.deck reading: every real deck (read or refused, written back byte for byte), values,
prescribed series, the older and current mode codes, and fields() for the model.
"""
import re
import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest

from stc_tmdi._registry import TYPES
from stc_tmdi.io.deck import new_deck, read_deck, write_deck
from stc_tmdi.errors import DeckError, StcWarning

from tests.support.helpers import DATA, HAVE_CORE, copy_deck, read_quiet

ROOT = Path(__file__).resolve().parents[2]
INPUTS = sorted((ROOT / "inputs").glob("*.dat"))


def _is_stc(path):
    return "STRUCTURAL CONTROL" in path.read_text(errors="replace").splitlines()[0].upper()


REAL_FILES = sorted(p for p in DATA.rglob("*") if p.is_file() and p.name != "README.md")
STC_DECKS = [p for p in REAL_FILES if _is_stc(p)]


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
        deck = read_quiet(path)
        assert deck.path == str(path)
        assert deck.layout == "mainline"
    else:
        with pytest.raises(DeckError) as err:
            read_quiet(path)
        assert err.value.path == str(path) and err.value.line is not None


@pytest.mark.parametrize("path", STC_DECKS + INPUTS, ids=lambda p: p.name)
def test_unchanged_deck_is_written_byte_for_byte(path, tmp_path):
    deck = read_quiet(path)
    out = tmp_path / "out.dat"
    write_deck(deck, out)
    assert out.read_bytes() == path.read_bytes()


def test_values_of_the_openfast_docs_deck():
    """Values as written in the file: omni mass under its older name, the glued dash, the table."""
    deck = read_quiet(DATA / "openfast" / "NRELOffshrBsline5MW_StC.dat")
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
    deck = read_quiet(DATA / "r-test" / "StC-Sub-Zdof-1.dat")
    assert (deck["StC_Z_M"], deck["StC_Z_K"], deck["StC_Z_C"], deck["StC_Z_KS"]) == (2000.0, 2800.0, 280.0, 1500.0)
    assert deck["StC_Z_PreLd"] == "gravity" and deck.fields()["StC_Z_PreLdC"] == "gravity"
    assert deck["StC_Z_DOF"] is True and deck.dof_mode == 1 and not deck.is_tmdi


def test_prescribed_series_is_read_relative_to_the_deck():
    path = DATA / "r-test" / "StC-Bld-PrescribedForce.dat"
    deck = read_quiet(path)
    assert deck.dof_mode == 6 and deck["PrescribedForcesCoordSys"] == 2
    want = np.loadtxt(path.parent / "Bld-TimeForceSeries.dat", comments="#")
    (series,) = deck.prescribed_forces
    assert series.shape == (5, 7) and np.array_equal(series, want)
    assert deck.fields()["PrescribedForcesFile"] == str(path.parent / "Bld-TimeForceSeries.dat")


def test_series_with_trailing_comments(tmp_path):
    """OpenFAST's example series has a comment after the 7 numbers of a row and commented rows."""
    deck = copy_deck(DATA / "r-test" / "StC-Bld-PrescribedForce.dat", tmp_path)
    shutil.copy(DATA / "openfast" / "PrescribedForce.txt", tmp_path)
    deck.write_text(deck.read_text().replace('"Bld-TimeForceSeries.dat"', '"PrescribedForce.txt"    '))
    (series,) = read_quiet(deck).prescribed_forces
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
            read_quiet(DATA / "r-test" / "StC-Twr-TLCD.dat", dof_codes="current")
        assert err.value.field == "StC_Omni_M" and err.value.line == 30
    # older code 4 (prescribed) is reserved in the current codes
    with pytest.raises(DeckError, match="unknown DOF mode 4") as err:
        read_quiet(DATA / "r-test" / "StC-Bld-PrescribedForce.dat", dof_codes="current")
    assert err.value.line == 6 and err.value.field == "StC_DOF_MODE"


def test_current_codes_without_a_warning(tmp_path):
    path = tmp_path / "d.dat"
    write_deck(new_deck(StC_DOF_MODE=5), path)
    with warnings.catch_warnings():
        warnings.simplefilter("error", StcWarning)
        deck = read_deck(path)
    assert deck.codes == "current" and deck.dof_mode == 5


def test_setting_a_mode_writes_the_code_list_of_the_file(tmp_path):
    deck = read_quiet(copy_deck(DATA / "r-test" / "StC-Twr-TLCD.dat", tmp_path))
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
        read_quiet(path)


# ---------------------------------------------------------------------------------------------
# fields() for the model
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("path", STC_DECKS + INPUTS, ids=lambda p: p.name)
def test_fields_are_the_registry_input_file(path):
    deck = read_quiet(path)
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
