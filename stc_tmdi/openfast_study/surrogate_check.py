"""The reduced-order study checked against the OpenFAST campaign, seed by seed.

Two surrogates on the FE stick of the campaign's IEA 15 MW files:

- ``appendix-b``: the paper's Appendix B loads and the FE stick's modes (1 % damping, plus the
  thrust's aerodynamic damping in DLC 1.2), its own seeds;
- ``openfast``: FA1 and SS1 at the frequency and damping of OpenFAST's free decay, under the
  first-mode loads identified from OpenFAST's no-device run of the same seed
  (``structure.identified``): what OpenFAST's wind and waves did to the first modes.

For each, per DLC and device, the metrics of Figs. 14-19 beside OpenFAST's (the same seeds
averaged), their difference, and the wall times.  ``accuracy`` condenses the table into what
``stc-tmdi study`` prints with its results.
"""
import time

import numpy as np

from ..structure import devices as dev, study
from ..structure.study import REDUCED
from .compare import format_metric

METRICS = ["red_" + m for m in REDUCED] + ["stroke_fa", "stroke_ss", "inerter_force_fa", "inerter_force_ss"]
HEADLINE = ("red_std_fa", "red_std_ss")     # the reductions the surrogate must hold within 5 points
TARGET_POINTS = 5.0
# Why a surrogate (KINDS) misses where it does, as measured (docs/surrogate-vs-openfast.md): attached
# to its DLC's accuracy when that metric misses the target or ranks the devices otherwise than OpenFAST.
# Appendix B's misses have their causes in the doc's tables; the one listed here is the OpenFAST-loads one.
KNOWN_CAUSES = {
    ("openfast", "6.1", "red_std_fa"): "parked FA, large inertance: OpenFAST's glue code gives a tower StC a "
                                       "biased tower-top acceleration that the inerter multiplies by b; with "
                                       "AeroDyn's tower loads off (no bias) OpenFAST's beta 40 % TMDI gains "
                                       "5.2 pt (seed 0, 100-400 s) and 10.1 pt (seed 1) on the TMD and "
                                       "ranks ahead of it, as the surrogate does",
}


def run_surrogates(openfast_rows, *, identified, structure=None, devices=None, appendix_seeds=6):
    """{"openfast": summary rows, "appendix-b": summary rows, "wall_s": {kind: s}} on the DLCs,
    devices and (for "openfast") seeds of ``openfast_rows`` (the campaign's per-run rows)."""
    structure = structure or study.iea15()
    dlcs = sorted({r["dlc"] for r in openfast_rows})
    todo = dev.with_reference(devices or sorted({r["device"] for r in openfast_rows}), structure)
    out, wall = {}, {}
    rows = []
    t0 = time.perf_counter()
    for dlc in dlcs:
        seeds = sorted({r["seed"] for r in openfast_rows if r["dlc"] == dlc and r["device"] == "none"}
                       & set(identified.seeds(dlc)))
        for seed in seeds:
            # only the devices OpenFAST ran on this seed: each device's means are over its own
            # OpenFAST seeds, as OpenFAST's are (the campaign runs some devices on fewer seeds)
            ran = {r["device"] for r in openfast_rows if r["dlc"] == dlc and r["seed"] == seed}
            mine = [d for d in todo if d is None or d.name in ran]
            rows += study.run(structure, mine, [dlc], [seed], identified=identified)
    wall["openfast"] = time.perf_counter() - t0
    out["openfast"] = study.summarise(rows) if rows else []
    t0 = time.perf_counter()
    out["appendix-b"] = study.summarise(study.run(structure, todo, dlcs, range(appendix_seeds)))
    wall["appendix-b"] = time.perf_counter() - t0
    out["wall_s"] = wall
    return out


def openfast_summary(openfast_rows, seeds_of):
    """OpenFAST's summary over the seeds ``seeds_of[dlc]`` only (those the surrogate ran)."""
    keep = [r for r in openfast_rows if r["seed"] in seeds_of.get(r["dlc"], ())]
    return study.summarise(keep)


KINDS = {"openfast": "surrogate_openfast_loads", "appendix-b": "surrogate_appendix_b"}   # table columns


def table(openfast, surrogates):
    """Rows {dlc, device, metric, n_seeds, openfast, and per surrogate kind its value and its
    difference to OpenFAST (columns KINDS[kind], KINDS[kind] + "_diff")} for every device and METRICS."""
    by = {kind: {(r["dlc"], r["device"]): r for r in surrogates[kind]} for kind in KINDS}
    out = []
    for r in sorted(openfast, key=lambda r: (r["dlc"], r["device"])):
        if r["device"] == "none":
            continue
        for m in METRICS:
            if m.startswith("inerter") and r["beta"] == 0:
                continue
            row = {"dlc": r["dlc"], "device": r["device"], "metric": m, "n_seeds": r["n_seeds"],
                   "openfast": r.get(m)}
            for kind, col in KINDS.items():
                s = by[kind].get((r["dlc"], r["device"]))
                v = None if s is None else s.get(m)
                row[col] = v
                row[col + "_diff"] = None if v is None or row["openfast"] is None else v - row["openfast"]
            out.append(row)
    return out


