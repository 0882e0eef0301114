"""Non-finite numbers: every NaN or Inf input, state or parameter that reaches a computation is an
StcError naming its field, in every DOF mode and through every entry point, whichever branch it
would have taken (a comparison with NaN is false, so a branch can hide it)."""
import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi._registry import TYPES
from stc_tmdi.core.inputs import FIELDS

TMD = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_Z_DOF=False, StC_X_M=322.2,
           StC_Y_M=250.0, StC_X_K=3.99e3, StC_Y_K=3.1e3, StC_X_C=42.0, StC_Y_C=30.0, StC_X_PSP=0.6,
           StC_X_NSP=-0.7, StC_Y_PSP=0.8, StC_Y_NSP=-0.5, StC_X_KS=1.5e4, StC_Y_KS=1.2e4)
OMNI = dict(StC_Omni_M=2.0e4, StC_X_K=2.8e4, StC_Y_K=3.1e4, StC_Z_K=2.5e4, StC_X_C=2.8e3,
            StC_Y_C=3.0e3, StC_Z_C=2.6e3)
TLCD = dict(StC_DOF_MODE=5, L_X=7.9325, B_X=6.5929, area_X=2.0217, area_ratio_X=0.913,
            headLossCoeff_X=2.5265, rho_X=1000.0, L_Y=3.5767, B_Y=2.1788, area_Y=1.2252,
            area_ratio_Y=2.7232, headLossCoeff_Y=0.6433, rho_Y=1000.0)
SERIES = np.array([[0.0, 1, 2, 3, 4, 5, 6], [1.0, 2, 3, 4, 5, 6, 7]])
DECKS = {
    "none": dict(StC_DOF_MODE=0),
    "tmd": TMD,                                   # z locked
    "tmdi": dict(TMD, StC_X_b=3e4, StC_T_Z=-20.0),
    "semi": dict(TMD, StC_CMODE=1, StC_SA_MODE=1, StC_X_C_HIGH=90.0, StC_X_C_LOW=10.0,
                 StC_Y_C_HIGH=80.0, StC_Y_C_LOW=20.0),
    "active": dict(TMD, StC_CMODE=3),
    "omni-xy": dict(OMNI, StC_DOF_MODE=2),
    "omni-xyz": dict(OMNI, StC_DOF_MODE=3),
    "tlcd": TLCD,
    "prescribed": dict(StC_DOF_MODE=6, PrescribedForces=SERIES),
    "external": dict(StC_DOF_MODE=7, StC_CMODE=3, PrescribedForcesCoordSys=1),
}
NODE_P = [n for n, f in FIELDS.items() if f[0] == "P"]
NODE_T = [n for n, f in FIELDS.items() if f[0] == "T"]
COMMANDS = [n for n, f in FIELDS.items() if f[0] is None]


def read_inputs(deck):
    """The inputs a deck's model reads: P always, T's acceleration with an inerter (the terminal's
    acceleration is all the inerter reads of T: docs/stc-notes.md), commands when controlled."""
    names = list(NODE_P)
    if deck == "tmdi":
        names += ["acc_t"]
    if deck in ("active", "external"):
        names += COMMANDS
    return names


def field_text(name):
    node, cname = FIELDS[name][:2]
    return f"{node} {cname}" if node else cname


JACOBIAN_MODES = (1, 2, 3)                        # the DOF modes with analytic Jacobians


def calls(model, x, u):
    """The entry points that read one input level and the states, each as a thunk: the Jacobians
    (both tables, StC_JacobianPInput first) where the model's mode has them."""
    out = {
        "deriv": lambda: model.deriv(x, u),
        "output": lambda: model.output(x, u),
        "update_states rk4": lambda: model.update_states(0.0, 0.01, x.copy(), [st.Inputs(1), u],
                                                         [0.0, 0.01]),
        "update_states abm4": lambda: model.update_states(0.0, 0.01, x.copy(), [u, st.Inputs(1)],
                                                          [0.0, 0.01], method="abm4"),
    }
    if int(model.p[0]["StC_DOF_MODE"]) in JACOBIAN_MODES:
        out["jacobian"] = lambda: model.jacobian(x, u)
    return out


