"""Parser of OpenFAST StC decks: the field table, the lexical rules and one positional pass.

The parser follows OpenFAST's reader (StC_ParseInputFileInfo): comment and blank lines are dropped
(ProcessComFile), then the lines are read in a fixed order, each value line as
``VALUE  NAME  - description``.  Unlike OpenFAST it says which line is missing, extra or out of
order.  It keeps, for every field, where its value is on its line, so that a value can be
rewritten in place (stc_tmdi.deck).
"""
import math
import re

import numpy as np

from .._registry import ALIASES, DECK_NAMES, PARAMS
from ..errors import DeckError

MAX_POINTS = PARAMS["STC_MAX_POINTS"]
_PRELD_LEN = 63            # CHARACTER(64) in the registry, one byte for the C terminator
_PATH_LEN = 1023           # CHARACTER(1024)

# ---------------------------------------------------------------------------------------------
# Field table: deck name -> kind.  Kinds: bool, int, dof/cmode (mode codes), real, preld (the
# StC_Z_PreLd string or number), chan (StC_CChan, one integer per mesh point), file.
# ---------------------------------------------------------------------------------------------
_T_FIELDS = ("StC_T_X", "StC_T_Y", "StC_T_Z")
_B_FIELDS = ("StC_X_b", "StC_Y_b", "StC_Z_b")
TMDI_FIELDS = _T_FIELDS + _B_FIELDS

# The mainline deck: ("hdr", n) header lines, ("sep",) a section separator, ("T",)/("B",) where the
# inline TMDI lines go, ("table",) the spring-force table, (kind, name) a value line.
_R = "real"
_LAYOUT = (
    [("hdr", 3), ("bool", "Echo"), ("sep",),
     ("dof", "StC_DOF_MODE"), ("bool", "StC_X_DOF"), ("bool", "StC_Y_DOF"), ("bool", "StC_Z_DOF"), ("sep",),
     (_R, "StC_P_X"), (_R, "StC_P_Y"), (_R, "StC_P_Z"), ("T",), ("sep",),
     (_R, "StC_X_DSP"), (_R, "StC_Y_DSP"), (_R, "StC_Z_DSP"), ("preld", "StC_Z_PreLd"), ("sep",)]
    + [(_R, n) for n in ("StC_X_PSP", "StC_X_NSP", "StC_Y_PSP", "StC_Y_NSP", "StC_Z_PSP", "StC_Z_NSP")]
    + [("sep",)]
    + [(_R, n) for n in ("StC_X_M", "StC_Y_M", "StC_Z_M", "StC_Omni_M", "StC_X_K", "StC_Y_K", "StC_Z_K",
                         "StC_X_C", "StC_Y_C", "StC_Z_C")]
    + [("B",)]
    + [(_R, n) for n in ("StC_X_KS", "StC_Y_KS", "StC_Z_KS", "StC_X_CS", "StC_Y_CS", "StC_Z_CS")]
    + [("sep",), ("bool", "Use_F_TBL"), ("int", "NKInpSt"), ("table",), ("sep",),
       ("cmode", "StC_CMODE"), ("chan", "StC_CChan"), ("int", "StC_SA_MODE")]
    + [(_R, n) for n in ("StC_X_C_HIGH", "StC_X_C_LOW", "StC_Y_C_HIGH", "StC_Y_C_LOW", "StC_Z_C_HIGH",
                         "StC_Z_C_LOW", "StC_X_C_BRAKE", "StC_Y_C_BRAKE", "StC_Z_C_BRAKE")]
    + [("sep",)]
    + [(_R, f"{q}_{a}") for a in "XY" for q in ("L", "B", "area", "area_ratio", "headLossCoeff", "rho")]
    + [("sep",), ("int", "PrescribedForcesCoordSys"), ("file", "PrescribedForcesFile")]
)

KINDS = {item[1]: item[0] for item in _LAYOUT if len(item) == 2 and item[0] != "hdr"}
KINDS.update({n: _R for n in TMDI_FIELDS})
KINDS["F_TBL"] = "table"

# Spellings the file may use for each field (compared case-insensitively, as OpenFAST does),
# from the registry's tables: deck name -> its spellings.
_SPELLINGS = {sp[0]: sp for sp in DECK_NAMES.values()}
_MATCH = {n: {s.lower() for s in sp} for n, sp in _SPELLINGS.items()}

# Any accepted name (file spellings, the registry's field names), lower case -> deck name.
_ALIASES = {s: DECK_NAMES[field][0] for s, field in ALIASES.items()}

