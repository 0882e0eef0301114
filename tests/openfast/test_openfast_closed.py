"""Closed loop: `openfast` built with stc_tmdi's StrucCtrl (the stc/ build of `make test-openfast`) against the
original OpenFAST's outputs stored in tests/openfast-ref (tests/support/openfast_cases.py made them; its README
says with which commit and compiler), and the TMDI inside OpenFAST.

Cases (tests/support/openfast_cases.py): the tower TMD of the case folder, a nacelle TMD, an omni-directional TMD, the
spring-force table, a substructure StC with a Z DOF and the gravity pre-load, blade TMDs on flexible blades and
the blade prescribed forces; 60 s at 0.01 s.  Every output channel agrees to 1e-9 of its largest value (measured:
they are bit-identical), except the glue code's ConvError, the residual of its input-output solve, a round-off
quantity (1e-12 of the first step's): it agrees to 1e-12 absolute.
"""
from pathlib import Path

import numpy as np
import pytest

import stc_tmdi as st
from tests.support.openfast_cases import CASES, build_case
from tests.support.openfast_helpers import REF, WORK, read_out, run

pytestmark = pytest.mark.openfast

ROOT = Path(__file__).resolve().parents[2]
OPENFAST = WORK / "stc" / "glue-codes" / "openfast" / "openfast"
RTOL = 1e-9


TMDI_CHANNELS = [f"TStC1_{s}" for s in ("FxiT", "FyiT", "FziT", "FxlT", "FylT", "FzlT", "XFIn", "YFIn", "ZFIn")]


def _run_case(name, folder, deck=None, tmax=60.0, gravity=None):
    fst = build_case(name, folder, deck=deck, tmax=tmax, extra_channels=TMDI_CHANNELS if deck else (),
                     gravity=gravity)
    rc, log = run(OPENFAST, [fst.name], folder)
    assert rc == 0, log[-3000:]
    return read_out(Path(folder) / f"{name}.out")


@pytest.mark.parametrize("name", list(CASES))
def test_matches_original_openfast(name, tmp_path):
    names_ref, ref = read_out(REF / f"{name}.out")
    names, ours = _run_case(name, tmp_path)
    assert names == names_ref
    assert ours.shape == ref.shape
    conv = names.index("ConvError")
    assert np.abs(ours[:, conv] - ref[:, conv]).max() <= 1e-12
    ours, ref = np.delete(ours, conv, axis=1), np.delete(ref, conv, axis=1)
    names = names[:conv] + names[conv + 1:]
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


def test_tmdi_with_a_motionless_terminal_is_a_tmd_of_mass_m_plus_b(tmp_path):
    """With T on a point that does not move (the fixed tower base of this case), the inerter force is b times
    the mass's absolute acceleration along its axis, so along that axis the TMDI is a TMD of mass m + b,
    except for gravity and the rotational terms, which act on m only; the load at T goes into the fixed base.
    (T at P would not do: the inerter then acts on the motion relative to P only, a one-point inerter that the
    tower's motion does not drive.)  A fore-aft device only: a TMD's mass is also carried rigidly along the
    other axes, which the inerter is not.  With gravity off, the fore-aft tower-top motions of the two differ
    by far less than either differs from the tower without StC; with gravity on, by more (b g times the tower
    top's tilt enters the TMD only)."""
    m, b = 322.2, 322200.0
    base = -129.386   # from P at the tower top down to the tower base
    fa = dict(StC_Y_DOF=False, StC_Y_b=0.0)
    tmdi = _tmdi_deck(tmp_path / "tmdi", StC_T_Z=base, **fa)
    tmd = _tmdi_deck(tmp_path / "tmd", StC_X_b=0.0, StC_X_M=m + b, StC_T_Z=0.0, **fa)
    none = _tmdi_deck(tmp_path / "none", StC_X_DOF=False, StC_Y_DOF=False, StC_X_b=0.0, StC_Y_b=0.0)
    res = {}
    for g in (0.0, 9.80665):
        for key, deck in (("tmdi", tmdi), ("tmd", tmd), ("none", none)):
            names, y = _run_case("tower_tmd", tmp_path / f"{key}{g}", deck=deck, gravity=g)
            res[key, g] = y[:, names.index("TTDspFA")]
            if key == "tmdi":   # the inerter's reaction goes to the motionless base, through T
                assert np.abs(y[:, names.index("TStC1_FxiT")]).max() > 10.0
    gap = {g: np.abs(res["tmdi", g] - res["tmd", g]).max() for g in (0.0, 9.80665)}
    effect = np.abs(res["tmd", 0.0] - res["none", 0.0]).max()
    assert effect > 0.1
    assert gap[0.0] < 0.01 * effect, (gap, effect)
    assert gap[9.80665] > 3 * gap[0.0], gap


def test_zero_inertance_tmdi_layout_equals_tmd_closed_loop(tmp_path):
    """A zero-inertance deck in the TMDI (inline) layout gives exactly the plain TMD's outputs."""
    values = dict(st.read_deck(REF / "TStC_TMD.dat").items())
    values.update(StC_T_Z=-28.9, StC_X_b=0.0, StC_Y_b=0.0)
    (tmp_path / "inline").mkdir(parents=True)
    deck = tmp_path / "inline" / "TStC_TMD_inline.dat"
    st.write_deck(st.new_deck(layout="inline", **values), deck)
    n1, y1 = _run_case("tower_tmd", tmp_path / "plain", deck=REF / "TStC_TMD.dat", tmax=20.0)
    n2, y2 = _run_case("tower_tmd", tmp_path / "inline", deck=deck, tmax=20.0)
    assert n1 == n2 and np.array_equal(y1, y2)
    assert not np.any(y1[:, n1.index("TStC1_FxiT")])   # one node: nothing at T
