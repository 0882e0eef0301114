"""inputs/: the paper's decks (Sec. 3 and Table 2) as TMDI decks, values as the paper gives them."""
import warnings
from pathlib import Path

import pytest

from stc_tmdi.io.deck import read_deck
from stc_tmdi.errors import StcWarning

INPUTS = Path(__file__).resolve().parents[2] / "inputs"
M = 3222e3            # kg, total mass of the IEA 15 MW turbine with its monopile (paper, Eq. 28)
H = 28.9              # m, inerter span


def _read(name):
    with warnings.catch_warnings():
        warnings.simplefilter("error", StcWarning)            # current codes, no rule warnings
        return read_deck(INPUTS / name)


def _axis(deck, a):
    return tuple(deck[f"StC_{a}_{q}"] for q in ("M", "b", "K", "C"))


# name, axes, (m kg, b kg, k N/m, c Ns/m), T (m, local frame)
CASES = [
    ("TMDI-Twr-FA-SS.dat", "XY", (322.2, 322.2e3, 399.04e3, 42.225e3), (0.0, 0.0, -H)),
    ("TMDI-Bld-Flap-Edge.dat", "XY", (6.84, 6.84e3, 75.18e3, 5.65e3), (0.0, 0.0, H)),
    ("TMDI-Sub-Heave-Col1.dat", "Z", (137.23, 137.23e3, 23e3, 1.72e3), (0.0, 0.0, 0.0)),
    ("TMDI-Sub-Heave-Col2.dat", "Z", (137.23, 137.23e3, 23e3, 1.72e3), (0.0, 0.0, 0.0)),
    ("TMDI-Sub-Heave-Col3.dat", "Z", (137.23, 137.23e3, 23e3, 1.72e3), (0.0, 0.0, 0.0)),
    ("TMD-Twr-Table2-mu1.dat", "XY", (0.01 * M, 0.0, 40.1e3, 3.59e3), (0.0, 0.0, 0.0)),
    ("TMDI-Twr-Table2-beta05.dat", "XY", (1e-4 * M, 0.05 * M, 201.86e3, 15.09e3), (0.0, 0.0, -H)),
    ("TMDI-Twr-Table2-beta10.dat", "XY", (1e-4 * M, 0.10 * M, 399.04e3, 42.33e3), (0.0, 0.0, -H)),
    ("TMDI-Twr-Table2-beta20.dat", "XY", (1e-4 * M, 0.20 * M, 781.63e3, 117.84e3), (0.0, 0.0, -H)),
    ("TMDI-Twr-Table2-beta30.dat", "XY", (1e-4 * M, 0.30 * M, 1148.44e3, 212.86e3), (0.0, 0.0, -H)),
    ("TMDI-Twr-Table2-beta40.dat", "XY", (1e-4 * M, 0.40 * M, 1499.68e3, 322.58e3), (0.0, 0.0, -H)),
]


def test_every_deck_of_inputs_is_a_case():
    assert sorted(p.name for p in INPUTS.glob("*.dat")) == sorted(c[0] for c in CASES)


@pytest.mark.parametrize("name, axes, mbkc, t", CASES, ids=[c[0] for c in CASES])
def test_paper_decks(name, axes, mbkc, t):
    deck = _read(name)
    assert deck.dof_mode == 1 and deck.codes == "current"
    assert [a for a in "XYZ" if deck[f"StC_{a}_DOF"]] == list(axes)
    for a in axes:
        assert _axis(deck, a) == pytest.approx(mbkc, rel=1e-12), a
    for a in set("XYZ") - set(axes):
        assert deck[f"StC_{a}_b"] == 0.0
    assert (deck["StC_T_X"], deck["StC_T_Y"], deck["StC_T_Z"]) == t
    tmdi = mbkc[1] > 0
    assert deck.is_tmdi == tmdi and deck.layout == ("inline" if tmdi else "mainline")
    assert deck["StC_X_KS"] == deck["StC_Y_KS"] == deck["StC_Z_KS"] == 0.0     # no stoppers (paper Sec. 4.3)
    assert deck["StC_Z_PreLd"] == "none"


def test_tower_decks_sit_at_the_tower_top():
    """TStC: P at the tower top, 144.386 m - 15 m above the tower base (ROSCO's ElastoDyn deck)."""
    for name, *_ in CASES:
        if "-Twr-" in name:
            assert _read(name)["StC_P_Z"] == pytest.approx(144.386 - 15.0, abs=1e-9)


def test_semi_columns_are_on_the_inner_walls():
    """OC4 columns at radius 28.8675 m, 12 m wide: P 6 m nearer the centre, 12 m below the top."""
    for k in (1, 2, 3):
        deck = _read(f"TMDI-Sub-Heave-Col{k}.dat")
        r = (deck["StC_P_X"] ** 2 + deck["StC_P_Y"] ** 2) ** 0.5
        assert r == pytest.approx(28.8675 - 6.0, abs=1e-3) and deck["StC_P_Z"] == 0.0
