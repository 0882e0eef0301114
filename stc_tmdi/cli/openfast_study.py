"""The paper's Section 4.3 campaign in OpenFAST itself: the IEA 15 MW monopile, fully coupled
(ElastoDyn, AeroDyn, InflowWind with TurbSim fields, ServoDyn with ROSCO and our StrucCtrl,
SeaState, HydroDyn, SubDyn), DLC 1.2 and 6.1, no device / the TMD / five TMDIs of Table 2.

  setup   pin the openfast and turbsim executables and build the model (README of
          stc_tmdi/openfast_study: every line changed in ROSCO's model and why)
  run     the wind fields and cases not yet finished, on local processes or a Dask cluster;
          resumable: a finished case is never rerun, an interrupted one is rerun from scratch
  report  the summary table, --json rows (the keys of `stc-tmdi study --json`), CSV, Markdown, PNGs
  compare OpenFAST's summary beside the reduced-order `stc-tmdi study` (on the same model files, DLCs,
          devices and seed count) and the values the paper states, per metric
  surrogate the reduced-order study beside OpenFAST, seed by seed: on OpenFAST's identified loads
          and on Appendix B's (docs/surrogate-vs-openfast.md, and the accuracy `stc-tmdi study` prints)
  identify the first FA/SS modes of each DLC from a free decay in OpenFAST (run unless done) and the
          first-mode loads of the finished no-device runs, for `stc-tmdi study --loads openfast`

Example (`make iea15` builds the executables and runs setup):
  stc-tmdi openfast-study run --work ~/iea15-campaign --workers 2 --rows docs/openfast-study.json
  stc-tmdi openfast-study report --rows docs/openfast-study.json --plot figs
Each case folder (work/cases/DLC<d>/<device>/seed<s>) reruns with plain `openfast IEA15.fst`.
"""
import json
import os
import sys

from ..errors import StcError

HELP = "the Section 4.3 campaign in OpenFAST: IEA 15 MW monopile, DLC 1.2 / 6.1, Table 2 devices"


def _work(p):
    p.add_argument("--work", metavar="DIR", default=os.environ.get("STC_OPENFAST_STUDY_WORK"),
                   help="the campaign's work folder, outside the checkout (default $STC_OPENFAST_STUDY_WORK)")


def _plan_args(p):
    p.add_argument("--dlc", default="1.2,6.1", help="DLCs, comma-separated (default 1.2,6.1)")
    p.add_argument("--seeds", type=int, default=3, metavar="N",
                   help="seeds of none, tmd, tmdi:0.1, tmdi:0.4 (default 3)")
    p.add_argument("--seeds-others", type=int, default=1, metavar="N",
                   help="seeds of tmdi:0.05, 0.2, 0.3 (default 1)")
    p.add_argument("--devices", default=None, help="comma-separated subset of none,tmd,tmdi:0.05..0.4")


def add_arguments(p):
    sub = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    s = sub.add_parser("setup", help="pin the executables, build the model")
    _work(s)
    s.add_argument("--openfast", required=True, metavar="EXE", help="openfast built by `make openfast`")
    s.add_argument("--turbsim", required=True, metavar="EXE", help="turbsim from the same build")
    s.add_argument("--rosco-wheel", metavar="WHL", help="the rosco 2.10.6 wheel (default: pip download)")
    r = sub.add_parser("run", help="run what is not finished")
    _work(r)
    _plan_args(r)
    r.add_argument("--workers", type=int, default=2, metavar="N", help="local processes (default 2)")
    r.add_argument("--scheduler", metavar="ADDRESS", help="dask.distributed scheduler instead of local processes")
    r.add_argument("--rows", metavar="FILE", help="write every finished run's row to FILE (JSON) as it finishes")
    r.add_argument("--trust-rows", action="store_true",
                   help="take the cases whose row --rows FILE holds as finished (a campaign carried to a new "
                        "work folder by its rows, e.g. docs/openfast-study.json); the rows must be of this "
                        "campaign's builder and executables")
    r.add_argument("--no-progress", action="store_true", help="no progress line")
    q = _summary_parser(sub, "report", "summary of the finished runs")
    q.add_argument("--csv", metavar="FILE", help="write the summary as CSV")
    q.add_argument("--plot", metavar="DIR", help="write the PSD and bar-chart PNGs into DIR")
    _summary_parser(sub, "compare", "OpenFAST beside the reduced-order study and the paper")
    g = sub.add_parser("surrogate", help="the reduced-order study checked against the campaign")
    g.add_argument("--rows", required=True, metavar="FILE", help="the campaign's rows (openfast-study run --rows)")
    g.add_argument("--identified", metavar="FILE", help="identified data (default: the package's)")
    g.add_argument("--markdown", metavar="FILE", help="write the table as Markdown")
    g.add_argument("--figure", metavar="PNG", help="write the first-mode load spectra figure")
    g.add_argument("--accuracy", metavar="FILE",
                   help="write the accuracy summary (JSON; the package's: stc_tmdi/data/iea15_surrogate_accuracy.json)")
    i = sub.add_parser("identify", help="modes and loads of the reduced-order study from the campaign")
    _work(i)
    i.add_argument("--dlc", default="1.2,6.1", help="DLCs, comma-separated (default 1.2,6.1)")
    i.add_argument("--out", required=True, metavar="FILE",
                   help="the .npz to write (the package's: stc_tmdi/data/iea15_openfast_identified.npz)")
    i.add_argument("--keep", metavar="FILE",
                   help="an earlier identified .npz whose runs the work folder lacks are kept (its modes must "
                        "be the ones identified now: the same model and OpenFAST)")


