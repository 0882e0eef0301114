"""OpenFAST text output ``.out``: header, rows, reading.

Text ``.out`` (OpenFAST's layout, which openfast-io's ``load_ascii_output`` reads by line number)::

    line 1  (blank)
    line 2  Predictions were generated on DATE at TIME using stc_tmdi VERSION
    line 3  Status: complete, N rows ...  |  Status: INCOMPLETE ...   (patched in place on close)
    line 4  (blank)
    line 5  the description
    line 6  (blank)
    line 7  names, tab-separated:  Time  TStC1_XQ ...
    line 8  units in parentheses:  (s)   (m) ...
    then    one row per output time, tab-separated, every value in ``%.{digits-1}E`` (ES-like,
            ``digits`` significant digits, default 9: relative round-off <= 5e-9)
"""
import datetime
import warnings

import numpy as np

from ..errors import StcError, StcWarning


def write_header(f, names, units, description, status, version):
    """Writes lines 1-8; returns the offset of the status line (``status``: bytes of fixed width)."""
    now = datetime.datetime.now()
    f.write(b"\n")
    f.write(f"Predictions were generated on {now:%d-%b-%Y} at {now:%H:%M:%S} using stc_tmdi "
            f"{version} (OpenFAST-compatible StC with TMDI)\n".encode("ascii", "replace"))
    status_at = f.tell()
    f.write(status + b"\n")
    f.write(b"\n" + description.encode("ascii", "replace") + b"\n\n")
    f.write("\t".join(names).encode() + b"\n")
    f.write("\t".join(f"({u})" for u in units).encode() + b"\n")
    return status_at


def rows_bytes(rows, digits):
    """The text of rows (n, nchan), tab-separated, ``digits`` significant digits."""
    line = "\t".join([f"%.{digits - 1}E"] * rows.shape[1])
    return (("\n".join([line] * rows.shape[0]) + "\n") % tuple(rows.ravel().tolist())).encode("ascii")


def read_text(path):
    """(names, units, data, info) of the text output file ``path``."""
    with open(path, "r", encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    i_names = None
    for i, line in enumerate(lines[:100]):
        words = line.split()
        nxt = lines[i + 1].split() if i + 1 < len(lines) else []
        if words and words[0].lower() == "time" and nxt and all(u[:1] == "(" and u[-1:] == ")" for u in nxt):
            i_names = i        # the names line is followed by the units line, "(s)  (m) ..."
            break
    if i_names is None or i_names + 1 >= len(lines):
        raise StcError(f"{path}: no names line starting with 'Time' followed by a units line")
    names = lines[i_names].split()
    units = [u[1:-1] if u.startswith("(") and u.endswith(")") else u for u in lines[i_names + 1].split()]
    rows = [s for s in lines[i_names + 2:] if s.strip()]
    if rows and len(rows[-1].split()) != len(names):
        warnings.warn(f"{path}: last line incomplete (an interrupted write); ignored", StcWarning, stacklevel=3)
        rows = rows[:-1]
    try:
        data = np.loadtxt(rows, ndmin=2) if rows else np.zeros((0, len(names)))
    except ValueError as exc:
        raise StcError(f"{path}: cannot read the data rows: {exc}") from None
    if data.shape[1] != len(names):
        raise StcError(f"{path}: {data.shape[1]} data columns for {len(names)} names")
    status = next((s.strip() for s in lines[:i_names] if s.strip().startswith("Status:")), "")
    desc = lines[4].strip() if i_names >= 6 else ""
    return names, units, data, {"format": "out", "file_id": None, "description": desc, "status": status}
