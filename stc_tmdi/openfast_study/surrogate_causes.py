"""Why the reduced-order study on Appendix B loads differs from OpenFAST, each cause measured.

- ``modes_table``: the first FA/SS modes of the FE stick (and the damping the Appendix B study
  gives them: 1 % structural plus, producing power, the thrust's aerodynamic damping) beside the
  free decays of the coupled OpenFAST model.
- ``load_spectra``: the first-mode load spectra Appendix B gives beside those identified from
  OpenFAST's no-device runs (a figure with ``load_spectra_figure``).
- ``attribution``: the std reductions of the surrogate with each of the two swapped for
  OpenFAST's alone (modes, loads) and both, on the same seeds: which one closes the gap.
- ``damping_what_if``: the surrogate on OpenFAST's loads with one first mode's damping set to other
  values: how much of a difference to the paper's numbers a different damping of that mode (a
  feathered rotor's side-side aerodynamic damping, say) would explain.
"""
import numpy as np

from ..errors import StcError
from ..structure import devices as dev, study
from ..structure.identified import AXES
from . import identify

VARIANTS = ("appendix-b", "openfast modes", "openfast loads", "openfast modes + loads")
RESONANT_BAND = 0.15    # +-15 % of f1: the variance a tuned device acts on


def resonant_share(structure, identified, dlc):
    """Rows (dlc, axis, OpenFAST, Appendix B): the share of the no-device tower-top displacement
    variance within RESONANT_BAND of f1, seed means.  OpenFAST's is that of the surrogate on its
    identified loads, which reproduces OpenFAST's no-device displacement (``run_loads``)."""
    from scipy.signal import welch
    s = identified.structure_for(structure, dlc)
    out = []
    for k, (axis, label) in enumerate(AXES.items()):
        f1 = s.freq[s.labels.index(label)]
        shares = {"openfast": [], "appendix_b": []}
        for seed in identified.seeds(dlc):
            for kind in shares:
                if kind == "openfast":
                    case = identified.case_loads(s, dlc, seed, duration=study.DURATION)
                    row = study.run_case(s, None, dlc, seed, loads=case, keep_series=True)
                else:
                    row = study.run_case(structure, None, dlc, seed, keep_series=True)
                t, d = row["series"]["t"], row["series"]["disp"][:, k]
                f, p = welch(d - d.mean(), fs=1.0 / (t[1] - t[0]), nperseg=int(round(200.0 / (t[1] - t[0]))))
                band = np.abs(f - f1) <= RESONANT_BAND * f1
                shares[kind].append(p[band].sum() / p.sum())
        out.append({"dlc": dlc, "axis": axis, "openfast": float(np.mean(shares["openfast"])),
                    "appendix_b": float(np.mean(shares["appendix_b"]))})
    return out


def _appendix_b_damping(structure, dlc):
    """The damping ratios the Appendix B study gives each mode in ``dlc`` (structural + aerodynamic)."""
    _, _, extra = study.case_loads(structure, dlc, 0, duration=10.0)
    return structure.zeta + extra


def modes_table(structure, identified):
    """Rows (dlc, mode, FE frequency, Appendix B damping, OpenFAST frequency, OpenFAST damping)."""
    out = []
    for dlc, modes in identified.modes.items():
        zeta = _appendix_b_damping(structure, dlc)
        for axis, label in AXES.items():
            j = structure.labels.index(label)
            out.append({"dlc": dlc, "mode": label, "fe_freq": float(structure.freq[j]),
                        "appendix_b_zeta": float(zeta[j]), "openfast_freq": modes[axis]["freq"],
                        "openfast_zeta": modes[axis]["zeta"]})
    return out


