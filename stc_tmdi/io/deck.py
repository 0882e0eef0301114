"""Read, validate and write OpenFAST StC decks (StC input files), TMDI fields included.

A :class:`Deck` keeps the lines of its file exactly as read: writing an unchanged deck reproduces
the file byte for byte, and setting a value rewrites only that value's text on its line (the
description stays).  Fields are read and set by their deck names (``deck["StC_X_K"]``), both
spellings of the renamed fields accepted (``StC_XY_M`` = ``StC_Omni_M``, ``PrescribedForcesCoord``
= ``PrescribedForcesCoordSys``).  Mode codes are always the current OpenFAST codes in the API,
whatever code list the file uses (see :func:`read_deck`).

Three layouts hold the six TMDI fields (DESIGN.md): ``"mainline"`` (none: a TMD), ``"inline"``
(``StC_T_X/Y/Z`` after ``StC_P_Z``, ``StC_X_b/Y_b/Z_b`` after ``StC_Z_C``, as in the paper
authors' OpenFAST branch) and ``"trailing"`` (a ``StC INERTER (TMDI)`` section after
``PrescribedForcesFile``).

The reader checks what it parses (names, line counts, numbers, booleans, table length,
prescribed-force files, mode codes); the rules of stc-notes.md are checked once, by the C core
(``stc_tmdi.core.validate_fields``), and reported here at the line of the field they blame.
"""
import importlib
import math
import numbers
import os
import re
import warnings

import numpy as np

from .._registry import TYPES
from .deck_parse import (CMODES, DOF_MODES, KINDS, MAX_POINTS, TMDI_FIELDS, _ALIASES, _B_FIELDS, _CURRENT_CODES,
                         _CURRENT_LIST, _EXPECTED_CODES, _EXTRA_FILE_DESC, _INT32, _LAYOUT, _LAYOUTS, _OLD_LIST,
                         _OLD_TO_CURRENT, _PATH_LEN, _PRELD_LEN, _REGISTRY_TO_DECK, _T_FIELDS, _TMDI_DESC,
                         _TRAILING_HEADER, _body, _eol, _fmt_bool, _fmt_real, _format_like, _Parser, _place,
                         _row_numbers, _significant, _tokens, _unquote)
from .deck_template import TEMPLATE as _TEMPLATE
from ..errors import DeckError, StcError, StcWarning

__all__ = ["Deck", "DeckKeyError", "read_deck", "write_deck", "new_deck", "DOF_MODES", "CMODES", "TMDI_FIELDS"]

# ---------------------------------------------------------------------------------------------
# The Deck
# ---------------------------------------------------------------------------------------------
class DeckKeyError(DeckError, KeyError):
    """An unknown field name (a DeckError that is also a KeyError, so ``in`` and ``get`` work)."""

    def __str__(self):
        return Exception.__str__(self)


def _resolve_codes(dof_codes, desc, omni_spelling):
    """('current'|'old', reason for a warning or None)."""
    if dof_codes in ("current", "old"):
        return dof_codes, None
    if dof_codes != "auto":
        raise StcError(f"dof_codes={dof_codes!r}; expected 'auto', 'current' or 'old'")
    old, cur = _OLD_LIST.search(desc), _CURRENT_LIST.search(desc)
    if old and not cur:
        return "old", ("its StC_DOF_MODE description lists the older OpenFAST codes (3: TLCD; 4: prescribed; "
                       "5: external force)")
    if not old and not cur and omni_spelling.lower() == "stc_xy_m":
        return "old", ("its StC_DOF_MODE description lists no codes and it names the omni mass StC_XY_M, "
                       "as OpenFAST before 5.0 did")
    return "current", None


