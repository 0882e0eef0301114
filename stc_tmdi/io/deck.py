"""Read, validate and write OpenFAST StC decks (StC input files), TMDI fields included.

A :class:`Deck` keeps the lines of its file exactly as read: writing an unchanged deck reproduces
the file byte for byte, and setting a value rewrites only that value's text on its line (the
description stays).  Fields are read and set by their deck names (``deck["StC_X_K"]``), both
spellings of the renamed fields accepted (``StC_XY_M`` = ``StC_Omni_M``, ``PrescribedForcesCoord``
= ``PrescribedForcesCoordSys``).  Mode codes are always the current OpenFAST codes in the API,
whatever code list the file uses (see :func:`read_deck`).

Three layouts hold the six TMDI fields (docs/DESIGN.md): ``"mainline"`` (none: a TMD), ``"inline"``
(``StC_T_X/Y/Z`` after ``StC_P_Z``, ``StC_X_b/Y_b/Z_b`` after ``StC_Z_C``, as in the paper
authors' OpenFAST branch) and ``"trailing"`` (a ``StC INERTER (TMDI)`` section after
``PrescribedForcesFile``).

The reader checks what it parses (names, line counts, numbers, booleans, table length,
prescribed-force files, mode codes); the rules of docs/stc-notes.md are checked once, by the C core
(``stc_tmdi.core.binding.validate_fields``), and reported here at the line of the field they blame.

The pieces: deck_layout (the layout table), deck_text (tokens, value reading and formatting),
deck_parse (the parser), deck_model (the Deck), deck_values (the text of a value set), deck_edit
(line edits), deck_series (prescribed forces); this module reads, validates, writes and makes new decks.
"""
import importlib
import os
import warnings

from . import deck_text as tx
from .deck_layout import ALIASES, B_FIELDS, CMODES, DOF_MODES, TMDI_FIELDS
from .deck_model import Deck, DeckKeyError
from .deck_template import TEMPLATE
from ..errors import DeckError, StcError, StcWarning

__all__ = ["Deck", "DeckKeyError", "read_deck", "write_deck", "new_deck", "DOF_MODES", "CMODES", "TMDI_FIELDS"]


# ---------------------------------------------------------------------------------------------
# Validation by the C core
# ---------------------------------------------------------------------------------------------
_core_missing_warned = False


def _validate(deck):
    """The rules of docs/stc-notes.md, checked by the C core; errors at the line of their field."""
    global _core_missing_warned
    try:
        core = importlib.import_module("stc_tmdi.core.binding")
    except ImportError:
        if not _core_missing_warned:
            _core_missing_warned = True
            warnings.warn("stc_tmdi.core is not built: the deck rules of docs/stc-notes.md were not checked",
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
        raise DeckError(deck._where, line, ALIASES.get(field.lower(), field) if field else "", msg) from exc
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
    return tx.split_lines(data.decode("utf-8", errors="surrogateescape"))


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
    out = deck if layout is None else deck._reparse(deck._relayout(layout))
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
    The layout follows docs/DESIGN.md: mainline when every inertance is zero, inline otherwise
    (``layout`` overrides: "trailing" for tools that need it).  ``title`` replaces header line 2.
    """
    if template is None:
        deck = Deck._from_lines(tx.split_lines(TEMPLATE), None, "current")
    else:
        deck = read_deck(template) if not isinstance(template, Deck) else template.copy()
        deck.path = None
    if title is not None:
        t = str(title).replace("\r", " ").replace("\n", " ")
        i = [k for k, ln in enumerate(deck._lines) if tx.significant(ln)][1]
        lines = list(deck._lines)
        lines[i] = t + (tx.eol(lines[i]) or "\n")
        deck._replace(lines)
    table = values.pop("F_TBL", None)
    for key in [k for k in values if deck._key(k) in ("StC_DOF_MODE",)]:
        deck[key] = values.pop(key)     # the mode first: it decides how the others read
    for key, v in values.items():
        deck[key] = v
    if table is not None:
        deck.spring_table = table
    want = layout or ("mainline" if all(deck[b] == 0 for b in B_FIELDS) else
                      ("trailing" if deck.layout == "trailing" else "inline"))
    if want != deck.layout:
        deck._replace(deck._relayout(want))
    return deck

