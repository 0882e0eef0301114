"""stc_tmdi.io.deck editing: a set value rewrites only its line and keeps its column, tables, refused
values, extra files and channels, and the text a user wrote (equal values, lines after the known
ones, CRLF and comment lines) kept as it is.
"""
import re

import numpy as np
import pytest

from stc_tmdi.io.deck import DeckKeyError, new_deck, write_deck
from stc_tmdi.errors import DeckError

from tests.support.helpers import DATA, read_quiet

def _lines_differing(a, b):
    la, lb = a.splitlines(), b.splitlines()
    assert len(la) == len(lb)
    return [i for i, (x, y) in enumerate(zip(la, lb)) if x != y]


def _desc_after_name(line, name):
    """The text after the field name on a value line."""
    m = re.search(re.escape(name) + r"\S*", line)
    return line[m.end():]


# ---------------------------------------------------------------------------------------------
# editing
# ---------------------------------------------------------------------------------------------
EDITS = [("StC_X_K", 12345.5), ("StC_XY_M", 7.0), ("Echo", False), ("StC_Z_DOF", True), ("StC_P_Z", -1e-07),
         ("StC_Z_PreLd", "gravity"), ("StC_Z_PreLd", 1500.0), ("StC_CChan", [1, 2, 3]), ("StC_SA_MODE", 3),
         ("PrescribedForcesCoord", 2), ("PrescribedForcesFile", "other file.dat"), ("rho_Y", 998.25)]


@pytest.mark.parametrize("name, value", EDITS)
def test_setting_a_value_rewrites_only_its_line(name, value, tmp_path):
    path = DATA / "openfast" / "NRELOffshrBsline5MW_StC.dat"
    deck = read_quiet(path)
    before = deck.text
    line = deck.line_of(name)
    deck[name] = value
    changed = _lines_differing(before, deck.text)
    assert changed == [line - 1]
    old, new = before.splitlines()[line - 1], deck.text.splitlines()[line - 1]
    spelled = old.split()[1] if name != "StC_CChan" else "StC_CChan"
    assert _desc_after_name(new, spelled) == _desc_after_name(old, spelled)
    write_deck(deck, tmp_path / "d.dat", validate=False)
    back = read_quiet(tmp_path / "d.dat", dof_codes="old")
    want = value if name != "PrescribedForcesFile" else value
    assert back[name] == want and deck[name] == want


def test_values_keep_their_columns():
    deck = read_quiet(DATA / "openfast" / "NRELOffshrBsline5MW_StC.dat")
    before = deck.text.splitlines()[deck.line_of("StC_X_K") - 1]
    deck["StC_X_K"] = 1.5
    after = deck.text.splitlines()[deck.line_of("StC_X_K") - 1]
    assert after.index("StC_X_K") == before.index("StC_X_K")
    assert after.index("1.5") + 3 == before.index("28000") + 5      # right edge kept


def test_changed_table_rewrites_changed_rows_and_the_count(tmp_path):
    deck = read_quiet(DATA / "openfast" / "NRELOffshrBsline5MW_StC.dat")
    before = deck.text
    t = deck.spring_table
    t[3, 1] = -654321.125
    deck["F_TBL"] = t
    assert _lines_differing(before, deck.text) == [deck.line_of("F_TBL") - 1 + 3]
    deck.spring_table = t[:5]
    assert deck["NKInpSt"] == 5 and deck.spring_table.shape == (5, 6)
    write_deck(deck, tmp_path / "d.dat", validate=False)
    assert np.array_equal(read_quiet(tmp_path / "d.dat").spring_table, t[:5])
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
    back = read_quiet(path)
    assert back.n_points == 3 and back["StC_CChan"] == [1, 2, 3]
    assert [s[1, 1] for s in back.prescribed_forces] == [1000.0, 2000.0, 3000.0]
    one = read_quiet(path, n_points=3)
    one["PrescribedForcesFile"] = "F2.dat"
    assert one.prescribed_files == ["F2.dat"] and len(one.prescribed_forces) == 3
    with pytest.raises(DeckError, match="3 control channels for 2 mesh points"):
        read_quiet(path, n_points=2)
    assert new_deck(StC_CChan=4).fields(n_points=3)["StC_CChan"] == [4, 4, 4]


def test_setting_an_equal_value_keeps_the_text(tmp_path):
    text = new_deck().text.replace("          0   StC_X_K ", "      0.0E0   StC_X_K ").replace(
        "false         StC_X_DOF", "F             StC_X_DOF")
    (tmp_path / "d.dat").write_text(text)
    deck = read_quiet(tmp_path / "d.dat")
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
        deck = read_quiet(path)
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
    deck = read_quiet(path)
    assert deck.line_of("StC_P_X") == 13
    deck["StC_P_X"] = 2.5
    write_deck(deck, tmp_path / "o.dat", validate=False)
    out = (tmp_path / "o.dat").read_bytes()
    assert out.count(b"\r\n") == len(lines) and b"! a comment line" in out
    assert read_quiet(tmp_path / "o.dat")["StC_P_X"] == 2.5