class Deck:
    """An StC deck: its lines as read, and its fields by their deck names.

    Get and set fields with ``deck[name]`` (deck names; ``StC_XY_M``/``StC_Omni_M`` and
    ``PrescribedForcesCoord``/``PrescribedForcesCoordSys`` are the same field; ``StC_Z_PreLd`` is a
    string or a number as written; ``StC_CChan`` a list of ints; ``PrescribedForcesFile`` the first
    file as written; ``F_TBL`` the spring force table).  Mode codes are the current OpenFAST codes
    whatever the file uses (``deck.codes`` says which list the file uses; setting a mode writes the
    file's code).  The six TMDI fields read 0 when the deck has none; setting one non-zero in a
    mainline deck adds them in the inline layout.
    """

    def __init__(self, lines, parsed, path, codes, n_points=None):
        self._lines = list(lines)
        self._p = parsed
        self.path = path
        self.codes = codes
        self._n_points = n_points
        self._series = None

    # -- construction --------------------------------------------------------------------
    @classmethod
    def _from_lines(cls, lines, path, dof_codes="auto", n_points=None, warn=True):
        where = str(path) if path is not None else "<new deck>"
        p = _Parser(lines, where).parse()
        omni = p.slots["StC_Omni_M"].spelling
        codes, reason = _resolve_codes(dof_codes, p.dof_desc, omni)
        for name in ("StC_DOF_MODE", "StC_CMODE"):
            v = p.raw[name]
            known = _OLD_TO_CURRENT[name] if codes == "old" else _CURRENT_CODES[name]
            if v not in known:
                what = "DOF mode" if name == "StC_DOF_MODE" else "control mode"
                raise DeckError(where, p.slots[name].index + 1, name, f"unknown {what} {v}",
                                _EXPECTED_CODES[(name, codes)])
        deck = cls(lines, p, path, codes, n_points)
        deck._check_points()
        if reason and warn:
            mode = p.raw["StC_DOF_MODE"]
            warnings.warn(f"{where}: read with the older OpenFAST mode codes because {reason}: StC_DOF_MODE "
                          f"{mode} means {DOF_MODES[deck.dof_mode]} (current code {deck.dof_mode}); pass "
                          "dof_codes='current' (--dof-codes current on the command line) to read the "
                          "current codes", StcWarning, stacklevel=3)
        return deck

    def _reparse(self, lines):
        """A deck of new lines with this deck's code list, path and mesh-point count."""
        return Deck._from_lines(lines, self.path, self.codes, self._n_points, warn=False)

    def _replace(self, lines):
        new = self._reparse(lines)
        self._lines, self._p = new._lines, new._p
        self._series = None

    def copy(self):
        """An independent copy."""
        return self._reparse(self._lines)

    # -- where ---------------------------------------------------------------------------
    @property
    def _where(self):
        return str(self.path) if self.path is not None else "<new deck>"

    @property
    def layout(self):
        """'mainline' (no TMDI lines), 'inline' or 'trailing'."""
        return self._p.layout

    @property
    def text(self):
        """The deck's text, exactly as it would be written."""
        return "".join(self._lines)

    def line_of(self, name):
        """1-based line number of a field's line (F_TBL: the first row), or None when it has none."""
        key = _ALIASES.get(str(name).lower(), str(name))
        if key == "F_TBL":
            rows = self._p.table_rows
            return rows[0] + 1 if rows else self._p.slots["NKInpSt"].index + 1
        slot = self._p.slots.get(key)
        return None if slot is None else slot.index + 1

    # -- mesh points ---------------------------------------------------------------------
    @property
    def n_points(self):
        """Mesh points: as given to read_deck, else one per StC_CChan value or prescribed file."""
        if self._n_points is not None:
            return self._n_points
        return max(len(self._p.raw["StC_CChan"]), len(self._p.files), 1)

    def _check_points(self):
        n = self._n_points
        if n is None:
            return
        if not 1 <= n <= MAX_POINTS:
            raise StcError(f"n_points={n}; expected 1 to {MAX_POINTS}")
        chans = self._p.raw["StC_CChan"]
        if len(chans) not in (1, n):
            raise DeckError(self._where, self.line_of("StC_CChan"), "StC_CChan",
                            f"{len(chans)} control channels for {n} mesh points", f"1 or {n}")
        if self.dof_mode == 6 and len(self._p.files) not in (1, n):
            raise DeckError(self._where, self.line_of("PrescribedForcesFile"), "PrescribedForcesFile",
                            f"{len(self._p.files)} prescribed-force files for {n} mesh points", f"1 or {n}")

    # -- mapping interface ---------------------------------------------------------------
    def _key(self, name):
        key = _ALIASES.get(str(name).lower())
        if key is None:
            raise DeckKeyError(self._where, None, str(name), "not a field of an StC deck",
                               "a deck field name such as StC_X_K")
        return key

    def keys(self):
        """The deck names of the fields (current spellings, TMDI fields included), in deck order."""
        return list(_DECK_ORDER)

    def __iter__(self):
        return iter(self.keys())

    def __len__(self):
        return len(_DECK_ORDER)

    def __contains__(self, name):
        return str(name).lower() in _ALIASES

    def items(self):
        return [(k, self[k]) for k in self.keys()]

    def get(self, name, default=None):
        try:
            return self[name]
        except DeckKeyError:
            return default

    def __getitem__(self, name):
        key = self._key(name)
        if key == "F_TBL":
            return self.spring_table
        if key in TMDI_FIELDS and key not in self._p.raw:
            return 0.0
        v = self._p.raw[key]
        if key in _OLD_TO_CURRENT and self.codes == "old":
            return _OLD_TO_CURRENT[key][v]
        if key == "StC_CChan":
            return list(v)
        return v

    def __setitem__(self, name, value):
        key = self._key(name)
        if key == "F_TBL":
            self.spring_table = value
            return
        if key == "NKInpSt":
            n = self._int(key, value)
            if n != self._p.raw["NKInpSt"]:
                raise DeckError(self._where, self.line_of(key), key, "NKInpSt follows the table",
                                "set deck['F_TBL'] (or deck.spring_table) to a table of the rows wanted")
            return
        if key == "PrescribedForcesFile":
            self._set_files(value)
            return
        if key in TMDI_FIELDS and key not in self._p.slots:
            v = self._real(key, value)
            if v == 0.0:
                return
            self._replace(_relayout(self, "inline"))
        kind = KINDS[key]
        slot = self._p.slots[key]
        body = _body(self._lines[slot.index])
        text = self._format(key, kind, value, slot)
        if self._same(key, kind, value):
            return                      # an equal value keeps its text (2.8E4 stays 2.8E4)
        new = _place(body, slot.start, slot.end, slot.name_start, text)
        if new == body:
            return
        lines = list(self._lines)
        lines[slot.index] = new + _eol(self._lines[slot.index])
        self._replace(lines)

    # -- value formatting for set ------------------------------------------------------------
    def _same(self, key, kind, value):
        old = self[key]
        if kind == "chan":
            return old == ([int(value)] if isinstance(value, numbers.Real) else [int(v) for v in value])
        if kind == "preld" and isinstance(old, str) != isinstance(value, str):
            return False
        return type(old) is not bool and old == value or type(old) is bool and old is bool(value)

    def _err(self, key, message, expected):
        return DeckError(self._where, self.line_of(key), key, message, expected)

    def _int(self, key, value):
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
            raise self._err(key, f"{value!r} is not an integer", "an integer")
        if isinstance(value, numbers.Integral):
            v = int(value)
        elif math.isfinite(float(value)) and float(value) == int(float(value)):
            v = int(float(value))
        else:
            raise self._err(key, f"{value!r} is not an integer", "an integer")
        if not _INT32[0] <= v <= _INT32[1]:
            raise self._err(key, f"{v} is out of range", "a 32-bit integer")
        return v

    def _real(self, key, value):
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
            raise self._err(key, f"{value!r} is not a number", "a finite real number")
        v = float(value)
        if not math.isfinite(v):
            raise self._err(key, f"{value!r} is not finite", "a finite real number")
        return v

    def _format(self, key, kind, value, slot):
        if kind == "bool":
            if isinstance(value, (bool, np.bool_)) or (isinstance(value, numbers.Integral) and value in (0, 1)):
                return _fmt_bool(bool(value), slot.texts[0])
            raise self._err(key, f"{value!r} is not a flag", "True or False")
        if kind in ("int", "dof", "cmode"):
            v = self._int(key, value)
            if kind in ("dof", "cmode"):
                if v not in _CURRENT_CODES[key]:
                    raise self._err(key, f"unknown mode {v}", _EXPECTED_CODES[(key, "current")])
                if self.codes == "old":
                    back = {c: o for o, c in _OLD_TO_CURRENT[key].items()}
                    if v not in back:
                        raise self._err(key, f"mode {v} ({(DOF_MODES if kind == 'dof' else CMODES)[v]}) has no "
                                        "code in the older OpenFAST code list this deck uses",
                                        "a mode of that list, or a deck in the current format (new_deck)")
                    v = back[v]
            return str(v)
        if kind == "real":
            return _fmt_real(self._real(key, value))
        if kind == "preld":
            if isinstance(value, str):
                if not value.isascii() or len(value) > _PRELD_LEN or any(c in value for c in "\"'\r\n"):
                    raise self._err(key, f"{value!r} cannot be written as a pre-load", '"gravity", "none" or a number')
                return f'"{value}"'
            return _fmt_real(self._real(key, value))
        if kind == "chan":
            try:
                vals = [self._int(key, v) for v in ([value] if isinstance(value, numbers.Real) else list(value))]
            except TypeError:
                raise self._err(key, f"{value!r} is not a list of integers", "an integer per mesh point")
            if not 1 <= len(vals) <= MAX_POINTS:
                raise self._err(key, f"{len(vals)} channels", f"1 to {MAX_POINTS}")
            return " ".join(str(v) for v in vals)
        raise self._err(key, "cannot be set", "")   # pragma: no cover

    def _set_files(self, value):
        files = [value] if isinstance(value, (str, os.PathLike)) else list(value)
        if not 1 <= len(files) <= MAX_POINTS:
            raise self._err("PrescribedForcesFile", f"{len(files)} files", f"1 to {MAX_POINTS}")
        texts = []
        for f in files:
            f = os.fspath(f) if isinstance(f, os.PathLike) else f
            if not isinstance(f, str) or not f or '"' in f or any(ord(c) < 32 for c in f) or len(f) > _PATH_LEN:
                raise self._err("PrescribedForcesFile", f"{f!r} cannot be written as a file name",
                                "a file name without quotes or control characters")
            texts.append(f)
        if texts == self.prescribed_files:
            return
        lines = list(self._lines)
        old = self._p.files
        first = old[0][1]
        slot = self._p.slots["PrescribedForcesFile"]
        body = _body(lines[first])
        lines[first] = _place(body, slot.start, slot.end, slot.name_start, f'"{texts[0]}"') + _eol(lines[first])
        # rewrite or drop the extra lines, add new ones after the last
        extra_idx = [i for _, i in old[1:]]
        new_extra = []
        for k, t in enumerate(texts[1:], start=2):
            new_extra.append(_format_like(lines[first], f'"{t}"', "PrescribedForcesFile",
                                          _EXTRA_FILE_DESC.format(n=k)))
        for k, i in enumerate(extra_idx):
            if k < len(texts) - 1 and _unquote(_tokens(_body(lines[i]), 1)[0][2])[0] == texts[k + 1]:
                new_extra[k] = lines[i]      # unchanged: keep the line as it was
        out = []
        for i, line in enumerate(lines):
            if i in extra_idx:
                continue
            out.append(line)
            if i == first:
                if new_extra and not _eol(out[-1]):
                    out[-1] += "\n"
                out.extend(new_extra)
        self._replace(out)

    # -- typed views ---------------------------------------------------------------------
    @property
    def dof_mode(self):
        """StC_DOF_MODE in the current OpenFAST codes."""
        return self["StC_DOF_MODE"]

    @property
    def cmode(self):
        """StC_CMODE in the current OpenFAST codes."""
        return self["StC_CMODE"]

    @property
    def spring_table(self):
        """The spring force table, an (NKInpSt, 6) array of X F_X Y F_Y Z F_Z (m, N); a copy."""
        return self._p.table.copy()

    @spring_table.setter
    def spring_table(self, table):
        try:
            t = np.asarray(table, dtype=float)
        except (TypeError, ValueError):
            raise self._err("F_TBL", "not a table of numbers", "an (n, 6) array")
        if t.ndim != 2 or t.shape[1] != 6 or not np.all(np.isfinite(t)):
            raise self._err("F_TBL", f"array of shape {t.shape}", "an (n, 6) array of finite numbers")
        _set_table(self, t)

    @property
    def prescribed_files(self):
        """The prescribed-force file names as written (one, or one per mesh point)."""
        return [t for t, _ in self._p.files]

    @property
    def prescribed_paths(self):
        """The prescribed-force files resolved relative to the deck's folder."""
        base = os.path.dirname(os.path.abspath(self.path)) if self.path is not None else os.getcwd()
        return [t if os.path.isabs(t) else os.path.join(base, t) for t in self.prescribed_files]

    @property
    def prescribed_forces(self):
        """Prescribed force series, one (n, 7) array (time, FX, FY, FZ, MX, MY, MZ) per mesh point;
        empty unless StC_DOF_MODE is 6 (prescribed force)."""
        if self.dof_mode != 6:
            return []
        key = (tuple(self.prescribed_paths), self.n_points)
        if self._series is None or self._series[0] != key:
            series = [_read_series(self, k) for k in range(len(self._p.files))]
            if len(series) == 1:
                series = series * self.n_points
            self._series = (key, series)
        return [s.copy() for s in self._series[1]]

    @property
    def is_tmdi(self):
        """True when an enabled axis has inertance > 0 (only StC_DOF_MODE 1 uses inertance)."""
        if self.dof_mode != 1:
            return False
        return any(self[d] and self[b] > 0 for d, b in zip(("StC_X_DOF", "StC_Y_DOF", "StC_Z_DOF"), _B_FIELDS))

    def fields(self, n_points=None):
        """The fields keyed by the registry's InputFile names, for stc_tmdi.Model and the C core.

        ``StC_Z_PreLdC`` is the pre-load text, ``StC_CChan`` a list of ints (broadcast to
        ``n_points`` when one value is given and n_points is), ``F_TBL`` the (NKInpSt, 6) array,
        ``PrescribedForcesFile`` the first file resolved relative to the deck, modes current codes,
        the TMDI fields 0 when the deck has none.
        """
        out = {}
        for name, *_ in TYPES["InputFile"]:
            key = _REGISTRY_TO_DECK.get(name, name)
            if key == "StC_Z_PreLd":
                slot = self._p.slots[key]
                out[name] = _unquote(slot.texts[0])[0]
            elif key == "F_TBL":
                out[name] = np.ascontiguousarray(self.spring_table)
            elif key == "StC_CChan":
                ch = self["StC_CChan"]
                out[name] = ch * n_points if (n_points and len(ch) == 1) else ch
            elif key == "PrescribedForcesFile":
                out[name] = self.prescribed_paths[0]
            elif key in KINDS:
                out[name] = self[key]
            else:
                raise StcError(f"registry field {name} is not known to the deck reader", field=name)
        return out

    def __repr__(self):
        return (f"<Deck {self._where}: mode {self.dof_mode} ({DOF_MODES[self.dof_mode]}), "
                f"{'TMDI' if self.is_tmdi else 'TMD'}, layout {self.layout}, {self.codes} codes>")