def _summary_parser(sub, name, help_text):
    """report and compare: they read the finished runs (work folder or --rows) and print or write a table."""
    p = sub.add_parser(name, help=help_text)
    _work(p)
    _plan_args(p)
    p.add_argument("--rows", metavar="FILE", help="read the runs' rows from FILE instead of the work folder")
    p.add_argument("--json", action="store_true", help="print the rows as JSON")
    p.add_argument("--markdown", metavar="FILE", help="write the table as Markdown")
    return p

def _plan(args):
    from ..openfast_study.dlcs import DEVICE_DECKS, DLCS, plan
    dlcs = [d.strip() for d in args.dlc.split(",") if d.strip()]
    for d in dlcs:
        if d not in DLCS:
            raise StcError(f"--dlc {d}: the campaign has {', '.join(DLCS)}", field="dlc")
    devices = tuple(DEVICE_DECKS) if not args.devices else tuple(d.strip() for d in args.devices.split(","))
    for d in devices:
        if d not in DEVICE_DECKS:
            raise StcError(f"--devices {d}: the campaign has {', '.join(DEVICE_DECKS)}", field="devices")
    if args.seeds < 1 or args.seeds_others < 0:
        raise StcError("--seeds must be >= 1 and --seeds-others >= 0", field="seeds")
    return plan(dlcs, args.seeds, args.seeds_others, devices)


def _untrusted(plan, known, path):
    """(the cases of ``plan`` without a row in ``known``, how many had one).  A row counts only if
    it is of a whole run (t_end the case's TMAX): a smoke run's row would stand for a campaign's."""
    from ..openfast_study.dlcs import TMAX
    if not path:
        raise StcError("--trust-rows needs --rows FILE", field="trust_rows")
    for key, row in known.items():
        if key in plan and abs(float(row.get("t_end", -1.0)) - TMAX) > 1.0:
            raise StcError(f"{path}: the row of DLC {key[0]} {key[1]} seed {key[2]} ends at "
                           f"{row.get('t_end')} s, not the campaign's {TMAX:g} s: not a campaign row",
                           field="trust_rows")
    left = [k for k in plan if k not in known]
    return left, len(plan) - len(left)


def _need_work(args):
    if not args.work:
        raise StcError("--work DIR is needed (or STC_OPENFAST_STUDY_WORK)", field="work")
    return os.path.abspath(os.path.expanduser(args.work))


def write_rows(path, rows):
    """Every finished run's row (PSDs included), sorted, written atomically."""
    from ..openfast_study.campaign import atomic_json
    rows = sorted((r for r in rows if "failed" not in r), key=lambda r: (r["dlc"], r["device"], r["seed"]))
    atomic_json(path, {"runs": rows})


def read_rows(path):
    try:
        with open(path) as fh:
            return json.load(fh)["runs"]
    except (OSError, ValueError, KeyError) as exc:
        raise StcError(f"{path}: not a rows file of `openfast-study run --rows` ({exc})", field="rows") from None


