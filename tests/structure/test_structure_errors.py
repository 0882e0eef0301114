"""Bad arguments to st.couple, st.ModalStructure, st.simulate_many and st.sweep raise StcError
naming the argument (never a bare ValueError, TypeError or AttributeError from numpy or Python)."""
import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi.errors import StcError

TMDI = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=322.2, StC_Y_M=322.2,
            StC_X_K=399.04e3, StC_Y_K=399.04e3, StC_X_C=42.225e3, StC_Y_C=42.225e3,
            StC_X_b=322.2e3, StC_Y_b=322.2e3, StC_T_Z=-28.9)


def _refused(call, field, *words):
    with pytest.raises(StcError) as err:
        call()
    assert type(err.value) is StcError
    assert err.value.field == field
    msg = str(err.value)
    assert msg.startswith(field) or field in msg
    for w in words:
        assert w in msg, msg
    return msg


@pytest.fixture(scope="module")
def coupled():
    s = st.ModalStructure([0.3, 0.32], 0.01, [4e5, 4e5], ["x", "y"], {"top": [1.0, 1.0], "mid": [0.6, 0.6]},
                          heights={"top": 150.0, "mid": 121.1})
    return s, st.Model(TMDI), np.arange(0, 1, 0.01)


@pytest.mark.parametrize("q0", [[1, 2, 3], "ab", np.zeros((2, 3)), np.full((2, 2), np.nan),
                                [[0, np.inf], [0, 0]]])
def test_couple_refuses_a_bad_q0(coupled, q0):
    s, m, t = coupled
    _refused(lambda: st.couple(s, m, t, terminal="mid", q0=q0), "q0", "q0:")


@pytest.mark.parametrize("x0", [[1, 2], "abcdef", np.zeros((2, 6)), [np.nan] * 6, [0, 0, np.inf, 0, 0, 0]])
def test_couple_refuses_a_bad_x0(coupled, x0):
    s, m, t = coupled
    _refused(lambda: st.couple(s, m, t, terminal="mid", x0=x0), "x0", "x0:")


@pytest.mark.parametrize("t", ["abc", ["a", "b"], [0.0, 0.1, np.inf]])
def test_couple_refuses_bad_times(coupled, t):
    s, m, _ = coupled
    _refused(lambda: st.couple(s, m, t, terminal="mid"), "t", "t:")


@pytest.mark.parametrize("loads", ["abc", [["a", "b"]], object()])
def test_couple_refuses_loads_that_are_not_numbers(coupled, loads):
    s, m, t = coupled
    _refused(lambda: st.couple(s, m, t, terminal="mid", loads=loads), "loads", "loads:")


def test_couple_refuses_a_deck_for_the_model(coupled):
    s, _, t = coupled
    _refused(lambda: st.couple(s, TMDI, t, terminal="mid"), "model", "Model", "dict")
    _refused(lambda: st.structure.couple.linear_system(s, TMDI, terminal="mid"), "model", "Model")


@pytest.mark.parametrize("structure", [None, {"top": [1.0]}])
def test_couple_refuses_what_is_not_a_modal_structure(coupled, structure):
    _, m, t = coupled
    _refused(lambda: st.couple(structure, m, t, terminal="mid"), "structure", "ModalStructure")


@pytest.mark.parametrize("direction", [[[1, 0]], [[1, 0, 0, 0]], [[1, 0, 0], [0, 1, 0]], 5, ["x", "y"],
                                       [[np.nan, 0, 0]], [["x", 1, 0]]])
def test_modal_structure_refuses_directions_of_the_wrong_shape_or_kind(direction):
    _refused(lambda: st.ModalStructure([0.3], 0.01, [1.0], direction, {"top": [1.0]}), "direction",
             "direction:")


def test_modal_structure_refuses_a_zero_direction():
    msg = _refused(lambda: st.ModalStructure([0.3, 0.4], 0.01, [1.0, 1.0], [[1, 0, 0], [0, 0, 0]],
                                             {"top": [1.0, 1.0]}), "direction", "zero")
    assert "mode 2" in msg


def test_modal_structure_directions_still_accepted():
    s = st.ModalStructure([0.3, 0.4], 0.01, [1.0, 1.0], "y", {"top": [1.0, 1.0]})
    assert np.array_equal(s.direction, [[0, 1, 0], [0, 1, 0]])
    s = st.ModalStructure([0.3], 0.01, [1.0], [3.0, 4.0, 0.0], {"top": [1.0]})
    assert np.allclose(s.direction, [[0.6, 0.8, 0.0]])


def _history(n=21):
    t = np.arange(n) * 5e-3
    u = st.Inputs(1, n_times=n)
    return t, u


@pytest.mark.parametrize("decks", [None, 5, "abc", TMDI])
def test_simulate_many_refuses_decks_that_are_not_a_sequence(decks):
    t, u = _history()
    _refused(lambda: st.simulate_many(decks, t, u), "decks", "decks:")


def test_simulate_many_names_itself_for_every_and_samples_per_step():
    t, u = _history()
    with pytest.raises(StcError, match=r"^simulate_many: .*every"):
        st.simulate_many([TMDI], t, u, every=0)
    t, u = _history(20)
    with pytest.raises(StcError, match=r"^simulate_many: .*samples"):
        st.simulate_many([TMDI], t, u, samples_per_step=2)


@pytest.mark.parametrize("devices", [None, 3, "mu", {"mu": 1e-3, "nu": 1.0, "xi": 0.1}, [None], [3]])
def test_sweep_refuses_devices_that_are_not_a_list_of_dicts(devices, tmp_path):
    _refused(lambda: st.sweep(devices, elastodyn=str(tmp_path / "none.dat"), workers=0, progress=False),
             "devices", "devices:")
