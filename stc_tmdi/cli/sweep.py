"""Evaluate a grid (or a CSV list) of devices over DLCs and seeds (``stc_tmdi.structure.sweep``),
on a local process pool, or on a Dask cluster with --scheduler; writes the per-device table
(means over seeds, reductions against no device) as CSV or Parquet and a trade-off plot.

Device ratios are to the first mode (generalised mass M1, frequency f1): mu = m/M1, beta = b/M1,
chi = height of T above the sea / the top's, nu, xi (Eq. 28).  Example:
  stc-tmdi sweep --mu 1e-4 --beta 0.05,0.1,0.2 \\
      --nu 0.9,0.95,1.0 --xi 0.05,0.1,0.2 --seeds 2 -o sweep.csv --plot tradeoff.png
(the shipped IEA 15 MW monopile, Appendix B loads; --elastodyn ED.dat --subdyn SD.dat for another)
"""
import csv

from ..errors import StcError

HELP = "sweep devices (mu, beta, chi, nu, xi) over DLCs and seeds: local pool or Dask; CSV/Parquet + plot"


def add_arguments(p):
    p.add_argument("--elastodyn", metavar="FILE",
                   help="ElastoDyn main file (default: the IEA 15 MW monopile the package ships)")
    p.add_argument("--subdyn", metavar="FILE", help="SubDyn file of the monopile (with --elastodyn)")
    g = p.add_argument_group("devices: a grid of comma-separated lists, or --devices-file")
    for key, default in (("mu", None), ("beta", "0"), ("chi", "0.8"), ("nu", None), ("xi", None)):
        g.add_argument(f"--{key}", default=default, help=f"{key} values" + (f" (default {default})" if default else ""))
    g.add_argument("--devices-file", metavar="CSV", help="a CSV with columns mu, nu, xi and optionally beta, chi")
    p.add_argument("--dlc", default="1.2,6.1", help="DLCs (default 1.2,6.1)")
    p.add_argument("--seeds", type=int, default=2, metavar="N", help="seeds per DLC (default 2)")
    p.add_argument("--duration", type=float, default=700.0, metavar="S", help="run length (s, default 700)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="dask.distributed scheduler (default: local processes)")
    p.add_argument("--workers", type=int, default=None, help="local processes (default: CPU count; 0: none)")
    p.add_argument("-o", "--output", default="sweep.csv", metavar="TABLE", help="table file: .csv or .parquet")
    p.add_argument("--plot", metavar="PNG", help="trade-off plot: std reduction against stroke and inerter force")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _list(text, name):
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise StcError(f"--{name}: expected comma-separated numbers, got {text!r}", field=name) from None


def _devices(args):
    from ..structure.sweep import KEYS, grid
    if args.devices_file:
        with open(args.devices_file, newline="", encoding="utf-8") as fh:
            out = [{k: float(v) for k, v in row.items() if k in KEYS and v not in ("", None)}
                   for row in csv.DictReader(fh)]
        if not out:
            raise StcError(f"{args.devices_file}: no devices", field="devices-file")
        return out
    if args.mu is None or args.nu is None or args.xi is None:
        raise StcError("give --mu, --nu and --xi (or --devices-file)", field="mu")
    return grid(**{k: _list(getattr(args, k), k) for k in KEYS})


def run(args):
    from ..structure import figures, sweep
    if args.seeds < 1:
        raise StcError(f"--seeds must be >= 1, got {args.seeds}", field="seeds")
    rows = sweep.sweep(_devices(args), elastodyn=args.elastodyn, subdyn=args.subdyn,
                       dlcs=[d.strip() for d in args.dlc.split(",") if d.strip()], seeds=range(args.seeds),
                       duration=args.duration, scheduler=args.scheduler, workers=args.workers,
                       progress=not args.no_progress)
    table = sweep.summary(rows)
    sweep.write_table(table, args.output)
    print(f"{len(rows)} runs, {len(table)} device-DLC rows -> {args.output}")
    if args.plot:
        figures.tradeoff(table, args.plot)
        print(f"trade-off plot -> {args.plot}")
    return 0