def _compare(args, summ):
    from ..openfast_study import compare
    model = os.path.join(_need_work(args), "model")
    dlcs = sorted({r["dlc"] for r in summ})
    devices = sorted({r["device"] for r in summ})
    reduced = compare.surrogate(model, dlcs, devices, max(r["n_seeds"] for r in summ))
    rows = compare.side_by_side(summ, reduced)
    if args.markdown:
        with open(args.markdown, "w") as fh:
            fh.write(compare.markdown(rows))
    if args.json:
        json.dump(rows, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(compare.markdown(rows))
    return 0


def _surrogate(args):
    from ..openfast_study import surrogate_check as sc
    from ..openfast_study.campaign import atomic_json
    from ..structure import identified as ident
    rows = read_rows(args.rows)
    identified = ident.load(args.identified)
    sur = sc.run_surrogates(rows, identified=identified)
    seeds = {d: identified.seeds(d) for d in identified.modes}
    openfast = sc.openfast_summary(rows, seeds)
    table = sc.table(openfast, sur)
    acc = sc.accuracy(table, openfast, sur)
    compared = [r for r in rows if r["seed"] in seeds.get(r["dlc"], ())]
    text = sc.markdown(table, acc, sur["wall_s"], sum(r.get("wall_s", 0.0) for r in compared))
    text += "\n" + _causes(args, identified, rows, openfast)
    if args.markdown:
        with open(args.markdown, "w") as fh:
            fh.write(text)
    if args.accuracy:
        atomic_json(args.accuracy, {**acc, "source": "docs/surrogate-vs-openfast.md"})
    sys.stdout.write(text)
    return 0


def _causes(args, identified, rows, openfast):
    from ..openfast_study import surrogate_causes as causes
    from ..structure import study
    structure = study.iea15()
    attribution, shares = [], []
    for dlc in identified.modes:
        if identified.seeds(dlc):
            shares += causes.resonant_share(structure, identified, dlc)
        ran = sorted({r["device"] for r in rows if r["dlc"] == dlc and r["seed"] in identified.seeds(dlc)})
        if identified.seeds(dlc) and len(ran) > 1:
            attribution += causes.attribution(structure, identified, dlc, ran)
    figure = None
    if args.figure:
        causes.load_spectra_figure(structure, identified, args.figure)
        figure = os.path.relpath(args.figure, os.path.dirname(os.path.abspath(args.markdown or args.figure)))
    text = causes.markdown(causes.modes_table(structure, identified), attribution, openfast, figure, shares)
    if identified.seeds("6.1"):
        # the paper's parked numbers against ours: what a lighter damping of either first mode would
        # give, down to OpenFAST's own without aerodynamics
        text += "\nThe parked first modes at other damping ratios (the surrogate on OpenFAST's loads; " \
                "`surrogate_causes.damping_what_if`):\n\n"
        for axis in ("ss", "fa"):
            measured = identified.modes["6.1"][axis]["zeta"]
            rows = causes.damping_what_if(structure, identified, "6.1", axis, (measured,) + causes.WHAT_IF_ZETAS,
                                          ["tmd", "tmdi:0.1", "tmdi:0.4"])
            text += causes.what_if_markdown(rows, measured) + "\n"
    return text


def _identify(args):
    from ..openfast_study.dlcs import DLCS
    from ..openfast_study.identify import identify_campaign
    from ..structure import study
    dlcs = [d.strip() for d in args.dlc.split(",") if d.strip()]
    for d in dlcs:
        if d not in DLCS:
            raise StcError(f"--dlc {d}: the campaign has {', '.join(DLCS)}", field="dlc")
    meta = identify_campaign(_need_work(args), args.out, structure=study.iea15(), dlcs=dlcs, keep=args.keep)
    for dlc, modes in meta["modes"].items():
        seeds = [r["seed"] for r in meta["runs"] if r["dlc"] == dlc]
        print(f"DLC {dlc}: " + "; ".join(f"{a.upper()}1 {m['freq']:.4f} Hz, zeta {100 * m['zeta']:.2f} % "
                                           f"({m['cycles']:.0f} cycles)" for a, m in modes.items())
              + f"; loads of seeds {seeds or 'none yet'}")
    print(f"wrote {args.out}")
    return 0


def run(args):
    from ..openfast_study import campaign, report
    if args.action == "setup":
        work = _need_work(args)
        versions = campaign.setup(work, openfast=args.openfast, turbsim_exe=args.turbsim, wheel=args.rosco_wheel)
        print(f"{work}: model built; executables pinned " +
              ", ".join(f"{k} {v['sha256'][:12]}" for k, v in versions.items()))
        return 0
    if args.action == "identify":
        return _identify(args)
    if args.action == "surrogate":
        return _surrogate(args)
    plan = _plan(args)
    if args.action == "run":
        work = _need_work(args)
        known = {}
        if args.rows and os.path.isfile(args.rows):
            known = {(r["dlc"], r["device"], r["seed"]): r for r in read_rows(args.rows)}
        if args.trust_rows:
            plan, taken = _untrusted(plan, known, args.rows)
            print(f"{taken} of the plan's cases taken from the rows of {args.rows}; {len(plan)} to run")

        def keep(res):
            if args.rows and "failed" not in res:
                known[(res["dlc"], res["device"], res["seed"])] = res
                write_rows(args.rows, list(known.values()))

        results = campaign.run(work, plan, workers=args.workers, scheduler=args.scheduler,
                               progress=not args.no_progress, on_result=keep)
        failed = [r for r in results if "failed" in r]
        for r in failed:
            sys.stderr.write(f"FAILED DLC {r['dlc']} {r['device']} seed {r['seed']}:\n{r['failed']}\n")
        print(f"{len(results) - len(failed)} of {len(plan)} cases finished, {len(failed)} failed")
        return 1 if failed else 0
    rows = read_rows(args.rows) if args.rows else campaign.collect(_need_work(args), plan)
    wanted = set(plan)
    rows = [r for r in rows if (r["dlc"], r["device"], r["seed"]) in wanted]
    if not rows:
        raise StcError("no finished runs to report", field="rows")
    summ = report.summary(rows)
    if args.action == "compare":
        return _compare(args, summ)
    if args.csv:
        report.write_csv(summ, args.csv)
    if args.markdown:
        with open(args.markdown, "w") as fh:
            fh.write(report.markdown(summ))
    if args.plot:
        report.plots(rows, summ, args.plot)
    if args.json:
        json.dump(report.json_rows(summ), sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(report.text_table(summ))
    return 0
