"""Convert an StC deck to its Fortran namelist form (``--to namelist``) or a namelist (or a deck)
to a deck (``--to deck``, with ``--layout`` to choose where the TMDI fields go).  The output goes
next to the input with the suffix .nml or .dat unless ``-o`` names it; an existing file is not
replaced without ``--force``.  A namelist must give every deck field, unless ``--template DECK``
is given: then the fields it leaves out keep the template's values."""
import os

from ..io.deck import read_deck, write_deck
from ..errors import DeckError
from ..io.namelist import deck_from_namelist, deck_to_namelist

HELP = "convert a deck to a Fortran namelist (f90nml) or back"


def add_arguments(parser):
    parser.add_argument("deck", metavar="DECK", help="an StC deck, or a namelist with --to deck")
    parser.add_argument("--to", choices=("namelist", "deck"), required=True, help="output form")
    parser.add_argument("-o", "--output", metavar="FILE", help="output file (default: DECK with .nml or .dat)")
    parser.add_argument("--layout", choices=("mainline", "inline", "trailing"), default=None,
                        help="TMDI layout of an output deck (default: mainline for a TMD, inline for a TMDI)")
    parser.add_argument("--template", metavar="DECK",
                        help="with a namelist and --to deck: deck whose values fill the fields the "
                             "namelist leaves out (default: every field must be given)")
    parser.add_argument("-f", "--force", action="store_true", help="replace an existing output file")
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
    if os.path.exists(out) and not args.force:
        raise DeckError(out, None, "", "the output file exists already",
                        "--force to replace it, or another output file (-o)")
    namelist_in = args.to == "deck" and _is_namelist(src)
    if args.template and not namelist_in:
        raise DeckError(src, None, "", "--template applies only to a namelist converted --to deck",
                        "a namelist (&stc_input ... /) with --to deck")
    if args.to == "namelist":
        deck_to_namelist(read_deck(src, dof_codes=args.dof_codes), out)
    elif namelist_in:
        write_deck(deck_from_namelist(src, template=args.template, layout=args.layout), out)
    else:
        write_deck(read_deck(src, dof_codes=args.dof_codes), out, layout=args.layout)
    print(f"wrote {out}")
    return 0
