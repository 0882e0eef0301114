"""The campaign's summary: per (DLC, device) means over the paired seeds, seed scatter and
reductions against no device (``structure.study.summarise``), as a text table, JSON rows (the
keys of ``stc-tmdi study --json``), CSV, Markdown, and the paper's figures as PNGs."""
import csv
import io
import os

import numpy as np

from ..structure import figures
from ..structure.study import METRICS, REDUCED, summarise
from .dlcs import DEVICE_DECKS, STROKE_LIMIT

KEYS = ("device", "dlc", "mu", "beta", "std_fa", "std_ss", "peak_fa", "peak_ss", "stroke_fa",
        "stroke_ss", "inerter_force_fa", "inerter_force_ss")
ORDER = list(DEVICE_DECKS)


def _sorted(rows):
    return sorted(rows, key=lambda r: (r["dlc"], ORDER.index(r["device"]) if r["device"] in ORDER else 99))


def summary(rows):
    """Summary rows of the finished runs (rows without a result are left out), in table order.
    Reductions are paired: a device's run is compared with the run of no device on its seed."""
    ok = [r for r in rows if "failed" not in r]
    out = _sorted(summarise(ok)) if ok else []
    for r in out:
        r["seeds"] = sorted(x["seed"] for x in ok if x["device"] == r["device"] and x["dlc"] == r["dlc"])
        r["wall_s"] = float(np.mean([x["wall_s"] for x in ok if x["device"] == r["device"]
                                     and x["dlc"] == r["dlc"] and "wall_s" in x] or [np.nan]))
    return out


def json_rows(summary_rows):
    """study --json's key order first, then the rest (PSDs left out: they are per run)."""
    return [{**{k: r[k] for k in KEYS}, **{k: v for k, v in r.items() if k not in KEYS}} for r in summary_rows]


def text_table(summary_rows):
    out = io.StringIO()
    out.write(f"{'dlc':4} {'device':10} {'n':>2} {'std FA m':>9} {'red%':>6} {'std SS m':>9} {'red%':>6} "
              f"{'peak FA':>8} {'red%':>6} {'peak SS':>8} {'red%':>6} {'stroke FA/SS m':>15} {'F_inr FA/SS kN':>15}\n")
    for r in summary_rows:
        red = ["" if r["device"] == "none" or r.get("red_" + k) is None else f"{r['red_' + k]:.1f}"
               for k in ("std_fa", "std_ss", "peak_fa", "peak_ss")]
        flag = " !" if max(r["stroke_fa"], r["stroke_ss"]) > STROKE_LIMIT else ""
        out.write(f"{r['dlc']:4} {r['device']:10} {r['n_seeds']:>2} {r['std_fa']:9.4f} {red[0]:>6} "
                  f"{r['std_ss']:9.4f} {red[1]:>6} {r['peak_fa']:8.3f} {red[2]:>6} {r['peak_ss']:8.3f} "
                  f"{red[3]:>6} {r['stroke_fa']:7.3f}/{r['stroke_ss']:<7.3f} "
                  f"{r['inerter_force_fa'] / 1e3:7.0f}/{r['inerter_force_ss'] / 1e3:<7.0f}{flag}\n")
    out.write(f"(means over the n paired seeds; reductions against no device on the same seeds; "
              f"! a stroke over the {STROKE_LIMIT:g} m limit)\n")
    return out.getvalue()


def markdown(summary_rows):
    cols = ["dlc", "device", "n_seeds"] + [m for m in METRICS] + ["red_" + m for m in REDUCED]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in summary_rows:
        cells = []
        for c in cols:
            v = r.get(c)
            cells.append("" if v is None else (f"{v:.4g}" if isinstance(v, float) else str(v)))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_csv(summary_rows, path):
    cols = list(KEYS) + [k for k in summary_rows[0] if k not in KEYS and k != "seeds"] if summary_rows else list(KEYS)
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in summary_rows:
            w.writerow(r)
    return path


def plots(rows, summary_rows, out_dir, f1=None):
    """Fig. 13 (the seeds' mean PSD per device) and Figs. 14-19 (bars) into out_dir."""
    os.makedirs(out_dir, exist_ok=True)
    spectra = {}
    for r in rows:
        if "psd_f" in r:
            spectra.setdefault((r["dlc"], r["device"]), []).append(r)
    mean = {k: (np.array(v[0]["psd_f"]), np.mean([x["psd_fa"] for x in v], axis=0),
                np.mean([x["psd_ss"] for x in v], axis=0)) for k, v in spectra.items()}
    ordered = {k: mean[k] for k in sorted(mean, key=lambda k: (k[0], ORDER.index(k[1])))}
    paths = [figures.psd_spectra(ordered, os.path.join(out_dir, "psd.png"), f1=f1, title="OpenFAST ")] if mean else []
    return paths + (figures.bars(summary_rows, out_dir) if summary_rows else [])
