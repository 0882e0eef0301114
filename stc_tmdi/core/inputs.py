"""Inputs of the StC: motion of nodes P and T (global frame) and controller commands.

``Inputs(n_points)`` is one time level: its fields are views into a numpy array laid out as the C
struct array ``StC_InputType[n_points]``, so per-step calls pass it to C without a copy.
``Inputs(n_points, n_times=N)`` is a history for ``Model.simulate``: each field is its own
C-contiguous array with a leading time axis, allocated when first touched; fields never touched
are passed to C as NULL (zeros; identity for orientations), which keeps memory proportional to
the fields a study really prescribes.
"""
import numpy as np

from .. import _checks as checks
from .._registry import INPUT_FIELDS
from ..errors import StcError, shown
from .structs import dtype

# name -> (node or None, C field, shape per point, units, what it is), from the registry
FIELDS = INPUT_FIELDS


def _is_orientation(name):
    return FIELDS[name][1] == "Orientation"


class Inputs:
    """Inputs for ``n_points`` mesh points, one time level or (``n_times``) a history.

    Fields (global frame; see ``FIELDS``): disp_p, orient_p, vel_p, omega_p, acc_p, alpha_p, the
    same with ``_t`` for node T, and cmd_stiff, cmd_damp, cmd_brake, cmd_force, cmd_moment.
    Shapes: (n_points, 3) or (n_points, 3, 3); with a history (n_times, n_points, ...).
    Orientations start as identity matrices, everything else as zeros.

    Setting a history field from a C-contiguous float64 array of exactly the field's shape keeps
    that array (no copy, so a 1e6-sample history costs no second copy): changing the array later
    changes the inputs.  Any other value is copied.
    """

    def __init__(self, n_points=1, n_times=None):
        # the counts go to C as ints: whole numbers of at least 1 that fit one
        n_points = checks.whole("n_points", n_points, lo=1, where="Inputs: ")
        if n_times is not None:
            n_times = checks.whole("n_times", n_times, lo=1, where="Inputs: ")
        object.__setattr__(self, "n_points", n_points)
        object.__setattr__(self, "n_times", n_times)
        object.__setattr__(self, "_series", {})
        if self.n_times is None:
            struct = np.zeros(n_points, dtype=dtype("InputType"))
            struct["P"]["Orientation"][:] = np.eye(3)
            struct["T"]["Orientation"][:] = np.eye(3)
            object.__setattr__(self, "struct", struct)
        else:
            object.__setattr__(self, "struct", None)

    # -- field access -------------------------------------------------------------------------
    def _shape(self, name):
        per_point = (self.n_points,) + FIELDS[name][2]
        return per_point if self.n_times is None else (self.n_times,) + per_point

    def _struct_view(self, name):
        node, cname = FIELDS[name][0], FIELDS[name][1]
        return self.struct[node][cname] if node else self.struct[cname]

    def __getattr__(self, name):
        if name not in FIELDS:
            raise AttributeError(f"Inputs has no field {shown(name)}; fields: {', '.join(FIELDS)}")
        if self.n_times is None:
            return self._struct_view(name)
        arr = self._series.get(name)
        if arr is None:
            arr = np.zeros(self._shape(name))
            if _is_orientation(name):
                arr[...] = np.eye(3)
            self._series[name] = arr
        return arr

    def __setattr__(self, name, value):
        if name not in FIELDS:
            raise AttributeError(f"Inputs has no field {shown(name)}; fields: {', '.join(FIELDS)}")
        shape = self._shape(name)
        try:
            value = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError, OverflowError):
            raise StcError(f"Inputs.{name}: expected numbers of shape {shape}") from None
        if self.n_times is not None and value.shape == shape and value.flags.c_contiguous:
            self._series[name] = value  # an array of the right shape is kept, not copied
            return
        target = self._struct_view(name) if self.n_times is None else np.empty(shape)
        try:
            target[...] = value
        except ValueError:
            raise StcError(f"Inputs.{name}: shape {value.shape} does not fit {shape} "
                           f"(n_times, n_points, ...)") from None
        if self.n_times is not None:
            self._series[name] = target

    def set(self, **fields):
        """Set several fields at once; returns self."""
        for k, v in fields.items():
            setattr(self, k, v)
        return self

    def given(self):
        """Names of the history fields that have been set or touched (all fields for one level)."""
        return list(FIELDS) if self.n_times is None else list(self._series)

    def series_arrays(self):
        """The history's arrays by field name, each C-contiguous float64 (only the given ones)."""
        if self.n_times is None:
            raise StcError("Inputs.series_arrays: these inputs are one time level, not a history")
        return dict(self._series)

    def at(self, k):
        """Time level k of a history as a one-level Inputs (a copy)."""
        if self.n_times is None:
            raise StcError("Inputs.at: these inputs are one time level, not a history")
        k = checks.whole("k", k, where="Inputs.at: ")
        if not -self.n_times <= k < self.n_times:
            raise StcError(f"Inputs.at({k}): the history has {self.n_times} samples")
        one = Inputs(self.n_points)
        for name, arr in self._series.items():
            setattr(one, name, arr[k])
        return one

    def __repr__(self):
        kind = "one level" if self.n_times is None else f"{self.n_times} samples"
        return f"<Inputs n_points={self.n_points}, {kind}>"
