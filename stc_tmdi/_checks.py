"""The one checker of scalar arguments: a finite number, optionally within bounds."""
import math
import numbers

from .errors import StcError, clip, shown


def real(name, value, *, lo=None, lo_open=False, hi=None, where=""):
    """``float(value)`` when finite and in [lo, hi] ((lo, hi] with lo_open), else StcError.

    ``name`` is the argument (also the error's ``field``); ``where`` prefixes the message
    (e.g. ``"reference: "``) so that the caller's context is in it.
    """
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        raise StcError(f"{where}{name} must be a number, got {shown(value)}", field=name) from None
    if not math.isfinite(x):
        raise StcError(f"{where}{name} must be finite, got {shown(value)}", field=name)
    if lo is not None and (x < lo or (lo_open and x == lo)):
        rel = ">" if lo_open else ">="
        raise StcError(f"{where}{name} must be {rel} {lo:g}, got {x:g}", field=name)
    if hi is not None and x > hi:
        raise StcError(f"{where}{name} must be <= {hi:g}, got {x:g}", field=name)
    return x


def text(name, value, length, *, where=""):
    """``str(value)`` when it fits a C ``char[length + 1]`` field whole (UTF-8 bytes) and has no
    control character (a NUL would end the C string early, hiding what follows), else StcError:
    a text field is never cut, so what C reads is what was given."""
    s = str(value)
    if any(ord(c) < 32 or ord(c) == 127 for c in s):
        raise StcError(f"{where}{name}: control character in {clip(s)!r}", field=name)
    size = len(s.encode("utf-8", "surrogateescape"))
    if size > length:
        raise StcError(f"{where}{name}: {size} characters in {clip(s)!r}; at most {length}", field=name)
    return s


C_INT = (-2 ** 31, 2 ** 31 - 1)     # what a C int argument holds


def whole(name, value, *, lo=C_INT[0], hi=C_INT[1], where=""):
    """``int(value)`` when ``value`` is a whole number (an int, or a float with no fraction; not a
    bool) in [lo, hi] (by default a C int), else StcError: never rounded, never wrapped."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise StcError(f"{where}{name} must be a whole number, got {shown(value)}", field=name)
    if isinstance(value, numbers.Integral):
        v = int(value)
    else:
        x = float(value)
        if not (math.isfinite(x) and x.is_integer()):
            raise StcError(f"{where}{name} must be a whole number, got {shown(value)}", field=name)
        v = int(x)
    if not lo <= v <= hi:
        raise StcError(f"{where}{name} must be {lo} to {hi}, got {clip(v)}", field=name)
    return v
