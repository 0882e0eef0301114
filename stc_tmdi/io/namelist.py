"""A Fortran namelist form of an StC deck (through f90nml), for Fortran programs that read their
parameters with a native ``NAMELIST`` read.

One group, ``&stc_input``, holds every field of the registry's InputFile type by its registry
name (``StC_Omni_M``, ``PrescribedForcesCoordSys``, ``StC_Z_PreLdC`` the pre-load text), the six
TMDI fields included, mode codes in the current OpenFAST codes.  ``F_TBL(i, j)`` is row i,
column j of the spring force table (X F_X Y F_Y Z F_Z), as OpenFAST's ``F_TBL(NKInpSt, 6)``;
``StC_CChan`` and ``PrescribedForcesFile`` hold one value per mesh point when the deck gives
several.  File names stay as the deck writes them (relative to the deck's folder).

Reading it back (``deck_from_namelist``, ``stc-tmdi convert FILE.nml --to deck``) needs the group
``&stc_input`` and every field written here (all of InputFile; ``F_TBL`` only when ``NKInpSt > 0``),
so that a field left out is an error rather than a silent default.  With a template deck
(``template=``, ``--template``) fields left out keep the template's values instead.

A Fortran program reads it with, for example::

    real(8) :: StC_X_M, ..., F_TBL(100, 6)
    character(64) :: StC_Z_PreLdC
    namelist /stc_input/ Echo, StC_DOF_MODE, ..., F_TBL, ..., StC_X_b, StC_Y_b, StC_Z_b
    read(unit, nml=stc_input)
"""
import os

import f90nml
import numpy as np

from .._registry import TYPES
from .deck import Deck, new_deck
from .deck_layout import ALIASES
from .deck_text import parse_real
from ..errors import DeckError, StcError

GROUP = "stc_input"

_REGISTRY = [f[0] for f in TYPES["InputFile"]]


def deck_to_namelist(deck, path=None):
    """The deck as an f90nml.Namelist with one group ``stc_input``; written to ``path`` if given."""
    if not isinstance(deck, Deck):
        raise StcError(f"deck_to_namelist needs a Deck, not {type(deck).__name__}")
    group = f90nml.Namelist()
    fields = deck.fields()
    for name in _REGISTRY:
        if name == "F_TBL":
            table = deck.spring_table
            if len(table):
                # f90nml's nested lists run over the last index first: a list per column j
                # gives F_TBL(:, j), so F_TBL(i, j) is row i, column j as in OpenFAST.
                group[name] = table.T.tolist()
        elif name == "PrescribedForcesFile":
            files = deck.prescribed_files
            group[name] = files[0] if len(files) == 1 else files
        elif name == "StC_CChan":
            ch = deck["StC_CChan"]
            group[name] = ch[0] if len(ch) == 1 else ch
        elif name == "StC_Z_PreLdC":
            group[name] = fields[name]
        else:
            v = fields[name]
            group[name] = bool(v) if isinstance(v, (bool, np.bool_)) else v
    nml = f90nml.Namelist({GROUP: group})
    if path is not None:
        try:
            nml.write(os.fspath(path), force=True)
        except OSError as exc:
            raise DeckError(os.fspath(path), None, "", f"cannot write the namelist: {exc.strerror or exc}")
    return nml


# the fields deck_to_namelist always writes, by the name deck_from_namelist gives them
# (F_TBL is written only for a table of rows: _normalise checks it against NKInpSt)
_REQUIRED = [(name, ALIASES[name.lower()]) for name in _REGISTRY if name != "F_TBL"]


def _group(nml, where):
    try:
        groups = {str(k).lower(): v for k, v in nml.items()}
    except AttributeError:
        raise StcError(f"deck_from_namelist needs a file or an f90nml.Namelist, not "
                       f"{type(nml).__name__}") from None
    if GROUP in groups:
        return groups[GROUP]
    found = ", ".join(f"&{g}" for g in groups) or "none"
    raise DeckError(where, None, "", f"no &{GROUP} group (groups found: {found})",
                    f"the group &{GROUP}")


