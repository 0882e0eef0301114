"""Exceptions of stc_tmdi: every one says what was wrong and where."""


CLIP = 60                  # characters of a file's text quoted in a message (chosen: one screen line)


def clip(text, width=CLIP):
    """``text`` (any value, as str) cut to ``width`` characters with "..." when longer: a message
    quotes what it refuses, but a 1 MB token must not make a 1 MB message."""
    if isinstance(text, int) and text.bit_length() > 64:
        return f"an integer of {text.bit_length()} bits"    # str() refuses 4,300 digits or more
    s = str(text)
    return s if len(s) <= width else s[:width - 3] + "..."


def shown(value, width=CLIP):
    """``repr(value)`` for a message, cut like clip (a str is quoted, an integer too long for
    repr is named by its size)."""
    if isinstance(value, int) and value.bit_length() > 64:
        return clip(value, width)
    return clip(repr(value), width)


class StcError(ValueError):
    """An error reported by the C core (status >= 2) or by the Python layer around it.

    A ValueError, so that ``except ValueError`` catches a bad argument as it does in numpy and
    scipy (DeckError, a bad deck, too).  Attributes: ``status`` (the C status code, or None), ``field`` (the deck field to blame, or "").
    """

    def __init__(self, message, status=None, field=""):
        super().__init__(message)
        self.status = status
        self.field = field


class DeckError(StcError):
    """A deck (StC input file) that cannot be read or fails validation.

    Attributes: ``path``, ``line`` (1-based, or None), ``field`` and ``expected``.
    The message reads ``path:line: field: what was found; expected ...``.
    """

    def __init__(self, path, line, field, message, expected=""):
        where = f"{path}:{line}" if line else f"{path}"
        text = f"{where}: {clip(field)}: {message}" if field else f"{where}: {message}"
        if expected:
            text += f"; expected {expected}"
        super().__init__(text, field=field)
        self.path, self.line, self.expected = path, line, expected


class StcWarning(UserWarning):
    """A warning from the C core or the deck reader (the run goes on)."""
