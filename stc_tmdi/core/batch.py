"""``simulate_many``: many devices (decks, parameter sets) through one input history in one C call
(StC_SimulateBatch), for parameter studies: tuning checks, device sweeps, seeds.

Passive DOF mode 1 decks of one mesh point under RK4 run together in the core, laid out so one
vectorised loop over devices takes each RK4 stage; any other set runs device by device in the same
call.  The GIL is released for the whole call; ``threads`` shares the devices out among C threads.
"""
from collections.abc import Iterable, Mapping

import numpy as np

from . import binding as core
from .. import _checks as checks
from .._core import ffi, lib
from .._registry import OUTPUT_FIELDS
from ..constants import GRAVITY
from ..errors import StcError
from .methods import method_code
from .model import Model, SimResult
from .series import input_series, num_kept
from .structs import dtype


class BatchResult(SimResult):
    """Result of ``simulate_many``: ``t`` (n_keep,), ``x`` (n_dev, n_keep, n_points, 6), the
    outputs of ``Model.output`` with leading device and record axes (force_p: (n_dev, n_keep,
    n_points, 3), ...; None with ``outputs=False``), and ``x_last`` (n_dev, n_points, 6)."""


def simulate_many(decks, t, u, x0=None, method="rk4", interp_order=1, every=1, samples_per_step=1,
                  threads=1, outputs=True, n_points=None, gravity=GRAVITY):
    """Run every deck on one prescribed input history, each from a fresh start.

    Parameters
    ----------
    decks : sequence of dicts, Decks or Models
        The devices (their parameters); all of the same number of mesh points.  Dicts and Decks
        become ``Model(deck, n_points=..., gravity=...)``.
    t, u : sample times (s) and Inputs history, as for ``Model.simulate``.
    x0 : array (n_dev, n_points, 6), optional
        Initial states; default each deck's.
    method : "rk4" or "abm4"; interp_order : 1 or 2; every, samples_per_step : as ``Model.simulate``.
    threads : int
        C threads to share the devices among (1: the calling thread).
    outputs : bool
        Compute the loads of every kept record (False: states only, faster).
    n_points : int, optional
        Mesh points of the decks given as dicts or Decks (default u.n_points).
    gravity : 3 floats (m/s^2, global), for the decks given as dicts or Decks.

    Returns a ``BatchResult`` (device axis first).  States equal ``Model.simulate``'s of each deck
    to rounding.
    """
    n_points = getattr(u, "n_points", 1) if n_points is None else n_points
    models = _models(decks, n_points, gravity)
    n_dev, n_pts = len(models), models[0].n_points
    samples_per_step, every = checks.whole("samples_per_step", samples_per_step), checks.whole("every", every)
    interp_order = checks.whole("interp_order", interp_order)
    threads = checks.whole("threads", threads, lo=1)
    code = method_code(method)
    t, _dt, series, _arrays = input_series(t, u, n_pts)
    n_keep = num_kept(len(t), samples_per_step, every, "simulate_many")
    params = np.concatenate([m.p for m in models])  # the models keep their tables alive
    x0p = ffi.NULL
    if x0 is not None:
        try:
            x0 = np.ascontiguousarray(x0, dtype=np.float64).reshape(n_dev, n_pts, 6)
        except (TypeError, ValueError, OverflowError):
            raise StcError(f"x0: expected numbers of shape ({n_dev}, {n_pts}, 6)", field="x0") from None
        x0p = core.ptr("StC_ContinuousStateType *", x0)
    t_out = np.empty(n_keep)
    x_out = np.empty((n_dev, n_keep, n_pts, 6))
    x_last = np.empty((n_dev, n_pts, 6))
    # not zeroed: the core writes every field of every kept record or fails (stc_dispatch_outputs;
    # test_every_returned_array_is_written_by_the_core)
    y_out = np.empty((n_dev, n_keep, n_pts), dtype=dtype("OutputType")) if outputs else None
    msg = ffi.new("char[]", core.MSG_LEN)
    status = lib.StC_SimulateBatch(n_dev, core.ptr("StC_ParameterType *", params), series, x0p, code,
                                   interp_order, samples_per_step, every, threads,
                                   core.ptr("double *", t_out),
                                   core.ptr("StC_ContinuousStateType *", x_out),
                                   core.ptr("StC_OutputType *", y_out) if outputs else ffi.NULL,
                                   core.ptr("StC_ContinuousStateType *", x_last), msg)
    core.check(status, msg, "simulate_many: ")
    return _result(t_out, x_out, y_out, x_last)


def _models(decks, n_points, gravity):
    """The devices as Models, all of one mesh (one input history drives them); StcError naming
    ``decks`` otherwise."""
    if isinstance(decks, (str, bytes, Mapping)) or not isinstance(decks, Iterable) or hasattr(decks, "fields"):
        raise StcError(f"decks: expected a sequence of dicts, Decks or Models, got {type(decks).__name__}",
                       field="decks")
    models = [d if isinstance(d, Model) else Model(d, n_points=n_points, gravity=gravity) for d in decks]
    if not models:
        raise StcError("decks: expected at least one deck", field="decks")
    if any(m.n_points != models[0].n_points for m in models):
        raise StcError("decks: every device needs the same number of mesh points (one input history)",
                       field="decks")
    return models


def _result(t_out, x_out, y_out, x_last):
    """The BatchResult of the filled arrays; without output records (y_out None) every output is
    None."""
    if y_out is not None:
        res = BatchResult(y_out, t=t_out, x=x_out)
    else:
        res = BatchResult.__new__(BatchResult)
        res.records, res.t, res.x = None, t_out, x_out
        for name in OUTPUT_FIELDS:
            setattr(res, name, None)
    res.x_last = x_last
    return res
