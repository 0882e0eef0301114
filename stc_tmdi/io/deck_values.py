"""The text a Deck writes for a value set by name: each kind of field (deck_layout.KINDS) checked
as the reader would read it back and formatted for its line.

Every function takes ``err(key, message, expected)``, the Deck's maker of a DeckError that names
its file and the field's line, so the message points where the value would go.
"""
import math
import numbers
import os

import numpy as np

from . import deck_text as tx
from .deck_layout import CMODES, CURRENT_CODES, DOF_MODES, EXPECTED_CODES, INT32, MAX_POINTS, OLD_TO_CURRENT, PATH_LEN, PRELD_LEN


def unchanged(old, kind, value):
    """Whether ``value`` equals the field's current value ``old``, so that its text stays as written
    (2.8E4 stays 2.8E4)."""
    if kind == "chan":
        return old == ([int(value)] if isinstance(value, numbers.Real) else [int(v) for v in value])
    if kind == "preld" and isinstance(old, str) != isinstance(value, str):
        return False
    return type(old) is not bool and old == value or type(old) is bool and old is bool(value)


def as_int(err, key, value):
    """``value`` as a 32-bit integer (an int, or a float with no fraction; not a bool)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise err(key, f"{value!r} is not an integer", "an integer")
    if isinstance(value, numbers.Integral):
        v = int(value)
    elif math.isfinite(float(value)) and float(value) == int(float(value)):
        v = int(float(value))
    else:
        raise err(key, f"{value!r} is not an integer", "an integer")
    if not INT32[0] <= v <= INT32[1]:
        raise err(key, f"{v} is out of range", "a 32-bit integer")
    return v


def as_real(err, key, value):
    """``value`` as a finite float (not a bool)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise err(key, f"{value!r} is not a number", "a finite real number")
    v = float(value)
    if not math.isfinite(v):
        raise err(key, f"{value!r} is not finite", "a finite real number")
    return v


def value_text(err, key, kind, value, slot, codes):
    """The text of ``value`` for field ``key`` of ``kind`` on its line ``slot``; a mode in the
    deck's code list ``codes`` ('current' or 'old')."""
    if kind == "bool":
        if isinstance(value, (bool, np.bool_)) or (isinstance(value, numbers.Integral) and value in (0, 1)):
            return tx.fmt_bool(bool(value), slot.texts[0])
        raise err(key, f"{value!r} is not a flag", "True or False")
    if kind in ("int", "dof", "cmode"):
        v = as_int(err, key, value)
        if kind in ("dof", "cmode"):
            v = _mode_code(err, key, kind, v, codes)
        return str(v)
    if kind == "real":
        return tx.fmt_real(as_real(err, key, value))
    if kind == "preld":
        if isinstance(value, str):
            if not value.isascii() or len(value) > PRELD_LEN or any(c in value for c in "\"'\r\n"):
                raise err(key, f"{value!r} cannot be written as a pre-load", '"gravity", "none" or a number')
            return f'"{value}"'
        return tx.fmt_real(as_real(err, key, value))
    if kind == "chan":
        try:
            vals = [as_int(err, key, v) for v in ([value] if isinstance(value, numbers.Real) else list(value))]
        except TypeError:
            raise err(key, f"{value!r} is not a list of integers", "an integer per mesh point")
        if not 1 <= len(vals) <= MAX_POINTS:
            raise err(key, f"{len(vals)} channels", f"1 to {MAX_POINTS}")
        return " ".join(str(v) for v in vals)
    raise err(key, "cannot be set", "")   # pragma: no cover


def _mode_code(err, key, kind, v, codes):
    """The code the deck writes for the current-code mode ``v`` (the older code in an old deck)."""
    if v not in CURRENT_CODES[key]:
        raise err(key, f"unknown mode {v}", EXPECTED_CODES[(key, "current")])
    if codes != "old":
        return v
    back = {c: o for o, c in OLD_TO_CURRENT[key].items()}
    if v not in back:
        raise err(key, f"mode {v} ({(DOF_MODES if kind == 'dof' else CMODES)[v]}) has no "
                  "code in the older OpenFAST code list this deck uses",
                  "a mode of that list, or a deck in the current format (new_deck)")
    return back[v]


def file_texts(err, value):
    """The prescribed-force file names of ``value`` (one name or one per mesh point) as written."""
    files = [value] if isinstance(value, (str, os.PathLike)) else list(value)
    if not 1 <= len(files) <= MAX_POINTS:
        raise err("PrescribedForcesFile", f"{len(files)} files", f"1 to {MAX_POINTS}")
    texts = []
    for f in files:
        f = os.fspath(f) if isinstance(f, os.PathLike) else f
        if not isinstance(f, str) or not f or '"' in f or any(ord(c) < 32 for c in f) or len(f) > PATH_LEN:
            raise err("PrescribedForcesFile", f"{f!r} cannot be written as a file name",
                      "a file name without quotes or control characters")
        texts.append(f)
    return texts