def _deck_order():
    out = []
    for item in _LAYOUT:
        if item[0] == "T":
            out.extend(_T_FIELDS)
        elif item[0] == "B":
            out.extend(_B_FIELDS)
        elif item[0] == "table":
            out.append("F_TBL")
        elif len(item) == 2 and item[0] != "hdr":
            out.append(item[1])
    return out


_DECK_ORDER = _deck_order()      # the fields in the order of an inline deck


# ---------------------------------------------------------------------------------------------
# Line surgery: table, layouts
# ---------------------------------------------------------------------------------------------
def _row_text(row, like):
    toks = _tokens(_body(like), 6) if like is not None else []
    width = max((e - s for s, e, _ in toks), default=14)
    return "  ".join(f"{_fmt_real(v):>{width}}" for v in row)


def _set_table(deck, t):
    p = deck._p
    lines = list(deck._lines)
    old_rows = p.table_rows
    like = lines[old_rows[0]] if old_rows else None
    eol = _eol(lines[p.table_units]) or "\n"
    new_rows = []
    for r, row in enumerate(t):
        if r < len(old_rows) and np.array_equal(p.table[r], row):
            new_rows.append(lines[old_rows[r]])            # unchanged row: keep its text
        else:
            new_rows.append(_row_text(row, like) + eol)
    if len(t) != len(old_rows):            # the NKInpSt line follows the row count
        slot = p.slots["NKInpSt"]
        body = _body(lines[slot.index])
        lines[slot.index] = _place(body, slot.start, slot.end, slot.name_start, str(len(t))) + _eol(lines[slot.index])
    drop = set(old_rows)
    anchor = old_rows[-1] if old_rows else p.table_units
    out = []
    for i, line in enumerate(lines):
        if i in drop and i != anchor:
            continue
        if i == anchor:
            if i not in drop:
                out.append(line if _eol(line) else line + "\n")
            out.extend(new_rows)
            continue
        out.append(line)
    deck._replace(out)


