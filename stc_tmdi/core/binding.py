"""The cffi binding: C structs from numpy arrays without copies, status codes to exceptions.

Deck fields arrive as a mapping by deck name (a dict, or a Deck through its ``fields()``) and are
packed into the C struct ``StC_InputFile``; every validation rule lives in the C core
(``StC_ValidateInputFile``), so Python and C callers get the same answer.
"""
import warnings
from collections.abc import Mapping

import numpy as np

from .. import _checks as checks
from .._core import ffi, lib
from .._registry import ALIASES, DEFAULTS, PARAMS, TYPES
from ..errors import StcError, StcWarning, shown
from .structs import MAX_POINTS, dtype

MSG_LEN = lib.STC_MSG_LEN
FIELD_LEN = lib.STC_FIELD_LEN

# Defaults of fields a hand-written parameter dict leaves out (a deck gives them all).
_INPUT_FILE = {f[0]: f for f in TYPES["InputFile"]}

# The key of a parameter dict that carries the prescribed-force series of StC_DOF_MODE 6 (a deck
# only names its file, PrescribedForcesFile; a Deck reads it: Deck.prescribed_forces).  The series
# reach the C core through the init input (StC_InitInputType PrescribedForces), not the deck struct.
SERIES_KEY = "PrescribedForces"


def _check_layout():
    """The numpy dtypes must be the C structs byte for byte (they are views, not copies)."""
    for tname, fields in TYPES.items():
        c_name, dt = f"StC_{tname}", dtype(tname)
        if dt.itemsize != ffi.sizeof(c_name):
            raise ImportError(f"stc_tmdi: numpy layout of {c_name} ({dt.itemsize} bytes) differs "
                              f"from C ({ffi.sizeof(c_name)} bytes); rebuild with `make`")
        for name, *_ in fields:
            if dt.fields[name][1] != ffi.offsetof(c_name, name):
                raise ImportError(f"stc_tmdi: {c_name}.{name} sits at a different offset in numpy "
                                  f"and C; rebuild with `make`")


def _check_abi():
    """The library's StC_CheckABI on the version and struct sizes of the Python tables, which a
    `make regen` without a rebuild (or the reverse) makes differ from the compiled core."""
    sizes = ffi.new("size_t[]", [dtype(tname).itemsize for tname in TYPES])
    msg = ffi.new("char[]", MSG_LEN)
    if lib.StC_CheckABI(PARAMS["STC_VERSION_MAJOR"], PARAMS["STC_VERSION_MINOR"], len(TYPES), sizes,
                        msg) != lib.STC_OK:
        raise ImportError(f"stc_tmdi: {ffi.string(msg).decode()}; rebuild with `make`")


_check_abi()
_check_layout()


def ptr(ctype, array):
    """A C pointer to a numpy array's data (no copy; the caller keeps the array alive)."""
    return ffi.cast(ctype, ffi.from_buffer(array))


def message(buf):
    return ffi.string(buf).decode("utf-8", "replace")


def check(status, buf, what=""):
    """Raise StcError for STC_SEVERE or worse, warn for STC_WARNING; returns the status."""
    if status >= lib.STC_SEVERE:
        raise StcError(f"{what}{message(buf)}" if what else message(buf), status=status)
    if status == lib.STC_WARNING:
        for line in message(buf).splitlines():
            warnings.warn(line, StcWarning, stacklevel=3)
    return status


def _as_fields(params):
    if hasattr(params, "fields") and callable(params.fields):
        return params.fields()
    if not isinstance(params, Mapping):
        raise StcError(f"params: expected a dict of deck fields or a Deck, got {type(params).__name__}")
    return dict(params)


def pack_input_file(params):
    """StC_InputFile (a one-element numpy record) from deck fields; returns (record, keep-alive)."""
    fields = _as_fields(params)
    rec = np.zeros(1, dtype=dtype("InputFile"))
    keep = []
    values = dict(DEFAULTS)
    for key, value in fields.items():
        if key == SERIES_KEY:
            continue  # the series go to the init input (pack_prescribed_forces)
        name = ALIASES.get(str(key).lower())   # deck names and older spellings, any case
        if name is None:
            raise StcError(f"unknown StC field {shown(key)}; fields are: {', '.join(_INPUT_FILE)}",
                           field=key)
        values[name] = value
    for name, value in values.items():
        ftype, dims = _INPUT_FILE[name][1], _INPUT_FILE[name][2]
        try:
            if name == "F_TBL":
                # an own copy: the core keeps a pointer, and the table is validated only once
                table = np.array(value, dtype=np.float64, order="C").reshape(-1, 6)
                keep.append(table)
                rec[0]["F_TBL"] = int(ffi.cast("uintptr_t", ffi.from_buffer(table))) if table.size else 0
            elif ftype.upper().startswith("CHARACTER("):
                # the whole text or an error: never cut (one byte is the C terminator)
                limit = int(ftype[10:-1]) - 1
                rec[0][name] = checks.text(name, value, limit).encode("utf-8", "surrogateescape")
            elif dims:
                items = [_int(v) if ftype in ("IntKi", "LOGICAL") else float(v)
                         for v in np.atleast_1d(np.asarray(value, dtype=object)).ravel()]
                if len(items) > dims[0]:
                    raise ValueError(f"at most {dims[0]} values")
                rec[0][name][: len(items)] = items
            elif ftype == "LOGICAL":
                rec[0][name] = _flag(value)
            elif ftype == "IntKi":
                rec[0][name] = _int(value)
            else:
                rec[0][name] = float(value)
        except StcError:
            raise
        except (TypeError, ValueError, OverflowError) as exc:
            raise StcError(f"{name}: {shown(value)} is not a valid {ftype} ({exc})", field=name) from None
    n_rows = len(keep[0]) if keep else 0
    if "F_TBL" in values and "NKInpSt" not in fields:
        rec[0]["NKInpSt"] = n_rows
    if rec[0]["Use_F_TBL"] and rec[0]["NKInpSt"] > n_rows:  # C would read past the table
        raise StcError(f"NKInpSt: {int(rec[0]['NKInpSt'])} spring force stations, but F_TBL has "
                       f"{n_rows} rows", field="NKInpSt")
    return rec, keep