def test_the_jacobians_are_among_the_entry_points_checked():
    jacobian_decks = [d for d in DECKS if "jacobian" in calls(st.Model(DECKS[d]), np.zeros((1, 6)), st.Inputs(1))]
    assert jacobian_decks == ["tmd", "tmdi", "semi", "active", "omni-xy", "omni-xyz"]


@pytest.mark.parametrize("deck, name", [(d, n) for d in DECKS for n in read_inputs(d)])
def test_a_non_finite_input_is_named_by_every_entry_point(deck, name):
    model = st.Model(DECKS[deck])
    for value in (np.nan, np.inf, -np.inf):
        u = st.Inputs(1)
        arr = getattr(u, name).copy()
        arr.flat[1] = value  # a component a branch could hide (velocity sign, off-diagonal of R)
        setattr(u, name, arr)
        for what, call in calls(model, np.zeros((1, 6)), u).items():
            with pytest.raises(st.StcError, match=f"mesh point 1: {field_text(name)} is not finite"):
                call()
                pytest.fail(f"{what} accepted {value} in {name}")


def test_the_two_reported_cases_semi_active_velocity_and_mode_7_orientation():
    """A NaN P velocity took one ground-hook branch and gave a finite, different damping; an Inf
    orientation in mode 7 gave Inf/NaN local loads with status OK."""
    u = st.Inputs(1)
    u.vel_p = [[np.nan, 0.0, 0.0]]
    with pytest.raises(st.StcError, match="P TranslationVel is not finite"):
        st.Model(DECKS["semi"]).deriv(np.array([[0.1, 0.2, 0, 0, 0, 0]]), u)
    u = st.Inputs(1)
    u.orient_p = [[[1.0, np.inf, 0], [0, 1, 0], [0, 0, 1]]]
    u.cmd_force = [[1.0, 2.0, 3.0]]
    with pytest.raises(st.StcError, match="P Orientation is not finite"):
        st.Model(DECKS["external"]).output(np.zeros((1, 6)), u)


def test_inputs_a_model_never_reads_are_not_checked():
    """Node T of a TMD and the commands of a passive model: NaN there changes nothing."""
    x = np.array([[0.1, 0.2, -0.1, 0.0, 0.0, 0.0]])
    model = st.Model(DECKS["tmd"])
    clean = st.Inputs(1)
    clean.acc_p = [[0.3, -0.2, 0.1]]
    u = st.Inputs(1)
    u.acc_p = clean.acc_p
    u.acc_t = [[np.nan] * 3]
    u.cmd_force = [[np.nan] * 3]
    np.testing.assert_array_equal(model.deriv(x, u), model.deriv(x, clean))


@pytest.mark.parametrize("name", [n for n in NODE_T if n != "acc_t"])
def test_a_tmdi_reads_only_the_acceleration_of_node_t(name):
    """T's position, orientation, velocities and rotational acceleration enter no equation of a
    TMDI (its inerter force is b times the relative acceleration, Eq. 24, with T's acceleration
    taken into P's frame), so NaN or Inf there leaves every entry point's result unchanged."""
    model = st.Model(DECKS["tmdi"])
    x = np.array([[0.1, 0.2, -0.1, 0.3, 0.0, 0.0]])
    clean = st.Inputs(1)
    clean.acc_p = [[0.3, -0.2, 0.1]]
    clean.acc_t = [[0.1, 0.05, -0.02]]
    clean.omega_p = [[0.01, -0.02, 0.03]]
    for value in (np.nan, np.inf):
        u = st.Inputs(1)
        u.acc_p, u.acc_t, u.omega_p = clean.acc_p, clean.acc_t, clean.omega_p
        arr = getattr(u, name).copy()
        arr[...] = value
        setattr(u, name, arr)
        np.testing.assert_array_equal(model.deriv(x, u), model.deriv(x, clean))
        got, want = model.output(x, u), model.output(x, clean)
        for field in ("force_p", "force_t", "moment_p", "inerter_force"):
            np.testing.assert_array_equal(getattr(got, field), getattr(want, field))
        for method in ("rk4", "abm4"):  # a fresh model each: a step counter of its own
            step = [st.Model(DECKS["tmdi"]).update_states(0.0, 0.01, x.copy(), [v, v], [0.0, 0.01],
                                                          method=method) for v in (u, clean)]
            np.testing.assert_array_equal(step[0], step[1])


