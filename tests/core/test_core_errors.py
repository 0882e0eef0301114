"""Bad input never crashes the core: it raises StcError naming the field or the sample."""
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

import stc_tmdi as st

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GOOD = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=322.2, StC_X_K=399.04e3, StC_X_C=42.225e3,
            StC_X_b=322.2e3, StC_T_Z=-28.9)


@pytest.mark.parametrize("change, field, words", [
    (dict(StC_X_b=-1.0), "StC_X_b", "expected >= 0"),
    (dict(StC_X_M=0.0), "StC_X_M", "expected > 0"),
    (dict(StC_X_K=-5.0), "StC_X_K", "expected > 0"),
    (dict(StC_X_C=float("nan")), "StC_X_C", "not a finite number"),
    (dict(StC_DOF_MODE=4), "StC_DOF_MODE", "unknown DOF mode 4"),
    (dict(StC_CMODE=4), "StC_CMODE", "Simulink"),
    (dict(StC_CMODE=2), "StC_CMODE", "unknown control mode"),
    (dict(StC_CMODE=1, StC_SA_MODE=9), "StC_SA_MODE", "expected 1 to 5"),
    (dict(StC_CMODE=5, StC_CChan=[11]), "StC_CChan", "expected 0 to 10"),
    (dict(StC_DOF_MODE=5, StC_CMODE=5), "StC_CMODE", "needs StC_DOF_MODE 1, 2, 3 or 7"),
    (dict(StC_DOF_MODE=7, StC_CMODE=0), "StC_CMODE", "needs StC_CMODE 3 or 5"),
    (dict(StC_DOF_MODE=7, StC_CMODE=5, StC_CChan=[1], PrescribedForcesCoordSys=2),
     "PrescribedForcesCoordSys", "global"),
    (dict(StC_Z_PreLd="heavy"), "StC_Z_PreLd", "gravity"),
    (dict(StC_DOF_MODE=2, StC_Omni_M=0.0), "StC_Omni_M", "expected > 0"),
    (dict(StC_DOF_MODE=3, StC_Omni_M=5.0, StC_Y_K=1.0, StC_Z_K=0.0), "StC_Z_K", "expected > 0"),
    (dict(StC_X_PSP=-1.0, StC_X_NSP=1.0), "StC_X_PSP", "below the negative stop"),
    (dict(Use_F_TBL=True, F_TBL=np.zeros((1, 6))), "NKInpSt", "at least 2"),
])
def test_validation_rules_name_the_field(change, field, words):
    params = dict(GOOD, **change)
    with pytest.raises(st.StcError) as exc:
        st.validate_fields(params)
    assert exc.value.field == field
    assert words in str(exc.value)
    with pytest.raises(st.StcError):
        st.Model(params)


def test_validation_warnings():
    warnings = st.validate_fields(dict(GOOD, StC_CMODE=5, StC_CChan=[0, 2, 2]), n_points=3)
    assert any("no control force" in w for w in warnings)
    assert any("share control channel 2" in w for w in warnings)


@pytest.mark.parametrize("change", [
    dict(StC_DOF_MODE=2, StC_Omni_M=100.0, StC_Y_K=1e3),
    dict(StC_DOF_MODE=3, StC_Omni_M=100.0, StC_Y_K=1e3, StC_Z_K=1e3),
    dict(StC_DOF_MODE=5, L_X=2.0, B_X=1.0, area_X=0.5, area_ratio_X=1.0, rho_X=1000.0,
         L_Y=2.0, B_Y=1.0, area_Y=0.5, area_ratio_Y=1.0, rho_Y=1000.0),
    dict(StC_DOF_MODE=6, PrescribedForces=np.zeros((2, 7)) + [[0.0] * 7, [1.0] * 7]),
    dict(StC_DOF_MODE=7, StC_CMODE=5, StC_CChan=[1]),
    dict(StC_CMODE=1, StC_SA_MODE=4),
])
def test_every_mode_that_validates_has_its_equations(change):
    params = dict(GOOD, **change)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.StcWarning)  # inertance outside mode 1
        st.validate_fields(params)
        model = st.Model(params)
    d = model.deriv(np.zeros((1, 6)), st.Inputs(1))
    assert np.all(np.isfinite(d))