_TRUE = {"true", "t", "1", ".true.", "yes"}
_FALSE = {"false", "f", "0", ".false.", "no"}
_INT32 = (-2 ** 31, 2 ** 31 - 1)


def _flag(value):
    """A deck flag: a bool, 0/1, or the deck spellings (True, false, T, F); never bool("False")."""
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, str):
        text = value.strip().strip("'\"").lower()
        if text in _TRUE or text in _FALSE:
            return int(text in _TRUE)
        raise ValueError("expected True or False")
    if isinstance(value, (int, np.integer)) and value in (0, 1):
        return int(value)
    raise ValueError("expected True or False")


def _int(value):
    """An integer that fits the C int (no silent wrap-around)."""
    if isinstance(value, (float, np.floating)) and not float(value).is_integer():
        raise ValueError("not an integer")
    v = int(value)
    if not _INT32[0] <= v <= _INT32[1]:
        raise ValueError("out of the range of a C int")
    return v


def pack_prescribed_forces(params, n_points=1):
    """Prescribed force series for StC_InitInputType: (rows per mesh point, one (sum rows, 7) array).

    Only for StC_DOF_MODE 6; otherwise (zeros, None).  The series come from a Deck
    (``Deck.prescribed_forces``) or from ``params["PrescribedForces"]``: one (n, 7) array of time
    (s), FX, FY, FZ (N), MX, MY, MZ (N-m) for every mesh point, or a list of one per mesh point.
    The returned array must stay alive as long as the parameters (the core keeps a pointer).
    """
    counts = np.zeros(MAX_POINTS, dtype=np.int32)
    fields = _as_fields(params)
    if fields.get("StC_DOF_MODE") != 6:
        return counts, None
    if hasattr(params, "prescribed_forces") and not isinstance(params, dict):
        series = params.prescribed_forces
    else:
        series = fields.get(SERIES_KEY)
    if series is None or (isinstance(series, (list, tuple)) and not len(series)):
        raise StcError("StC_DOF_MODE 6 (prescribed force) needs its time series: pass a Deck (its "
                       "PrescribedForcesFile is read) or params['PrescribedForces'] = an (n, 7) array "
                       "(time, FX, FY, FZ, MX, MY, MZ) or a list of one per mesh point",
                       field="PrescribedForcesFile")
    if isinstance(series, np.ndarray) and series.ndim == 2:
        series = [series]
    series = list(series)
    if len(series) == 1:
        series = series * n_points
    if len(series) != n_points:
        raise StcError(f"PrescribedForcesFile: {len(series)} prescribed force series for {n_points} "
                       "mesh points; expected 1 or one per mesh point", field="PrescribedForcesFile")
    rows = []
    for i, s in enumerate(series):
        try:
            a = np.asarray(s, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise StcError(f"PrescribedForcesFile: series of mesh point {i + 1} is not numbers ({exc})",
                           field="PrescribedForcesFile") from None
        if a.ndim != 2 or a.shape[1] != 7 or len(a) < 1:
            raise StcError(f"PrescribedForcesFile: series of mesh point {i + 1} has shape {a.shape}; "
                           "expected (n, 7): time, FX, FY, FZ, MX, MY, MZ", field="PrescribedForcesFile")
        counts[i] = len(a)
        rows.append(a)
    return counts, np.ascontiguousarray(np.concatenate(rows))


def validate_fields(params, n_points=1):
    """Check deck fields with the C core's rules; returns the warnings, raises StcError(.field)."""
    rec, keep = pack_input_file(params)
    field = ffi.new("char[]", FIELD_LEN)
    msg = ffi.new("char[]", MSG_LEN)
    status = lib.StC_ValidateInputFile(ptr("StC_InputFile *", rec), int(n_points), field, msg)
    del keep
    if status >= lib.STC_SEVERE:
        raise StcError(message(msg), status=status, field=message(field))
    return message(msg).splitlines() if status == lib.STC_WARNING else []
