"""The input history of a run, as the C core reads it (StC_InputSeriesType), and its record count:
shared by ``Model.simulate`` and ``simulate_many``."""
import numpy as np

from . import binding as core
from .._core import ffi, lib
from ..errors import StcError
from .inputs import Inputs


def input_series(t, u, n_points):
    """(t, dt, StC_InputSeriesType, arrays) of a run's sample times and Inputs history, checked
    (uniform increasing times, finite samples); the arrays must outlive the series."""
    try:
        t = np.ascontiguousarray(t, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise StcError("t: expected an array of sample times (s)") from None
    if t.ndim != 1 or len(t) < 2:
        raise StcError(f"t: expected at least two sample times, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise StcError(f"t: sample {int(np.argmin(np.isfinite(t)))} is not finite")
    dt = (t[-1] - t[0]) / (len(t) - 1)
    steps = np.diff(t)
    bad = np.nonzero(np.abs(steps - dt) > 1e-6 * max(abs(dt), 1e-300) + 1e-12 * np.abs(t[1:]))[0]
    if not dt > 0 or len(bad):
        k = int(bad[0]) + 1 if len(bad) else 1
        raise StcError(f"t: samples must be uniform and increasing; t[{k}] - t[{k - 1}] = "
                       f"{t[k] - t[k - 1]:.9g} s, expected {dt:.9g} s")
    if not isinstance(u, Inputs) or u.n_times is None:
        raise StcError("u: expected stc_tmdi.Inputs(n_points, n_times=len(t))")
    if u.n_points != n_points or u.n_times != len(t):
        raise StcError(f"u: {u.n_times} samples of {u.n_points} mesh points; expected {len(t)} "
                       f"samples of {n_points}")
    arrays = u.series_arrays()
    for name, arr in arrays.items():
        if not np.all(np.isfinite(arr)):
            k = int(np.nonzero((~np.isfinite(arr.reshape(len(t), -1))).any(axis=1))[0][0])
            raise StcError(f"u.{name}: sample {k} (t = {t[k]:.9g} s) is not finite")
    series = ffi.new("StC_InputSeriesType *")
    series.n_times = len(t)
    series.t0 = float(t[0])
    series.dt = float(dt)
    for name, arr in arrays.items():
        setattr(series, name, core.ptr("double *", arr))
    return t, dt, series, arrays


def num_kept(n_times, samples_per_step, every):
    """The records a run keeps (StC_NumKept), StcError when the arguments do not fit."""
    n_keep, keep_msg = ffi.new("int *"), ffi.new("char[]", core.MSG_LEN)
    core.check(lib.StC_NumKept(n_times, int(samples_per_step), int(every), n_keep, keep_msg), keep_msg,
               "simulate: ")
    return n_keep[0]
