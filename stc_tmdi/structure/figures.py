"""Figures of the study: tower-top displacement PSDs (like the paper's Fig. 13) and bar charts of
the summary rows (Figs. 14-19), and the sweep's trade-off plot.  PNG files, headless."""
import os

import numpy as np
import scipy.signal


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def psd(series, path, f1=None):
    """series: {(dlc, device): {"t": (n,), "disp": (n, 2)}} -> one panel per DLC and direction."""
    spectra = {}
    for key, s in series.items():
        fs = 1.0 / (s["t"][1] - s["t"][0])
        f, p_fa = scipy.signal.welch(s["disp"][:, 0] - s["disp"][:, 0].mean(), fs=fs, nperseg=4096)
        _, p_ss = scipy.signal.welch(s["disp"][:, 1] - s["disp"][:, 1].mean(), fs=fs, nperseg=4096)
        spectra[key] = (f, p_fa, p_ss)
    return psd_spectra(spectra, path, f1)


def psd_spectra(spectra, path, f1=None, title=""):
    """spectra: {(dlc, device): (f, psd_fa, psd_ss)} -> one panel per DLC and direction."""
    plt = _plt()
    dlcs = sorted({k[0] for k in spectra})
    fig, axes = plt.subplots(len(dlcs), 2, figsize=(10, 3.5 * len(dlcs)), squeeze=False)
    for i, dl in enumerate(dlcs):
        for j, axis in enumerate(("FA", "SS")):
            ax = axes[i, j]
            for (d, name), (f, *p) in spectra.items():
                if d == dl:
                    ax.semilogy(f, p[j], label=name, lw=1)
            if f1 is not None:
                ax.axvline(f1, ls="--", color="k", lw=0.8)
            top = max(line.get_ydata().max() for line in ax.get_lines() if len(line.get_ydata()) > 2)
            ax.set_ylim(top * 1e-7, top * 3)     # seven decades: the loads stop at f_max
            ax.set(xlim=(0, 1.5), xlabel="frequency (Hz)", ylabel="PSD (m$^2$/Hz)",
                   title=f"{title}DLC {dl} {axis}")
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


BARS = {"displacement": ("std_fa", "std_ss", "peak_fa", "peak_ss"),
        "acceleration": ("std_acc_fa", "std_acc_ss", "peak_acc_fa", "peak_acc_ss"),
        "stroke": ("stroke_fa", "stroke_ss"), "inerter_force": ("inerter_force_fa", "inerter_force_ss")}


def bars(summary, out_dir):
    """One PNG per quantity group and DLC: bars per device with the seed scatter as error bars
    and the reduction against no device written above (where there is one)."""
    plt = _plt()
    paths = []
    for dl in sorted({r["dlc"] for r in summary}):
        rows = [r for r in summary if r["dlc"] == dl]
        for group, keys in BARS.items():
            fig, axes = plt.subplots(1, len(keys), figsize=(3.2 * len(keys), 3.6), squeeze=False)
            for ax, key in zip(axes[0], keys):
                names = [r["device"] for r in rows]
                vals = [r[key] for r in rows]
                ax.bar(range(len(rows)), vals, yerr=[r[key + "_sd"] for r in rows], capsize=2)
                for x, r in enumerate(rows):
                    red = r.get("red_" + key)
                    if red is not None and r["device"] != "none":
                        ax.text(x, r[key], f"{red:.1f}%", ha="center", va="bottom", fontsize=6, rotation=90)
                ax.set_xticks(range(len(rows)), names, rotation=70, fontsize=7)
                ax.set_title(key, fontsize=9)
            fig.suptitle(f"DLC {dl}: {group.replace('_', ' ')}")
            fig.tight_layout()
            path = os.path.join(out_dir, f"dlc{dl}_{group}.png")
            fig.savefig(path, dpi=110)
            plt.close(fig)
            paths.append(path)
    return paths


def tradeoff(rows, path):
    """Std reduction against peak stroke and peak inerter force, one point per device and DLC."""
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for dl in sorted({r["dlc"] for r in rows}):
        rs = [r for r in rows if r["dlc"] == dl and r["device"] != "none"]
        red = np.array([max(r["red_std_fa"], r["red_std_ss"]) for r in rs])
        axes[0].scatter([max(r["stroke_fa"], r["stroke_ss"]) for r in rs], red, s=10, label=f"DLC {dl}")
        axes[1].scatter([max(r["inerter_force_fa"], r["inerter_force_ss"]) / 1e3 for r in rs], red, s=10,
                        label=f"DLC {dl}")
    axes[0].set(xlabel="peak stroke (m)", ylabel="std reduction, larger of FA/SS (%)")
    axes[1].set(xlabel="peak inerter force (kN)", ylabel="std reduction, larger of FA/SS (%)")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
