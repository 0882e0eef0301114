"""OpenFAST output files: text ``.out`` and binary ``.outb``, written as a run proceeds.

``OutWriter`` streams rows (time first) to disk chunk by chunk, in place: the header says
"Status: INCOMPLETE" from the first write and ``close()`` patches it to "complete" (or to
INCOMPLETE with the reason), so a file is either complete or marked INCOMPLETE, and after every
chunk it holds whole rows only (an interrupted run keeps what it wrote); ``read_out`` reads both
formats (ours, OpenFAST's and openfast-io's).  The file appears with its first rows (a run
stopped before them leaves none); stc_tmdi.io.outfile_target says where the stream goes.

The formats: stc_tmdi.io.outfile_text (text ``.out``, OpenFAST's layout) and
stc_tmdi.io.outfile_binary (binary ``.outb``, OpenFAST's ``WrBinFAST`` layout, FileID 3 streamed,
FileID 4 packed on close); this module checks what is written and keeps the file valid.
"""
import io
import os
import re

import numpy as np

from . import outfile_binary as outb
from . import outfile_target as target
from . import outfile_text as outt
from .outfile_binary import FILEID_CHANLEN_IN, FILEID_NOCOMPRESS, FILEID_WITH_TIME, FILEID_WITHOUT_TIME
from ..errors import StcError

__all__ = ["OutWriter", "read_out", "STATUS_WIDTH", "FILEID_WITH_TIME", "FILEID_WITHOUT_TIME",
           "FILEID_NOCOMPRESS", "FILEID_CHANLEN_IN"]

STATUS_WIDTH = 120           # characters reserved for the status (chosen: room for the longest status)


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
            long_names = [s for s in self.names if len(s) > outb.NAME_LEN] + \
                [u for u in self.units if len(u) + 2 > outb.NAME_LEN]
            if file_id is None:
                file_id = FILEID_CHANLEN_IN if long_names else FILEID_NOCOMPRESS
            if file_id not in (FILEID_NOCOMPRESS, FILEID_CHANLEN_IN):
                raise StcError(f"OutWriter: file_id must be 3 (float64) or 4 (packed int16), got {file_id!r}")
            if file_id == FILEID_NOCOMPRESS and long_names:
                raise StcError("OutWriter: FileID 3 holds 10-character names and units; too long: "
                               f"{', '.join(long_names)} (use file_id=4 or the text format)")
        self.file_id = file_id if fmt == "outb" else None
        self._nchan = nchan
        self._stream = target.prepare(self.path, fmt)
        self._f = None            # opened by the first rows (or close): no file holds a header alone
        self._good_size = 0

    # -- headers ---------------------------------------------------------------------------
    def _status_bytes(self, status):
        return _one_line(status)[:STATUS_WIDTH].ljust(STATUS_WIDTH).encode("ascii", "replace")

    def _header(self):
        """The header's bytes (status INCOMPLETE), written with the first rows in one write."""
        buf = io.BytesIO()
        if self.fmt == "out":
            self._status_at = outt.write_header(buf, self.names, self.units, self.description,
                                                self._status_bytes(self._initial_status()), _version())
        else:
            # streamed as FileID 3 (FileID 4 is packed from it on close) with names cut to 10
            # characters but kept distinct, so that a reader of an unpacked file sees every column
            names = outb.short_names(self.names) if self.file_id == FILEID_CHANLEN_IN else self.names
            desc_end, self._data_at = outb.write_header(buf, names, self.units,
                                                        self._binary_desc(self._initial_status()))
            self._status_at = desc_end - STATUS_WIDTH
        return buf.getvalue()

    def _open(self):
        try:
            self._f = open(self._stream, "wb")
        except OSError as exc:
            raise target.io_error(self.path, exc) from None

    def _initial_status(self):
        if self.file_id == FILEID_CHANLEN_IN:
            return ("Status: INCOMPLETE - run in progress, or stopped before the output was closed "
                    "and packed (names cut)")
        return "Status: INCOMPLETE - run in progress, or stopped before the output was closed"

    def _binary_desc(self, status):
        return self.description.encode("ascii", "replace") + b" | " + self._status_bytes(status)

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
        if self.fmt == "out":
            data = outt.rows_bytes(rows, self.digits)
        else:
            data = np.ascontiguousarray(rows[:, 1:], dtype="<f8").tobytes()
        if self._f is None:
            self._open()
            data = self._header() + data
        try:
            f = self._f
            f.seek(self._good_size)
            f.write(data)
            f.flush()
            # a binary file counts its rows in the header (patched after the data): its readers
            # never see a half-written chunk
            self._good_size = f.tell()
            self.rows_written += rows.shape[0]
            if self._t0 is None:
                self._t0 = float(t[0])
            self._t_last = float(t[-1])
            if self.fmt == "outb":
                self._patch_counts()
        except OSError as exc:
            raise target.io_error(self.path, exc) from None

    def _check_uniform(self, t):
        t0 = self._t0 if self._t0 is not None else float(t[0])
        dt = outb.uniform_step(self.path, t, t0, self.rows_written, self._dt)
        if self._dt is None and dt is not None:
            self._dt_est = dt

    @property
    def _step(self):
        return self._dt if self._dt is not None else self._dt_est

    def _patch_counts(self):
        outb.patch_counts(self._f, self.rows_written, self._t0 if self._t0 is not None else 0.0, self._step)
        self._f.flush()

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
        """Finish the file: truncate anything past the last complete chunk, patch the header.

        FileID 4 is packed from the streamed FileID 3 file into a new file that replaces it; until
        then the streamed file says INCOMPLETE (an interrupted packing leaves it so)."""
        if self.closed:
            return
        self.closed = True
        status = self._final_status(_reason)
        packed = self.fmt == "outb" and self.file_id == FILEID_CHANLEN_IN
        try:
            if self._f is None:          # no row: the header alone, as the file's whole content
                self._open()
                self._f.write(self._header())
                self._good_size = self._f.tell()
            f = self._f
            try:
                f.truncate(self._good_size)
                f.seek(self._status_at)
                f.write(self._status_bytes(self._unpacked_status() if packed else status))
                if self.fmt == "outb":
                    self._patch_counts()
                f.flush()
            finally:
                f.close()
            if packed:
                outb.pack_fileid4(self._stream, self._data_at, self.rows_written, self._nchan, self._t0,
                                  self._step, self.names, self.units, self._binary_desc(status))
        except OSError as exc:
            raise target.io_error(self.path, exc) from None
        target.finish(self._stream, self.path)

    def _unpacked_status(self):
        w = self.rows_written
        return (f"Status: INCOMPLETE - {w} rows written, but packing them into FileID 4 did not finish "
                "(names cut)")

    def abort(self, reason="aborted"):
        """Stop: remove the file if no row was written, else close it marked INCOMPLETE."""
        if self.closed:
            return
        if self.rows_written == 0:
            self.closed = True
            if self._f is not None:
                self._f.close()
            target.discard(self._stream)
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


# ------------------------------------------------------------------------------------------------
# reading
# ------------------------------------------------------------------------------------------------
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
    names, units, data, meta = outb.read_binary(path, raw) if binary else outt.read_text(path)
    return (names, units, data, meta) if info else (names, units, data)