def _relayout(deck, layout):
    """The deck's lines with the TMDI fields in another layout."""
    if layout not in _LAYOUTS:
        raise StcError(f"layout={layout!r}; expected one of {', '.join(_LAYOUTS)}")
    p = deck._p
    if layout == p.layout:
        return list(deck._lines)
    vals = {n: deck[n] for n in TMDI_FIELDS}
    if layout == "mainline" and any(vals[b] != 0 for b in _B_FIELDS):
        raise DeckError(deck._where, deck.line_of("StC_X_b"), "StC_X_b",
                        "a mainline deck cannot hold the inertance: the TMDI would be lost",
                        "layout 'inline' or 'trailing' for a TMDI")
    lines = list(deck._lines)
    remove = set(p.tmdi_lines)
    if p.trailing_header is not None:
        remove.add(p.trailing_header)
    insert = {}

    def block(names, model):
        return [_format_like(lines[model], _fmt_real(vals[n]), n, _TMDI_DESC[n]) for n in names]

    pz = p.slots["StC_P_Z"].index
    if layout == "inline":
        insert[pz] = block(_T_FIELDS, pz)
        insert[p.slots["StC_Z_C"].index] = block(_B_FIELDS, p.slots["StC_Z_C"].index)
    elif layout == "trailing":
        last = p.files[-1][1]
        eol = _eol(lines[pz]) or "\n"
        insert[last] = [_TRAILING_HEADER + eol] + block(TMDI_FIELDS, pz)
    out = []
    for i, line in enumerate(lines):
        if i in remove:
            continue
        if i in insert and not _eol(line):
            line += "\n"
        out.append(line)
        out.extend(insert.get(i, []))
    return out


