"""Open-loop parity with OpenFAST: OpenFAST's ServoDyn and ServoDyn with stc_tmdi's StrucCtrl run the same StC
deck under the same prescribed motion of every StC mesh (openfast/driver/srvd_openloop.f90, 10 s at 0.01 s with
three input levels), and every StC output channel agrees to 1e-12 relative to the channel's largest value.

The reference is OpenFAST main's own StrucCtrl.f90 (built from the vendored tarball by `make openfast-servodyn`),
so the test is against an independent implementation.  Decks: every StC deck of tests/data (the copies of
shared/decks) and of inputs/ with zero inertance, and the closed-loop case's TMD (tests/openfast-ref), each as written and rewritten
with the current OpenFAST mode codes (OpenFAST main reads the codes at face value: older decks mean something
else there, or nothing).  As written, whatever the original refuses ours must refuse too, except the older
spellings ours accepts on purpose (StC_XY_M, PrescribedForcesCoord).
"""
import warnings
from pathlib import Path

import numpy as np
import pytest

import stc_tmdi as st
from tests.support.openfast_helpers import REF, WORK, channels, location_of, read_table, rewrite_current, run, srvd_file

pytestmark = pytest.mark.openfast

ROOT = Path(__file__).resolve().parents[2]
RTOL = 1e-12


def _decks():
    out = []
    for path in sorted((ROOT / "tests" / "data").rglob("*.dat")) + sorted((ROOT / "inputs").glob("*.dat")):
        try:
            with warnings.catch_warnings():   # older mode codes: read as such, by design
                warnings.simplefilter("ignore", st.StcWarning)
                d = st.read_deck(path, n_points=3 if location_of(path) == "BStC" else None)
        except (st.DeckError, st.StcError):
            continue   # not an StC deck (ElastoDyn, SubDyn, ... files of the same folders)
        if d.is_tmdi:
            continue   # OpenFAST's own StrucCtrl has no inertance
        out.append(path)
    return out + [REF / "TStC_TMD.dat"]   # the closed-loop case's TMD


DECKS = _decks()


def _run_both(folder, deck_name, location):
    srvd_file(folder, location, deck_name, channels(location))
    results = {}
    for build in ("orig", "stc"):
        rc, log = run(WORK / build / "srvd_openloop", ["SrvD.dat", f"{build}.txt", 0.01, 1000], folder)
        results[build] = (rc, log, folder / f"{build}.txt")
    return results


def _assert_same(results):
    names_o, orig = read_table(results["orig"][2])
    names_s, ours = read_table(results["stc"][2])
    assert names_o == names_s
    assert orig.shape == ours.shape and orig.shape[0] == 1001
    scale = np.maximum(np.abs(orig).max(axis=0), 1e-300)
    err = np.abs(ours - orig).max(axis=0) / scale
    worst = int(np.argmax(err))
    assert err.max() <= RTOL, f"{names_o[worst]}: relative difference {err[worst]:.3e}"
    return err.max()


@pytest.mark.parametrize("deck", DECKS, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_current_codes_match_openfast(deck, tmp_path):
    """The deck with the current codes: both run it, every channel agrees."""
    location = location_of(deck)
    new = rewrite_current(deck, tmp_path, n_points=3 if location == "BStC" else 1)
    results = _run_both(tmp_path, new.name, location)
    d = st.read_deck(new, n_points=3 if location == "BStC" else None)
    if d["StC_CMODE"] == 5 or d["StC_DOF_MODE"] == 7:
        # a Bladed-style controller DLL drives it, and this case has none: both must stop at ServoDyn's init
        for build, (rc, log, _) in results.items():
            assert rc != 0 and "dynamic library" in log, f"{build}: {log[-1000:]}"
        return
    for build, (rc, log, _) in results.items():
        assert rc == 0, f"{build} failed on {new}:\n{log[-2000:]}"
    _assert_same(results)


@pytest.mark.parametrize("deck", DECKS, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_as_written_matches_openfast(deck, tmp_path):
    """The deck as its authors wrote it: ours runs what OpenFAST runs, with the same channels, and refuses
    what OpenFAST refuses (unless OpenFAST trips only over an older spelling ours accepts)."""
    location = location_of(deck)
    text = deck.read_bytes()
    (tmp_path / deck.name).write_bytes(text)
    for extra in deck.parent.glob("*"):   # prescribed-force files beside it
        if extra.suffix in (".dat", ".txt") and extra != deck:
            (tmp_path / extra.name).write_bytes(extra.read_bytes())
    results = _run_both(tmp_path, deck.name, location)
    rc_o, log_o, _ = results["orig"]
    rc_s, log_s, _ = results["stc"]
    if rc_o == 0:
        assert rc_s == 0, f"ours failed where OpenFAST ran:\n{log_s[-2000:]}"
        _assert_same(results)
    elif b"StC_XY_M" in text or b"PrescribedForcesCoord " in text:
        pass   # the older spellings: OpenFAST main refuses them by name, ours reads them
    else:
        assert rc_s != 0, f"ours ran a deck OpenFAST refuses:\n{log_o[-2000:]}"
