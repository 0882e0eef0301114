"""``Model``: one StC instance (a deck on ``n_points`` mesh points) running in the C core.

Per-step calls mirror OpenFAST's framework routines; ``simulate`` runs a whole prescribed history
in C.  All arrays are numpy float64 and go to C without copies when they already have the C
layout (C-contiguous, float64).

Threads: the C calls release the GIL, so every call gets its own work arrays (misc, the message
buffer, simulate's ABM4 history) and one Model may serve any number of threads, in parallel.  The
one piece shared on purpose, the ABM4 history of ``update_states`` and ``resume``, is read and
written under a lock.
"""

import math
import threading
import warnings

import numpy as np

from . import binding as core
from . import jacobian as _jacobian
from .. import _checks as checks
from .._core import ffi, lib
from .._registry import OUTPUT_FIELDS
from ..constants import GRAVITY
from ..errors import StcError, StcWarning, shown
from .inputs import Inputs
from .methods import method_code
from .series import input_series, num_kept
from .stability import stability_note
from .structs import MAX_POINTS, dtype

class Outputs:
    """Outputs of one evaluation or a history: numpy views into the C output records.

    force_p, moment_p, force_t, moment_t: loads on the structure at P and T, global (N, N-m);
    force_p_local, moment_p_local, force_t_local: the same in the local frame; inerter_force:
    per axis, local (N); inerter_rel_acc: xdd + xdd_P - xdd_T per axis (m/s^2); meas_disp,
    meas_vel: the mass motion relative to P (m, m/s).  Shapes (..., n_points, 3).
    """

    def __init__(self, records, t=None, x=None):
        self.records = records
        if t is not None:
            self.t = t
        if x is not None:
            self.x = x
        for name, cname in OUTPUT_FIELDS.items():
            setattr(self, name, records[cname])

    def __repr__(self):
        return f"<Outputs shape={self.records.shape}>"


class SimResult(Outputs):
    """Result of ``Model.simulate``: ``t`` (n_keep,), ``x`` (n_keep, n_points, 6), the outputs, and
    ``x_last`` (n_points, 6), the state at the last sample (kept or not) to continue from."""


