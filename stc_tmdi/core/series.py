"""The input history of a run, as the C core reads it (StC_InputSeriesType), and its record count:
the one check of both for ``Model.simulate`` and ``simulate_many``.

On good input the checks read each array once and make no temporary of its size, so they cost
little beside the run (a 1e6-sample history is 56 MB): a bulk test first, and only when it fails
the element-wise search, which names the first bad sample and decides.  The bulk tests never
accept what the search would refuse (see each)."""
import numpy as np

from . import binding as core
from .._core import ffi, lib
from ..errors import StcError
from .inputs import Inputs

STEP_RTOL = 1e-6    # a step may differ from the mean step by this much of it ...
STEP_TTOL = 1e-12   # ... plus this much of the sample time (rounding of late times)
STEP_BLOCK = 1 << 15  # steps of t taken at a time by the bulk test (256 kB of scratch)


def input_series(t, u, n_points):
    """(t, dt, StC_InputSeriesType, arrays) of a run's sample times and Inputs history, checked
    (uniform increasing times, finite samples); the arrays must outlive the series."""
    t, dt = sample_times(t)
    if not isinstance(u, Inputs) or u.n_times is None:
        raise StcError("u: expected stc_tmdi.Inputs(n_points, n_times=len(t))")
    if u.n_points != n_points or u.n_times != len(t):
        raise StcError(f"u: {u.n_times} samples of {u.n_points} mesh points; expected {len(t)} "
                       f"samples of {n_points}")
    arrays = u.series_arrays()  # C-contiguous float64 already (Inputs): passed without a copy
    for name, arr in arrays.items():
        if not all_finite(arr):
            k = int(np.nonzero((~np.isfinite(arr.reshape(len(t), -1))).any(axis=1))[0][0])
            raise StcError(f"u.{name}: sample {k} (t = {t[k]:.9g} s) is not finite")
    series = ffi.new("StC_InputSeriesType *")
    series.n_times = len(t)
    series.t0 = float(t[0])
    series.dt = float(dt)
    for name, arr in arrays.items():
        setattr(series, name, core.ptr("double *", arr))
    return t, dt, series, arrays


def all_finite(a):
    """Whether every element of a is finite.  A sum is finite only when every term is (a NaN or an
    Inf carries through it); only when it is not, or overflowed, the element-wise test decides."""
    with np.errstate(over="ignore", invalid="ignore"):
        if np.isfinite(np.add.reduce(a, axis=None)):
            return True
    return bool(np.all(np.isfinite(a)))


def sample_times(t):
    """(t as C-contiguous float64, its mean step dt) when the samples are finite, uniform and
    increasing; StcError naming the first sample or step that is not."""
    try:
        t = np.ascontiguousarray(t, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise StcError("t: expected an array of sample times (s)") from None
    if t.ndim != 1 or len(t) < 2:
        raise StcError(f"t: expected at least two sample times, got shape {t.shape}")
    dt = (t[-1] - t[0]) / (len(t) - 1)
    if not _even_steps(t, dt):
        _name_bad_sample(t, dt)
    return t, dt


def _even_steps(t, dt):
    """True only when every sample is finite and every step within STEP_RTOL dt of dt.

    Bulk: the shortest and longest step.  Rounding is monotonic, so no step is further from dt
    than they are, and a NaN or Inf sample makes one of them NaN or Inf when t[0] is finite.
    Accepting them only within STEP_RTOL dt, the smaller part of the tolerance, never accepts what
    _name_bad_sample refuses."""
    if not (np.isfinite(t[0]) and np.isfinite(dt) and dt > 0):
        return False
    lo, hi = _step_range(t)
    tol = STEP_RTOL * dt
    return bool(np.isfinite(lo) and np.isfinite(hi) and hi - dt <= tol and dt - lo <= tol)


def _step_range(t):
    """(shortest, longest) step of t, NaN when any step is NaN: STEP_BLOCK steps at a time into a
    scratch array that stays in cache, rather than all steps into a temporary of t's size."""
    scratch = np.empty(min(STEP_BLOCK, len(t) - 1))
    lo, hi = np.inf, -np.inf
    with np.errstate(over="ignore", invalid="ignore"):
        for i in range(0, len(t) - 1, STEP_BLOCK):
            j = min(i + STEP_BLOCK, len(t) - 1)
            steps = np.subtract(t[i + 1:j + 1], t[i:j], out=scratch[:j - i])
            # np.minimum, not min: a NaN must carry through (min(x, nan) is x)
            lo = np.minimum(lo, np.minimum.reduce(steps))
            hi = np.maximum(hi, np.maximum.reduce(steps))
    return lo, hi


def _name_bad_sample(t, dt):
    """StcError for the first sample that is not finite, or the first step off the mean dt by more
    than STEP_RTOL |dt| + STEP_TTOL |t|; returns when there is none."""
    if not np.all(np.isfinite(t)):
        raise StcError(f"t: sample {int(np.argmin(np.isfinite(t)))} is not finite")
    with np.errstate(over="ignore", invalid="ignore"):
        off = np.abs(np.diff(t) - dt) > STEP_RTOL * max(abs(dt), 1e-300) + STEP_TTOL * np.abs(t[1:])
    bad = np.nonzero(off)[0]
    if not dt > 0 or len(bad):
        k = int(bad[0]) + 1 if len(bad) else 1
        raise StcError(f"t: samples must be uniform and increasing; t[{k}] - t[{k - 1}] = "
                       f"{t[k] - t[k - 1]:.9g} s, expected {dt:.9g} s")


def num_kept(n_times, samples_per_step, every, caller="simulate"):
    """The records a run keeps (StC_NumKept); StcError naming ``caller`` when the arguments do not
    fit."""
    n_keep, keep_msg = ffi.new("int *"), ffi.new("char[]", core.MSG_LEN)
    core.check(lib.StC_NumKept(n_times, int(samples_per_step), int(every), n_keep, keep_msg), keep_msg,
               f"{caller}: ")
    return n_keep[0]