# Registry InputFile name -> deck name (fields() uses the registry's names).
_REGISTRY_TO_DECK = {field: sp[0] for field, sp in DECK_NAMES.items() if sp[0] != field}

# ---------------------------------------------------------------------------------------------
# Mode codes.  The API always uses the current (OpenFAST 5.0) codes; decks of OpenFAST 3.5-4.2
# (also the paper authors' TMDI branch, on 4.1.2) use the older DOF codes.
# ---------------------------------------------------------------------------------------------
DOF_MODES = {0: "none", 1: "independent", 2: "omni XY", 3: "omni XYZ", 5: "TLCD", 6: "prescribed force",
             7: "external force (DLL)"}
CMODES = {0: "none", 1: "semi-active", 3: "active (user subroutine)", 4: "active (Simulink, not available)",
          5: "active (DLL)"}
_OLD_TO_CURRENT = {"StC_DOF_MODE": {0: 0, 1: 1, 2: 2, 3: 5, 4: 6, 5: 7},
                   "StC_CMODE": {0: 0, 1: 1, 4: 4, 5: 5}}
_CURRENT_CODES = {"StC_DOF_MODE": set(DOF_MODES), "StC_CMODE": set(CMODES)}
_EXPECTED_CODES = {
    ("StC_DOF_MODE", "current"): "0 none, 1 independent, 2 omni XY, 3 omni XYZ, 5 TLCD, 6 prescribed force, "
                                 "7 external force (current OpenFAST codes; 4 is reserved)",
    ("StC_DOF_MODE", "old"): "0 none, 1 independent, 2 omni, 3 TLCD, 4 prescribed force, 5 external force "
                             "(the older OpenFAST codes this deck uses)",
    ("StC_CMODE", "current"): "0 none, 1 semi-active, 3 active (user subroutine), 4 Simulink, 5 active (DLL)",
    ("StC_CMODE", "old"): "0 none, 1 semi-active, 4 Simulink, 5 active (DLL) (the older OpenFAST codes)",
}
_OLD_LIST = re.compile(r"\b3\s*:\s*tlcd|\b4\s*:\s*prescribed|\b5\s*:\s*force determined", re.I)
_CURRENT_LIST = re.compile(r"\b5\s*:\s*tlcd|\b6\s*:\s*prescribed|\b3\s*:\s*stc_xyz|\b7\s*:", re.I)

# Lines added by the writer, with the descriptions of DESIGN.md.
_TMDI_DESC = {
    "StC_T_X": "- X position of inerter terminal T relative to P, local frame (m)",
    "StC_T_Y": "- Y position of inerter terminal T relative to P, local frame (m)",
    "StC_T_Z": "- Z position of inerter terminal T relative to P, local frame (m)",
    "StC_X_b": "- StC X inertance (kg) [used only when StC_DOF_MODE=1]",
    "StC_Y_b": "- StC Y inertance (kg) [used only when StC_DOF_MODE=1]",
    "StC_Z_b": "- StC Z inertance (kg) [used only when StC_DOF_MODE=1]",
}
_TRAILING_HEADER = ("---------------------- StC INERTER (TMDI) ------------------------------------ "
                    "[used only when StC_DOF_MODE=1]")
_EXTRA_FILE_DESC = "- Time series force and moment of mesh point {n} (7 columns of time, FX, FY, FZ, MX, MY, MZ)"
_LAYOUTS = ("mainline", "inline", "trailing")

# ---------------------------------------------------------------------------------------------
# Lexical helpers
# ---------------------------------------------------------------------------------------------
# A value is a quoted string (an unterminated quote runs to the end of the line) or a run of
# characters other than blanks and commas (Fortran list-directed input separates with both).
_TOKEN = re.compile(r'"[^"]*"?|\'[^\']*\'?|[^\s,]+')
_REAL = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eEdD][+-]?[0-9]+)?\Z")
_INT = re.compile(r"[+-]?[0-9]+\Z")
_BOOL = re.compile(r"\.?(t|f|true|false)\.?\Z", re.I)
_COMMENT_CHARS = "!#%"
_INT32 = (-2 ** 31, 2 ** 31 - 1)


def _body(line):
    """The line without its end-of-line characters."""
    return line.rstrip("\r\n")


def _eol(line):
    return line[len(_body(line)):]


def _significant(line):
    """OpenFAST's ProcessComFile drops blank lines and lines starting with ! # or %."""
    s = line.strip()
    return bool(s) and s[0] not in _COMMENT_CHARS


