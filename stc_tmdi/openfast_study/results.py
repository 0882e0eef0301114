"""The campaign's numbers from OpenFAST's output, as the paper reports them (Figs. 13-19).

Per run, after the first 100 s (Section 4.3): std (of the fluctuation) and peak (largest absolute
value) of the tower-top fore-aft and side-side displacement and acceleration, the device's peak
strokes and peak inerter forces, and the PSD of the fluctuating displacement.

- Displacement: ElastoDyn's TwrTpTDxi / TwrTpTDyi, the tower top's displacement in the inertial
  frame (the monopile's motion included, as the reduced-order study's "top" point); x is fore-aft
  (downwind, wind and waves at 0 deg), y side-side.
- Acceleration: YawBrTAxp / YawBrTAyp (tower-top frame; its tilt is below 1 deg here).
- Stroke: TStC1_XQ / TStC1_YQ, the damper mass relative to P (m).
- Inerter force: TStC1_XFIn / TStC1_YFIn, b (xdd + xdd_P - xdd_T) (kN in the file; N here).

The rows have the keys of ``stc-tmdi study --json`` (``structure.study.METRICS``), so
``structure.study.summarise`` averages them and adds the paired reductions.
"""
import numpy as np
from scipy.signal import welch

from ..errors import StcError
from ..io.outfile import read_out
from .dlcs import DEVICE_DECKS, TRANSIENT

PSD_SEGMENT = 200.0      # s: Welch segments (0.005 Hz resolution; three segments, half overlap)
PSD_FMAX = 2.0           # Hz: kept up to the second tower modes (1.2-1.3 Hz)
CHANNELS = {"disp": ("TwrTpTDxi", "TwrTpTDyi"), "acc": ("YawBrTAxp", "YawBrTAyp"),
            "stroke": ("TStC1_XQ", "TStC1_YQ"), "inerter": ("TStC1_XFIn", "TStC1_YFIn")}


def _mu_beta(device):
    from ..structure.devices import TABLE2
    mu, beta, _, _ = TABLE2.get(device, (0.0, 0.0, 0.0, 0.0))
    return mu, beta


def metrics(outb, *, dlc, device, seed):
    """The row of one run (see the module docstring) from its .outb (or .out) file."""
    names, units, data = read_out(outb)
    col = {n: i for i, n in enumerate(names)}
    need = CHANNELS["disp"] + CHANNELS["acc"] + (CHANNELS["stroke"] + CHANNELS["inerter"]
                                                 if DEVICE_DECKS.get(device) else ())
    missing = [n for n in need if n not in col]
    if missing:
        raise StcError(f"{outb}: no channel {', '.join(missing)}", field="channels")
    t = data[:, 0]
    keep = t >= TRANSIENT - 1e-9
    if not np.all(np.isfinite(data[keep][:, [col[n] for n in need]])):
        raise StcError(f"{outb}: non-finite values in {', '.join(need)}")
    if t[-1] < TRANSIENT + 1.0:
        raise StcError(f"{outb}: ends at {t[-1]:g} s, before the {TRANSIENT:g} s transient is over")
    mu, beta = _mu_beta(device)
    row = {"device": device, "dlc": str(dlc), "seed": int(seed), "mu": mu, "beta": beta,
           "t_end": float(t[-1])}
    dt = float(np.median(np.diff(t)))
    for k, axis in enumerate(("fa", "ss")):
        d = data[keep, col[CHANNELS["disp"][k]]].astype(float)
        a = data[keep, col[CHANNELS["acc"][k]]].astype(float)
        row[f"std_{axis}"], row[f"peak_{axis}"] = float(np.std(d - d.mean())), float(np.abs(d).max())
        row[f"mean_{axis}"] = float(d.mean())
        row[f"std_acc_{axis}"], row[f"peak_acc_{axis}"] = float(np.std(a)), float(np.abs(a).max())
        if DEVICE_DECKS.get(device):
            row[f"stroke_{axis}"] = float(np.abs(data[keep, col[CHANNELS["stroke"][k]]]).max())
            row[f"inerter_force_{axis}"] = 1e3 * float(np.abs(data[keep, col[CHANNELS["inerter"][k]]]).max())
        else:
            row[f"stroke_{axis}"] = row[f"inerter_force_{axis}"] = 0.0
        f, p = welch(d - d.mean(), fs=1.0 / dt, nperseg=int(round(PSD_SEGMENT / dt)))
        sel = f <= PSD_FMAX
        row.setdefault("psd_f", [float(x) for x in f[sel]])
        row[f"psd_{axis}"] = [float(x) for x in p[sel]]
    return row
