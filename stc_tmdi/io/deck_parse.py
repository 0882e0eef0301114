"""Parser of OpenFAST StC decks: one positional pass over the lines, names checked.

The parser follows OpenFAST's reader (StC_ParseInputFileInfo): comment and blank lines are dropped
(ProcessComFile), then the lines are read in the fixed order of the layout table
(stc_tmdi.io.deck_layout), each value line as ``VALUE  NAME  - description``.  Unlike OpenFAST it
says which line is missing, extra or out of order.  It keeps, for every field, where its value is
on its line, so that the Deck can rewrite a value in place.

Interface: ``parse(lines, where)`` returns a :class:`ParsedDeck` (of :class:`Slot`) or raises
DeckError; nothing else here is meant for other modules.
"""
import numpy as np

from . import deck_text as tx
from .deck_layout import ALIASES, B_FIELDS, LAYOUT, MATCH, MAX_POINTS, PATH_LEN, PRELD_LEN, T_FIELDS, TMDI_FIELDS
from ..errors import DeckError, clip

_R = "real"


# ---------------------------------------------------------------------------------------------
# The parser: one pass over the significant lines, positional like OpenFAST, names checked.
# ---------------------------------------------------------------------------------------------
class Slot:
    """Where a field's value is on its line: line index, value span, name start, value text."""
    __slots__ = ("index", "start", "end", "name_start", "texts", "quoted", "spelling")

    def __init__(self, index, start, end, name_start, texts, quoted, spelling):
        self.index, self.start, self.end, self.name_start = index, start, end, name_start
        self.texts, self.quoted, self.spelling = texts, quoted, spelling


class ParsedDeck:
    """Everything the parser found; a Deck wraps one.  Line indices are 0-based into the lines
    given to parse(); raw values are as the file writes them (its mode codes)."""

    def __init__(self):
        self.raw = {}           # deck name -> raw parsed value (file codes)
        self.slots = {}         # deck name -> Slot
        self.files = []         # [(text as written, line index)]
        self.table = None       # (n, 6) array
        self.table_rows = []    # line indices of the rows
        self.table_units = None  # line index of the units line (rows follow it)
        self.layout = "mainline"
        self.trailing_header = None
        self.tmdi_lines = []    # line indices of TMDI lines (any layout)
        self.dof_desc = ""


