"""Extreme inputs to the deck and motion readers and the API (the classes a fault campaign found).

Every case is judged against the rule it breaks (a deck of any content reads as a Deck or a
DeckError, in time linear in its size; a bad argument is an StcError), never against our own
output of the same call.
"""
import json
import math
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi.cli import main
from stc_tmdi.errors import DeckError, StcError, StcWarning
from stc_tmdi.io.deck import new_deck, read_deck

ROOT = Path(__file__).resolve().parents[2]
MB = 1_000_000
CLIP = 60                  # a quoted token is cut to 60 characters with "...": a message stays readable


def _deck(**values):
    return new_deck(StC_X_DOF=True, StC_X_M=1.0, StC_X_K=2.0, **values)


def _replace_value(text, line, new):
    """The deck text with the value (first token) of 1-based ``line`` replaced by ``new``."""
    lines = text.splitlines(True)
    body = lines[line - 1].lstrip()
    lines[line - 1] = new + " " + body.split(None, 1)[1]
    return "".join(lines)


def _read_quiet(path, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StcWarning)
        return read_deck(path, **kw)


# -- a deck of any content: a Deck or a DeckError, in linear time --------------------------------
def _pathological_files(tmp_path):
    """{name: path} of decks and a force series whose one bad token is a 1 MB run of digits."""
    digits = "1" * MB + "x"
    base = _deck(Use_F_TBL=True, F_TBL=[[0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1]])
    files, lines = {}, {}
    for name, field in (("value", "StC_X_M"), ("table", "F_TBL"), ("integer", "NKInpSt")):
        p = tmp_path / f"{name}.dat"
        # a table row keeps its first number (else it reads as the end of the table)
        new = "0 " + digits if field == "F_TBL" else digits
        p.write_text(_replace_value(base.text, base.line_of(field), new))
        files[name], lines[name] = p, base.line_of(field)
    p = tmp_path / "fraction.dat"       # digits, a point, digits, an exponent, then garbage
    p.write_text(_replace_value(base.text, base.line_of("StC_X_K"), "1" * MB + "." + "2" * MB + "e5x"))
    files["fraction"], lines["fraction"] = p, base.line_of("StC_X_K")
    series = tmp_path / "forces.dat"
    series.write_text("0 0 0 0 0 0 0\n" + digits + " 0 0 0 0 0 0\n")
    mode6 = new_deck(StC_DOF_MODE=6, PrescribedForcesFile="forces.dat")
    p = tmp_path / "mode6.dat"
    p.write_text(mode6.text)
    files["series"] = p
    return files, lines


def test_a_one_megabyte_digit_run_is_refused_within_a_timeout(tmp_path):
    files, lines = _pathological_files(tmp_path)
    # in a child process with a timeout: a backtracking regular expression holds the GIL in C, so
    # neither a signal nor a thread could stop it here (the old pattern would take hours)
    script = textwrap.dedent(f"""
        import json, sys, warnings
        sys.path.insert(0, {str(ROOT)!r})
        from stc_tmdi.io.deck import read_deck
        from stc_tmdi.errors import DeckError
        out = {{}}
        for name, path in json.loads(sys.argv[1]).items():
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    read_deck(path)
                out[name] = ["Deck", ""]
            except DeckError as exc:
                out[name] = ["DeckError", str(exc)]
        print(json.dumps(out))
    """)
    arg = json.dumps({k: str(v) for k, v in files.items()})
    done = subprocess.run([sys.executable, "-c", script, arg], capture_output=True, text=True, timeout=30)
    assert done.returncode == 0, done.stderr[-2000:]
    out = json.loads(done.stdout)
    for name, (kind, msg) in out.items():
        assert kind == "DeckError", name
        assert len(msg) < 400 and "..." in msg, (name, msg[:400])     # the token is shortened
        if name in lines:
            assert msg.startswith(f"{files[name]}:{lines[name]}: "), msg
    assert out["value"][1].startswith(f"{files['value']}:{lines['value']}: StC_X_M: '{'1' * (CLIP - 3)}...'")
    assert "forces.dat:2: PrescribedForcesFile" in out["series"][1]