# ---------------------------------------------------------------------------------------------
# Prescribed-force series
# ---------------------------------------------------------------------------------------------
def _read_series(deck, k):
    text, index = deck._p.files[k]
    path = deck.prescribed_paths[k]
    where = deck._where
    expected = "a time series file of 7 columns: time, FX, FY, FZ, MX, MY, MZ"
    if not os.path.isfile(path):
        raise DeckError(where, index + 1, "PrescribedForcesFile", f"file {text!r} not found (looked for {path})",
                        expected)
    try:
        with open(path, "rb") as fh:
            data = fh.read().decode("utf-8", errors="surrogateescape")
    except OSError as exc:
        raise DeckError(where, index + 1, "PrescribedForcesFile", f"cannot read {path}: {exc.strerror}", expected)
    rows = []
    for n, line in enumerate(re.split(r"(?<=\n)", data), start=1):
        if not _significant(line):
            continue
        vals = _row_numbers(_body(line), 7)
        if vals is None:
            raise DeckError(path, n, "PrescribedForcesFile", f"{_body(line).strip()[:40]!r} is not 7 numbers",
                            "time, FX, FY, FZ, MX, MY, MZ (comment lines start with ! # or %)")
        if rows and vals[0] < rows[-1][0]:
            raise DeckError(path, n, "PrescribedForcesFile", f"time {vals[0]:g} s after {rows[-1][0]:g} s",
                            "times that do not decrease")
        rows.append(vals)
    if not rows:
        raise DeckError(path, None, "PrescribedForcesFile", "no data rows", expected)
    return np.array(rows, dtype=float)


