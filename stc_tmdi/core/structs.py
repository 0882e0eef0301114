"""numpy dtypes of the C structs, built from the registry tables (stc_tmdi/_registry.py).

A numpy array of one of these dtypes has the memory layout of an array of the C struct, so it is
handed to the C core without a copy; stc_tmdi.core checks every size against cffi at import.
"""
import numpy as np

from .._registry import PARAMS, TYPES

_SCALAR = {"LOGICAL": np.int32, "IntKi": np.int32, "ReKi": np.float64, "DbKi": np.float64,
           "R8Ki": np.float64}

_cache = {}


def dtype(type_name):
    """The aligned numpy dtype of the C struct StC_<type_name>."""
    if type_name in _cache:
        return _cache[type_name]
    fields = []
    for name, ftype, dims, _ctrl, _desc, _units in TYPES[type_name]:
        if ftype.upper().startswith("CHARACTER("):
            fields.append((name, f"S{int(ftype[10:-1])}"))
        elif dims and dims[0] == ":":
            fields.append((name, np.uintp))
        else:
            base = _SCALAR.get(ftype) or dtype(ftype)
            fields.append((name, base, tuple(dims)) if dims else (name, base))
    dt = np.dtype(fields, align=True)
    _cache[type_name] = dt
    return dt


def field_names(type_name):
    return [f[0] for f in TYPES[type_name]]


MAX_POINTS = PARAMS["STC_MAX_POINTS"]