TIE_POINTS = 1.0       # devices whose OpenFAST reductions differ by less are a tie (below the seed scatter)


def same_order(openfast, surrogate, dlc, metric, tie=TIE_POINTS):
    """(agree, pairs): whether the surrogate orders every pair of devices of ``dlc`` whose
    OpenFAST ``metric`` differs by more than ``tie`` points as OpenFAST does, and how many pairs
    that is (0: all devices tie in OpenFAST, nothing to rank)."""
    of = {r["device"]: r[metric] for r in openfast if r["dlc"] == dlc and r["device"] != "none"
          and r.get(metric) is not None}
    su = {r["device"]: r[metric] for r in surrogate if r["dlc"] == dlc and r["device"] in of
          and r.get(metric) is not None}
    names = sorted(su)
    pairs = [(a, b) for i, a in enumerate(names) for b in names[i + 1:] if abs(of[a] - of[b]) > tie]
    return all((of[a] - of[b]) * (su[a] - su[b]) > 0 for a, b in pairs), len(pairs)


def accuracy(rows, openfast, surrogates):
    """{kind: {dlc: {"devices", "seeds", "metrics": {metric: {"max_abs_diff"}}, "same_ranking":
    {metric: (agree, pairs)}, "why": [...]}}}: the largest difference of each reduction over the
    devices, whether the devices rank the same (``same_order``), and the measured cause
    (KNOWN_CAUSES) of each headline metric that misses the target or the ranking."""
    out = {}
    for kind, col in KINDS.items():
        per = {}
        for dlc in sorted({r["dlc"] for r in rows}):
            mine = [r for r in rows if r["dlc"] == dlc and r[col + "_diff"] is not None]
            if not mine:
                continue
            metrics = {}
            for m in ("red_std_fa", "red_std_ss", "red_peak_fa", "red_peak_ss"):
                d = [abs(r[col + "_diff"]) for r in mine if r["metric"] == m]
                if d:
                    metrics[m] = {"max_abs_diff": float(max(d))}
            same = {m: same_order(openfast, surrogates[kind], dlc, m) for m in HEADLINE}
            notes = [KNOWN_CAUSES[(kind, dlc, m)] for m in HEADLINE if (kind, dlc, m) in KNOWN_CAUSES
                     and m in metrics and (metrics[m]["max_abs_diff"] > TARGET_POINTS or not same[m][0])]
            per[dlc] = {"devices": len({r["device"] for r in mine}), "seeds": int(mine[0]["n_seeds"]),
                        "metrics": metrics, "same_ranking": same, "why": notes}
        out[kind] = per
    return out


def _diff(v, m):
    if v is None:
        return ""
    if m.startswith("inerter"):
        return f"{v / 1e3:+.0f} kN"
    return f"{v:+.3f} m" if m.startswith("stroke") else f"{v:+.1f} pt"


def markdown(rows, acc, wall, openfast_wall):
    """The table, the accuracy summary and the wall times as Markdown."""
    a, b = KINDS["openfast"], KINDS["appendix-b"]
    lines = ["| DLC | device | metric | OpenFAST (seeds) | surrogate, OpenFAST loads | difference | "
             "surrogate, Appendix B | difference |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        m = r["metric"]
        lines.append(f"| {r['dlc']} | {r['device']} | {m} | {format_metric(r['openfast'], m)} ({r['n_seeds']}) | "
                     f"{format_metric(r[a], m)} | {_diff(r[a + '_diff'], m)} | "
                     f"{format_metric(r[b], m)} | {_diff(r[b + '_diff'], m)} |")
    lines += ["", "| surrogate loads | DLC | devices | seeds | largest difference of the reductions (pt) | "
              f"same device ranking (std FA, std SS; pairs more than {TIE_POINTS:g} pt apart in OpenFAST) |",
              "|---|---|---|---|---|---|"]
    for kind, per in acc.items():
        for dlc, x in per.items():
            diffs = ", ".join(f"{m.replace('red_', '')} {v['max_abs_diff']:.1f}" for m, v in x["metrics"].items())
            same = ", ".join(("yes" if x["same_ranking"][m][0] else "no") + f" ({x['same_ranking'][m][1]} pairs)"
                             for m in HEADLINE)
            lines.append(f"| {kind} | {dlc} | {x['devices']} | {x['seeds']} | {diffs} | {same} |")
    lines += ["", f"Wall time: OpenFAST {openfast_wall / 3600:.1f} h of runs for the cases compared (sum of the "
              f"runs' wall times); the surrogate with OpenFAST loads {wall['openfast']:.1f} s, with Appendix B loads "
              f"{wall['appendix-b']:.1f} s (one process, the same machine)."]
    return "\n".join(lines) + "\n"