class Model:
    """An StC instance in the C core.

    Parameters
    ----------
    params : dict or Deck
        Deck fields by name (``StC_X_M``, ``StC_X_b``, ...; current mode codes), or a Deck.
        For StC_DOF_MODE 6 a dict gives the series as ``PrescribedForces``: an (n, 7) array of
        time (s), FX, FY, FZ (N), MX, MY, MZ (N-m), or a list of one per mesh point (a Deck reads
        its PrescribedForcesFile).
    n_points : int
        Mesh points (1, or one per blade), at most ``STC_MAX_POINTS``.
    gravity : 3 floats
        Gravitational acceleration in the global frame (m/s^2).
    ref_pos, ref_orient : arrays (n_points, 3) and (n_points, 3, 3), optional
        Reference position (m) and orientation of each mesh point's component origin, for the node
        positions reported in ``ref_pos_p`` and ``ref_pos_t``.
    """

    def __init__(self, params, n_points=1, gravity=GRAVITY, ref_pos=None,
                 ref_orient=None):
        n_points = _whole(n_points, "n_points")
        if not 1 <= n_points <= MAX_POINTS:
            raise StcError(f"n_points = {n_points}; expected 1 to {MAX_POINTS}")
        self.n_points = n_points
        inp, self._keep = core.pack_input_file(params)
        init = np.zeros(1, dtype=dtype("InitInputType"))
        init[0]["NumMeshPts"] = n_points
        init[0]["Gravity"] = _vector(gravity, "gravity")
        init[0]["InitRefOrient"][:] = np.eye(3)
        if ref_pos is not None:
            init[0]["InitRefPos"][:n_points] = _array(ref_pos, (n_points, 3), "ref_pos")
        if ref_orient is not None:
            init[0]["InitRefOrient"][:n_points] = _array(ref_orient, (n_points, 3, 3), "ref_orient")
        # StC_DOF_MODE 6: the prescribed force series, kept alive with the deck's arrays
        counts, series = core.pack_prescribed_forces(params, n_points)
        init[0]["NumPrescribed"] = counts
        if series is not None:
            self._keep.append(series)
            init[0]["PrescribedForces"] = int(ffi.cast("uintptr_t", ffi.from_buffer(series)))
        self._inp = inp
        self.p = np.zeros(1, dtype=dtype("ParameterType"))
        self.x0 = np.zeros((n_points, 6))
        self.other = np.zeros(n_points, dtype=dtype("OtherStateType"))
        self.misc, _ = self._scratch()
        self._history = threading.Lock()  # guards self.other (the step counter and ABM4 history)
        self._advanced = 0  # how often update_states or simulate(resume=True) advanced self.other
        initout = np.zeros(1, dtype=dtype("InitOutputType"))
        msg = ffi.new("char[]", core.MSG_LEN)
        status = lib.StC_Init(core.ptr("StC_InputFile *", inp), core.ptr("StC_InitInputType *", init),
                              self._p, core.ptr("StC_ContinuousStateType *", self.x0),
                              core.ptr("StC_OtherStateType *", self.other),
                              core.ptr("StC_InitOutputType *", initout), msg)
        self.warnings = core.message(msg).splitlines() if status == lib.STC_WARNING else []
        core.check(status, msg)
        self.num_nodes = int(initout[0]["NumNodes"])
        self.ref_pos_p = initout[0]["RefPosP"][:n_points].copy()
        self.ref_pos_t = initout[0]["RefPosT"][:n_points].copy() if self.num_nodes == 2 else None

    def _scratch(self):
        """Work arrays of one call: misc (n_points) and a message buffer.  Per call, never shared,
        because the C call runs without the GIL (see the module's docstring)."""
        return np.zeros(self.n_points, dtype=dtype("MiscVarType")), ffi.new("char[]", core.MSG_LEN)

    @property
    def _p(self):
        return core.ptr("StC_ParameterType *", self.p)

    # -- parameters ---------------------------------------------------------------------------
    @property
    def is_tmdi(self):
        return self.num_nodes == 2

    def _param(self, name):
        return self.p[0][name].copy()

    mass = property(lambda self: self._param("M"), doc="mass per axis (kg)")
    inertance = property(lambda self: self._param("B"), doc="inertance per axis (kg)")
    stiffness = property(lambda self: self._param("K"), doc="stiffness per axis (N/m)")
    damping = property(lambda self: self._param("C"), doc="damping per axis (N s/m)")
    dof = property(lambda self: self._param("DOF").astype(bool), doc="enabled axes")
    t_offset = property(lambda self: self._param("T_offset"), doc="T relative to P, local (m)")

    # -- per-step routines --------------------------------------------------------------------
    def _states(self, x, name="x"):
        try:
            x = np.ascontiguousarray(x, dtype=np.float64)
        except (TypeError, ValueError, OverflowError):
            raise StcError(f"{name}: expected numbers, shape ({self.n_points}, 6)") from None
        if x.shape == (6,) and self.n_points == 1:
            x = x.reshape(1, 6)
        if x.shape != (self.n_points, 6):
            raise StcError(f"{name}: shape {x.shape}; expected ({self.n_points}, 6) "
                           "(x, xd, y, yd, z, zd per mesh point)")
        return x

    def _inputs(self, u):
        if not isinstance(u, Inputs) or u.n_times is not None:
            raise StcError("u: expected stc_tmdi.Inputs of one time level, "
                           f"got {type(u).__name__}" + ("" if not isinstance(u, Inputs) else " history"))
        if u.n_points != self.n_points:
            raise StcError(f"u: {u.n_points} mesh points; the model has {self.n_points}")
        return core.ptr("StC_InputType *", u.struct)

    def deriv(self, x, u, t=0.0):
        """dx/dt (n_points, 6) of Eqs. 19-22 at states x (n_points, 6) and inputs u (Inputs)."""
        t = _time(t, "t")
        x = self._states(x)
        dxdt = np.empty_like(x)
        misc, msg = self._scratch()
        status = lib.StC_CalcContStateDeriv(float(t), self._inputs(u), self._p,
                                            core.ptr("StC_ContinuousStateType *", x),
                                            core.ptr("StC_MiscVarType *", misc),
                                            core.ptr("StC_ContinuousStateType *", dxdt), msg)
        core.check(status, msg)
        self.misc = misc  # the terms of the last call, for inspection
        return dxdt

    def output(self, x, u, t=0.0):
        """Loads at P (Eq. 23) and T (Eq. 24) and the inerter force: an ``Outputs``."""
        t = _time(t, "t")
        x = self._states(x)
        y = np.zeros(self.n_points, dtype=dtype("OutputType"))
        misc, msg = self._scratch()
        status = lib.StC_CalcOutput(float(t), self._inputs(u), self._p,
                                    core.ptr("StC_ContinuousStateType *", x),
                                    core.ptr("StC_MiscVarType *", misc),
                                    core.ptr("StC_OutputType *", y), msg)
        core.check(status, msg)
        self.misc = misc
        return Outputs(y)

    def jacobian(self, x, u, t=0.0):
        """Analytic Jacobians at states x (n_points, 6), inputs u (Inputs) and time t (s): a
        ``Jacobian`` with dxdt_dx, dxdt_du, y_dx, y_du and the names of their rows and columns
        (DOF modes 1, 2 and 3; StcError for the others).  See ``stc_tmdi.core.jacobian``."""
        return _jacobian.evaluate(self, x, u, t)

    def update_states(self, t, dt, x, u_levels, u_times, method="rk4", interp_order=1, n=None):
        """Advance x (n_points, 6) in place from t to t + dt (s): step n of OpenFAST's UpdateStates.

        u_levels: list of one-level Inputs at u_times (s), interpolated at interp_order 1 or 2.
        n: the step counter.  The same n as the last call corrects that step (a glue code's
        correction pass: give x at t again), n + 1 is the next step, anything else raises
        StcError; the first call after construction or ``reset_history`` may take any n.
        None (default) is the next step after the last call (0 after a reset), so a caller
        that never corrects need not count.  ``self.other`` holds the step counter and the ABM4
        derivative history; a failed call leaves x and ``self.other`` unchanged.
        Threads: steps of one model take turns on that state (a lock); deriv, output and
        simulate of one model run side by side.
        """
        t, dt, interp_order = _time(t, "t"), _time(dt, "dt"), _whole(interp_order, "interp_order")
        if not isinstance(u_levels, (list, tuple)):
            raise StcError(f"u_levels: expected a list of 2 or 3 one-level Inputs, got {type(u_levels).__name__}")
        try:
            u_times = np.ascontiguousarray(u_times, dtype=np.float64).ravel()
        except (TypeError, ValueError, OverflowError):
            raise StcError(f"u_times: expected {len(u_levels)} times (s), got {shown(u_times)}") from None
        x = np.asarray(x)
        if x.dtype != np.float64 or not x.flags.c_contiguous or x.shape != (self.n_points, 6):
            raise StcError(f"x: expected a C-contiguous float64 array ({self.n_points}, 6) to update "
                           "in place")
        if not 2 <= len(u_levels) <= 3:
            raise StcError(f"u_levels: {len(u_levels)} input levels; expected 2 (linear) or 3 (quadratic)")
        levels = np.concatenate([self._level(u) for u in u_levels])
        times = np.ascontiguousarray(u_times, dtype=np.float64)
        if len(times) != len(u_levels):
            raise StcError(f"u_times: {len(times)} times for {len(u_levels)} input levels")
        misc, msg = self._scratch()
        # the step counter and the ABM4 history are the model's one shared state: one step at a time
        with self._history:
            if n is None:
                n = int(self.other[0]["n_step"]) + 1 if self.other[0]["n_hist"] else 0
            n = checks.whole("n", n, lo=-math.inf, hi=math.inf)
            if not -2 ** 31 <= n < 2 ** 31:
                raise StcError(f"n = {n}: the step counter is a C int")
            status = lib.StC_UpdateStates(float(t), n, float(dt),
                                          core.ptr("StC_InputType *", levels),
                                          core.ptr("double *", times), len(u_levels), int(interp_order),
                                          method_code(method), self._p,
                                          core.ptr("StC_ContinuousStateType *", x),
                                          core.ptr("StC_OtherStateType *", self.other),
                                          core.ptr("StC_MiscVarType *", misc), msg)
            self._advanced += status < lib.STC_SEVERE
        core.check(status, msg)
        self.misc = misc
        return x

    def _level(self, u):
        self._inputs(u)
        return u.struct

    def reset_history(self):
        """Forget the step counter and the ABM4 derivative history (after a change of step)."""
        with self._history:
            self.other[:] = 0
            self._advanced += 1

    # -- a whole history ----------------------------------------------------------------------
    def simulate(self, t, u, x0=None, method="rk4", interp_order=1, every=1, samples_per_step=1,
                 resume=False):
        """Run a prescribed input history in C.

        Parameters
        ----------
        t : array (n_times,)
            Uniform sample times (s).  With ``samples_per_step=2`` the step is 2 (t[1] - t[0]) and
            every RK4 stage time is a sample (n_times odd).
        u : Inputs with ``n_times`` samples
            Fields not given are zeros (identity for orientations).
        x0 : array (n_points, 6), optional
            Initial states; default the deck's.
        method : "rk4" or "abm4"
        interp_order : 1 (linear) or 2 (quadratic) input interpolation inside a step.
        every : int
            Keep every ``every``-th step (memory grows with the records kept).
        resume : bool
            Continue the step counter and ABM4 history of the previous call (a run in chunks:
            pass the previous result's ``x_last`` as x0 and t starting at its last time); False
            starts afresh.  A model is one StC instance with one trajectory (step counter and
            ABM4 history, ``self.other``): ``update_states`` and ``resume=True`` continue it and
            take turns on it; ``resume=False`` runs on a history of its own, side by side with
            any other call, and then becomes the trajectory, unless ``update_states`` or a
            continuation advanced it during the run.  So a caller stepping a model with
            ``update_states`` and ``n=None`` continues any fresh ``simulate`` finished in between
            (an explicit n raises instead): keep such runs on another Model.

        A run that starts afresh warns (``StcWarning``) when the step is past the method's
        stability limit on the deck's own modes (``stc_tmdi.core.stability``).

        Returns a ``SimResult``: t, x and the outputs of ``output`` with a leading record axis.
        """
        if not isinstance(resume, (bool, np.bool_)):
            raise StcError(f"resume must be True or False, got {shown(resume)}", field="resume")
        samples_per_step, every = _whole(samples_per_step, "samples_per_step"), _whole(every, "every")
        interp_order = _whole(interp_order, "interp_order")
        t, dt, series, _arrays = input_series(t, u, self.n_points)
        n_keep = num_kept(len(t), samples_per_step, every)
        code = method_code(method)
        if not resume:  # once per run: a run in chunks continues with resume=True
            note = stability_note(self, dt * samples_per_step, method)
            if note:
                warnings.warn(note, StcWarning, stacklevel=2)
        x0p = ffi.NULL
        if x0 is not None:
            x0 = self._states(x0, "x0")
            x0p = core.ptr("StC_ContinuousStateType *", x0)
        misc, msg = self._scratch()
        t_out, x_out, y_out, x_last = self._records(n_keep)

        def run(other):
            return lib.StC_Simulate(self._p, series, x0p, code, int(interp_order),
                                    int(samples_per_step), every, core.ptr("double *", t_out),
                                    core.ptr("StC_ContinuousStateType *", x_out),
                                    core.ptr("StC_OutputType *", y_out),
                                    core.ptr("StC_ContinuousStateType *", x_last),
                                    core.ptr("StC_OtherStateType *", other),
                                    core.ptr("StC_MiscVarType *", misc), msg)

        status = self._continue_trajectory(run) if resume else self._run_fresh(run)
        core.check(status, msg, "simulate: ")
        res = SimResult(y_out, t=t_out, x=x_out)
        res.x_last = x_last
        return res

    def _records(self, n_keep):
        """The arrays ``simulate`` fills: t (n_keep,), x (n_keep, n_points, 6), the output records
        (n_keep, n_points) and the last state (n_points, 6)."""
        # not zeroed: the core writes every field of every kept record or fails (stc_dispatch_outputs;
        # test_every_returned_array_is_written_by_the_core)
        return (np.empty(n_keep), np.empty((n_keep, self.n_points, 6)),
                np.empty((n_keep, self.n_points), dtype=dtype("OutputType")), np.empty((self.n_points, 6)))

    def _continue_trajectory(self, run):
        """``run(other)`` on a copy of the model's trajectory, which becomes the trajectory when the
        run succeeds.  Exclusive: update_states and other continuations wait, so no step is lost
        or taken twice."""
        with self._history:
            other = self.other.copy()
            status = run(other)
            if status < lib.STC_SEVERE:
                self.other = other
                self._advanced += 1
        return status

    def _run_fresh(self, run):
        """``run(other)`` on a history of its own, side by side with other calls.  Its end becomes
        the model's trajectory (for a later resume=True) unless the trajectory was advanced
        meanwhile (update_states in another thread), which it must not undo."""
        with self._history:
            start = self._advanced
        other = np.zeros_like(self.other)
        status = run(other)
        if status < lib.STC_SEVERE:
            with self._history:
                if self._advanced == start:
                    self.other = other
        return status

    def __repr__(self):
        kind = "TMDI" if self.is_tmdi else "TMD"
        return f"<stc_tmdi.Model {kind}, mode {int(self.p[0]['StC_DOF_MODE'])}, {self.n_points} point(s)>"


def _vector(v, name):
    return _array(v, (3,), name)


def _array(v, shape, name):
    """A finite float array of the given shape, or StcError naming the argument."""
    try:
        a = np.asarray(v, dtype=np.float64).reshape(shape)
    except (TypeError, ValueError, OverflowError):
        raise StcError(f"{name}: expected finite numbers of shape {shape}, got {shown(v)}") from None
    if not np.all(np.isfinite(a)):
        raise StcError(f"{name}: expected finite numbers, got {shown(v)}")
    return a


def _whole(v, name):
    """A whole number that fits the C int it is passed as (StcError otherwise, never wrapped)."""
    return checks.whole(name, v)


def _time(v, name):
    return checks.real(name, v)

