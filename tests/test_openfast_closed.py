"""Closed loop: `openfast` built with stc_tmdi's StrucCtrl (the stc/ build of `make test-openfast`) against the
original OpenFAST's outputs stored in tests/data/openfast-ref (tests/openfast_cases.py made them; its README
says with which commit and compiler), and the TMDI inside OpenFAST.

Cases (tests/openfast_cases.py): the tower TMD of the case folder, a nacelle TMD, an omni-directional TMD, the
spring-force table, a substructure StC with a Z DOF and the gravity pre-load, blade TMDs on flexible blades and
the blade prescribed forces; 60 s at 0.01 s.  Every output channel agrees to 1e-9 of its largest value.
"""
from pathlib import Path

import numpy as np
import pytest

import stc_tmdi as st
from openfast_cases import CASES, build_case
from openfast_helpers import REF, WORK, read_out, run

pytestmark = pytest.mark.openfast

ROOT = Path(__file__).resolve().parent.parent
OPENFAST = WORK / "stc" / "glue-codes" / "openfast" / "openfast"
RTOL = 1e-9


def _run_case(name, folder, deck=None, tmax=60.0):
    fst = build_case(name, folder, deck=deck, tmax=tmax)
    rc, log = run(OPENFAST, [fst.name], folder)
    assert rc == 0, log[-3000:]
    return read_out(Path(folder) / f"{name}.out")


@pytest.mark.parametrize("name", list(CASES))
def test_matches_original_openfast(name, tmp_path):
    names_ref, ref = read_out(REF / f"{name}.out")
    names, ours = _run_case(name, tmp_path)
    assert names == names_ref
    assert ours.shape == ref.shape
    scale = np.maximum(np.abs(ref).max(axis=0), 1e-300)
    err = np.abs(ours - ref).max(axis=0) / scale
    worst = int(np.argmax(err))
    assert err.max() <= RTOL, f"{names[worst]}: {err[worst]:.3e}"


def _tmdi_deck(folder, **changes):
    values = dict(st.read_deck(ROOT / "inputs" / "TMDI-Twr-FA-SS.dat").items())
    values.update(changes)
    Path(folder).mkdir(parents=True, exist_ok=True)
    path = Path(folder) / "TMDI.dat"
    st.write_deck(st.new_deck(**values), path)
    return path


def test_tmdi_runs_with_node_t_on_the_tower(tmp_path):
    """The paper's tower-top FA+SS TMDI in openfast: the inerter force and the load at T are ServoDyn channels,
    and the load at T is the inerter force (Eq. 24) rotated to global (the tower top barely rotates)."""
    deck = _tmdi_deck(tmp_path)
    names, y = _run_case("tower_tmd", tmp_path, deck=deck)
    col = {n: y[:, i] for i, n in enumerate(names)}
    assert np.abs(col["TStC1_FxiT"]).max() > 1.0 and np.abs(col["TStC1_XFIn"]).max() > 1.0
    assert np.abs(col["TStC1_FxiT"] - col["TStC1_XFIn"]).max() < 0.02 * np.abs(col["TStC1_XFIn"]).max()


def test_tmdi_with_t_at_p_is_a_tmd_of_mass_m_plus_b(tmp_path):
    """T placed at P: the inerter then acts like added mass b on the damper's axes, so the TMDI is a TMD of mass
    m + b except for gravity and the rotational terms, which act on m only.  The tower-top motion of the two
    differs by far less than either differs from the tower without StC."""
    m, b = 322.2, 322200.0
    tmdi = _tmdi_deck(tmp_path / "tmdi", StC_T_Z=0.0)
    tmd = _tmdi_deck(tmp_path / "tmd", StC_X_b=0.0, StC_Y_b=0.0, StC_X_M=m + b, StC_Y_M=m + b, StC_T_Z=0.0)
    none = _tmdi_deck(tmp_path / "none", StC_X_DOF=False, StC_Y_DOF=False)
    res = {}
    for key, deck in (("tmdi", tmdi), ("tmd", tmd), ("none", none)):
        names, y = _run_case("tower_tmd", tmp_path / key, deck=deck)
        res[key] = y[:, [names.index("TTDspFA"), names.index("TTDspSS")]]
    gap = np.abs(res["tmdi"] - res["tmd"]).max()
    effect = np.abs(res["tmd"] - res["none"]).max()
    assert effect > 0.01
    assert gap < 0.02 * effect, (gap, effect)


def test_zero_inertance_tmdi_layout_equals_tmd_closed_loop(tmp_path):
    """A zero-inertance deck in the TMDI (inline) layout gives exactly the plain TMD's outputs."""
    values = dict(st.read_deck(REF / "TStC_TMD.dat").items())
    values.update(StC_T_Z=-28.9, StC_X_b=0.0, StC_Y_b=0.0)
    (tmp_path / "inline").mkdir(parents=True)
    deck = tmp_path / "inline" / "TStC_TMD_inline.dat"
    st.write_deck(st.new_deck(layout="inline", **values), deck)
    n1, y1 = _run_case("tower_tmd", tmp_path / "plain", tmax=20.0)
    n2, y2 = _run_case("tower_tmd", tmp_path / "inline", deck=deck, tmax=20.0)
    assert n1 == n2 and np.array_equal(y1, y2)