def _tokens(text, limit=None):
    out = []
    for m in _TOKEN.finditer(text):
        out.append((m.start(), m.end(), m.group()))
        if limit is not None and len(out) >= limit:
            break
    return out


def _clean_name(tok):
    """A name token without a glued description dash (``PrescribedForcesCoord-``)."""
    return tok.split("-", 1)[0]


def _is_separator(text):
    return text.lstrip().startswith("---")


def _unquote(tok):
    """(text, quoted, terminated) of a value token."""
    if tok[:1] in "\"'":
        q = tok[0]
        if len(tok) >= 2 and tok.endswith(q):
            return tok[1:-1], True, True
        return tok[1:], True, False
    return tok, False, True


def _parse_real(tok):
    if not _REAL.match(tok):
        return None
    v = float(tok.replace("d", "e").replace("D", "e"))
    return v if math.isfinite(v) else None


def _parse_int(tok):
    if not _INT.match(tok):
        return None
    v = int(tok)
    return v if _INT32[0] <= v <= _INT32[1] else None


def _parse_bool(tok):
    m = _BOOL.match(tok)
    return None if m is None else m.group(1)[0].lower() == "t"


def _row_numbers(text, n=6):
    """The first n numbers of a line, or None when the line does not start with n numbers."""
    toks = _tokens(text, n)
    if len(toks) < n:
        return None
    vals = [_parse_real(t[2]) for t in toks]
    return None if any(v is None for v in vals) else vals


def _fmt_real(v):
    """Shortest text that reads back as exactly v (Fortran reads both forms)."""
    v = float(v)
    if v == int(v) and abs(v) < 1e16:
        return str(int(v))
    return repr(v)


def _fmt_bool(v, like=""):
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


def _place(body, s, e, name_start, new):
    """Replaces body[s:e] by new, keeping the name's column when the new text fits."""
    if s > 0:       # indented value: keep its right edge
        left = e - len(new)
        if left >= 0:
            return " " * left + new + body[e:]
        return new + body[e:]
    pad = max(1, name_start - len(new))
    return new + " " * pad + body[name_start:]


def _format_like(model, value, name, desc):
    """A new value line with the columns of the value line ``model``."""
    toks = _tokens(_body(model), 3)
    eol = _eol(model) or "\n"
    if len(toks) < 2:
        return f"{value:>11}   {name:<12} {desc}{eol}"
    (s, e, _), (ns, ne, _) = toks[0], toks[1]
    ds = toks[2][0] if len(toks) > 2 else ne + 1
    text = value.rjust(e) if s > 0 else value
    text += " " * max(1, ns - len(text)) + name
    text += " " * max(1, ds - len(text)) + desc
    return text + eol


# ---------------------------------------------------------------------------------------------
# The parser: one pass over the significant lines, positional like OpenFAST, names checked.
# ---------------------------------------------------------------------------------------------
class _Slot:
    """Where a field's value is on its line: line index, value span, name start, value text."""
    __slots__ = ("index", "start", "end", "name_start", "texts", "quoted", "spelling")

    def __init__(self, index, start, end, name_start, texts, quoted, spelling):
        self.index, self.start, self.end, self.name_start = index, start, end, name_start
        self.texts, self.quoted, self.spelling = texts, quoted, spelling


class _Parsed:
    """Everything the parser found; a Deck wraps one."""

    def __init__(self):
        self.raw = {}           # deck name -> raw parsed value (file codes)
        self.slots = {}         # deck name -> _Slot
        self.files = []         # [(text as written, line index)]
        self.table = None       # (n, 6) array
        self.table_rows = []    # line indices of the rows
        self.table_units = None  # line index of the units line (rows follow it)
        self.layout = "mainline"
        self.trailing_header = None
        self.tmdi_lines = []    # line indices of TMDI lines (any layout)
        self.dof_desc = ""


