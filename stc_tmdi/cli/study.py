"""The paper's Section 4.3 on the reduced-order IEA 15 MW (``stc_tmdi.structure.study``): tower-top
FA/SS displacement and acceleration (std and peak) with no device, the Table 2 devices and the
same devices retuned to the first mode's generalised mass ("+modal"), with peak strokes and
inerter forces, averaged over seeds (scatter: the seeds' standard deviation).

Example:
  stc-tmdi study --elastodyn IEA-15-240-RWT-Monopile_ElastoDyn.dat \\
      --subdyn IEA-15-240-RWT-Monopile_SubDyn.dat --dlc 6.1 --seeds 6 --plot figs
"""
import json
import os
import sys

from ..errors import StcError

HELP = "the Section 4.3 study: Table 2 devices on the reduced-order IEA 15 MW under DLC 1.2 / 6.1"
DEFAULT_DEVICES = ("tmd,tmdi:0.05,tmdi:0.1,tmdi:0.2,tmdi:0.3,tmdi:0.4,"
                   "tmd+modal,tmdi:0.05+modal,tmdi:0.1+modal,tmdi:0.2+modal,tmdi:0.3+modal,tmdi:0.4+modal")
TABLE1 = {"FA1": 0.179, "SS1": 0.175, "FA2": 1.225, "SS2": 1.276}   # the paper's OpenFAST column (Hz)
KEYS = ("device", "dlc", "mu", "beta", "std_fa", "std_ss", "peak_fa", "peak_ss", "stroke_fa",
        "stroke_ss", "inerter_force_fa", "inerter_force_ss")


def add_arguments(p):
    p.add_argument("--elastodyn", required=True, metavar="FILE", help="ElastoDyn main file (its TwrFile next to it)")
    p.add_argument("--subdyn", metavar="FILE", help="SubDyn file of the monopile (default: tower alone)")
    p.add_argument("--dlc", default="1.2,6.1", help="DLCs: 1.2, 6.1 or both comma-separated (default both)")
    p.add_argument("--seeds", type=int, default=6, metavar="N", help="seeds per DLC (default 6)")
    p.add_argument("--devices", default=DEFAULT_DEVICES,
                   help="comma-separated: none, tmd, tmdi:0.05 .. tmdi:0.4, any with +modal (default all)")
    p.add_argument("--duration", type=float, default=700.0, metavar="S", help="run length (s, default 700)")
    p.add_argument("--json", action="store_true", help="print the rows as JSON")
    p.add_argument("--plot", metavar="DIR", help="write PSD and bar-chart PNGs into DIR")


def _print(rows, structure, out):
    modes = ", ".join(f"{lab} {f:.3f} Hz (Table 1: {TABLE1.get(lab, float('nan')):.3f})"
                      for lab, f in zip(structure.labels, structure.freq))
    out.write(f"structure: {modes}; first-mode generalised mass {structure.mass[0] / 1e3:.0f} t\n")
    out.write(f"{'dlc':4} {'device':16} {'std FA m':>9} {'red%':>6} {'std SS m':>9} {'red%':>6} "
              f"{'peak FA':>8} {'red%':>6} {'peak SS':>8} {'red%':>6} {'stroke FA/SS m':>15} {'F_inr FA/SS kN':>15}\n")
    for r in rows:
        red = [r.get("red_" + k) for k in ("std_fa", "std_ss", "peak_fa", "peak_ss")]
        red = ["" if v is None or r["device"] == "none" else f"{v:.1f}" for v in red]
        out.write(f"{r['dlc']:4} {r['device']:16} {r['std_fa']:9.4f} {red[0]:>6} {r['std_ss']:9.4f} {red[1]:>6} "
                  f"{r['peak_fa']:8.3f} {red[2]:>6} {r['peak_ss']:8.3f} {red[3]:>6} "
                  f"{r['stroke_fa']:7.3f}/{r['stroke_ss']:<7.3f} "
                  f"{r['inerter_force_fa'] / 1e3:7.0f}/{r['inerter_force_ss'] / 1e3:<7.0f}\n")
    out.write(f"(means over {rows[0]['n_seeds']} seeds; reductions against no device)\n")


def run(args):
    from ..structure import devices as dev, figures, study
    if args.seeds < 1:
        raise StcError(f"--seeds must be >= 1, got {args.seeds}", field="seeds")
    dlcs = [d.strip() for d in args.dlc.split(",") if d.strip()]
    structure = study.iea15(args.elastodyn, args.subdyn)
    devices = dev.parse(["none"] + [d for d in args.devices.split(",") if d.strip().lower() != "none"],
                        structure)
    rows = study.run(structure, devices, dlcs, range(args.seeds), duration=args.duration,
                     series_seed=0 if args.plot else None)
    summary = study.summarise(rows)
    if args.plot:
        os.makedirs(args.plot, exist_ok=True)
        series = {(r["dlc"], r["device"]): r["series"] for r in rows if "series" in r}
        figures.psd(series, os.path.join(args.plot, "psd.png"), f1=structure.freq[0])
        figures.bars(summary, args.plot)
    if args.json:
        json.dump([{**{k: r[k] for k in KEYS}, **{k: v for k, v in r.items() if k not in KEYS}}
                   for r in summary], sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        _print(summary, structure, sys.stdout)
    return 0
