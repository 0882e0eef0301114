"""Convert an StC deck to its Fortran namelist form (``--to namelist``) or a namelist (or a deck)
to a deck (``--to deck``, with ``--layout`` to choose where the TMDI fields go).  The output goes
next to the input with the suffix .nml or .dat unless ``-o`` names it."""
import os

from .deck import read_deck, write_deck
from .errors import DeckError
from .namelist import deck_from_namelist, deck_to_namelist

HELP = "convert a deck to a Fortran namelist (f90nml) or back"


def add_arguments(parser):
    parser.add_argument("deck", metavar="DECK", help="an StC deck, or a namelist with --to deck")
    parser.add_argument("--to", choices=("namelist", "deck"), required=True, help="output form")
    parser.add_argument("-o", "--output", metavar="FILE", help="output file (default: DECK with .nml or .dat)")
    parser.add_argument("--layout", choices=("mainline", "inline", "trailing"), default=None,
                        help="TMDI layout of an output deck (default: mainline for a TMD, inline for a TMDI)")
    parser.add_argument("--dof-codes", choices=("auto", "current", "old"), default="auto",
                        help="mode code list of an input deck (default: guess)")


def _is_namelist(path):
    """A namelist starts (after comments and blank lines) with &group."""
    try:
        with open(path, "rb") as fh:
            for raw in fh:
                s = raw.strip()
                if s and not s.startswith(b"!"):
                    return s.startswith(b"&") or s.startswith(b"$")
    except OSError:
        return False
    return False


def run(args):
    src = args.deck
    out = args.output or os.path.splitext(src)[0] + (".nml" if args.to == "namelist" else ".dat")
    if os.path.exists(out) and os.path.exists(src) and os.path.samefile(src, out):
        raise DeckError(src, None, "", "the output would overwrite the input", "another output file (-o)")
    if args.to == "namelist":
        deck_to_namelist(read_deck(src, dof_codes=args.dof_codes), out)
    elif _is_namelist(src):
        write_deck(deck_from_namelist(src, layout=args.layout), out)
    else:
        write_deck(read_deck(src, dof_codes=args.dof_codes), out, layout=args.layout)
    print(f"wrote {out}")
    return 0
