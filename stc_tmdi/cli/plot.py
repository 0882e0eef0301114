"""Plot channels of an OpenFAST output file (.out or .outb): time histories, or with --psd their
power spectral densities (Welch, mean removed), one panel per channel, into a PNG (headless).

Channels are matched case-insensitively and may be wildcards (TStC1_X*).  Examples:
  stc-tmdi plot run.outb TStC1_XQ TStC1_XFIn -o run.png
  stc-tmdi plot run.out 'TStC1_*In' --psd --tmin 100
"""
import difflib
import fnmatch
import os

import numpy as np

from ..errors import StcError
from .figure import check_figure
from ..io.outfile import read_out

HELP = "plot channels of a .out/.outb file: time histories or (--psd) spectra, to a PNG"



MIN_NPERSEG = 8          # chosen: the shortest Welch segment that still resolves a few frequencies
DEFAULT_NPERSEG = 64     # chosen: the default segment is a quarter of the record, but no fewer samples
MIN_PSD_SAMPLES = 16     # chosen: two segments of MIN_NPERSEG
CLOSE_MATCHES = 5        # chosen: suggestions for a mistyped channel name (difflib's cutoff 0.5)
LISTED_CHANNELS = 30     # chosen: channels listed when nothing is close

def add_arguments(parser):
    parser.add_argument("out", metavar="OUT", help="OpenFAST output file (.out text or .outb binary)")
    parser.add_argument("channels", metavar="CHANNEL", nargs="+",
                        help="channel names (case-insensitive; wildcards * and ? allowed)")
    parser.add_argument("-o", "--output", metavar="PNG",
                        help="image to write (default: OUT with .png, or _psd.png with --psd)")
    parser.add_argument("--psd", action="store_true",
                        help="plot power spectral densities (Welch, mean removed) instead of time histories")
    parser.add_argument("--tmin", type=float, metavar="S", help="start of the time window (s)")
    parser.add_argument("--tmax", type=float, metavar="S", help="end of the time window (s)")
    parser.add_argument("--nperseg", type=int, metavar="N",
                        help="Welch segment length in samples (default: about a quarter of the window)")
    parser.add_argument("--dpi", type=int, default=120, help="image resolution (default 120)")   # chosen: screen


def select_channels(names, requested, path="OUT"):
    """Column indices of the requested channels (exact, case-insensitive, or wildcard patterns)."""
    lower = [n.lower() for n in names]
    chosen = []
    for req in requested:
        r = req.lower()
        if any(ch in r for ch in "*?["):
            hits = [i for i, n in enumerate(lower) if fnmatch.fnmatchcase(n, r) and i != 0]
        else:
            hits = [lower.index(r)] if r in lower else []
        if not hits:
            close = difflib.get_close_matches(r, lower, n=CLOSE_MATCHES, cutoff=0.5)
            if close:
                hint = "close matches: " + ", ".join(names[lower.index(c)] for c in close)
            else:
                shown = ", ".join(names[1:LISTED_CHANNELS + 1]) + (", ..." if len(names) > LISTED_CHANNELS + 1 else "")
                hint = f"channels: {shown}"
            raise StcError(f"{path}: no channel {req!r}; {hint}")
        chosen += [i for i in hits if i not in chosen]
    return chosen


def psd(t, x, nperseg=None):
    """One-sided PSD of x(t) by Welch's method: ``(f, p)`` in Hz and units^2/Hz.

    Hann window, segments of ``nperseg`` samples overlapping by half, each segment's mean removed,
    periodograms averaged (scipy.signal.welch's defaults, in numpy: scipy.signal takes seconds to
    import).  Default segment: a quarter of the record (at least 64 samples).
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    dt = float(np.median(np.diff(t)))
    nper = min(len(t), max(DEFAULT_NPERSEG, len(t) // 4)) if nperseg is None else int(nperseg)
    if not MIN_NPERSEG <= nper <= len(t):
        raise StcError(f"--nperseg must be {MIN_NPERSEG}..{len(t)} (samples in the window), got {nper}")
    win = 0.5 - 0.5 * np.cos(2.0 * np.pi * np.arange(nper) / nper)   # periodic Hann
    hop = nper - nper // 2                                            # overlap nper // 2
    starts = range(0, len(x) - nper + 1, hop)
    seg = np.stack([x[s:s + nper] for s in starts])
    seg = (seg - seg.mean(axis=1, keepdims=True)) * win
    p = np.mean(np.abs(np.fft.rfft(seg, axis=1)) ** 2, axis=0) * dt / np.sum(win ** 2)
    p[1:-1 if nper % 2 == 0 else None] *= 2.0          # one-sided: fold negative frequencies
    return np.fft.rfftfreq(nper, dt), p


def _default_output(out, want_psd):
    stem = os.path.splitext(out)[0]
    return stem + ("_psd.png" if want_psd else ".png")


def run(args):
    png = args.output or _default_output(args.out, args.psd)
    check_figure(png, dpi=args.dpi, option="-o")                 # before reading: fail fast
    if args.nperseg is not None and args.nperseg < MIN_NPERSEG:
        raise StcError(f"--nperseg must be at least {MIN_NPERSEG} samples, got {args.nperseg}", field="nperseg")
    names, units, data, info = read_out(args.out, info=True)
    cols = select_channels(names, args.channels, args.out)
    t = data[:, 0]
    keep = np.ones(len(t), dtype=bool)
    if args.tmin is not None:
        keep &= t >= args.tmin
    if args.tmax is not None:
        keep &= t <= args.tmax
    t, data = t[keep], data[keep]
    need = MIN_PSD_SAMPLES if args.psd else 2          # a line needs two samples
    if len(t) < need:
        raise StcError(f"{args.out}: {len(t)} samples in the time window; need at least {need}"
                       + (" for a spectrum" if args.psd else ""))

    # headless: a Figure with the Agg canvas, no pyplot and no display
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    n = len(cols)
    fig = Figure(figsize=(8.0, 1.3 + 2.0 * n))          # chosen (in): 2 in per panel plus title and axis
    FigureCanvasAgg(fig)
    axes = fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]
    if args.psd:
        for ax, c in zip(axes, cols):
            f, p = psd(t, data[:, c], args.nperseg)
            pos = f > 0
            ax.loglog(f[pos], np.maximum(p[pos], np.finfo(float).tiny), lw=1.0)
            ax.set_ylabel(f"{names[c]}\n({units[c]})\u00b2/Hz")
            ax.grid(True, which="both", alpha=0.3)
        axes[-1].set_xlabel("frequency (Hz)")
        what = f"PSD (Welch, df = {f[1] - f[0]:.3g} Hz)"
    else:
        for ax, c in zip(axes, cols):
            ax.plot(t, data[:, c], lw=1.0)
            ax.set_ylabel(f"{names[c]}\n({units[c]})")
            ax.grid(True, alpha=0.3)
        axes[-1].set_xlabel(f"{names[0]} ({units[0]})")
        what = "time histories"
    title = f"{os.path.basename(args.out)}: {what}"
    if info.get("description"):
        title += f"\n{info['description'][:90]}"
    if info.get("status", "").startswith("Status: INCOMPLETE"):
        title += "\n(incomplete run)"
    axes[0].set_title(title, fontsize=9)
    fig.tight_layout()
    try:
        fig.savefig(png, dpi=args.dpi)
    except OSError as exc:
        raise StcError(f"cannot write {png}: {exc.strerror or exc}") from None
    print(f"wrote {png} ({n} channel{'s' if n > 1 else ''}, {len(t)} samples)")
    return 0
