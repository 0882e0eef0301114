"""OpenFAST binary output ``.outb``: the streamed FileID 3 header, FileID 4 packing, reading.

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
characters, made distinct by short_names, header marked INCOMPLETE) and packed into FileID 4
on close.  FileID 4 precision: one quantum
(max - min)/65535 of the channel, plus float32 round-off of the offset (~2.4e-7 max|value|).
Both read back with openfast-io's ``FASTOutputFile``.
"""
import os
import struct
import warnings

import numpy as np

from ..errors import StcError, StcWarning

FILEID_WITH_TIME = 1
FILEID_WITHOUT_TIME = 2
FILEID_NOCOMPRESS = 3
FILEID_CHANLEN_IN = 4
NAME_LEN = 10                # name and unit length of FileIDs 1-3
_INT_MIN, _INT_MAX = -32768.0, 32767.0
_INT_RNG = _INT_MAX - _INT_MIN
TIME_TOL = 1e-4              # written times must be t0 + k*dt to this fraction of dt
_ROWS_PER_CHUNK = 65536      # rows per block when packing FileID 4 (chosen: 65536 x n doubles in memory)

# Byte offsets of the FileID 3 header: int16 FileID, int32 NumOutChans, then these.
NT_AT = 6                    # int32 NT
TIME_AT = 10                 # float64 TimeOut1, float64 TimeIncr


def write_header(f, names, units, desc):
    """Writes a FileID 3 header with NT = 0 (patched by patch_counts); returns the offset of the
    end of the description (the status is its tail) and the offset of the data."""
    f.write(struct.pack("<hii", FILEID_NOCOMPRESS, len(names) - 1, 0))
    f.write(struct.pack("<dd", 0.0, 0.0))
    f.write(struct.pack("<i", len(desc)))
    desc_end = f.tell() + len(desc)
    f.write(desc)
    f.write(b"".join(s[:NAME_LEN].ljust(NAME_LEN).encode() for s in names))
    f.write(b"".join(f"({u})"[:NAME_LEN].ljust(NAME_LEN).encode() for u in units))
    return desc_end, f.tell()


def short_names(names, width=NAME_LEN):
    """Names of at most ``width`` characters, distinct (case-insensitively) as the full names are:
    the first ``width`` characters, or, when those repeat an earlier name, fewer and a tag ``~k``
    (``BStC1_B1_XQ``, ``BStC1_B1_XQD`` -> ``BStC1_B1_X``, ``BStC1_B1~1``)."""
    out, seen = [], set()
    for name in names:
        short, k = name[:width], 0
        while short.lower() in seen:
            k += 1
            tag = f"~{k}"
            short = name[:width - len(tag)] + tag
        seen.add(short.lower())
        out.append(short)
    return out


def patch_counts(f, nt, t0, dt):
    """Patches NT, TimeOut1 and TimeIncr (s) of a FileID 3 header."""
    f.seek(NT_AT)
    f.write(struct.pack("<i", nt))
    f.seek(TIME_AT)
    f.write(struct.pack("<dd", t0, dt))


def uniform_step(path, t, t0, k0, dt=None):
    """The time step (s) of rows k0, k0+1, ... at times ``t`` after the first row's time ``t0``
    (``dt`` when given, else estimated; None from one row); StcError when not t0 + k*dt."""
    k = k0 + np.arange(len(t))
    k_last = int(k[-1])
    if dt is None and k_last > 0:
        dt = (float(t[-1]) - t0) / k_last      # refined with every chunk: least round-off
    if dt is None:
        return None
    err = np.abs(t - (t0 + k * dt))
    bad = err > TIME_TOL * dt
    if bad.any():
        i = int(np.argmax(bad))
        raise StcError(f"OutWriter {path}: time {t[i]:.10g} s of row {k[i] + 1} is not "
                       f"t0 + k dt = {t0 + k[i] * dt:.10g} s; the binary .outb stores a uniform time "
                       "(start and step); use the text format for other times")
    return dt


def pack_fileid4(path, data_at, nt, n, t0, dt, names, units, desc):
    """Rewrite the streamed FileID 3 file ``path`` (``nt`` rows of ``n`` channels from byte
    ``data_at``) as FileID 4 (int16, full-length names), time ``t0 + k*dt`` (s)."""
    src = np.memmap(path, dtype="<f8", mode="r", offset=data_at, shape=(nt, n)) \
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
        warnings.warn(f"{path}: NaN or inf values cannot be packed in FileID 4; written "
                      "clipped to the channel's range (NaN as its minimum)", StcWarning, stacklevel=3)
    # OpenFAST's scaling (WrBinFAST), in single precision
    rng = (hi - lo).astype(np.float32)
    scl = np.where(hi == lo, np.float32(_INT_RNG / np.sqrt(np.finfo(np.float32).eps)),
                   np.float32(_INT_RNG) / np.where(rng == 0, np.float32(1), rng)).astype(np.float32)
    off = (np.float32(_INT_MIN) - scl * lo.astype(np.float32)).astype(np.float32)
    len_name = max(max(len(s) for s in names), max(len(u) + 2 for u in units))
    tmp = path + ".packing"
    try:
        with open(tmp, "wb") as f:
            f.write(struct.pack("<hhii", FILEID_CHANLEN_IN, len_name, n, nt))
            f.write(struct.pack("<dd", t0 if nt else 0.0, dt))
            f.write(scl.astype("<f4").tobytes())
            f.write(off.astype("<f4").tobytes())
            f.write(struct.pack("<i", len(desc)) + desc)
            f.write(b"".join(s.ljust(len_name).encode() for s in names))
            f.write(b"".join(f"({u})".ljust(len_name).encode() for u in units))
            s64, o64 = scl.astype(np.float64), off.astype(np.float64)
            for s in range(0, nt, _ROWS_PER_CHUNK):
                blk = np.asarray(src[s:s + _ROWS_PER_CHUNK], dtype=np.float64)
                blk = np.where(np.isnan(blk), lo, blk)
                packed = np.clip(np.rint(s64 * blk + o64), _INT_MIN, _INT_MAX)
                f.write(packed.astype("<i2").tobytes())
        del src
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def read_binary(path, raw):
    """(names, units, data, info) of the bytes ``raw`` of the binary output file ``path``."""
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