class _Parser:
    """One pass over a deck's lines; ``parse()`` returns a _Parsed or raises DeckError."""

    def __init__(self, lines, where):
        self.lines = lines
        self.where = where
        self.sig = [i for i, ln in enumerate(lines) if _significant(ln)]
        self.pos = 0
        self.p = _Parsed()

    # -- errors and cursor ---------------------------------------------------------------
    def error(self, index, field, message, expected=""):
        line = None if index is None else index + 1
        return DeckError(self.where, line, field, message, expected)

    def peek(self, k=0):
        j = self.pos + k
        return self.sig[j] if j < len(self.sig) else None

    def take(self, field):
        """The index of the next significant line, or a 'missing lines' error."""
        i = self.peek()
        if i is None:
            last = self.sig[-1] if self.sig else (len(self.lines) - 1 if self.lines else None)
            raise self.error(last, field, f"the deck ends before the line of {field}",
                             f"the {field} line and the lines after it")
        self.pos += 1
        return i

    def name_at(self, i):
        """The deck name of a value line (its second token), or None."""
        toks = _tokens(_body(self.lines[i]), 2)
        if len(toks) < 2:
            return None
        return _ALIASES.get(_clean_name(toks[1][2]).lower())

    # -- structure -----------------------------------------------------------------------
    def header(self, n, next_field):
        for k in range(n):
            i = self.take(next_field)
            if self.name_at(i) == next_field:
                raise self.error(i, next_field, f"only {k} header lines before {next_field}",
                                 f"{n} header lines (title, description, separator) before {next_field}")

    def separator(self, next_field):
        i = self.take(next_field)
        name = self.name_at(i)
        if name is not None and not _is_separator(self.lines[i]):
            if name == next_field:
                raise self.error(i, next_field, f"the section separator line before {next_field} is missing",
                                 f"a line starting with --- before {next_field}")
            raise self.error(i, name, f"found {name} where the section separator before {next_field} "
                             "belongs (a line is extra or out of order)",
                             f"a line starting with --- before {next_field}")

    def value(self, kind, field):
        i = self.take(field)
        body = _body(self.lines[i])
        if _is_separator(body):
            raise self.error(i, field, f"found a section separator where {field} belongs (a line is missing)",
                             f"a line `VALUE  {field}  - description`")
        if kind == "chan":
            return self._chan(i, body, field)
        toks = _tokens(body, 2)
        names = _MATCH[field]
        if len(toks) < 2:
            if toks and _clean_name(toks[0][2]).lower() in names:
                raise self.error(i, field, "no value before the name", self._expect(kind, field))
            raise self.error(i, field, f"no field name after the value {toks[0][2]!r}" if toks else "empty line",
                             f"`VALUE  {field}  - description`")
        (s, e, vtok), (ns, _, ntok) = toks
        name = _clean_name(ntok)
        if name.lower() not in names:
            if _clean_name(vtok).lower() in names:
                raise self.error(i, field, "no value before the name", self._expect(kind, field))
            if vtok[:1] in "\"'" and any(w.lower() in names for w in vtok.split()[1:]):
                # the quote of the value runs over the name: its closing quote is missing
                raise self.error(i, field, f"unterminated quote in {vtok.split()[0]!r}", self._expect(kind, field))
            self._wrong_name(i, name, field)
        value, quoted = self._convert(i, kind, field, vtok)
        self.p.raw[field] = value
        self.p.slots[field] = _Slot(i, s, e, ns, [vtok], quoted, name)
        return i

    def _wrong_name(self, i, name, field):
        other = _ALIASES.get(name.lower())
        if other is not None or name in TMDI_FIELDS:
            raise self.error(i, field, f"found {name} where {field} belongs "
                             "(a line is missing, extra or out of order)", field)
        raise self.error(i, field, f"wrong field name {name!r}" if name else "no field name", field)

    @staticmethod
    def _expect(kind, field):
        return {"bool": "a flag: True or False", "int": "an integer", "dof": "an integer mode code",
                "cmode": "an integer mode code", "real": "a real number such as 2800, 1e5 or 1.0E+05",
                "preld": '"gravity", "none" or a number', "file": "a quoted file name",
                "chan": "one integer, or one per mesh point"}.get(kind, field)

    def _convert(self, i, kind, field, tok):
        text, quoted, closed = _unquote(tok)
        if not closed:
            raise self.error(i, field, f"unterminated quote in {tok!r}", self._expect(kind, field))
        if kind in ("preld", "file"):
            if any(ord(c) < 32 for c in text):
                raise self.error(i, field, "control character in the text", self._expect(kind, field))
            if kind == "preld":
                if len(text) > _PRELD_LEN or not text.isascii():
                    raise self.error(i, field, f"{text!r} is not readable as a pre-load",
                                     self._expect(kind, field))
                if not quoted and _parse_real(text) is not None:
                    return _parse_real(text), False
                return text, quoted
            if len(text) > _PATH_LEN:
                raise self.error(i, field, f"file name of {len(text)} characters", f"at most {_PATH_LEN}")
            return text, quoted
        if quoted:
            raise self.error(i, field, f"quoted text {tok!r} where a value belongs", self._expect(kind, field))
        if kind == "bool":
            v = _parse_bool(text)
        elif kind in ("int", "dof", "cmode"):
            v = _parse_int(text)
        else:
            v = _parse_real(text)
        if v is None:
            what = {"bool": "a flag", "real": "a finite number"}.get(kind, "an integer")
            raise self.error(i, field, f"{text!r} is not {what}", self._expect(kind, field))
        return v, False

    def _chan(self, i, body, field):
        toks = _tokens(body, MAX_POINTS + 2)
        vals = []
        for s, e, t in toks:
            v = _parse_int(t)
            if v is None:
                break
            vals.append((s, e, t, v))
        if not vals:
            first = toks[0][2] if toks else ""
            if _clean_name(first).lower() == "stc_cchan":
                raise self.error(i, field, "no value before the name", self._expect("chan", field))
            raise self.error(i, field, f"{first!r} is not an integer", self._expect("chan", field))
        if len(vals) > MAX_POINTS:
            raise self.error(i, field, f"more than {MAX_POINTS} control channels",
                             f"at most {MAX_POINTS} (one per mesh point)")
        if len(toks) <= len(vals):
            raise self.error(i, field, "no field name after the values", "`CHANNEL(S)  StC_CChan  - description`")
        ns, ntok = toks[len(vals)][0], toks[len(vals)][2]
        name = _clean_name(ntok)
        if name.lower() != "stc_cchan":
            self._wrong_name(i, name, field)
        self.p.raw[field] = [v for *_, v in vals]
        self.p.slots[field] = _Slot(i, vals[0][0], vals[-1][1], ns, [t for _, _, t, _ in vals], False, name)
        return i

    def table(self):
        n = self.p.raw["NKInpSt"]
        if n < 0:
            raise self.error(self.p.slots["NKInpSt"].index, "NKInpSt", f"{n} stations", "0 or more")
        # separator, names line, units line: OpenFAST skips them without looking
        for what in ("the table's section separator", "the table's names line", "the table's units line"):
            i = self.take("F_TBL")
            if _row_numbers(_body(self.lines[i])) is not None:
                raise self.error(i, "F_TBL", f"a table row where {what} belongs (a line is missing)",
                                 "a separator, a names line and a units line before the rows")
        self.p.table_units = i
        rows = []
        for r in range(n):
            i = self.peek()
            body = _body(self.lines[i]) if i is not None else ""
            toks = _tokens(body, 1)
            if i is None or not toks or _parse_real(toks[0][2]) is None:
                where = i if i is not None else (self.sig[-1] if self.sig else None)
                raise self.error(where, "F_TBL", f"the spring force table has {r} rows",
                                 f"NKInpSt = {n} rows of 6 numbers (X F_X Y F_Y Z F_Z)")
            vals = _row_numbers(body)
            if vals is None:
                bad = [t for _, _, t in _tokens(body, 6) if _parse_real(t) is None]
                msg = f"{bad[0]!r} is not a number" if bad else "fewer than 6 numbers"
                raise self.error(i, "F_TBL", f"row {r + 1}: {msg}", "6 numbers: X F_X Y F_Y Z F_Z")
            self.pos += 1
            rows.append(vals)
            self.p.table_rows.append(i)
        i = self.peek()
        if i is not None and _row_numbers(_body(self.lines[i])) is not None:
            raise self.error(i, "F_TBL", f"the spring force table has more than NKInpSt = {n} rows",
                             "NKInpSt equal to the number of rows")
        self.p.table = np.array(rows, dtype=float).reshape(n, 6)

    def tmdi_block(self, names):
        """Inline TMDI lines: parsed when the next line names a TMDI field."""
        i = self.peek()
        if i is None or self.name_at_tmdi(i) is None:
            return False
        for n in names:
            self.p.tmdi_lines.append(self.value(_R, n))
        return True

    def name_at_tmdi(self, i):
        toks = _tokens(_body(self.lines[i]), 2)
        if len(toks) < 2:
            return None
        name = _clean_name(toks[1][2]).lower()
        return next((n for n in TMDI_FIELDS if n.lower() == name), None)

    def extra_files(self, first):
        self.p.files.append((self.p.raw["PrescribedForcesFile"], first))
        while True:
            i = self.peek()
            if i is None:
                return
            # an extra file line names PrescribedForcesFile, or is a quoted name alone
            toks = _tokens(_body(self.lines[i]), 2)
            if not toks:
                return
            named = len(toks) == 2 and _clean_name(toks[1][2]).lower().startswith("prescribedforcesfile")
            bare = toks[0][2][:1] in "\"'" and (len(toks) == 1 or toks[1][2].startswith("-"))
            if not (named or bare):
                return
            if len(self.p.files) >= MAX_POINTS:
                raise self.error(i, "PrescribedForcesFile", f"more than {MAX_POINTS} prescribed-force files",
                                 f"at most {MAX_POINTS} (one per mesh point)")
            self.pos += 1
            text, _ = self._convert(i, "file", "PrescribedForcesFile", toks[0][2])
            self.p.files.append((text, i))

    def trailing(self):
        """The StC INERTER (TMDI) section after the prescribed-force file lines, if any."""
        k, header = 0, None
        while True:
            i = self.peek(k)
            if i is None or not _is_separator(self.lines[i]):
                break
            up = self.lines[i].upper()
            if "INERTER" in up or "TMDI" in up:
                header = i
            k += 1
        i = self.peek(k)
        if i is None or self.name_at_tmdi(i) is None:
            if header is not None:
                raise self.error(header, "StC_T_X", "the StC INERTER (TMDI) section has no TMDI lines",
                                 "six lines StC_T_X, StC_T_Y, StC_T_Z, StC_X_b, StC_Y_b, StC_Z_b")
            return
        if self.p.layout == "inline":
            raise self.error(i, self.name_at_tmdi(i), "the TMDI fields are given twice (inline and in a "
                             "trailing section)", "one of the two layouts")
        self.pos += k
        self.p.trailing_header = header
        seen = set()
        for _ in TMDI_FIELDS:
            i = self.peek()
            name = self.name_at_tmdi(i) if i is not None else None
            if name is None or name in seen:
                missing = [n for n in TMDI_FIELDS if n not in seen]
                where = i if i is not None else self.sig[-1]
                got = f" (found {name} twice)" if name in seen else ""
                raise self.error(where, missing[0], f"the TMDI section lacks {', '.join(missing)}{got}",
                                 "six lines StC_T_X, StC_T_Y, StC_T_Z, StC_X_b, StC_Y_b, StC_Z_b")
            seen.add(name)
            self.p.tmdi_lines.append(self.value(_R, name))
        self.p.layout = "trailing"

    # -- the whole deck -------------------------------------------------------------------
    def parse(self):
        try:
            return self._parse()
        except DeckError:
            if self.looks_like_namelist():     # the field-by-field message would only confuse
                raise self.error(None, "", "looks like a Fortran namelist; convert it first with "
                                 f"stc-tmdi convert {self.where} --to deck") from None
            raise

    def looks_like_namelist(self, first=5):
        """A line starting with & among the first non-blank, non-comment lines (``&stc_input``)."""
        heads = [ln.strip() for ln in self.lines if ln.strip() and not ln.strip().startswith("!")]
        return any(h.startswith("&") for h in heads[:first])

    def _parse(self):
        items = _LAYOUT
        for k, item in enumerate(items):
            nxt = next((it[1] for it in items[k + 1:] if len(it) == 2 and it[0] != "hdr"), "F_TBL")
            tag = item[0]
            if tag == "hdr":
                self.header(item[1], nxt)
            elif tag == "sep":
                self.separator(nxt)
            elif tag == "T":
                if self.tmdi_block(_T_FIELDS):
                    self.p.layout = "inline"
            elif tag == "B":
                i = self.peek()
                found = i is not None and self.name_at_tmdi(i) is not None
                if self.p.layout == "inline" or found:
                    if self.p.layout != "inline":
                        raise self.error(i, "StC_T_X", f"{self.name_at_tmdi(i)} is inline but StC_T_X, StC_T_Y "
                                         "and StC_T_Z are not after StC_P_Z", "StC_T_X/Y/Z after StC_P_Z")
                    if not self.tmdi_block(_B_FIELDS):
                        self.value(_R, "StC_X_b")          # reports the line found instead
            elif tag == "table":
                self.table()
            else:
                i = self.value(tag, item[1])
                if item[1] == "StC_DOF_MODE":
                    rest = _tokens(_body(self.lines[i]), 2)
                    self.p.dof_desc = _body(self.lines[i])[rest[1][1]:]
                if item[1] == "PrescribedForcesFile":
                    self.extra_files(i)
        self.trailing()
        return self.p