def test_prescribed_mode_without_its_series_is_refused_with_a_reason():
    with pytest.raises(st.StcError, match="needs its time series") as exc:
        st.Model(dict(GOOD, StC_DOF_MODE=6))
    assert exc.value.field == "PrescribedForcesFile"


def test_unknown_field_and_bad_types():
    with pytest.raises(st.StcError, match="unknown StC field 'StC_X_Mass'"):
        st.Model(dict(GOOD, StC_X_Mass=1.0))
    with pytest.raises(st.StcError, match="StC_X_M"):
        st.Model(dict(GOOD, StC_X_M="heavy"))
    with pytest.raises(st.StcError, match="n_points"):
        st.Model(GOOD, n_points=0)
    with pytest.raises(st.StcError, match="n_points"):
        st.Model(GOOD, n_points=99)
    with pytest.raises(st.StcError, match="gravity"):
        st.Model(GOOD, gravity=(0, 0))


def test_nan_inputs_raise_with_the_field_and_time():
    model = st.Model(GOOD)
    u = st.Inputs(1)
    u.acc_t = [np.nan, 0, 0]
    with pytest.raises(st.StcError, match="T TranslationAcc is not finite"):
        model.deriv(np.zeros((1, 6)), u)
    with pytest.raises(st.StcError, match="not finite"):
        model.output(np.zeros((1, 6)), u)
    x = np.zeros((1, 6))
    x[0, 1] = np.inf
    with pytest.raises(st.StcError, match="state"):
        model.deriv(x, st.Inputs(1))
    t = np.arange(10) * 0.1
    us = st.Inputs(1, n_times=10)
    us.acc_p = np.zeros((10, 1, 3))
    us.acc_p[4, 0, 0] = np.nan
    with pytest.raises(st.StcError, match=r"u.acc_p: sample 4 \(t = 0.4 s\)"):
        model.simulate(t, us)


def test_empty_and_mismatched_arrays():
    model = st.Model(GOOD)
    with pytest.raises(st.StcError, match="shape"):
        model.deriv(np.zeros((2, 6)), st.Inputs(1))
    with pytest.raises(st.StcError, match="shape"):
        model.deriv(np.zeros((0,)), st.Inputs(1))
    with pytest.raises(st.StcError, match="mesh points"):
        model.deriv(np.zeros((1, 6)), st.Inputs(2))
    with pytest.raises(st.StcError, match="at least two"):
        model.simulate(np.zeros(0), st.Inputs(1, n_times=1))
    with pytest.raises(st.StcError, match="samples"):
        model.simulate(np.arange(5) * 0.1, st.Inputs(1, n_times=4))
    with pytest.raises(st.StcError, match="uniform"):
        model.simulate(np.array([0, 0.1, 0.3]), st.Inputs(1, n_times=3))
    with pytest.raises(st.StcError, match="uniform"):
        model.simulate(np.array([0, -0.1, -0.2]), st.Inputs(1, n_times=3))
    with pytest.raises(st.StcError, match="method"):
        model.simulate(np.arange(3) * 0.1, st.Inputs(1, n_times=3), method="euler")
    with pytest.raises(st.StcError, match="interp_order"):
        model.simulate(np.arange(3) * 0.1, st.Inputs(1, n_times=3), interp_order=3)
    with pytest.raises(st.StcError, match="every"):
        model.simulate(np.arange(3) * 0.1, st.Inputs(1, n_times=3), every=0)
    with pytest.raises(st.StcError, match="odd"):
        model.simulate(np.arange(4) * 0.1, st.Inputs(1, n_times=4), samples_per_step=2)
    u = st.Inputs(1, n_times=3)
    with pytest.raises(st.StcError, match="does not fit"):
        u.acc_p = np.zeros((4, 1, 3))
    with pytest.raises(AttributeError, match="no field"):
        u.acc = 1.0


def test_generated_files_are_up_to_date_with_the_registry():
    out = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "regen.py"), "--check"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr


def test_generated_files_say_so_on_their_first_line():
    for path in ("csrc/include/stc_types.h", "csrc/include/stc_fields.h", "csrc/fortran/stc_tmdi_c_types.f90",
                 "stc_tmdi/_registry.py", "stc_tmdi/_version.py"):
        with open(os.path.join(ROOT, path)) as fh:
            first = fh.readline()
        assert "generated by tools/regen.py" in first and "make regen" in first, path


