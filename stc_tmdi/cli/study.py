"""The paper's Section 4.3 on the reduced-order IEA 15 MW (``stc_tmdi.structure.study``): tower-top
FA/SS displacement and acceleration (std and peak) with no device, the Table 2 devices and the
same devices retuned to the first mode's generalised mass ("+modal"), with peak strokes and
inerter forces, averaged over seeds (scatter: the seeds' standard deviation).

Structure: the FE stick of the IEA 15 MW monopile files the package ships, or of --elastodyn
(and --subdyn).  Loads (--loads):
  openfast    the first-mode loads and the FA1/SS1 frequency and damping identified from the
              OpenFAST campaign's no-device runs (`stc-tmdi openfast-study identify`): the same
              wind and waves as OpenFAST's seeds; only the shipped IEA 15 MW structure, and only
              the seeds the campaign has (the default without --elastodyn)
  appendix-b  the paper's Appendix B loads on the FE stick's modes, any seed (the default with
              --elastodyn)
The accuracy of each against OpenFAST is printed with the table (docs/surrogate-vs-openfast.md).

Examples:
  stc-tmdi study --dlc 1.2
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
    p.add_argument("--elastodyn", metavar="FILE",
                   help="ElastoDyn main file, its TwrFile next to it (default: the IEA 15 MW monopile shipped)")
    p.add_argument("--subdyn", metavar="FILE", help="SubDyn file of the monopile (default: tower alone; "
                   "with no --elastodyn, the shipped monopile)")
    p.add_argument("--loads", choices=("openfast", "appendix-b"), default=None,
                   help="openfast: identified from the OpenFAST campaign; appendix-b: the paper's synthetic "
                        "loads (default: openfast without --elastodyn, appendix-b with it)")
    p.add_argument("--dlc", default="1.2,6.1", help="DLCs: 1.2, 6.1 or both comma-separated (default both)")
    p.add_argument("--seeds", type=int, default=None, metavar="N",
                   help="seeds per DLC (default: 6 with appendix-b, every identified seed with openfast)")
    p.add_argument("--devices", default=DEFAULT_DEVICES,
                   help="comma-separated: none, tmd, tmdi:0.05 .. tmdi:0.4, any with +modal (default all)")
    p.add_argument("--duration", type=float, default=700.0, metavar="S", help="run length (s, default 700)")
    p.add_argument("--json", action="store_true", help="print the rows as JSON")
    p.add_argument("--plot", metavar="DIR", help="write PSD and bar-chart PNGs into DIR")


ACCURACY = "iea15_surrogate_accuracy.json"     # written by `stc-tmdi openfast-study surrogate --accuracy`


def _print(rows, structure, out):
    modes = ", ".join(f"{lab} {f:.3f} Hz (Table 1: {TABLE1.get(lab, float('nan')):.3f})"
                      for lab, f in zip(structure.labels, structure.freq))
    out.write(f"FE stick modes: {modes}; first-mode generalised mass {structure.mass[0] / 1e3:.0f} t\n")
    out.write(f"{'dlc':4} {'device':16} {'std FA m':>9} {'red%':>6} {'std SS m':>9} {'red%':>6} "
              f"{'peak FA':>8} {'red%':>6} {'peak SS':>8} {'red%':>6} {'stroke FA/SS m':>15} {'F_inr FA/SS kN':>15}\n")
    for r in rows:
        red = [r.get("red_" + k) for k in ("std_fa", "std_ss", "peak_fa", "peak_ss")]
        red = ["" if v is None or r["device"] == "none" else f"{v:.1f}" for v in red]
        out.write(f"{r['dlc']:4} {r['device']:16} {r['std_fa']:9.4f} {red[0]:>6} {r['std_ss']:9.4f} {red[1]:>6} "
                  f"{r['peak_fa']:8.3f} {red[2]:>6} {r['peak_ss']:8.3f} {red[3]:>6} "
                  f"{r['stroke_fa']:7.3f}/{r['stroke_ss']:<7.3f} "
                  f"{r['inerter_force_fa'] / 1e3:7.0f}/{r['inerter_force_ss'] / 1e3:<7.0f}\n")
    out.write("(means over each DLC's seeds above; reductions against no device on the same seeds)\n")


def _describe(args, plan, identified, out):
    """What the numbers rest on: the structure's files, each DLC's loads, their accuracy against OpenFAST."""
    files = "the IEA 15 MW monopile shipped (ROSCO 2.10.6's ElastoDyn + SubDyn)" if not args.elastodyn else \
        f"{args.elastodyn}" + (f" + {args.subdyn}" if args.subdyn else " (tower alone)")
    out.write(f"structure: FE stick of {files}\n")
    for dlc, (loads, seeds) in plan.items():
        if loads == "appendix-b":
            out.write(f"loads: DLC {dlc}: Appendix B (synthetic wind and waves), seeds {list(seeds)}\n")
        else:
            m = identified.modes[dlc]
            out.write(f"loads: DLC {dlc}: first-mode loads identified from OpenFAST's no-device runs, seeds "
                      f"{list(seeds)}; FA1 {m['fa']['freq']:.4f} Hz zeta {100 * m['fa']['zeta']:.2f} %, "
                      f"SS1 {m['ss']['freq']:.4f} Hz zeta {100 * m['ss']['zeta']:.2f} % (OpenFAST free decay)\n")
        for line in _accuracy(loads, dlc):
            out.write(line + "\n")


def _accuracy(loads, dlc):
    from .._paths import data_file
    try:
        with open(data_file(ACCURACY)) as fh:
            table = json.load(fh)
    except (StcError, OSError, ValueError):
        return ["  accuracy against OpenFAST: not measured (no docs/surrogate-vs-openfast.md data)"]
    acc = table.get(loads, {}).get(dlc)
    if not acc:
        return [f"  accuracy against OpenFAST: not measured yet for DLC {dlc} (no OpenFAST runs of it)"]
    parts = ", ".join(f"{k.replace('red_', '').replace('_', ' ')} {v['max_abs_diff']:.1f} pt"
                      for k, v in acc["metrics"].items())
    order = ", ".join(f"{m.replace('red_', '').replace('_', ' ')} {'same' if ok else 'NOT the same'}"
                      + ("" if n else " (all tie)") for m, (ok, n) in acc["same_ranking"].items())
    return ([f"  accuracy against OpenFAST ({table.get('source', '')}, {acc['devices']} devices, {acc['seeds']} "
             f"seed(s)): reductions within {parts}; device ranking: {order}"]
            + [f"  where it misses: {why}" for why in acc.get("why", [])])


def _plan(args, identified):
    """{dlc: (loads, seeds)}: OpenFAST's identified loads where the data has the DLC (or
    --loads openfast demands it), Appendix B's elsewhere (or with --loads appendix-b)."""
    plan = {}
    for dlc in [d.strip() for d in args.dlc.split(",") if d.strip()]:
        have = identified.seeds(dlc) if identified is not None else []
        loads = args.loads or ("openfast" if have else "appendix-b")
        if loads == "appendix-b":
            plan[dlc] = (loads, range(args.seeds or 6))
            continue
        if not have:
            raise StcError(f"no identified OpenFAST loads of DLC {dlc} yet (the campaign's data has "
                           f"{', '.join(f'{d}: seeds {identified.seeds(d)}' for d in identified.modes)}); "
                           "use --loads appendix-b", field="loads")
        if args.seeds is not None and args.seeds > len(have):
            raise StcError(f"--seeds {args.seeds}: the OpenFAST campaign has identified loads of seeds {have} "
                           f"of DLC {dlc}", field="seeds")
        plan[dlc] = (loads, have[:args.seeds] if args.seeds else have)
    return plan


def run(args):
    from ..structure import devices as dev, figures, identified as ident, study
    if args.seeds is not None and args.seeds < 1:
        raise StcError(f"--seeds must be >= 1, got {args.seeds}", field="seeds")
    if args.loads == "openfast" and args.elastodyn:
        raise StcError("--loads openfast belongs to the shipped IEA 15 MW: leave out --elastodyn", field="loads")
    structure = study.iea15(args.elastodyn, args.subdyn)
    identified = None if args.elastodyn or args.loads == "appendix-b" else ident.load()
    plan = _plan(args, identified)
    devices = dev.with_reference(args.devices.split(","), structure)
    rows = []
    for dlc, (loads, seeds) in plan.items():
        rows += study.run(structure, devices, [dlc], seeds, identified=identified if loads == "openfast" else None,
                          duration=args.duration, series_seed=seeds[0] if args.plot else None)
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
        _describe(args, plan, identified, sys.stdout)
        _print(summary, structure, sys.stdout)
    return 0
