"""OpenFAST output files: text ``.out`` and binary ``.outb``, written as a run proceeds.

``OutWriter`` streams rows (time first) to disk chunk by chunk; after every chunk the file on
disk is complete and valid (an interrupted run keeps what it wrote, and ``close()`` marks it
complete or not); ``read_out`` reads both formats (ours, OpenFAST's and openfast-io's).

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

Binary ``.outb`` (OpenFAST's ``WrBinFAST`` layout, little-endian, no time column: time is
``TimeOut1 + k*TimeIncr``)::

    int16 FileID; [FileID 4: int16 LenName]; int32 NumOutChans (without Time); int32 NT;
    float64 TimeOut1; float64 TimeIncr; [FileID 4: float32 ColScl(n); float32 ColOff(n)];
    int32 LenDesc; LenDesc bytes description; (n+1) names and (n+1) "(units)" of LenName bytes
    (10 for FileID 3), space-padded; data NT x n: float64 (FileID 3) or int16 (FileID 4), by row.

FileID 3 (FileFmtID_NoCompressWithoutTime, OpenFAST's uncompressed binary) is the default: its
values are the doubles we computed, bit for bit, and it streams (rows are appended, NT and
TimeIncr patched after every chunk).  Its names are 10 characters, so when a channel name is
longer (blades: ``BStC1_B1_XQD``) the writer uses FileID 4 (FileFmtID_ChanLen_In, OpenFAST's
default packed binary, any name length): int16 with per-channel float32 scale and offset, which
need the whole record, so the file is streamed as FileID 3 (a valid file, names cut to 10
characters) and packed into FileID 4 on close.  FileID 4 precision: one quantum
(max - min)/65535 of the channel, plus float32 round-off of the offset (~2.4e-7 max|value|).
Both read back with openfast-io's ``FASTOutputFile``.
"""
import datetime
import os
import re
import struct
import warnings

import numpy as np

from ..errors import StcError, StcWarning

FILEID_WITH_TIME = 1
FILEID_WITHOUT_TIME = 2
FILEID_NOCOMPRESS = 3
FILEID_CHANLEN_IN = 4
STATUS_WIDTH = 120           # characters reserved for the status (patched in place on close)
_INT_MIN, _INT_MAX = -32768.0, 32767.0
_INT_RNG = _INT_MAX - _INT_MIN
_TIME_TOL = 1e-4             # written times must be t0 + k*dt to this fraction of dt (.outb)
_ROWS_PER_CHUNK = 65536      # rows per block when packing FileID 4


def _version():
    try:
        from .. import __version__
        return __version__
    except ImportError:  # pragma: no cover
        return "?"


def _one_line(text):
    return re.sub(r"[\r\n\t]+", " ", str(text)).strip()