def load_spectra(structure, identified, dlc, *, segment=100.0):
    """{axis: {"f", "openfast" (seed mean), "appendix_b" (seed mean)}}: first-mode load PSDs (N^2/Hz),
    after the first 100 s, on the seeds the identified data has."""
    seeds = identified.seeds(dlc)
    s = identified.structure_for(structure, dlc)
    out = {}
    for axis, label in AXES.items():
        j = structure.labels.index(label)
        psd_of, psd_ab = [], []
        for seed in seeds:
            t, f, _ = identified.case_loads(s, dlc, seed, duration=study.DURATION)
            keep = t >= study.TRANSIENT
            freq, p = identify.force_psd(t[keep], f[keep, j], segment=segment)
            psd_of.append(p)
            ta, fa, _ = study.case_loads(structure, dlc, seed)
            keep = ta >= study.TRANSIENT
            _, p = identify.force_psd(ta[keep], fa[keep, j], segment=segment)
            psd_ab.append(p)
        out[axis] = {"f": freq, "openfast": np.mean(psd_of, axis=0), "appendix_b": np.mean(psd_ab, axis=0)}
    return out


def load_spectra_figure(structure, identified, path):
    """PNG: the first-mode load PSDs of each DLC and axis, OpenFAST's identified and Appendix B's."""
    from ..structure.figures import _plt
    plt = _plt()
    dlcs = list(identified.modes)
    fig, axes = plt.subplots(len(dlcs), 2, figsize=(10, 3.2 * len(dlcs)), squeeze=False)
    for i, dlc in enumerate(dlcs):
        if not identified.seeds(dlc):
            continue
        spectra = load_spectra(structure, identified, dlc)
        for k, axis in enumerate(AXES):
            ax = axes[i][k]
            sp = spectra[axis]
            ax.loglog(sp["f"][1:], sp["openfast"][1:], label="identified from OpenFAST")
            ax.loglog(sp["f"][1:], sp["appendix_b"][1:], label="Appendix B")
            ax.axvline(identified.modes[dlc][axis]["freq"], color="0.6", lw=0.8, ls="--")
            ax.set_title(f"DLC {dlc}, {AXES[axis]} load")
            ax.set_xlabel("f (Hz)")
            ax.set_ylabel("PSD (N$^2$/Hz)")
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def attribution(structure, identified, dlc, devices):
    """Rows (variant, device, red_std_fa, red_std_ss) averaged over the identified seeds of ``dlc``:
    Appendix B as it is; its loads on OpenFAST's modes (their damping replacing the aerodynamic
    one, not added); OpenFAST's loads on the FE stick's modes; both."""
    todo = dev.with_reference(devices)
    out = []
    for variant in VARIANTS:
        with_modes, with_loads = "modes" in variant, "loads" in variant
        s = identified.structure_for(structure, dlc) if with_modes else structure
        loads = {}
        for seed in identified.seeds(dlc):
            if with_loads:
                loads[seed] = identified.case_loads(s, dlc, seed, duration=study.DURATION)
            else:
                t, f, extra = study.case_loads(structure, dlc, seed)
                loads[seed] = (t, f, np.zeros_like(extra) if with_modes else extra)
        out += [{"variant": variant, "dlc": dlc, "device": r["device"],
                 "red_std_fa": r["red_std_fa"], "red_std_ss": r["red_std_ss"]}
                for r in _paired_summary(s, dlc, loads, todo)]
    return out


def _paired_summary(structure, dlc, loads_by_seed, devices):
    """The surrogate's seed-mean summary rows of ``devices`` (no device excluded) on the given loads."""
    rows = []
    for seed, case in loads_by_seed.items():
        rows += [study.run_case(structure, d, dlc, seed, loads=case) for d in devices]
    return [r for r in study.summarise(rows) if r["device"] != "none"]


WHAT_IF_METRICS = ("red_std", "red_std_acc", "red_peak_acc", "stroke")
# Measured, not in the identified data: the damping ratio of both parked first modes in the free
# decay of DLC 6.1 with AeroDyn off (CompAero 0, nothing else changed; docs/openfast-study.md,
# "Ours against the paper"), the lower end of what the paper's "no aerodynamic damping" could mean.
PARKED_DAMPING_WITHOUT_AERO = 0.0013
WHAT_IF_ZETAS = (0.03, 0.01, PARKED_DAMPING_WITHOUT_AERO)


