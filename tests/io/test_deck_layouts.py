"""stc_tmdi.io.deck and the TMDI: the three layouts of the inerter lines (mainline, inline, trailing)
read the same, the writer's layout, and their errors.
"""
import numpy as np
import pytest

from stc_tmdi.io.deck import new_deck, write_deck
from stc_tmdi.errors import DeckError

from tests.support.helpers import read_quiet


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
        decks[name] = read_quiet(tmp_path / f"{name}.dat")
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
        back = read_quiet(tmp_path / f"{layout}.dat")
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
            read_quiet(path)
        assert err.value.field == field, (message, str(err.value))