def test_spring_table_is_copied_and_its_length_checked():
    table = np.array([[0, 0, 0, 0, 0, 0], [1, 1e4, 1, 1e4, 1, 1e4], [2, 3e4, 2, 3e4, 2, 3e4]], float)
    p = dict(GOOD, StC_X_b=0.0, Use_F_TBL=True, F_TBL=table)
    model = st.Model(p, gravity=(0, 0, 0))
    u = st.Inputs(1)
    x = np.array([[0.5, 0, 0, 0, 0, 0]])
    before = model.deriv(x, u)[0, 1]
    table[1, 1] = 7e4  # the caller's array changes after the model was made: the model keeps its copy
    assert model.deriv(x, u)[0, 1] == before
    with pytest.raises(st.StcError, match="NKInpSt: 4 spring force stations, but F_TBL has 3 rows"):
        st.Model(dict(p, NKInpSt=4))


@pytest.mark.parametrize("change, words", [
    (dict(StC_DOF_MODE=2 ** 40), "range of a C int"),
    (dict(StC_CMODE=5, StC_CChan=[2 ** 32 + 3]), "range of a C int"),
    (dict(StC_Y_DOF="maybe"), "expected True or False"),
    (dict(StC_X_DOF=2), "expected True or False"),
])
def test_integers_and_flags_are_not_wrapped_or_guessed(change, words):
    with pytest.raises(st.StcError, match=words):
        st.Model(dict(GOOD, **change))


def test_flag_strings_read_as_decks_write_them():
    assert list(st.Model(dict(GOOD, StC_Y_DOF="False", StC_Z_DOF="F")).dof) == [True, False, False]


@pytest.mark.parametrize("call, words", [
    (lambda: st.Model(GOOD, gravity="xyz"), "gravity"),
    (lambda: st.Model(GOOD, ref_pos=[1, 2]), "ref_pos"),
    (lambda: st.Model(GOOD, ref_orient=[[np.nan] * 3] * 3), "ref_orient"),
    (lambda: st.Model(GOOD, n_points="a"), "n_points"),
    (lambda: st.Model(GOOD).deriv("a", st.Inputs(1)), "expected numbers"),
    (lambda: setattr(st.Inputs(1), "acc_p", "a"), "Inputs.acc_p"),
    (lambda: st.Inputs(1, n_times=3).at(99), r"Inputs.at\(99\)"),
    (lambda: st.Model(GOOD).simulate(np.arange(3.0), st.Inputs(1, n_times=3), samples_per_step="x"),
     "samples_per_step"),
    (lambda: st.Model(GOOD).update_states(0, 1, np.zeros((1, 6)), [], []), "input levels"),
])
def test_bad_python_arguments_raise_stc_error(call, words):
    with pytest.raises(st.StcError, match=words):
        call()


def test_nan_rotational_acceleration_is_caught_in_the_loads():
    u = st.Inputs(1)
    u.alpha_p = [np.nan, 0, 0]  # enters only the constraint reactions and moments
    with pytest.raises(st.StcError, match="P RotationAcc is not finite"):
        st.Model(GOOD).output(np.zeros((1, 6)), u)


def test_x_last_continues_a_run_whose_length_is_not_a_multiple_of_every():
    model = st.Model(GOOD, gravity=(0, 0, 0))
    t = np.arange(101) * 0.01
    u = st.Inputs(1, n_times=101)
    u.acc_p = np.sin(t)[:, None, None] * np.ones(3)
    whole = model.simulate(t, u, method="abm4")
    first = model.simulate(t[:51], _head(u, 51), method="abm4", every=7)
    assert first.t[-1] < t[50]  # the last kept record is not the last step ...
    rest = model.simulate(t[50:], _head(u, 51, 50), x0=first.x_last, method="abm4", resume=True)
    np.testing.assert_allclose(rest.x[-1], whole.x[-1], rtol=1e-12)  # ... yet x_last continues it


def _head(u, n, start=0):
    part = st.Inputs(u.n_points, n_times=n)
    for name, arr in u.series_arrays().items():
        setattr(part, name, arr[start:start + n])
    return part
