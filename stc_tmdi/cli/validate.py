"""Check StC decks: one line per deck with its mode, enabled axes, TMD or TMDI, and per axis the
mass m, inertance b, frequency sqrt(k/(m+b)) and damping ratio c/(2 sqrt((m+b) k)) (Eq. 28),
or the error that names the file, line and field.  Exits 1 when any deck fails."""
import math
import sys
import warnings

from ..io.deck import DOF_MODES, read_deck
from ..errors import StcError
from ..driver.summary import omega_zeta

HELP = "check StC decks and summarise each in one line"


def add_arguments(parser):
    parser.add_argument("decks", nargs="+", metavar="DECK", help="StC input files")
    parser.add_argument("--dof-codes", choices=("auto", "current", "old"), default="auto",
                        help="mode code list of the decks (default: guess from the StC_DOF_MODE description)")
    parser.add_argument("--n-points", type=int, default=None,
                        help="mesh points (blades: one per blade; default: from StC_CChan)")


def _axes(deck):
    """[(axis, m, b, k, c)] of the enabled axes; the omni modes share the omni mass, no inertance."""
    mode = deck.dof_mode
    if mode == 1:
        on = [a for a in "XYZ" if deck[f"StC_{a}_DOF"]]
        return [(a, deck[f"StC_{a}_M"], deck[f"StC_{a}_b"], deck[f"StC_{a}_K"], deck[f"StC_{a}_C"]) for a in on]
    if mode in (2, 3):
        return [(a, deck["StC_Omni_M"], 0.0, deck[f"StC_{a}_K"], deck[f"StC_{a}_C"])
                for a in ("XY" if mode == 2 else "XYZ")]
    return []


def summary(deck):
    """The one-line summary of a deck that read without error."""
    mode = deck.dof_mode
    axes = _axes(deck)
    head = [f"mode {mode} ({DOF_MODES[mode]})", "axes " + (" ".join(a for a, *_ in axes) or "none")]
    if mode in (1, 2, 3):  # the tuned-mass modes: a TMD, or with an inerter a TMDI
        head.append("TMDI" if deck.is_tmdi else "TMD")
    if deck.codes == "old":
        head.append("older OpenFAST codes")
    parts = [", ".join(head)]
    for a, m, b, k, c in axes:
        omega, zeta = omega_zeta(m, b, k, c)             # Eq. 28
        if math.isfinite(omega):
            parts.append(f"{a}: m {m:g} kg, b {b:g} kg, omega {omega:.6g} rad/s ({omega / (2 * math.pi):.6g} Hz), "
                         f"zeta {zeta:.4g}")
        else:
            parts.append(f"{a}: m {m:g} kg, b {b:g} kg, k {k:g} N/m")
    return "; ".join(parts)


def run(args):
    failed = 0
    for path in args.decks:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                deck = read_deck(path, dof_codes=args.dof_codes, n_points=args.n_points)
                line = f"OK    {path}: {summary(deck)}"
            except StcError as exc:
                failed += 1
                line = f"ERROR {exc}" if str(exc).startswith(str(path)) else f"ERROR {path}: {exc}"
        print(line)
        for w in caught:
            print(f"  warning: {w.message}", file=sys.stderr)
    return 1 if failed else 0
