"""Interoperability: openfast-io's positional StC reader (FAST_reader.InputReader_OpenFAST.read_StC)
reads the decks we read and the decks write_deck writes, TMDI decks included (trailing layout),
and returns the same values for every field it knows.

Known openfast-io behaviour accounted for (docs/stc-notes.md): it reads StC_X_C_LOW from the
StC_X_C_HIGH line and vice versa, keeps the quotes of StC_Z_PreLd, reads one StC_CChan and one
prescribed-force file (joined to its FAST directory), and gives the mode codes as written.
"""
import os
import warnings
from pathlib import Path

import numpy as np
import pytest

from stc_tmdi.io.deck import new_deck, read_deck, write_deck
from stc_tmdi.io.deck_layout import OLD_TO_CURRENT as _OLD_TO_CURRENT
from stc_tmdi.errors import StcWarning

from tests.support.helpers import DATA

FAST_reader = pytest.importorskip("openfast_io.FAST_reader", reason="openfast_io (a test dependency) is absent")

ROOT = Path(__file__).resolve().parents[2]
REAL = sorted(DATA.glob("*/StC*.dat")) + sorted(DATA.glob("*/NREL*.dat"))
INPUTS = sorted((ROOT / "inputs").glob("*.dat"))

_SWAPPED = {"StC_X_C_HIGH": "StC_X_C_LOW", "StC_X_C_LOW": "StC_X_C_HIGH"}
_RENAMED = {"PrescribedForcesCoord": "PrescribedForcesCoordSys"}


def _openfast_io(path):
    reader = FAST_reader.InputReader_OpenFAST()
    reader.FAST_directory = str(Path(path).parent)
    reader.fst_vt["Fst"]["ServoFile"] = "ServoDyn.dat"      # StC files are relative to ServoDyn's folder
    return reader.read_StC(Path(path).name)


def _file_code(deck, name):
    v = deck[name]
    if deck.codes == "old":
        return {c: o for o, c in _OLD_TO_CURRENT[name].items()}[v]
    return v


def _compare(deck, vt):
    """Every field openfast-io knows has our value; returns how many were compared."""
    n = 0
    for key, value in vt.items():
        if key == "SpringForceTable":
            cols = np.column_stack([value[c] for c in ("X", "F_X", "Y", "F_Y", "Z", "F_Z")]) if value["X"] else \
                np.zeros((0, 6))
            assert np.array_equal(cols, deck.spring_table)
        elif key in ("StC_DOF_MODE", "StC_CMODE"):
            assert value == _file_code(deck, key), key
        elif key == "StC_Z_PreLd":
            assert value.strip("\"'") == deck.fields()["StC_Z_PreLdC"]
        elif key == "StC_CChan":
            assert value == deck["StC_CChan"][0]
        elif key == "PrescribedForcesFile":
            assert value == os.path.join(os.path.dirname(deck.path), deck.prescribed_files[0])
        else:
            name = _RENAMED.get(key, _SWAPPED.get(key, key))
            assert value == deck[name], key
        n += 1
    return n


def _read(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StcWarning)
        return read_deck(path)


@pytest.mark.parametrize("path", REAL + INPUTS, ids=lambda p: p.name)
def test_openfast_io_reads_what_we_read(path, tmp_path):
    deck = _read(path)
    if deck.layout == "inline":
        # the inline layout is for the authors' OpenFAST branch; positional readers get the trailing one
        path = tmp_path / path.name
        write_deck(deck, path, layout="trailing")
        deck = _read(path)
        assert deck.is_tmdi and deck.layout == "trailing"
    assert _compare(deck, _openfast_io(path)) >= 60


WRITTEN = {
    "tmd": dict(StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=32220.0, StC_Y_M=32220.0, StC_X_K=40100.0, StC_Y_K=40100.0,
                StC_X_C=3590.0, StC_Y_C=3590.0, StC_P_Z=129.386, StC_X_C_HIGH=7.0, StC_X_C_LOW=3.0),
    "tmdi": dict(StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=322.2, StC_Y_M=322.2, StC_X_K=399040.0, StC_Y_K=399040.0,
                 StC_X_C=42225.0, StC_Y_C=42225.0, StC_X_b=322200.0, StC_Y_b=322200.0, StC_T_Z=-28.9,
                 StC_P_Z=129.386, StC_Z_PreLd="gravity", StC_CChan=[2, 3, 4]),
    "heave": dict(StC_Z_DOF=True, StC_Z_M=137.23, StC_Z_K=23000.0, StC_Z_C=1720.0, StC_Z_b=137230.0,
                  StC_P_X=-22.8675, StC_Z_PreLd=1234.5, Echo=True),
}


@pytest.mark.parametrize("case", sorted(WRITTEN))
def test_openfast_io_reads_what_write_deck_writes(case, tmp_path):
    deck = new_deck(layout="trailing" if any(k.endswith("_b") for k in WRITTEN[case]) else None, **WRITTEN[case])
    path = tmp_path / f"{case}.dat"
    write_deck(deck, path)
    ours = _read(path)
    assert _compare(ours, _openfast_io(path)) >= 60
    assert ours.layout == ("trailing" if case != "tmd" else "mainline")
    for k, v in WRITTEN[case].items():
        assert ours[k] == v, k


@pytest.mark.parametrize("path", REAL, ids=lambda p: p.name)
def test_openfast_io_reads_edited_real_decks(path, tmp_path):
    deck = _read(path)
    deck["StC_X_K"] = 31415.9
    deck["StC_Y_C_LOW"] = 2.5
    deck["StC_Y_b"] = 50.0                                   # makes it a TMDI deck
    out = tmp_path / path.name
    write_deck(deck, out, layout="trailing", validate=False)
    for f in path.parent.iterdir():
        if f.name != path.name and not (tmp_path / f.name).exists():
            (tmp_path / f.name).write_bytes(f.read_bytes())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StcWarning)        # inertance outside mode 1 is ignored (a warning)
        ours = read_deck(out, dof_codes=deck.codes)
    assert ours["StC_Y_b"] == 50.0 and ours["StC_X_K"] == 31415.9
    assert _compare(ours, _openfast_io(out)) >= 60
