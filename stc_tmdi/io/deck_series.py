"""The prescribed-force time series a deck of StC_DOF_MODE 6 names (PrescribedForcesFile): where its
files are and what they hold."""
import os

import numpy as np

from . import deck_text as tx
from ..errors import DeckError, clip

_EXPECTED = "a time series file of 7 columns: time, FX, FY, FZ, MX, MY, MZ"


def read_series(path, text, line, where):
    """The (n, 7) array (time s, FX FY FZ N, MX MY MZ N-m) of the file ``path``, which the deck
    ``where`` names as ``text`` on its 1-based ``line``; DeckError when missing or malformed."""
    if not os.path.isfile(path):
        raise DeckError(where, line, "PrescribedForcesFile", f"file {text!r} not found (looked for {path})",
                        _EXPECTED)
    try:
        with open(path, "rb") as fh:
            data = fh.read().decode("utf-8", errors="surrogateescape")
    except OSError as exc:
        raise DeckError(where, line, "PrescribedForcesFile", f"cannot read {path}: {exc.strerror}", _EXPECTED)
    rows = []
    for n, ln in enumerate(tx.split_lines(data), start=1):
        if not tx.significant(ln):
            continue
        vals = tx.row_numbers(tx.body(ln), 7)
        if vals is None:
            raise DeckError(path, n, "PrescribedForcesFile", f"{clip(tx.body(ln).strip())!r} is not 7 numbers",
                            "time, FX, FY, FZ, MX, MY, MZ (comment lines start with ! # or %)")
        if rows and vals[0] < rows[-1][0]:
            raise DeckError(path, n, "PrescribedForcesFile", f"time {vals[0]:g} s after {rows[-1][0]:g} s",
                            "times that do not decrease")
        rows.append(vals)
    if not rows:
        raise DeckError(path, None, "PrescribedForcesFile", "no data rows", _EXPECTED)
    return np.array(rows, dtype=float)


def resolve_paths(deck_path, texts):
    """The file names ``texts`` as written in the deck ``deck_path`` (None: a new deck, the current
    folder), resolved relative to the deck's folder."""
    base = os.path.dirname(os.path.abspath(deck_path)) if deck_path is not None else os.getcwd()
    return [t if os.path.isabs(t) else os.path.join(base, t) for t in texts]


def read_all(paths, files, where, n_points):
    """One (n, 7) array per mesh point: each file of ``paths``, named as ``files`` gives it ((text,
    0-based line) of the deck ``where``); a single file serves every one of ``n_points``."""
    series = [read_series(path, text, index + 1, where) for path, (text, index) in zip(paths, files)]
    if len(series) == 1:
        series = series * n_points
    return series