@pytest.mark.parametrize("digits", ["9" * 5000, "-" + "1" * 4400, "1" + "0" * 10])
def test_an_integer_field_of_thousands_of_digits_is_a_deck_error(tmp_path, digits):
    base = _deck()
    p = tmp_path / "big.dat"
    p.write_text(_replace_value(base.text, base.line_of("NKInpSt"), digits))
    with pytest.raises(DeckError, match=rf"big.dat:{base.line_of('NKInpSt')}: NKInpSt: '[-190]+(\.\.\.)?' is not"):
        _read_quiet(p)


def test_leading_zeros_do_not_count_as_digits(tmp_path):
    base = _deck()
    p = tmp_path / "zeros.dat"
    p.write_text(_replace_value(base.text, base.line_of("StC_SA_MODE"), "0" * 5000 + "2"))
    assert _read_quiet(p)["StC_SA_MODE"] == 2


def test_validate_reports_a_huge_integer_in_one_line(tmp_path, capsys):
    base = _deck()
    p = tmp_path / "big.dat"
    p.write_text(_replace_value(base.text, base.line_of("NKInpSt"), "9" * 5000))
    assert main(["validate", str(p)]) == 1
    out = capsys.readouterr()
    assert "Traceback" not in out.out + out.err
    assert out.out.startswith(f"ERROR {p}:{base.line_of('NKInpSt')}: NKInpSt: ") and len(out.out) < 300


@pytest.mark.parametrize("eol", ["\r", "\r\n"])
def test_cr_and_crlf_line_endings_read_like_lf(tmp_path, eol):
    base = _deck(StC_X_C=3.0, Use_F_TBL=True, F_TBL=[[0, 0, 0, 0, 0, 0], [1, 2, 3, 4, 5, 6]])
    p = tmp_path / "cr.dat"
    data = base.text.replace("\n", eol).encode()
    p.write_bytes(data)
    deck = _read_quiet(p)
    assert deck["StC_X_C"] == 3.0 and deck["StC_X_K"] == 2.0
    np.testing.assert_array_equal(deck.spring_table, [[0, 0, 0, 0, 0, 0], [1, 2, 3, 4, 5, 6]])
    assert deck.line_of("StC_X_M") == base.line_of("StC_X_M")
    deck["StC_X_K"] = 7.5                       # an edit keeps the file's line endings
    out = tmp_path / "cr_out.dat"
    st.write_deck(deck, out)
    assert out.read_bytes() == data.replace(b"          2   StC_X_K", b"        7.5   StC_X_K")


def test_a_huge_bad_token_in_a_motion_file_is_shortened(tmp_path):
    p = tmp_path / "m.out"
    p.write_text("Time\tP1_TDx\n(s)\t(m)\n0\t0\n0.1\t" + "z" * MB + "\n")
    with pytest.raises(DeckError) as err:
        st.motion.read_motion(p, fill_zeros=True, nodes="P")
    assert str(err.value).startswith(f"{p}:4: P1_TDx: not a number: 'zzz") and len(str(err.value)) < 200
    q = tmp_path / "n.out"
    q.write_text("Time\tP" + "1" * 5000 + "_TDx\n(s)\t(m)\n0\t0\n0.1\t0\n")
    with pytest.raises(DeckError, match=r"n.out:1: P1111.*\.\.\.: unknown column"):
        st.motion.read_motion(q, fill_zeros=True, nodes="P")


# -- every bad argument is an StcError ------------------------------------------------------------
def test_stc_error_is_a_value_error():
    assert issubclass(StcError, ValueError) and issubclass(DeckError, ValueError)
    with pytest.raises(ValueError):
        st.Inputs(0)


_GOOD = {"StC_DOF_MODE": 1, "StC_X_DOF": True, "StC_X_M": 1.0, "StC_X_K": 1.0}