def damping_what_if(structure, identified, dlc, axis, zetas, devices):
    """Rows {dlc, axis, zeta, device, red_std, red_std_acc, red_peak_acc, stroke} (reductions in %,
    stroke in m; means over the identified seeds of ``dlc``): the surrogate on the loads identified
    from OpenFAST, its first ``axis`` mode at the identified frequency and each damping ratio of
    ``zetas`` (the no-device reference at the same damping).  The loads stay those identified with
    the measured damping: the what-if keeps OpenFAST's wind and waves and changes the mode only."""
    if axis not in AXES:
        raise StcError(f"axis {axis!r}: one of {', '.join(AXES)}", field="axis")
    bad = [z for z in zetas if not (np.isfinite(z) and 0.0 <= z < 1.0)]
    if bad:
        raise StcError(f"damping ratios {bad}: each must be finite, >= 0 and < 1", field="zeta")
    label = AXES[axis]
    todo = dev.with_reference(devices)
    base = identified.structure_for(structure, dlc)
    freq = identified.modes[str(dlc)][axis]["freq"]
    # the loads do not depend on the damping: built once per seed
    loads = {seed: identified.case_loads(base, dlc, seed, duration=study.DURATION) for seed in identified.seeds(dlc)}
    out = []
    for zeta in zetas:
        s = base.with_mode(label, freq=freq, zeta=float(zeta))
        out += [{"dlc": str(dlc), "axis": axis, "zeta": float(zeta), "device": r["device"],
                 **{m: r[f"{m}_{axis}"] for m in WHAT_IF_METRICS}}
                for r in _paired_summary(s, dlc, loads, todo)]
    return out


def what_if_markdown(rows, measured_zeta):
    """The ``damping_what_if`` rows as a table, the measured damping marked."""
    lines = ["| DLC | axis | damping ratio | device | std reduction | std acc. reduction | peak acc. reduction | peak stroke |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        mark = " (OpenFAST's)" if abs(r["zeta"] - measured_zeta) < 1e-12 else ""
        lines.append(f"| {r['dlc']} | {r['axis'].upper()} | {100 * r['zeta']:.2f} %{mark} | {r['device']} | "
                     f"{r['red_std']:.1f} % | {r['red_std_acc']:.1f} % | {r['red_peak_acc']:.1f} % | {r['stroke']:.2f} m |")
    return "\n".join(lines) + "\n"


def markdown(modes, attribution_rows, openfast_summary, figure=None, shares=()):
    lines = []
    if shares:
        band = f"+-{100 * RESONANT_BAND:.0f} %"
        lines += [f"| DLC | axis | no-device variance within {band} of f1: OpenFAST | Appendix B |",
                  "|---|---|---|---|"]
        lines += [f"| {r['dlc']} | {r['axis'].upper()} | {100 * r['openfast']:.0f} % | {100 * r['appendix_b']:.0f} % |"
                  for r in shares]
        lines.append("")
    lines += ["| DLC | mode | FE stick f (Hz) | Appendix B damping | OpenFAST free decay f (Hz) | OpenFAST damping |",
             "|---|---|---|---|---|---|"]
    for r in modes:
        lines.append(f"| {r['dlc']} | {r['mode']} | {r['fe_freq']:.4f} | {100 * r['appendix_b_zeta']:.2f} % | "
                     f"{r['openfast_freq']:.4f} | {100 * r['openfast_zeta']:.2f} % |")
    of = {(r["dlc"], r["device"]): r for r in openfast_summary}
    lines += ["", "| DLC | device | metric | OpenFAST | " + " | ".join(VARIANTS) + " |",
              "|---|---|---|---|" + "---|" * len(VARIANTS)]
    keys = sorted({(r["dlc"], r["device"]) for r in attribution_rows})
    by = {(r["variant"], r["dlc"], r["device"]): r for r in attribution_rows}
    for dlc, device in keys:
        for m in ("red_std_fa", "red_std_ss"):
            ref = of.get((dlc, device), {}).get(m)
            cells = " | ".join(f"{by[(v, dlc, device)][m]:.1f}" for v in VARIANTS)
            lines.append(f"| {dlc} | {device} | {m} | {'' if ref is None else f'{ref:.1f}'} | {cells} |")
    if figure:
        lines += ["", f"![first-mode load spectra]({figure})"]
    return "\n".join(lines) + "\n"