class OutWriter:
    """Stream an OpenFAST output file.

    Parameters
    ----------
    path : str
        The file to write (replaced if it exists).
    names, units : list of str
        Channel names and units, Time first (``channels.channel_table`` gives them); no blanks.
    fmt : "out" or "outb", optional
        Text or binary; default from the extension (.outb binary, else text).  A .out path
        must be text and a .outb path binary (readers choose by the extension).
    description : str
        One line kept in the file's header.
    n_rows : int, optional
        The number of rows the run plans to write; a file closed with fewer says INCOMPLETE.
    digits : int
        Significant digits of the text format (default 9).
    file_id : 3 or 4, optional
        Binary format; default 3 when every name fits 10 characters, else 4 (see module doc).
    dt : float, optional
        Output time step (s) of the binary header; default from the times written.

    ``write(rows)`` appends rows (n, nchan) with time in column 0.  ``close()`` finalises the
    header (complete, or INCOMPLETE when fewer than ``n_rows`` rows were written).  ``abort(reason)``
    removes the file when no row was written, else closes it marked INCOMPLETE.  As a context
    manager, an exception inside the block aborts (keeping the rows written) and propagates.
    """

    def __init__(self, path, names, units, *, fmt=None, description="", n_rows=None, digits=9,
                 file_id=None, dt=None):
        self.path = os.fspath(path)
        self.names = [str(n) for n in names]
        self.units = [str(u) for u in units]
        ext = os.path.splitext(self.path)[1].lower()
        if fmt is None:
            fmt = "outb" if ext == ".outb" else "out"
        self.fmt = fmt
        if fmt not in ("out", "outb"):
            raise StcError(f"OutWriter: fmt must be 'out' or 'outb', got {fmt!r}")
        if ext in (".out", ".outb") and ext != "." + fmt:
            # openfast-io (and other tools) pick the reader by the extension
            raise StcError(f"OutWriter: {self.path}: a {fmt!r} file must not end in {ext}")
        if len(self.names) != len(self.units):
            raise StcError(f"OutWriter: {len(self.names)} names but {len(self.units)} units")
        if len(self.names) < 2:
            raise StcError("OutWriter: need Time and at least one channel")
        for kind, items in (("name", self.names), ("unit", self.units)):
            for s in items:
                if (kind == "name" and not s) or re.search(r"\s", s) or not s.isascii():
                    raise StcError(f"OutWriter: channel {kind} {s!r} must be non-empty ASCII without blanks")
        if len({n.lower() for n in self.names}) != len(self.names):
            dup = sorted({n for n in self.names if [m.lower() for m in self.names].count(n.lower()) > 1})
            raise StcError(f"OutWriter: duplicate channel names {', '.join(dup)}")
        if n_rows is not None and int(n_rows) < 0:
            raise StcError(f"OutWriter: n_rows must be >= 0, got {n_rows}")
        self.n_rows = None if n_rows is None else int(n_rows)
        self.digits = int(digits)
        if not 2 <= self.digits <= 17:
            raise StcError(f"OutWriter: digits must be 2..17, got {digits}")
        self.description = _one_line(description) or "stc_tmdi output"
        self.rows_written = 0
        self.closed = False
        self._t0 = None
        self._t_last = None
        self._dt = None if dt is None else float(dt)
        self._dt_est = 0.0
        if self._dt is not None and not self._dt > 0:
            raise StcError(f"OutWriter: dt must be > 0, got {dt}")
        nchan = len(self.names) - 1
        if fmt == "outb":
            long_names = [s for s in self.names if len(s) > 10] + \
                [u for u in self.units if len(u) + 2 > 10]
            if file_id is None:
                file_id = FILEID_CHANLEN_IN if long_names else FILEID_NOCOMPRESS
            if file_id not in (FILEID_NOCOMPRESS, FILEID_CHANLEN_IN):
                raise StcError(f"OutWriter: file_id must be 3 (float64) or 4 (packed int16), got {file_id!r}")
            if file_id == FILEID_NOCOMPRESS and long_names:
                raise StcError("OutWriter: FileID 3 holds 10-character names and units; too long: "
                               f"{', '.join(long_names)} (use file_id=4 or the text format)")
        self.file_id = file_id if fmt == "outb" else None
        self._nchan = nchan
        self._f = open(self.path, "wb")
        try:
            if fmt == "out":
                self._write_text_header()
            else:
                self._write_binary_header()
        except BaseException:
            self._f.close()
            os.remove(self.path)
            raise
        self._good_size = self._f.tell()

    # -- headers ---------------------------------------------------------------------------
    def _status_bytes(self, status):
        return _one_line(status)[:STATUS_WIDTH].ljust(STATUS_WIDTH).encode("ascii", "replace")

    def _write_text_header(self):
        now = datetime.datetime.now()
        f = self._f
        f.write(b"\n")
        f.write(f"Predictions were generated on {now:%d-%b-%Y} at {now:%H:%M:%S} using stc_tmdi "
                f"{_version()} (OpenFAST-compatible StC with TMDI)\n".encode("ascii", "replace"))
        self._status_at = f.tell()
        f.write(self._status_bytes(self._initial_status()) + b"\n")
        f.write(b"\n" + self.description.encode("ascii", "replace") + b"\n\n")
        f.write("\t".join(self.names).encode() + b"\n")
        f.write("\t".join(f"({u})" for u in self.units).encode() + b"\n")
        f.flush()

    def _initial_status(self):
        return "Status: INCOMPLETE - run in progress, or stopped before the output was closed"

    def _binary_desc(self, status):
        return self.description.encode("ascii", "replace") + b" | " + self._status_bytes(status)

    def _write_binary_header(self):
        # streamed as FileID 3 (FileID 4 is packed from it on close)
        f = self._f
        n = self._nchan
        f.write(struct.pack("<hii", FILEID_NOCOMPRESS, n, 0))
        self._nt_at = 6
        self._time_at = 10
        f.write(struct.pack("<dd", 0.0, 0.0))
        desc = self._binary_desc(self._initial_status())
        f.write(struct.pack("<i", len(desc)))
        self._status_at = f.tell() + len(desc) - STATUS_WIDTH
        f.write(desc)
        f.write(b"".join(s[:10].ljust(10).encode() for s in self.names))
        f.write(b"".join(f"({u})"[:10].ljust(10).encode() for u in self.units))
        self._data_at = f.tell()
        f.flush()

    # -- rows --------------------------------------------------------------------------------
    def write(self, rows):
        """Append rows (n, nchan) (time in column 0); the file is valid after each call."""
        if self.closed:
            raise StcError(f"OutWriter {self.path}: write after close")
        rows = np.asarray(rows, dtype=np.float64)
        if rows.ndim == 1:
            rows = rows[None, :]
        if rows.ndim != 2 or rows.shape[1] != len(self.names):
            raise StcError(f"OutWriter {self.path}: rows of shape {rows.shape}, expected (n, {len(self.names)})")
        if rows.shape[0] == 0:
            return
        t = rows[:, 0]
        if not np.all(np.isfinite(t)):
            raise StcError(f"OutWriter {self.path}: non-finite time in rows")
        prev = self._t_last if self._t_last is not None else -np.inf
        if (np.diff(np.concatenate([[prev], t])) <= 0).any():
            raise StcError(f"OutWriter {self.path}: time must increase from row to row")
        if self.fmt == "outb":
            self._check_uniform(t)
        f = self._f
        f.seek(self._good_size)
        if self.fmt == "out":
            line = "\t".join([f"%.{self.digits - 1}E"] * rows.shape[1])
            text = ("\n".join([line] * rows.shape[0]) + "\n") % tuple(rows.ravel().tolist())
            f.write(text.encode("ascii"))
        else:
            f.write(np.ascontiguousarray(rows[:, 1:], dtype="<f8").tobytes())
        f.flush()
        self._good_size = f.tell()
        self.rows_written += rows.shape[0]
        if self._t0 is None:
            self._t0 = float(t[0])
        self._t_last = float(t[-1])
        if self.fmt == "outb":
            self._patch_counts()

    def _check_uniform(self, t):
        t0 = self._t0 if self._t0 is not None else float(t[0])
        k = self.rows_written + np.arange(len(t))
        k_last = int(k[-1])
        dt = self._dt
        if dt is None and k_last > 0:
            dt = (float(t[-1]) - t0) / k_last      # refined with every chunk: least round-off
        if dt is None:
            return
        err = np.abs(t - (t0 + k * dt))
        bad = err > _TIME_TOL * dt
        if bad.any():
            i = int(np.argmax(bad))
            raise StcError(f"OutWriter {self.path}: time {t[i]:.10g} s of row {k[i] + 1} is not "
                           f"t0 + k dt = {t0 + k[i] * dt:.10g} s; the binary .outb stores a uniform time "
                           "(start and step); use the text format for other times")
        if self._dt is None:
            self._dt_est = dt

    def _patch_counts(self):
        f = self._f
        dt = self._dt if self._dt is not None else self._dt_est
        f.seek(self._nt_at)
        f.write(struct.pack("<i", self.rows_written))
        f.seek(self._time_at)
        f.write(struct.pack("<dd", self._t0 if self._t0 is not None else 0.0, dt))
        f.flush()

    # -- finishing ---------------------------------------------------------------------------
    def _final_status(self, reason=None):
        w = self.rows_written
        span = f"t = {self._t0:.10g} .. {self._t_last:.10g} s" if w else "no rows"
        if reason is not None:
            return f"Status: INCOMPLETE - {w} rows written ({span}), then stopped: {reason}"
        if self.n_rows is not None and w < self.n_rows:
            return f"Status: INCOMPLETE - {w} of {self.n_rows} planned rows written ({span})"
        return f"Status: complete, {w} rows ({span})"

    def close(self, _reason=None):
        """Finish the file: truncate anything past the last complete chunk, patch the header."""
        if self.closed:
            return
        self.closed = True
        f = self._f
        try:
            f.truncate(self._good_size)
            f.seek(self._status_at)
            f.write(self._status_bytes(self._final_status(_reason)))
            if self.fmt == "outb":
                self._patch_counts()
            f.flush()
        finally:
            f.close()
        if self.fmt == "outb" and self.file_id == FILEID_CHANLEN_IN:
            self._pack_fileid4(self._final_status(_reason))

    def abort(self, reason="aborted"):
        """Stop: remove the file if no row was written, else close it marked INCOMPLETE."""
        if self.closed:
            return
        if self.rows_written == 0:
            self.closed = True
            self._f.close()
            try:
                os.remove(self.path)
            except FileNotFoundError:
                pass
            return
        self.close(_reason=_one_line(reason) or "aborted")

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            self.close()
        else:
            self.abort(f"{exc_type.__name__}" + (f": {exc}" if str(exc) else ""))
        return False

    # -- FileID 4 ----------------------------------------------------------------------------
    def _pack_fileid4(self, status):
        """Rewrite the streamed FileID 3 file as FileID 4 (int16, full-length names)."""
        n, nt = self._nchan, self.rows_written
        src = np.memmap(self.path, dtype="<f8", mode="r", offset=self._data_at, shape=(nt, n)) \
            if nt else np.zeros((0, n))
        lo = np.full(n, np.inf)
        hi = np.full(n, -np.inf)
        nonfinite = False
        for s in range(0, nt, _ROWS_PER_CHUNK):
            blk = np.asarray(src[s:s + _ROWS_PER_CHUNK])
            fin = np.isfinite(blk)
            nonfinite |= not fin.all()
            lo = np.minimum(lo, np.where(fin, blk, np.inf).min(axis=0))
            hi = np.maximum(hi, np.where(fin, blk, -np.inf).max(axis=0))
        lo = np.where(np.isfinite(lo), lo, 0.0)
        hi = np.where(np.isfinite(hi), hi, 0.0)
        if nonfinite:
            warnings.warn(f"{self.path}: NaN or inf values cannot be packed in FileID 4; written "
                          "clipped to the channel's range (NaN as its minimum)", StcWarning, stacklevel=3)
        # OpenFAST's scaling (WrBinFAST), in single precision
        rng = (hi - lo).astype(np.float32)
        scl = np.where(hi == lo, np.float32(_INT_RNG / np.sqrt(np.finfo(np.float32).eps)),
                       np.float32(_INT_RNG) / np.where(rng == 0, np.float32(1), rng)).astype(np.float32)
        off = (np.float32(_INT_MIN) - scl * lo.astype(np.float32)).astype(np.float32)
        len_name = max(max(len(s) for s in self.names), max(len(u) + 2 for u in self.units))
        dt = self._dt if self._dt is not None else self._dt_est
        desc = self._binary_desc(status)
        tmp = self.path + ".packing"
        try:
            with open(tmp, "wb") as f:
                f.write(struct.pack("<hhii", FILEID_CHANLEN_IN, len_name, n, nt))
                f.write(struct.pack("<dd", self._t0 if nt else 0.0, dt))
                f.write(scl.astype("<f4").tobytes())
                f.write(off.astype("<f4").tobytes())
                f.write(struct.pack("<i", len(desc)) + desc)
                f.write(b"".join(s.ljust(len_name).encode() for s in self.names))
                f.write(b"".join(f"({u})".ljust(len_name).encode() for u in self.units))
                s64, o64 = scl.astype(np.float64), off.astype(np.float64)
                for s in range(0, nt, _ROWS_PER_CHUNK):
                    blk = np.asarray(src[s:s + _ROWS_PER_CHUNK], dtype=np.float64)
                    blk = np.where(np.isnan(blk), lo, blk)
                    packed = np.clip(np.rint(s64 * blk + o64), _INT_MIN, _INT_MAX)
                    f.write(packed.astype("<i2").tobytes())
            del src
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise


# ------------------------------------------------------------------------------------------------
# reading
# ------------------------------------------------------------------------------------------------
def _read_binary(path, raw):
    def take(fmt, at):
        size = struct.calcsize(fmt)
        if at + size > len(raw):
            raise StcError(f"{path}: truncated: the file ends inside its header ({len(raw)} bytes)")
        return struct.unpack_from(fmt, raw, at), at + size

    (fid,), at = take("<h", 0)
    if fid not in (1, 2, 3, 4):
        raise StcError(f"{path}: FileID {fid} is not an OpenFAST binary output format (1-4)")
    len_name = 10
    if fid == FILEID_CHANLEN_IN:
        (len_name,), at = take("<h", at)
    (n, nt), at = take("<ii", at)
    if n < 0 or nt < 0 or len_name <= 0:
        raise StcError(f"{path}: corrupt binary header: {n} channels, {nt} rows, names of "
                       f"{len_name} characters")
    if at + 16 + (8 * n if fid != FILEID_NOCOMPRESS else 0) > len(raw):   # before struct sizes n
        raise StcError(f"{path}: truncated: the file ends inside its header ({len(raw)} bytes)")
    (a, b), at = take("<dd", at)
    if fid != FILEID_NOCOMPRESS:
        scl, at = take(f"<{n}f", at)
        off, at = take(f"<{n}f", at)
    (len_desc,), at = take("<i", at)
    if len_desc < 0:
        raise StcError(f"{path}: corrupt binary header: description of {len_desc} characters")
    if at + len_desc + 2 * (n + 1) * len_name > len(raw):     # description, names and units
        raise StcError(f"{path}: truncated: the file ends inside its header ({len(raw)} bytes)")
    desc = raw[at:at + len_desc].decode("ascii", "replace").strip()
    at += len_desc
    names = [raw[at + i * len_name: at + (i + 1) * len_name].decode("ascii", "replace").strip()
             for i in range(n + 1)]
    at += (n + 1) * len_name
    units = [raw[at + i * len_name: at + (i + 1) * len_name].decode("ascii", "replace").strip()[1:-1]
             for i in range(n + 1)]
    at += (n + 1) * len_name
    if fid == FILEID_WITH_TIME:
        need = nt * 4
        if at + need > len(raw):
            raise StcError(f"{path}: truncated: {nt} time values announced")
        packed_t = np.frombuffer(raw, dtype="<i4", count=nt, offset=at)
        at += need
        time = (packed_t - b) / a
    else:
        time = a + b * np.arange(nt)
    item = 8 if fid == FILEID_NOCOMPRESS else 2
    need = nt * n * item
    if at + need > len(raw):
        have = (len(raw) - at) // max(1, n * item)
        raise StcError(f"{path}: truncated: {nt} rows announced, {have} complete rows present")
    if fid == FILEID_NOCOMPRESS:
        vals = np.frombuffer(raw, dtype="<f8", count=nt * n, offset=at).reshape(nt, n)
    else:
        pack = np.frombuffer(raw, dtype="<i2", count=nt * n, offset=at).reshape(nt, n).astype(float)
        vals = (pack - np.asarray(off, dtype=float)) / np.asarray(scl, dtype=float)
    data = np.column_stack([time, vals])
    status = desc.rsplit(" | ", 1)[1].strip() if " | Status:" in desc else ""
    info = {"format": "outb", "file_id": fid, "description": desc.rsplit(" | Status:", 1)[0].strip(),
            "status": status}
    return names, units, data, info


def _read_text(path):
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


def read_out(path, *, info=False):
    """Read an OpenFAST output file (.out text or .outb binary, FileID 1-4).

    Returns ``(names, units, data)`` with ``data`` (nt, nchan), Time in column 0; with
    ``info=True`` also a dict: format, file_id, description, status ("Status: complete ..." or
    "Status: INCOMPLETE ..." for files of OutWriter; "" otherwise).
    """
    path = os.fspath(path)
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError as exc:
        raise StcError(f"{path}: cannot read: {exc.strerror or exc}") from None
    binary = path.lower().endswith(".outb") or b"\x00" in raw[:512]
    names, units, data, meta = _read_binary(path, raw) if binary else _read_text(path)
    return (names, units, data, meta) if info else (names, units, data)
