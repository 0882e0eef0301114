"""Interrupted output: a file is complete or marked INCOMPLETE whatever stops the run, and what
openfast-io (an independent reader) reads of it is whole rows under distinct names.
"""
import errno
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi.cli import main
from stc_tmdi.driver.channels import channel_table
from stc_tmdi.driver.run import output_path, run_deck
from stc_tmdi.errors import StcError
from stc_tmdi.io import outfile_binary
from stc_tmdi.io.outfile import OutWriter, read_out

ofio = pytest.importorskip("openfast_io.FAST_output_reader")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOWER = os.path.join(ROOT, "inputs", "TMDI-Twr-FA-SS.dat")
BLADE = os.path.join(ROOT, "inputs", "TMDI-Bld-Flap-Edge.dat")


def _blade_table():
    tab = channel_table("blade", 1, 3, True)          # BStC1_B1_XQD...: longer than 10 characters
    return [a for a, _ in tab], [b for _, b in tab]


def _rows(names, nt, dt=0.01):
    rng = np.random.default_rng(3)
    return np.column_stack([dt * np.arange(nt), rng.normal(size=(nt, len(names) - 1))])


def _ofio(path):
    f = ofio.FASTOutputFile(str(path))
    return f.info["attribute_names"], np.asarray(f.data)


