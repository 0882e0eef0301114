"""The Deck: an StC deck's lines exactly as read, and its fields by their deck names.

Writing an unchanged deck reproduces the file byte for byte, and setting a value rewrites only
that value's text on its line (the description stays).  The Deck gets its lines' structure from
the parser's one public call (stc_tmdi.io.deck_parse.parse).  The other jobs have files of their
own: the text of a value set (deck_values), edits that add or remove lines (deck_edit), the
prescribed-force files (deck_series).  Reading, writing and new decks: stc_tmdi.io.deck.
"""
import warnings

import numpy as np

from .._registry import TYPES
from . import deck_edit, deck_series
from . import deck_text as tx
from . import deck_values as values
from .deck_layout import (ALIASES, B_FIELDS, CURRENT_CODES, CURRENT_LIST, DECK_ORDER, DOF_MODES, EXPECTED_CODES,
                          KINDS, LAYOUTS, MAX_POINTS, OLD_LIST, OLD_TO_CURRENT, REGISTRY_TO_DECK, TMDI_FIELDS)
from .deck_parse import parse
from ..errors import DeckError, StcError, StcWarning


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
    old, cur = OLD_LIST.search(desc), CURRENT_LIST.search(desc)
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
        p = parse(lines, where)
        omni = p.slots["StC_Omni_M"].spelling
        codes, reason = _resolve_codes(dof_codes, p.dof_desc, omni)
        for name in ("StC_DOF_MODE", "StC_CMODE"):
            v = p.raw[name]
            known = OLD_TO_CURRENT[name] if codes == "old" else CURRENT_CODES[name]
            if v not in known:
                what = "DOF mode" if name == "StC_DOF_MODE" else "control mode"
                raise DeckError(where, p.slots[name].index + 1, name, f"unknown {what} {v}",
                                EXPECTED_CODES[(name, codes)])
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

    def _relayout(self, layout):
        """The deck's lines with the TMDI fields in another layout."""
        if layout not in LAYOUTS:
            raise StcError(f"layout={layout!r}; expected one of {', '.join(LAYOUTS)}")
        vals = {n: self[n] for n in TMDI_FIELDS}
        if layout == "mainline" and any(vals[b] != 0 for b in B_FIELDS):
            raise DeckError(self._where, self.line_of("StC_X_b"), "StC_X_b",
                            "a mainline deck cannot hold the inertance: the TMDI would be lost",
                            "layout 'inline' or 'trailing' for a TMDI")
        return deck_edit.layout_lines(self._lines, self._p, vals, layout)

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
        key = ALIASES.get(str(name).lower(), str(name))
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
        key = ALIASES.get(str(name).lower())
        if key is None:
            raise DeckKeyError(self._where, None, str(name), "not a field of an StC deck",
                               "a deck field name such as StC_X_K")
        return key

    def keys(self):
        """The deck names of the fields (current spellings, TMDI fields included), in deck order."""
        return list(DECK_ORDER)

    def __iter__(self):
        return iter(self.keys())

    def __len__(self):
        return len(DECK_ORDER)

    def __contains__(self, name):
        return str(name).lower() in ALIASES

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
        if key in OLD_TO_CURRENT and self.codes == "old":
            return OLD_TO_CURRENT[key][v]
        if key == "StC_CChan":
            return list(v)
        return v

    def __setitem__(self, name, value):
        key = self._key(name)
        if key == "F_TBL":
            self.spring_table = value
            return
        if key == "NKInpSt":
            n = values.as_int(self._err, key, value)
            if n != self._p.raw["NKInpSt"]:
                raise DeckError(self._where, self.line_of(key), key, "NKInpSt follows the table",
                                "set deck['F_TBL'] (or deck.spring_table) to a table of the rows wanted")
            return
        if key == "PrescribedForcesFile":
            self._set_files(value)
            return
        if key in TMDI_FIELDS and key not in self._p.slots:
            v = values.as_real(self._err, key, value)
            if v == 0.0:
                return
            self._replace(self._relayout("inline"))
        kind = KINDS[key]
        slot = self._p.slots[key]
        body = tx.body(self._lines[slot.index])
        text = values.value_text(self._err, key, kind, value, slot, self.codes)
        if values.unchanged(self[key], kind, value):
            return                      # an equal value keeps its text (2.8E4 stays 2.8E4)
        new = tx.place(body, slot.start, slot.end, slot.name_start, text)
        if new == body:
            return
        lines = list(self._lines)
        lines[slot.index] = new + tx.eol(self._lines[slot.index])
        self._replace(lines)

    def _err(self, key, message, expected):
        return DeckError(self._where, self.line_of(key), key, message, expected)

    def _set_files(self, value):
        texts = values.file_texts(self._err, value)
        if texts == self.prescribed_files:
            return
        self._replace(deck_edit.files_lines(self._lines, self._p, texts))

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
        self._replace(deck_edit.table_lines(self._lines, self._p, t))

    @property
    def prescribed_files(self):
        """The prescribed-force file names as written (one, or one per mesh point)."""
        return [t for t, _ in self._p.files]

    @property
    def prescribed_paths(self):
        """The prescribed-force files resolved relative to the deck's folder."""
        return deck_series.resolve_paths(self.path, self.prescribed_files)

    @property
    def prescribed_forces(self):
        """Prescribed force series, one (n, 7) array (time, FX, FY, FZ, MX, MY, MZ) per mesh point;
        empty unless StC_DOF_MODE is 6 (prescribed force)."""
        if self.dof_mode != 6:
            return []
        key = (tuple(self.prescribed_paths), self.n_points)
        if self._series is None or self._series[0] != key:
            self._series = (key, deck_series.read_all(self.prescribed_paths, self._p.files, self._where,
                                                      self.n_points))
        return [s.copy() for s in self._series[1]]

    @property
    def is_tmdi(self):
        """True when an enabled axis has inertance > 0 (only StC_DOF_MODE 1 uses inertance)."""
        if self.dof_mode != 1:
            return False
        return any(self[d] and self[b] > 0 for d, b in zip(("StC_X_DOF", "StC_Y_DOF", "StC_Z_DOF"), B_FIELDS))

    def fields(self, n_points=None):
        """The fields keyed by the registry's InputFile names, for stc_tmdi.Model and the C core.

        ``StC_Z_PreLdC`` is the pre-load text, ``StC_CChan`` a list of ints (broadcast to
        ``n_points`` when one value is given and n_points is), ``F_TBL`` the (NKInpSt, 6) array,
        ``PrescribedForcesFile`` the first file resolved relative to the deck, modes current codes,
        the TMDI fields 0 when the deck has none.
        """
        out = {}
        for name, *_ in TYPES["InputFile"]:
            key = REGISTRY_TO_DECK.get(name, name)
            if key == "StC_Z_PreLd":
                slot = self._p.slots[key]
                out[name] = tx.unquote(slot.texts[0])[0]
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
