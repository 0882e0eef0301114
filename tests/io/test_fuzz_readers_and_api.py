"""Seeded fuzzing of decks, motion files and API arguments: every outcome is a valid
object or one of the package's exceptions (DeckError, StcError), never another exception and
never a hang.

The mutations are the classes the fault campaign found: long digit runs, integers of thousands
of digits, NaN/Inf text, CR and CRLF endings, truncation, garbage after a value, wrong types,
lines deleted, repeated and swapped.  ``STC_FUZZ_CASES`` sets the number of cases in all, shared
by the three kinds (default 3000, well under a minute; ``make fuzz`` runs 100,000) and
``STC_FUZZ_SEED`` the seed; a failure names the seed and case that reproduce it.
"""
import math
import os
import random
import signal
import tempfile
import warnings
from pathlib import Path

import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi.errors import DeckError, StcError, StcWarning
from stc_tmdi.io.deck import Deck, read_deck
from stc_tmdi.io.motion import read_motion, write_motion

ROOT = Path(__file__).resolve().parents[2]
DECKS = ROOT / "tests" / "data"  # copies of ../shared/decks (tests/data/README.md): a fresh clone has them
CASES = int(os.environ.get("STC_FUZZ_CASES", "3000")) // 3      # per kind: decks, motion files, API
SEED = int(os.environ.get("STC_FUZZ_SEED", "13"))
TIMEOUT = 60 + CASES // 20      # s for a whole test: a guard against a hang, not a measure of speed

_DECKS = sorted((ROOT / "inputs").glob("*.dat")) + sorted(DECKS.glob("*/StC*.dat"))
_DECK_TEXTS = [p.read_bytes().decode("utf-8", "surrogateescape") for p in _DECKS]

# Tokens that stress the readers: numbers of every Fortran form, huge and non-finite values,
# names, flags, quotes, separators, control and non-ASCII characters.
_WORDS = ["0", "-1", "7", "2.", ".5", "1e5", "1.0E+05", "1d3", "1e999", "-1e-999", "nan", "NaN", "inf",
          "-Infinity", "+.e5", "1..2", "2147483648", "-2147483649", "99999999999", "0x10", "1_0", "\u0661",
          "True", ".FALSE.", "T", "maybe", '"gravity"', '"none"', '"', "'", '"open', "---", "-", ",",
          "StC_X_K", "StC_X_b", "StC_T_Z", "NKInpSt", "StC_CChan", "PrescribedForcesFile", "Time",
          "P1_TDx", "(m)", "!", "#", "\t", "\x00", "\x7f", "\udcff", "\u00e9"]