@pytest.mark.parametrize("deck", DECKS)
@pytest.mark.parametrize("k", range(6))
def test_a_non_finite_state_is_named_even_where_no_equation_uses_it(deck, k):
    """Locked axes, mode 0, 6 and 7 (no states), the TLCD's z: a NaN state would pass through
    unchanged into the states and the measured motion."""
    model = st.Model(DECKS[deck])
    x = np.zeros((1, 6))
    x[0, k] = np.nan
    words = f"mesh point 1: state StC_x {k + 1} is not finite"
    for what, call in calls(model, x, st.Inputs(1)).items():
        with pytest.raises(st.StcError, match=words):
            call()
            pytest.fail(f"{what} accepted a NaN state {k + 1}")
    t = np.arange(5) * 0.01
    with pytest.raises(st.StcError, match=r"StC_Simulate: x0 \(t = 0 s\), " + words):
        model.simulate(t, st.Inputs(1, n_times=5), x0=x)


# the registry's real parameters held in the struct (the tables, ':' rows, are pointers)
PARAMETER_REALS = [(name, dims) for name, ftype, dims, *_ in TYPES["ParameterType"]
                   if ftype in ("ReKi", "R8Ki", "DbKi") and ":" not in dims]


def _component(name, dims, flat):
    if not dims or int(np.prod(dims)) == 1:
        return name
    if len(dims) == 1:
        return f"{name} {flat + 1}"
    return f"{name} {flat // dims[1] + 1} {flat % dims[1] + 1}"


@pytest.mark.parametrize("deck", DECKS)
def test_a_parameter_made_non_finite_after_init_is_named(deck):
    base = st.Model(DECKS[deck])
    assert PARAMETER_REALS and all(np.all(np.isfinite(base.p[0][n])) for n, _ in PARAMETER_REALS)
    for name, dims in PARAMETER_REALS:
        model = st.Model(DECKS[deck])
        values = model.p[0][name]
        flat = int(np.size(values)) - 1  # the last component
        if np.ndim(values):
            values.flat[flat] = np.nan
        else:
            model.p[0][name] = np.nan
        words = f"parameter {_component(name, dims, flat)} is not finite"
        for call in calls(model, np.zeros((1, 6)), st.Inputs(1)).values():
            with pytest.raises(st.StcError, match=words):
                call()
        with pytest.raises(st.StcError, match=words):
            model.simulate(np.arange(3) * 0.01, st.Inputs(1, n_times=3))


def test_a_spring_table_made_non_finite_after_init_is_named():
    table = np.array([[-1.0, -1e3, -1, -1e3, -1, -1e3], [0, 0, 0, 0, 0, 0], [1, 1e3, 1, 1e3, 1, 1e3]])
    model = st.Model(dict(TMD, Use_F_TBL=True, F_TBL=table))
    model._keep[0][1, 3] = np.nan  # the model's own copy, which the core reads
    with pytest.raises(st.StcError, match="parameter F_TBL row 2 column 4 is not finite"):
        model.deriv(np.zeros((1, 6)), st.Inputs(1))


def test_a_non_finite_abm4_history_is_named():
    model = st.Model(DECKS["tmd"])
    model.other[0]["n_hist"] = 3
    model.other[0]["xdot_hist"][2, 3] = np.inf
    with pytest.raises(st.StcError, match="mesh point 1: other state xdot_hist 3 4 is not finite"):
        model.update_states(0.0, 0.01, np.zeros((1, 6)), [st.Inputs(1)] * 2, [0.0, 0.01],
                            method="abm4")
    with pytest.raises(st.StcError, match="other state xdot_hist 3 4"):
        model.simulate(np.arange(3) * 0.01, st.Inputs(1, n_times=3), method="abm4", resume=True)
    model.other[0]["n_hist"] = 2  # level 3 is not read (no longer part of the history)
    model.update_states(0.0, 0.01, np.zeros((1, 6)), [st.Inputs(1)] * 2, [0.0, 0.01], method="abm4")


def test_an_overflow_inside_the_equations_is_reported_as_one():
    x = np.array([[1e306, 1e306, 0, 0, 0, 0]])  # k x and c v overflow
    with pytest.raises(st.StcError, match="not finite .an intermediate result overflowed"):
        st.Model(DECKS["tmd"]).output(x, st.Inputs(1))
