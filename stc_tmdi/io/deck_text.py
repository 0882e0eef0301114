"""The lexical rules of an StC deck: lines, tokens, value reading and value formatting.

OpenFAST reads each value line with Fortran list-directed input after ProcessComFile has dropped
comment and blank lines; these functions follow those rules, and write values back in the style
of the text they replace.  Used by the parser (reading) and the Deck's line edits (writing).
"""
import math
import re

from .deck_layout import INT32

# A value is a quoted string (an unterminated quote runs to the end of the line) or a run of
# characters other than blanks and commas (Fortran list-directed input separates with both).
_TOKEN = re.compile(r'"[^"]*"?|\'[^\']*\'?|[^\s,]+')
# The integer part, the point and the fraction do not overlap ([0-9]+(\.[0-9]*)?, not
# [0-9]+\.?[0-9]*): a run of digits then any other character fails in linear time, not quadratic.
_REAL = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eEdD][+-]?[0-9]+)?\Z")
_INT = re.compile(r"[+-]?[0-9]+\Z")
_BOOL = re.compile(r"\.?(t|f|true|false)\.?\Z", re.I)
_COMMENT_CHARS = "!#%"
_INT_DIGITS = len(str(INT32[1]))


# -- lines ----------------------------------------------------------------------------------
def split_lines(text):
    """The lines of a text, each with its end-of-line characters (LF, CRLF or CR alone, as
    Fortran's formatted reads on the platforms OpenFAST runs on)."""
    return [ln for ln in re.split(r"(?<=\n)|(?<=\r)(?!\n)", text) if ln]


def body(line):
    """The line without its end-of-line characters."""
    return line.rstrip("\r\n")


def eol(line):
    """The end-of-line characters of a line ('' on a last line without one)."""
    return line[len(body(line)):]


def significant(line):
    """OpenFAST's ProcessComFile drops blank lines and lines starting with ! # or %."""
    s = line.strip()
    return bool(s) and s[0] not in _COMMENT_CHARS


def is_separator(text):
    return text.lstrip().startswith("---")


# -- tokens and values ----------------------------------------------------------------------
def tokens(text, limit=None):
    """[(start, end, text)] of the first ``limit`` tokens of a line (all when None)."""
    out = []
    for m in _TOKEN.finditer(text):
        out.append((m.start(), m.end(), m.group()))
        if limit is not None and len(out) >= limit:
            break
    return out


def clean_name(tok):
    """A name token without a glued description dash (``PrescribedForcesCoord-``)."""
    return tok.split("-", 1)[0]


def unquote(tok):
    """(text, quoted, terminated) of a value token."""
    if tok[:1] in "\"'":
        q = tok[0]
        if len(tok) >= 2 and tok.endswith(q):
            return tok[1:-1], True, True
        return tok[1:], True, False
    return tok, False, True


def parse_real(tok):
    """The finite number a token reads as (Fortran D exponents too), or None."""
    if not _REAL.match(tok):
        return None
    v = float(tok.replace("d", "e").replace("D", "e"))
    return v if math.isfinite(v) else None


def parse_int(tok):
    """The 32-bit integer a token reads as, or None."""
    if not _INT.match(tok):
        return None
    digits = tok.lstrip("+-").lstrip("0") or "0"
    if len(digits) > _INT_DIGITS:
        return None         # more digits than any 32-bit value (and int() refuses 4,300 or more)
    v = -int(digits) if tok[0] == "-" else int(digits)
    return v if INT32[0] <= v <= INT32[1] else None


def parse_bool(tok):
    """True/False of a Fortran logical token (T, .true., False, ...), or None."""
    m = _BOOL.match(tok)
    return None if m is None else m.group(1)[0].lower() == "t"


def row_numbers(text, n=6):
    """The first n numbers of a line, or None when the line does not start with n numbers."""
    toks = tokens(text, n)
    if len(toks) < n:
        return None
    vals = [parse_real(t[2]) for t in toks]
    return None if any(v is None for v in vals) else vals


# -- formatting -----------------------------------------------------------------------------
def fmt_real(v):
    """Shortest text that reads back as exactly v (Fortran reads both forms)."""
    v = float(v)
    if v == int(v) and abs(v) < 1e16:
        return str(int(v))
    return repr(v)


def fmt_bool(v, like=""):
    """True/False in the style of the text it replaces (``true``, ``TRUE``, ``T``)."""
    word = "True" if v else "False"
    core = like.strip(".")
    if len(core) == 1:
        word = word[0]
    elif core.islower():
        word = word.lower()
    elif core.isupper():
        word = word.upper()
    return word


def place(text, s, e, name_start, new):
    """Replaces text[s:e] by new, keeping the name's column when the new text fits."""
    if s > 0:       # indented value: keep its right edge
        left = e - len(new)
        if left >= 0:
            return " " * left + new + text[e:]
        return new + text[e:]
    pad = max(1, name_start - len(new))
    return new + " " * pad + text[name_start:]


def format_like(model, value, name, desc):
    """A new value line with the columns of the value line ``model``."""
    toks = tokens(body(model), 3)
    end = eol(model) or "\n"
    if len(toks) < 2:
        return f"{value:>11}   {name:<12} {desc}{end}"
    (s, e, _), (ns, ne, _) = toks[0], toks[1]
    ds = toks[2][0] if len(toks) > 2 else ne + 1
    text = value.rjust(e) if s > 0 else value
    text += " " * max(1, ns - len(text)) + name
    text += " " * max(1, ds - len(text)) + desc
    return text + end
