"""stc_tmdi.io.deck errors: each names the file, line, field and what was expected; the core's
validation rules and warnings point at the field's line.
"""
import re

import pytest

from stc_tmdi.io.deck import new_deck, read_deck, write_deck
from stc_tmdi.errors import DeckError, StcWarning

from tests.support.helpers import HAVE_CORE, read_quiet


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
        assert read_quiet(path)["StC_Y_PSP"] == 10.0
        return
    with pytest.raises(DeckError) as err:
        read_quiet(path)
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
    deck = read_quiet(path)
    for k, v in values.items():
        deck[k] = v
    deck_text = deck.text
    path.write_text(deck_text)
    with pytest.raises(DeckError) as err:
        read_quiet(path)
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