# ---------------------------------------------------------------------------------------------
# Validation by the C core
# ---------------------------------------------------------------------------------------------
_core_missing_warned = False


def _validate(deck):
    """The rules of stc-notes.md, checked by the C core; errors at the line of their field."""
    global _core_missing_warned
    try:
        core = importlib.import_module("stc_tmdi.core.binding")
    except ImportError:
        if not _core_missing_warned:
            _core_missing_warned = True
            warnings.warn("stc_tmdi.core is not built: the deck rules of stc-notes.md were not checked",
                          StcWarning, stacklevel=3)
        return
    n = deck.n_points
    try:
        notes = core.validate_fields(deck.fields(n), n)
    except DeckError:
        raise
    except StcError as exc:
        field = getattr(exc, "field", "") or ""
        msg = str(exc)
        if field and msg.startswith(field + ":"):
            msg = msg[len(field) + 1:].strip()
        line = deck.line_of(field) if field else None
        raise DeckError(deck._where, line, _ALIASES.get(field.lower(), field) if field else "", msg) from exc
    for note in notes or ():
        # the core writes "FIELD: text": point at the field's line like an error does
        field = note.split(":", 1)[0].strip()
        line = deck.line_of(field) if field in deck else None
        warnings.warn(f"{deck._where}:{line}: {note}" if line else f"{deck._where}: {note}", StcWarning,
                      stacklevel=3)