def _digits(rng):
    """A long run of digits, perhaps with a point, an exponent and garbage after it."""
    n = rng.choice([50, 500, 4301, 20000])
    run = "".join(rng.choice("0123456789") for _ in range(8)) * (n // 8)
    tail = rng.choice(["", "x", ".", ".5e", "e" + "9" * 400, "e", "-", "d3", ",", "1.5"])
    return rng.choice(["", "-", "+", "0" * 5000]) + run + tail


def _mutate(text, rng):
    """1-4 mutations of a text file, line or character level."""
    lines = text.splitlines(True) or [""]
    for _ in range(rng.randint(1, 4)):
        i = rng.randrange(len(lines))
        op = rng.choice(["digits", "word", "garbage", "delete", "duplicate", "swap", "truncate", "bytes"])
        words = lines[i].split(" ")
        k = rng.randrange(len(words))
        if op == "digits":
            words[k] = _digits(rng)
        elif op == "word":
            words[k] = rng.choice(_WORDS)
        elif op == "garbage":        # glued after a value
            words[k] = words[k].rstrip("\r\n") + rng.choice(["x", "abc", "!", "'", "\x00", "e", _digits(rng)])
        elif op == "delete" and len(lines) > 1:
            del lines[i]
            continue
        elif op == "duplicate":
            lines.insert(i, lines[i])
            continue
        elif op == "swap":
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
            continue
        elif op == "truncate":
            lines = lines[:i] + [lines[i][:rng.randrange(len(lines[i]) + 1)]]
            continue
        elif op == "bytes":
            words[k] = "".join(chr(rng.randrange(1, 0x250)) for _ in range(rng.randint(1, 12)))
        lines[i] = " ".join(words)
        if i < len(lines) - 1 and not lines[i].endswith(("\n", "\r")):
            lines[i] += "\n"
    out = "".join(lines)
    eol = rng.choice(["keep", "keep", "cr", "crlf"])
    if eol != "keep":
        out = out.replace("\r\n", "\n").replace("\n", "\r" if eol == "cr" else "\r\n")
    return out


class _Guard:
    """Fails the test (instead of hanging) when it runs past ``seconds`` (SIGALRM, Unix)."""

    def __init__(self, seconds):
        self.seconds = seconds

    def __enter__(self):
        def expired(signum, frame):
            raise TimeoutError(f"fuzz test ran past {self.seconds} s: a hang")
        self.old = signal.signal(signal.SIGALRM, expired)
        signal.alarm(self.seconds)

    def __exit__(self, *exc):
        signal.alarm(0)
        signal.signal(signal.SIGALRM, self.old)


def _run_cases(kind, one_case):
    rng = random.Random(f"{SEED}-{kind}")
    with _Guard(TIMEOUT), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for n in range(CASES):
            state = rng.getstate()
            try:
                one_case(rng)
            except (DeckError, StcError):
                pass
            except Exception as exc:     # the property: no other exception
                rng.setstate(state)
                raise AssertionError(f"{kind} case {n} (STC_FUZZ_SEED={SEED}) raised "
                                     f"{type(exc).__name__}: {str(exc)[:300]}") from exc


_scratch = Path(tempfile.mkdtemp(prefix="stc_fuzz_"))
for src in DECKS.glob("*/*.dat"):
    if not src.name.startswith(("StC", "NREL")):
        (_scratch / src.name).write_bytes(src.read_bytes())     # force series the decks may name


@pytest.mark.skipif(not _DECK_TEXTS, reason="no decks to mutate")
def test_fuzz_decks():
    path = _scratch / "fuzzed.dat"

    def case(rng):
        text = _mutate(rng.choice(_DECK_TEXTS), rng)
        path.write_bytes(text.encode("utf-8", "surrogateescape"))
        try:
            deck = read_deck(path, dof_codes=rng.choice(["auto", "current", "old"]))
        except DeckError as exc:
            assert exc.path == str(path) and len(str(exc)) < 2000, str(exc)[:300]
            raise
        assert isinstance(deck, Deck)
        deck.fields()
    _run_cases("deck", case)


def _motion_text():
    t = np.arange(6) * 0.1
    u = st.Inputs(2, n_times=6)
    u.acc_p = np.ones((6, 2, 3))
    u.disp_t = np.full((6, 2, 3), 0.5)
    u.cmd_force = np.full((6, 2, 3), 3.0)
    p = _scratch / "base_motion.out"
    write_motion(str(p), t, u, description="fuzz base")
    return p.read_text()


def test_fuzz_motion_files():
    base = _motion_text()
    path = _scratch / "fuzzed_motion.out"

    def case(rng):
        path.write_bytes(_mutate(base, rng).encode("utf-8", "surrogateescape"))
        t, u = read_motion(path, n_points=rng.choice([None, 1, 2, 3]), fill_zeros=rng.random() < 0.5,
                           nodes=rng.choice(["PT", "P"]))
        assert isinstance(u, st.Inputs) and u.n_times == len(t) and np.all(np.isfinite(t))
    _run_cases("motion", case)


_GOOD = {"StC_DOF_MODE": 1, "StC_X_DOF": True, "StC_X_M": 2.0, "StC_X_K": 50.0, "StC_X_C": 1.0,
         "StC_X_b": 1.0, "StC_T_Z": -1.0}
_BAD = [None, "x", "", [], [1, 2], {}, math.nan, math.inf, -math.inf, 1.5, -1, 0, 2 ** 31, -2 ** 31 - 1,
        10 ** 5000, True, np.float32(2), np.int64(3), object(), b"1", "1" * 5000, "gravity" + " " * 70]


def _value(rng, good):
    return good if rng.random() < 0.5 else rng.choice(_BAD)


def test_fuzz_api_arguments():
    model = st.Model(_GOOD)

    def case(rng):
        what = rng.choice(["model", "inputs", "simulate", "update", "deriv", "field"])
        if what == "model":
            params = dict(_GOOD)
            params[rng.choice(list(_GOOD) + ["StC_Z_PreLd", "NKInpSt", "StC_CChan", "F_TBL"])] = rng.choice(_BAD)
            st.Model(_value(rng, params), n_points=_value(rng, 1), gravity=_value(rng, (0, 0, -9.8)))
        elif what == "inputs":
            u = st.Inputs(_value(rng, 1), n_times=_value(rng, 4))
            u.at(_value(rng, 0)) if u.n_times else None
        elif what == "simulate":
            n = rng.choice([3, 5, 11])
            t = _value(rng, np.linspace(0, 0.1 * (n - 1), n))
            model.simulate(t, _value(rng, st.Inputs(1, n_times=n)), x0=rng.choice([None, np.zeros(6), "x"]),
                           method=_value(rng, "rk4"), interp_order=_value(rng, 1), every=_value(rng, 1),
                           samples_per_step=_value(rng, 1))
        elif what == "update":
            model.update_states(_value(rng, 0.0), _value(rng, 0.01), np.zeros((1, 6)),
                                _value(rng, [st.Inputs(1), st.Inputs(1)]), _value(rng, [0.0, 0.01]),
                                method=_value(rng, "abm4"), interp_order=_value(rng, 1))
        elif what == "deriv":
            model.deriv(_value(rng, np.zeros(6)), _value(rng, st.Inputs(1)), t=_value(rng, 0.0))
        else:
            u = st.Inputs(1)
            setattr(u, rng.choice(["acc_p", "orient_t", "cmd_force"]), rng.choice(_BAD))
    _run_cases("api", case)
