"""Property: any line-level mutation of a real deck reads as a Deck or raises DeckError, never
another exception; and a mutated deck that reads is written back byte for byte."""
import shutil
import tempfile
import warnings
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stc_tmdi.io.deck import Deck, new_deck, read_deck, write_deck
from stc_tmdi.errors import DeckError, StcWarning

from tests.support.helpers import DATA

ROOT = Path(__file__).resolve().parents[2]

_SOURCES = sorted(DATA.glob("*/StC*.dat")) + sorted(DATA.glob("*/NREL*.dat"))
_SOURCES += sorted((ROOT / "inputs").glob("*.dat"))
_TEXTS = [p.read_bytes().decode("utf-8", "surrogateescape") for p in _SOURCES]
_TMDI = new_deck(StC_X_DOF=True, StC_X_M=1.0, StC_X_K=2.0, StC_X_b=3.0, StC_T_Z=-4.0)
_TEXTS += [_TMDI.text]                                         # inline
_TEXTS += [new_deck(layout="trailing", StC_X_DOF=True, StC_X_M=1.0, StC_X_K=2.0, StC_X_b=3.0).text]

# Tokens that the reader must judge: numbers of every Fortran form, names, flags, quotes, separators.
_WORDS = ["0", "1", "-1", "4", "6", "7", "17", "2.", ".5", "1e5", "1.0E+05", "1d3", "1e999", "nan", "inf",
          "99999999999", "1_0", "\u0661\u0662", "True", "false", "T", ".FALSE.", "maybe", '"gravity"', '"none"',
          "gravity", '"', "'", '"unterminated', '"Bld-TimeForceSeries.dat"', "---", "-", ",", "StC_X_K", "StC_T_X",
          "StC_X_b", "StC_XY_M", "StC_Omni_M", "PrescribedForcesFile", "PrescribedForcesCoord-", "NKInpSt",
          "StC_CChan", "!", "#", "%", "\t", "", "\x00", "\udcff", "StC INERTER (TMDI)"]

_scratch = Path(tempfile.mkdtemp(prefix="stc_deck_fuzz_"))
for src in DATA.glob("*/*.dat"):
    if not src.name.startswith(("StC", "NREL")):
        shutil.copy(src, _scratch / src.name)                  # force series the decks may name


@st.composite
def mutated(draw):
    lines = draw(st.sampled_from(_TEXTS)).splitlines(True)
    for _ in range(draw(st.integers(1, 3))):
        if not lines:
            break
        i = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(["delete", "duplicate", "swap", "token", "text", "insert", "truncate"]))
        if op == "delete":
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, lines[i])
        elif op == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif op == "token":
            words = lines[i].split(" ")
            k = draw(st.integers(0, len(words) - 1))
            words[k] = draw(st.sampled_from(_WORDS) | st.text(max_size=8))
            lines[i] = " ".join(words)
            if not lines[i].endswith("\n"):
                lines[i] += "\n"
        elif op == "text":
            lines[i] = draw(st.text(max_size=40)) + "\n"
        elif op == "insert":
            words = draw(st.lists(st.sampled_from(_WORDS), min_size=1, max_size=4))
            lines.insert(i, " ".join(words) + "\n")
        else:
            lines[i] = lines[i][:draw(st.integers(0, len(lines[i])))]
    return "".join(lines), draw(st.sampled_from(["auto", "current", "old"]))


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated())
def test_mutated_decks_read_or_raise_deck_error(case):
    text, codes = case
    path = _scratch / "mutated.dat"
    data = text.encode("utf-8", "surrogateescape")
    path.write_bytes(data)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StcWarning)
        try:
            deck = read_deck(path, dof_codes=codes)
        except DeckError as exc:
            assert exc.path == str(path)
            assert exc.line is None or 1 <= exc.line <= max(1, text.count("\n") + 1)
            return
        assert isinstance(deck, Deck)
        deck.fields()
        out = _scratch / "written.dat"
        write_deck(deck, out, validate=False)
        assert out.read_bytes() == data