def _sim(**kw):
    t = np.linspace(0.0, 1.0, 11)
    return st.Model(_GOOD).simulate(t, st.Inputs(1, n_times=11), **kw)


def _update(**kw):
    args = dict(t=0.0, dt=0.1, x=np.zeros((1, 6)), u_levels=[st.Inputs(1), st.Inputs(1)], u_times=[0.0, 0.1])
    args.update(kw)
    return st.Model(_GOOD).update_states(**args)


@pytest.mark.parametrize("call, words", [
    (lambda: _sim(every=2 ** 31), "every"),
    (lambda: _sim(samples_per_step=2 ** 31), "samples_per_step"),
    (lambda: _sim(interp_order=2 ** 31), "interp_order"),
    (lambda: _sim(interp_order=None), "interp_order"),
    (lambda: _sim(interp_order=math.nan), "interp_order"),
    (lambda: _sim(interp_order=1.5), "interp_order"),
    (lambda: _sim(every=10 ** 5000), "every"),
    (lambda: _sim(samples_per_step="x"), "samples_per_step"),
    (lambda: st.Model(_GOOD).simulate(None, st.Inputs(1, n_times=11)), "t"),
    (lambda: st.Inputs("x"), "n_points"),
    (lambda: st.Inputs(None), "n_points"),
    (lambda: st.Inputs(1.5), "n_points"),
    (lambda: st.Inputs(2 ** 70), "n_points"),
    (lambda: st.Inputs(1, n_times="x"), "n_times"),
    (lambda: st.Inputs(1, n_times=10 ** 30), "n_times"),
    (lambda: st.Inputs(1, n_times=3).at(1.5), "Inputs.at"),
    (lambda: st.Inputs(1, n_times=3).at(None), "Inputs.at"),
    (lambda: _update(interp_order=None), "interp_order"),
    (lambda: _update(interp_order=1.5), "interp_order"),
    (lambda: _update(interp_order=2 ** 31), "interp_order"),
    (lambda: _update(t=None), "t"),
    (lambda: _update(dt="x"), "dt"),
    (lambda: _update(u_levels=None), "u_levels"),
    (lambda: _update(u_times="xy"), "u_times"),
    (lambda: st.Model(_GOOD).deriv(np.zeros(6), st.Inputs(1), t="x"), "t"),
    (lambda: st.Model(_GOOD).output(np.zeros(6), st.Inputs(1), t=None), "t"),
    (lambda: st.Model(None), "params"),
    (lambda: st.Model([1, 2]), "params"),
])
def test_every_bad_argument_raises_stc_error(call, words):
    with pytest.raises(StcError, match=words):
        call()


# -- StC_Z_PreLd through the dict API: as the deck reader reads it --------------------------------
def _preload(text):
    params = dict(_GOOD, StC_Z_DOF=True, StC_Z_M=2.0, StC_Z_K=1.0, StC_Z_PreLd=text)
    return float(st.Model(params, gravity=(0, 0, -10.0)).p[0]["Z_PreLd"])


@pytest.mark.parametrize("text", ["gravity" + " " * 60 + "junk", "1.5" + " " * 61 + "x", "1.5\x00junk",
                                  "gravity\x00", "2" * 64])
def test_dict_preload_is_never_cut(tmp_path, text):
    with pytest.raises(StcError, match="StC_Z_PreLd"):
        _preload(text)
    # the deck reader refuses the same text
    deck = _deck()
    p = tmp_path / "preld.dat"
    p.write_text(_replace_value(deck.text, deck.line_of("StC_Z_PreLd"), '"' + text + '"'))
    with pytest.raises(DeckError, match="StC_Z_PreLd"):
        _read_quiet(p)


def test_dict_preload_of_63_characters_is_read_whole():
    assert _preload(" " * 59 + "2.25") == 2.25          # 63 characters: fits CHARACTER(64)
    assert _preload("gravity") == pytest.approx(20.0)   # -g_z m (docs/stc-notes.md) = 10 * 2