class _Parser:
    """One pass over a deck's lines; ``parse()`` returns a ParsedDeck or raises DeckError."""

    def __init__(self, lines, where):
        self.lines = lines
        self.where = where
        self.sig = [i for i, ln in enumerate(lines) if tx.significant(ln)]
        self.pos = 0
        self.p = ParsedDeck()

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
        toks = tx.tokens(tx.body(self.lines[i]), 2)
        if len(toks) < 2:
            return None
        return ALIASES.get(tx.clean_name(toks[1][2]).lower())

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
        if name is not None and not tx.is_separator(self.lines[i]):
            if name == next_field:
                raise self.error(i, next_field, f"the section separator line before {next_field} is missing",
                                 f"a line starting with --- before {next_field}")
            raise self.error(i, name, f"found {name} where the section separator before {next_field} "
                             "belongs (a line is extra or out of order)",
                             f"a line starting with --- before {next_field}")

    def value(self, kind, field):
        i = self.take(field)
        body = tx.body(self.lines[i])
        if tx.is_separator(body):
            raise self.error(i, field, f"found a section separator where {field} belongs (a line is missing)",
                             f"a line `VALUE  {field}  - description`")
        if kind == "chan":
            return self._chan(i, body, field)
        toks = tx.tokens(body, 2)
        names = MATCH[field]
        if len(toks) < 2:
            if toks and tx.clean_name(toks[0][2]).lower() in names:
                raise self.error(i, field, "no value before the name", self._expect(kind, field))
            raise self.error(i, field, f"no field name after the value {clip(toks[0][2])!r}" if toks else "empty line",
                             f"`VALUE  {field}  - description`")
        (s, e, vtok), (ns, _, ntok) = toks
        name = tx.clean_name(ntok)
        if name.lower() not in names:
            if tx.clean_name(vtok).lower() in names:
                raise self.error(i, field, "no value before the name", self._expect(kind, field))
            if vtok[:1] in "\"'" and any(w.lower() in names for w in vtok.split()[1:]):
                # the quote of the value runs over the name: its closing quote is missing
                raise self.error(i, field, f"unterminated quote in {clip(vtok.split()[0])!r}", self._expect(kind, field))
            self._wrong_name(i, name, field)
        value, quoted = self._convert(i, kind, field, vtok)
        self.p.raw[field] = value
        self.p.slots[field] = Slot(i, s, e, ns, [vtok], quoted, name)
        return i

    def _wrong_name(self, i, name, field):
        other = ALIASES.get(name.lower())
        if other is not None or name in TMDI_FIELDS:
            raise self.error(i, field, f"found {name} where {field} belongs "
                             "(a line is missing, extra or out of order)", field)
        raise self.error(i, field, f"wrong field name {clip(name)!r}" if name else "no field name", field)

    @staticmethod
    def _expect(kind, field):
        return {"bool": "a flag: True or False", "int": "an integer", "dof": "an integer mode code",
                "cmode": "an integer mode code", "real": "a real number such as 2800, 1e5 or 1.0E+05",
                "preld": '"gravity", "none" or a number', "file": "a quoted file name",
                "chan": "one integer, or one per mesh point"}.get(kind, field)

    def _convert(self, i, kind, field, tok):
        text, quoted, closed = tx.unquote(tok)
        if not closed:
            raise self.error(i, field, f"unterminated quote in {clip(tok)!r}", self._expect(kind, field))
        if kind in ("preld", "file"):
            if any(ord(c) < 32 for c in text):
                raise self.error(i, field, "control character in the text", self._expect(kind, field))
            if kind == "preld":
                if len(text) > PRELD_LEN or not text.isascii():
                    raise self.error(i, field, f"{clip(text)!r} is not readable as a pre-load",
                                     self._expect(kind, field))
                if not quoted and tx.parse_real(text) is not None:
                    return tx.parse_real(text), False
                return text, quoted
            if len(text) > PATH_LEN:
                raise self.error(i, field, f"file name of {len(text)} characters", f"at most {PATH_LEN}")
            return text, quoted
        if quoted:
            raise self.error(i, field, f"quoted text {clip(tok)!r} where a value belongs", self._expect(kind, field))
        if kind == "bool":
            v = tx.parse_bool(text)
        elif kind in ("int", "dof", "cmode"):
            v = tx.parse_int(text)
        else:
            v = tx.parse_real(text)
        if v is None:
            what = {"bool": "a flag", "real": "a finite number"}.get(kind, "an integer")
            raise self.error(i, field, f"{clip(text)!r} is not {what}", self._expect(kind, field))
        return v, False

    def _chan(self, i, body, field):
        toks = tx.tokens(body, MAX_POINTS + 2)
        vals = []
        for s, e, t in toks:
            v = tx.parse_int(t)
            if v is None:
                break
            vals.append((s, e, t, v))
        if not vals:
            first = toks[0][2] if toks else ""
            if tx.clean_name(first).lower() == "stc_cchan":
                raise self.error(i, field, "no value before the name", self._expect("chan", field))
            raise self.error(i, field, f"{clip(first)!r} is not an integer", self._expect("chan", field))
        if len(vals) > MAX_POINTS:
            raise self.error(i, field, f"more than {MAX_POINTS} control channels",
                             f"at most {MAX_POINTS} (one per mesh point)")
        if len(toks) <= len(vals):
            raise self.error(i, field, "no field name after the values", "`CHANNEL(S)  StC_CChan  - description`")
        ns, ntok = toks[len(vals)][0], toks[len(vals)][2]
        name = tx.clean_name(ntok)
        if name.lower() != "stc_cchan":
            self._wrong_name(i, name, field)
        self.p.raw[field] = [v for *_, v in vals]
        self.p.slots[field] = Slot(i, vals[0][0], vals[-1][1], ns, [t for _, _, t, _ in vals], False, name)
        return i

    def table(self):
        n = self.p.raw["NKInpSt"]
        if n < 0:
            raise self.error(self.p.slots["NKInpSt"].index, "NKInpSt", f"{n} stations", "0 or more")
        # separator, names line, units line: OpenFAST skips them without looking
        for what in ("the table's section separator", "the table's names line", "the table's units line"):
            i = self.take("F_TBL")
            if tx.row_numbers(tx.body(self.lines[i])) is not None:
                raise self.error(i, "F_TBL", f"a table row where {what} belongs (a line is missing)",
                                 "a separator, a names line and a units line before the rows")
        self.p.table_units = i
        rows = []
        for r in range(n):
            i = self.peek()
            body = tx.body(self.lines[i]) if i is not None else ""
            toks = tx.tokens(body, 1)
            if i is None or not toks or tx.parse_real(toks[0][2]) is None:
                where = i if i is not None else (self.sig[-1] if self.sig else None)
                raise self.error(where, "F_TBL", f"the spring force table has {r} rows",
                                 f"NKInpSt = {n} rows of 6 numbers (X F_X Y F_Y Z F_Z)")
            vals = tx.row_numbers(body)
            if vals is None:
                bad = [t for _, _, t in tx.tokens(body, 6) if tx.parse_real(t) is None]
                msg = f"{clip(bad[0])!r} is not a number" if bad else "fewer than 6 numbers"
                raise self.error(i, "F_TBL", f"row {r + 1}: {msg}", "6 numbers: X F_X Y F_Y Z F_Z")
            self.pos += 1
            rows.append(vals)
            self.p.table_rows.append(i)
        i = self.peek()
        if i is not None and tx.row_numbers(tx.body(self.lines[i])) is not None:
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
        toks = tx.tokens(tx.body(self.lines[i]), 2)
        if len(toks) < 2:
            return None
        name = tx.clean_name(toks[1][2]).lower()
        return next((n for n in TMDI_FIELDS if n.lower() == name), None)

    def extra_files(self, first):
        self.p.files.append((self.p.raw["PrescribedForcesFile"], first))
        while True:
            i = self.peek()
            if i is None:
                return
            # an extra file line names PrescribedForcesFile, or is a quoted name alone
            toks = tx.tokens(tx.body(self.lines[i]), 2)
            if not toks:
                return
            named = len(toks) == 2 and tx.clean_name(toks[1][2]).lower().startswith("prescribedforcesfile")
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
            if i is None or not tx.is_separator(self.lines[i]):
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
        items = LAYOUT
        for k, item in enumerate(items):
            nxt = next((it[1] for it in items[k + 1:] if len(it) == 2 and it[0] != "hdr"), "F_TBL")
            tag = item[0]
            if tag == "hdr":
                self.header(item[1], nxt)
            elif tag == "sep":
                self.separator(nxt)
            elif tag == "T":
                if self.tmdi_block(T_FIELDS):
                    self.p.layout = "inline"
            elif tag == "B":
                i = self.peek()
                found = i is not None and self.name_at_tmdi(i) is not None
                if self.p.layout == "inline" or found:
                    if self.p.layout != "inline":
                        raise self.error(i, "StC_T_X", f"{self.name_at_tmdi(i)} is inline but StC_T_X, StC_T_Y "
                                         "and StC_T_Z are not after StC_P_Z", "StC_T_X/Y/Z after StC_P_Z")
                    if not self.tmdi_block(B_FIELDS):
                        self.value(_R, "StC_X_b")          # reports the line found instead
            elif tag == "table":
                self.table()
            else:
                i = self.value(tag, item[1])
                if item[1] == "StC_DOF_MODE":
                    rest = tx.tokens(tx.body(self.lines[i]), 2)
                    self.p.dof_desc = tx.body(self.lines[i])[rest[1][1]:]
                if item[1] == "PrescribedForcesFile":
                    self.extra_files(i)
        self.trailing()
        return self.p




def parse(lines, where):
    """The ParsedDeck of a deck's lines (each with its end of line); ``where`` names the file in
    errors.  Raises DeckError at the first line that is not as OpenFAST reads it."""
    return _Parser(lines, where).parse()