class _FailingFile:
    """A file whose writes fail once after ``budget`` bytes with ``exc`` (a full disk, a Ctrl-C;
    then the space the writer frees by cutting the half-written chunk is there again)."""

    def __init__(self, f, budget, exc):
        self._f, self._budget, self._exc = f, budget, exc

    def write(self, data):
        if len(data) > self._budget:
            self._f.write(data[:self._budget])
            self._f.flush()
            self._budget = float("inf")
            raise self._exc
        self._budget -= len(data)
        return self._f.write(data)

    def __getattr__(self, name):
        return getattr(self._f, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._f.close()


@pytest.mark.parametrize("exc", [OSError(errno.ENOSPC, "No space left on device"), KeyboardInterrupt()])
def test_fileid4_interrupted_while_packing_says_incomplete_with_distinct_names(tmp_path, monkeypatch, exc):
    names, units = _blade_table()
    data = _rows(names, 300)
    p = tmp_path / "blade.outb"
    w = OutWriter(p, names, units, n_rows=300)
    w.write(data)
    real_open = open
    monkeypatch.setattr(outfile_binary, "open",
                        lambda path, mode="r": _FailingFile(real_open(path, mode), 5000, exc), raising=False)
    with pytest.raises(type(exc) if isinstance(exc, KeyboardInterrupt) else StcError) as err:
        w.close()
    if not isinstance(exc, KeyboardInterrupt):
        assert str(err.value).startswith(f"{p}: cannot write: No space left on device")
    assert not os.path.exists(str(p) + ".packing")
    status = read_out(p, info=True)[3]["status"]
    assert status.startswith("Status: INCOMPLETE") and "FileID 4" in status
    got, d = _ofio(p)
    assert len(set(n.lower() for n in got)) == len(names)              # no duplicate columns
    assert d.shape == (300, len(names))
    np.testing.assert_array_equal(d[:, 1:], data[:, 1:])            # the streamed doubles, whole


def test_a_fileid4_file_read_before_close_has_distinct_names(tmp_path):
    names, units = _blade_table()
    p = tmp_path / "live.outb"
    w = OutWriter(p, names, units)
    w.write(_rows(names, 40))
    got, d = _ofio(p)
    assert len(got) == len(names) and len(set(n.lower() for n in got)) == len(names)
    assert all(len(n) <= 10 and (n == full[:10] or "~" in n) for n, full in zip(got, names))
    assert d.shape == (40, len(names)) and "INCOMPLETE" in read_out(p, info=True)[3]["status"]
    w.close()
    assert _ofio(p)[0] == names                                      # packed: the full names


def test_a_stale_packing_file_and_an_older_output_are_removed(tmp_path):
    names, units = _blade_table()
    p = tmp_path / "old.outb"
    p.write_bytes(b"an older output")
    (tmp_path / "old.outb.packing").write_bytes(b"")
    w = OutWriter(p, names, units)
    assert not p.exists() and not (tmp_path / "old.outb.packing").exists()
    w.write(_rows(names, 5))
    w.close()
    assert _ofio(p)[0] == names


@pytest.mark.parametrize("fmt", ["out", "outb"])
def test_no_header_only_file_before_the_first_rows(tmp_path, fmt):
    names, units = [a for a, _ in channel_table("tower", 1, 1, True)], [b for _, b in channel_table("tower", 1, 1, True)]
    p = tmp_path / f"early.{fmt}"
    OutWriter(p, names, units)               # a run killed now leaves nothing openfast-io cannot read
    assert not p.exists()


def test_an_early_ctrl_c_leaves_no_output(tmp_path, monkeypatch):
    def interrupted(self, *a, **kw):
        raise KeyboardInterrupt

    monkeypatch.setattr(st.Model, "simulate", interrupted)
    out = tmp_path / "early.out"
    assert main(["run", TOWER, "--motion", "harmonic:f=0.18,ax=0.2", "--tmax", "5", "--dt", "0.01",
                 "-o", str(out), "-q"]) == 130
    assert not out.exists()
    assert "interrupted at t = 0" in (tmp_path / "early.sum").read_text()


def test_a_full_disk_names_the_file(tmp_path):
    names, units = [a for a, _ in channel_table("tower", 1, 1, True)], [b for _, b in channel_table("tower", 1, 1, True)]
    p = tmp_path / "full.out"
    w = OutWriter(p, names, units)
    w.write(_rows(names, 10))
    w._f = _FailingFile(w._f, 100, OSError(errno.ENOSPC, "No space left on device"))
    with pytest.raises(StcError, match=f"^{p}: cannot write: No space left on device"):
        w.write(_rows(names, 20)[10:])
    w.abort("disk full")
    _, d = _ofio(p)                                                  # the whole rows before
    assert d.shape == (10, len(names)) and "INCOMPLETE" in read_out(p, info=True)[3]["status"]


def test_a_device_or_fifo_output_is_written_as_named(tmp_path):
    assert output_path("/dev/null", TOWER, None) == ("/dev/null", None, "outb")
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    chunks, done = [], threading.Event()

    def read():
        """One open for the whole run, so the run's two opens (the output, then the summary) find
        a reader and their bytes arrive in order (reopening after the first end raced with the
        second open: both then went to the first read, and the second waited for ever)."""
        with open(fifo, "rb", buffering=0) as f:
            while True:
                block = f.read(1 << 16)
                if block:
                    chunks.append(block)
                elif done.is_set():
                    return
                else:  # no writer at the moment: the run is between its two opens, or finished
                    time.sleep(0.01)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        r = run_deck(BLADE, "harmonic:f=0.5,ax=0.1", tmax=1.0, dt=0.01, out=str(fifo), quiet=True,
                     component="blade")
    finally:
        done.set()
    reader.join(30)
    assert not reader.is_alive() and r.out_path == str(fifo)
    assert not os.path.exists(str(fifo) + ".outb") and not os.path.exists(str(fifo) + ".sum")
    data = b"".join(chunks)                  # the output file, then the summary's text
    at = data.rindex(b"stc-tmdi", 0, data.index(b" summary file, written on "))
    packed = tmp_path / "copy.outb"          # the bytes that went through the pipe: a FileID 4 file
    packed.write_bytes(data[:at])
    names, d = _ofio(packed)
    assert names[1].startswith("BStC1_B1_") and d.shape[0] == 101
    assert data[at:].startswith(b"stc-tmdi ") and b"Per axis" in data[at:]


_SLOW_CHILD = """
import sys, time
sys.path.insert(0, {root!r})
import stc_tmdi as st
import stc_tmdi.driver.run as driver
from stc_tmdi.cli import main
driver.CHUNK_STEPS = 1000
real, calls = st.Model.simulate, [0]
def slow(self, *a, **kw):
    calls[0] += 1
    if calls[0] == 3:             # two chunks are on disk: say so, then wait for the kill
        open({marker!r}, "w").close()
        time.sleep(120)
    return real(self, *a, **kw)
st.Model.simulate = slow
sys.exit(main(sys.argv[1:]))
"""


def test_kill_stops_a_run_like_ctrl_c(tmp_path):
    out, marker = tmp_path / "killed.out", tmp_path / "two_chunks_written"
    cmd = [sys.executable, "-c", _SLOW_CHILD.format(root=ROOT, marker=str(marker)), "run", TOWER,
           "--motion", "harmonic:f=0.18,ax=0.2", "--tmax", "60", "--dt", "0.01", "-o", str(out), "-q"]
    proc = subprocess.Popen(cmd, cwd=ROOT, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.time() + 120
        while not marker.exists() and proc.poll() is None and time.time() < deadline:
            time.sleep(0.02)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, err
    names, d = _ofio(out)                      # whole rows only: openfast-io reads every one
    assert d.shape == (2001, len(names)) and d[-1, 0] == pytest.approx(20.0)
    status = read_out(out, info=True)[3]["status"]
    assert status.startswith("Status: INCOMPLETE") and "interrupted at t = 20" in status
    assert "interrupted at t = 20" in (tmp_path / "killed.sum").read_text()
