"""OpenFAST (the campaign), the reduced-order study (``stc-tmdi study`` on the same model files,
DLCs, devices and seed count) and the paper's stated values, side by side per metric.

Reductions (``red_*``, %) are compared in points; strokes (m) and inerter forces (kN) by their
ratio to OpenFAST's.  The reduced-order study draws its own wind and wave histories (Appendix B
spectra, ``structure.loads``), so its seeds are not OpenFAST's: the comparison is of means over
seeds, with the seed scatter of both.
"""
import os

from ..structure.study import REDUCED
from .dlcs import DEVICE_DECKS
from .paper import DERIVED, PAPER, UPPER_BOUND

ROWS = ["red_" + m for m in REDUCED] + ["stroke_fa", "stroke_ss", "inerter_force_fa", "inerter_force_ss"]


def surrogate(model, dlcs, devices, n_seeds, duration=700.0):
    """The reduced-order study's summary rows on the campaign model's ElastoDyn and SubDyn files."""
    from ..structure import devices as dev, study
    structure = study.iea15(os.path.join(model, "ElastoDyn.dat"), os.path.join(model, "SubDyn.dat"))
    todo = dev.with_reference(devices, structure)
    return study.summarise(study.run(structure, todo, dlcs, range(n_seeds), duration=duration))


def side_by_side(openfast, reduced):
    """Rows (dlc, device, metric, openfast, openfast_sd, reduced, paper, reduced - openfast,
    paper - openfast) for every metric of ROWS the OpenFAST summary has."""
    red = {(r["dlc"], r["device"]): r for r in reduced}
    out = []
    for r in openfast:
        if r["device"] == "none":
            continue
        s = red.get((r["dlc"], r["device"]))
        for m in ROWS:
            if m.startswith("stroke") or m.startswith("inerter"):
                if not DEVICE_DECKS.get(r["device"]) or (m.startswith("inerter") and r["beta"] == 0):
                    continue
            of = r.get(m)
            sd = r.get(m + "_sd")         # for a reduction, the scatter of its paired per-seed values
            rom = None if s is None else s.get(m)
            pap = PAPER.get((r["dlc"], r["device"], m))
            out.append({"dlc": r["dlc"], "device": r["device"], "metric": m, "n_seeds": r["n_seeds"],
                        "openfast": of, "openfast_sd": sd, "reduced": rom, "paper": pap,
                        "reduced_minus_openfast": None if rom is None or of is None else rom - of,
                        "paper_minus_openfast": None if pap is None or of is None else pap - of,
                        "paper_note": ("derived" if (r["dlc"], r["device"], m) in DERIVED else
                                       "upper bound" if (r["dlc"], r["device"], m) in UPPER_BOUND else "")})
    return out


def format_metric(v, m):
    """A metric's value as the tables show it: reductions in %, strokes in m, inerter forces in kN."""
    if v is None:
        return ""
    if m.startswith("inerter"):
        return f"{v / 1e3:.0f} kN"
    if m.startswith("stroke"):
        return f"{v:.3f} m"
    return f"{v:.1f}"


def markdown(rows):
    f = format_metric
    lines = ["| DLC | device | metric | OpenFAST (n seeds, ±sd) | reduced-order | paper | reduced − OpenFAST | "
             "paper − OpenFAST |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        m = r["metric"]
        unit = "" if m.startswith(("stroke", "inerter")) else " pt"
        sd = "" if r["openfast_sd"] is None or r["n_seeds"] < 2 else f" ±{f(r['openfast_sd'], m)}"
        diff = lambda v: "" if v is None else (f(v, m) if unit == "" else f"{v:+.1f}{unit}")   # noqa: E731
        paper = f(r["paper"], m) + (f" ({r['paper_note']})" if r["paper_note"] else "")
        lines.append(f"| {r['dlc']} | {r['device']} | {m} | {f(r['openfast'], m)} ({r['n_seeds']}){sd} | "
                     f"{f(r['reduced'], m)} | {paper} | {diff(r['reduced_minus_openfast'])} | "
                     f"{diff(r['paper_minus_openfast'])} |")
    return "\n".join(lines) + "\n"

