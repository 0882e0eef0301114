"""The one checker of scalar arguments: a finite number, optionally within bounds."""
import math

from .errors import StcError


def real(name, value, *, lo=None, lo_open=False, hi=None, where=""):
    """``float(value)`` when finite and in [lo, hi] ((lo, hi] with lo_open), else StcError.

    ``name`` is the argument (also the error's ``field``); ``where`` prefixes the message
    (e.g. ``"reference: "``) so that the caller's context is in it.
    """
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        raise StcError(f"{where}{name} must be a number, got {value!r}", field=name) from None
    if not math.isfinite(x):
        raise StcError(f"{where}{name} must be finite, got {value!r}", field=name)
    if lo is not None and (x < lo or (lo_open and x == lo)):
        rel = ">" if lo_open else ">="
        raise StcError(f"{where}{name} must be {rel} {lo:g}, got {x:g}", field=name)
    if hi is not None and x > hi:
        raise StcError(f"{where}{name} must be <= {hi:g}, got {x:g}", field=name)
    return x
