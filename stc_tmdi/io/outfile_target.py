"""Where an output file is streamed, and what is left at its name when a run stops early.

A regular file (or a new name) is streamed in place: any older file of that name is removed
first, so that a run that stops before its first rows leaves no file rather than a stale one or
a header alone (the first rows and the header reach the disk in one write).  A device or a FIFO
(``-o /dev/null``) cannot be seeked, patched or packed: the stream goes to a temporary file,
copied to the target on close.  Every OSError becomes an StcError naming the file.
"""
import os
import shutil
import tempfile

from ..errors import StcError


def io_error(path, exc, what="cannot write"):
    """The StcError of an OSError on ``path``: the file, what failed and why (a full disk...)."""
    return StcError(f"{path}: {what}: {exc.strerror or exc}")


def is_special(path):
    """True for an existing path that is neither a regular file nor a folder (a device, a FIFO)."""
    return os.path.exists(path) and not os.path.isfile(path) and not os.path.isdir(path)


def prepare(path, fmt):
    """The file to stream ``path`` into (itself, or a temporary file for a special target), after
    removing an older output of that name and the leftovers of a killed FileID 4 packing."""
    if os.path.isdir(path):
        raise StcError(f"{path}: is a folder, not an output file")
    if is_special(path):
        fd, stream = tempfile.mkstemp(prefix="stc_tmdi_", suffix="." + fmt)
        os.close(fd)
        return stream
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise StcError(f"{path}: cannot write: No such file or directory ({folder})")
    if not os.access(folder, os.W_OK):
        raise StcError(f"{path}: cannot write: Permission denied ({folder})")
    for old in (path, path + ".packing"):
        try:
            os.remove(old)
        except FileNotFoundError:
            pass
        except OSError as exc:
            raise io_error(old, exc, "cannot replace") from None
    return path


def finish(stream, path):
    """Moves a finished stream to a special target (nothing to do when it was streamed in place)."""
    if stream == path:
        return
    try:
        with open(stream, "rb") as src, open(path, "wb") as dst:
            shutil.copyfileobj(src, dst)
    except OSError as exc:
        raise io_error(path, exc) from None
    finally:
        discard(stream)


def discard(stream):
    """Removes a stream: a temporary file, or an in-place stream of no rows (so never a device)."""
    try:
        os.remove(stream)
    except FileNotFoundError:
        pass
