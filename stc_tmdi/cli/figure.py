"""Checks of an image path and resolution before any work is done (shared by plot and tune).

Matplotlib only finds a bad image type or resolution when it saves, after the computation,
and then raises ValueError or MemoryError: check both up front and say which option is wrong.
"""
import math
import os

from ..errors import StcError

DPI_RANGE = (10, 1200)          # dots per inch: below 10 nothing is legible, above 1200 the
                                # Agg buffer of a multi-panel figure runs to gigabytes


def supported_filetypes():
    """Image types the headless Agg canvas can write: {extension: description}."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    return FigureCanvasAgg(Figure()).get_supported_filetypes()


def check_figure(path, dpi=None, option="-o"):
    """Raise StcError unless ``path`` has an image type matplotlib writes and ``dpi`` is in 10..1200.

    ``path`` without an extension is accepted (matplotlib then writes PNG and adds ``.png``).
    ``option`` names the command-line option in the message (e.g. ``"-o"``, ``"--plot"``).
    """
    if path is not None:
        ext = os.path.splitext(str(path))[1].lstrip(".").lower()
        if ext:
            types = supported_filetypes()
            if ext not in types:
                raise StcError(f"{option} {path}: unsupported image type '.{ext}'; expected one of "
                               + ", ".join(f".{e}" for e in sorted(types)), field=option.lstrip("-"))
    if dpi is not None:
        lo, hi = DPI_RANGE
        ok = isinstance(dpi, (int, float)) and math.isfinite(dpi) and lo <= dpi <= hi
        if not ok:
            raise StcError(f"--dpi must be {lo}..{hi} dots per inch, got {dpi}", field="dpi")