def _check_complete(values, where):
    """Every field deck_to_namelist writes must be there (without a template to fill them in)."""
    missing = [name for name, key in _REQUIRED if key not in values]
    if missing:
        shown = ", ".join(missing[:12]) + (f", ... ({len(missing)} in all)" if len(missing) > 12 else "")
        raise DeckError(where, None, "", f"&{GROUP} lacks {len(missing)} field"
                        f"{'s' if len(missing) > 1 else ''}: {shown}",
                        "every field of an StC deck (as convert --to namelist writes them), "
                        "or a template deck (--template) to take the missing ones from")


def deck_from_namelist(path_or_nml, template=None, layout=None):
    """A Deck from the namelist form (a file, or an f90nml.Namelist / dict of one group).

    The namelist must hold the group ``stc_input`` with every field ``deck_to_namelist`` writes
    (``F_TBL`` when ``NKInpSt > 0``); a field left out raises DeckError naming the file and the
    fields, unless ``template`` (a deck path or Deck) is given: then fields the namelist leaves
    out keep the template's values.  The layout follows new_deck (mainline without inertance,
    inline with) unless ``layout`` is given.
    """
    if isinstance(path_or_nml, (str, os.PathLike)):
        where = os.fspath(path_or_nml)
        try:
            nml = f90nml.read(where)
        except OSError as exc:
            raise DeckError(where, None, "", f"cannot read the namelist: {exc.strerror or exc}")
        except Exception as exc:     # f90nml raises ValueError, IndexError, ... on bad syntax
            raise DeckError(where, None, "", f"not a readable Fortran namelist ({exc})")
    else:
        where, nml = "<namelist>", path_or_nml
    group = _group(nml, where)
    values = {}
    for key, value in group.items():
        name = ALIASES.get(str(key).lower())
        if name is None:
            raise DeckError(where, None, str(key), "not a field of an StC deck", "a registry InputFile name")
        values[name] = value
    if template is None:
        _check_complete(values, where)
    values = _normalise(values, where)
    try:
        return new_deck(template, layout=layout, **values)
    except DeckError as exc:
        # the values were set on a scratch deck: report them against the namelist instead
        text = str(exc)
        head = f"{exc.path}:{exc.line}: " if exc.line else f"{exc.path}: "
        text = text[len(head):] if text.startswith(head) else text
        if exc.field and text.startswith(f"{exc.field}: "):
            text = text[len(exc.field) + 2:]
        raise DeckError(where, None, exc.field, text) from exc


def _normalise(values, where):
    """Namelist values as new_deck takes them: the table as rows, numbers of the pre-load as numbers."""
    out = dict(values)
    table = out.pop("F_TBL", None)
    n = out.pop("NKInpSt", None)
    if table is not None:
        try:
            cols = np.array(table, dtype=float)
        except (TypeError, ValueError):
            raise DeckError(where, None, "F_TBL", "not a full table of numbers", "F_TBL(1:NKInpSt, 1:6)")
        if cols.ndim == 1 and cols.size == 6:     # one row comes back as F_TBL(1, 1:6) flattened
            cols = cols.reshape(6, 1)
        if cols.ndim != 2 or cols.shape[0] != 6:
            raise DeckError(where, None, "F_TBL", f"array of shape {cols.shape[::-1]}", "F_TBL(1:NKInpSt, 1:6)")
        out["F_TBL"] = cols.T
    rows = len(out["F_TBL"]) if "F_TBL" in out else 0
    if n is not None and n != rows and not (table is None and n == 0):
        raise DeckError(where, None, "NKInpSt", f"NKInpSt = {n} but F_TBL has {rows} rows", "the two to agree")
    if n == 0 and table is None:
        out["F_TBL"] = np.zeros((0, 6))
    pre = out.get("StC_Z_PreLd")
    if isinstance(pre, str) and parse_real(pre.strip()) is not None:
        out["StC_Z_PreLd"] = parse_real(pre.strip())
    return out