# ---------------------------------------------------------------------------------------------
# Public functions
# ---------------------------------------------------------------------------------------------
def _read_lines(path):
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as exc:
        raise DeckError(str(path), None, "", f"cannot read the deck: {exc.strerror or exc}")
    text = data.decode("utf-8", errors="surrogateescape")
    return [ln for ln in re.split(r"(?<=\n)", text) if ln]


def read_deck(path, dof_codes="auto", n_points=None):
    """Reads an StC deck (any OpenFAST version, any TMDI layout) and checks it.

    Parameters
    ----------
    path : str or os.PathLike
        The deck.  Prescribed-force files are resolved relative to its folder.
    dof_codes : {"auto", "current", "old"}
        Code list of StC_DOF_MODE and StC_CMODE in the file.  "auto" reads the older codes of
        OpenFAST 3.5-4.2 (3 TLCD, 4 prescribed, 5 external force) when the StC_DOF_MODE
        description lists them (or lists none and the omni mass is named StC_XY_M), with a
        StcWarning; otherwise the current codes.
    n_points : int, optional
        Mesh points (blades: one per blade).  Default: one per StC_CChan value or prescribed file.

    Returns a Deck; raises DeckError naming the file, line, field and what was expected.
    """
    lines = _read_lines(path)
    deck = Deck._from_lines(lines, os.fspath(path), dof_codes, n_points)
    deck.prescribed_forces        # loads and checks the series of the prescribed mode
    _validate(deck)
    return deck


def write_deck(deck, path, layout=None, validate=True):
    """Writes a deck.

    layout None keeps the deck's lines (an unchanged deck is written byte for byte); "mainline",
    "inline" or "trailing" moves the TMDI fields (mainline refuses a non-zero inertance).  With
    validate, the deck is first checked by the C core (when it is built).
    """
    out = deck if layout is None else Deck._from_lines(_relayout(deck, layout), deck.path, deck.codes,
                                                       deck._n_points, warn=False)
    if validate:
        _validate(out)
    data = out.text.encode("utf-8", errors="surrogateescape")
    try:
        with open(path, "wb") as fh:
            fh.write(data)
    except OSError as exc:
        raise DeckError(os.fspath(path), None, "", f"cannot write the deck: {exc.strerror or exc}")


def new_deck(template=None, layout=None, title=None, **values):
    """A deck from scratch.

    template None starts from a built-in mainline deck of the current OpenFAST format with
    OpenFAST's usual descriptions (StC_DOF_MODE 1 with every axis off); a path starts from that
    deck's lines.  ``values`` are fields by deck name (or registry name), current mode codes.
    The layout follows DESIGN.md: mainline when every inertance is zero, inline otherwise
    (``layout`` overrides: "trailing" for tools that need it).  ``title`` replaces header line 2.
    """
    if template is None:
        deck = Deck._from_lines(_split(_TEMPLATE), None, "current")
    else:
        deck = read_deck(template) if not isinstance(template, Deck) else template.copy()
        deck.path = None
    if title is not None:
        t = str(title).replace("\r", " ").replace("\n", " ")
        i = [k for k, ln in enumerate(deck._lines) if _significant(ln)][1]
        lines = list(deck._lines)
        lines[i] = t + (_eol(lines[i]) or "\n")
        deck._replace(lines)
    table = values.pop("F_TBL", None)
    for key in [k for k in values if deck._key(k) in ("StC_DOF_MODE",)]:
        deck[key] = values.pop(key)     # the mode first: it decides how the others read
    for key, v in values.items():
        deck[key] = v
    if table is not None:
        deck.spring_table = table
    want = layout or ("mainline" if all(deck[b] == 0 for b in _B_FIELDS) else
                      ("trailing" if deck.layout == "trailing" else "inline"))
    if want != deck.layout:
        deck._replace(_relayout(deck, want))
    return deck


def _split(text):
    return [ln for ln in re.split(r"(?<=\n)", text) if ln]


