"""Run an StC deck on a prescribed motion of its attachment points (the standalone driver).

Writes OpenFAST output channels (ServoDyn's StC channels plus the TMDI's loads at T and inerter
force) to <root>.out or <root>.outb, a summary <root>.sum, and <root>.ech when the deck's Echo is
true.  Ctrl-C, kill (SIGTERM) and SIGHUP stop cleanly: what was written stays readable, its
header marked incomplete (a run stopped before its first rows leaves no output).
"""
import signal
import sys
import threading

from ..signals.spec import motion_help
from ..driver.run import run_deck
from ..driver.summary import device_name
from ..constants import GRAVITY

HELP = "run a deck on a prescribed motion; writes .out/.outb, .sum (and .ech)"


def add_arguments(p):
    p.epilog = "motion input:\n" + motion_help()
    p.add_argument("deck", help="StC deck (input file)")
    p.add_argument("--motion", required=True,
                   help="motion file (text or CSV), or a generator: harmonic:... or spectrum:...")
    p.add_argument("-o", "--out", help="output file or root (default: the deck's root)")
    p.add_argument("--format", choices=["out", "outb"], help="text .out or binary .outb (default outb)")
    p.add_argument("--dt", type=float, help="time step (s); a motion file's step must match it")
    p.add_argument("--tmax", type=float, help="end time (s); required with a generator")
    p.add_argument("--method", choices=["rk4", "abm4"], default="rk4", help="integrator (default rk4)")
    p.add_argument("--interp", type=int, choices=[1, 2], default=1,
                   help="input interpolation order inside a step (default 1)")
    p.add_argument("--every", type=int, default=1, help="write every N-th step (default 1)")
    p.add_argument("--component", choices=["nacelle", "tower", "blade", "platform"], default="tower",
                   help="where the StC sits: names the channels (default tower)")
    p.add_argument("--instance", type=int, default=1, help="instance number 1-4 (default 1)")
    p.add_argument("--gravity", type=float, nargs=3, metavar=("GX", "GY", "GZ"),
                   default=GRAVITY, help="gravity, global (m/s^2)")
    p.add_argument("--n-points", type=int, help="mesh points (default: from the motion; blades 3)")
    p.add_argument("--fill-zeros", action="store_true", help="take missing motion columns as zeros")
    p.add_argument("--dof-codes", choices=["auto", "current", "old"], default="auto",
                   help="StC_DOF_MODE code list of the deck (default: guess from its description)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar, no report")


def _stop(signum, frame):
    raise KeyboardInterrupt     # kill (SIGTERM) and a closed terminal stop like Ctrl-C: cleanly


def run(args):
    # a kill gives the output the same clean end as Ctrl-C: whole rows, header INCOMPLETE
    caught = [s for s in (signal.SIGTERM, getattr(signal, "SIGHUP", None)) if s is not None]
    before = {s: signal.signal(s, _stop) for s in caught} \
        if threading.current_thread() is threading.main_thread() else {}
    try:
        return _run(args)
    finally:
        for s, handler in before.items():
            signal.signal(s, handler)


def _run(args):
    try:
        r = run_deck(args.deck, args.motion, out=args.out, fmt=args.format, dt=args.dt, tmax=args.tmax,
                     method=args.method, interp=args.interp, every=args.every,
                     component=args.component, instance=args.instance, gravity=tuple(args.gravity),
                     fill_zeros=args.fill_zeros, n_points=args.n_points, quiet=args.quiet,
                     dof_codes=args.dof_codes)
    except KeyboardInterrupt:
        print("stc-tmdi run: interrupted; the output written so far is kept (marked incomplete)",
              file=sys.stderr)
        return 130                      # 128 + SIGINT (2), as stc_tmdi.cli.main
    if not args.quiet:
        kind = device_name(r.model, r.deck)
        print(f"{r.deck.path}: {kind}, {r.n_steps} steps of {r.dt:.6g} s in {r.wall:.2f} s "
              f"({(r.t_end - r.t0) / max(r.wall, 1e-9):.0f} x real time)")
        print(f"  wrote {r.out_path} ({r.rows} rows x {r.channels} channels), {r.sum_path}"
              + (f", {r.echo_path}" if r.echo_path else ""))
        for i in range(r.n_points):
            s, f = r.peak_stroke[i], r.peak_inerter[i] / 1e3
            tag = f"  point {i + 1}: " if r.n_points > 1 else "  "
            line = f"{tag}peak stroke X {s[0]:.4g} Y {s[1]:.4g} Z {s[2]:.4g} m"
            if r.model.is_tmdi:
                line += f"; peak inerter force X {f[0]:.4g} Y {f[1]:.4g} Z {f[2]:.4g} kN"
            print(line)
    return 0
