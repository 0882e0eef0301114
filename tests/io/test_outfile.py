"""Output channels and the .out / .outb writers, read back with openfast-io's reader.

Tolerances: text .out with 9 significant digits: |err| <= 5e-9 |x| (+ 1e-300); binary FileID 3:
bit for bit; FileID 4 (int16): (max - min)/65535 + 3e-7 max|x| per channel; time (start + k*step):
1e-12 s.
"""
import os
import re
import struct
from types import SimpleNamespace

import numpy as np
import pytest

from stc_tmdi.driver.channels import channel_data, channel_table
from stc_tmdi.errors import StcError
from stc_tmdi.io.outfile import OutWriter, read_out

openfast_io = pytest.importorskip("openfast_io.FAST_output_reader")


def ofio_read(path):
    f = openfast_io.FASTOutputFile(str(path))
    return f.info["attribute_names"], f.info["attribute_units"], f.data, f.info


def _fid(path):
    with open(path, "rb") as f:
        return struct.unpack("<h", f.read(2))[0]


# -- channels -----------------------------------------------------------------------------------
STANDARD = ["XQ", "XQD", "YQ", "YQD", "ZQ", "ZQD", "Fxi", "Fyi", "Fzi", "Mxi", "Myi", "Mzi",
            "Fxl", "Fyl", "Fzl", "Mxl", "Myl", "Mzl"]
EXTRA = ["FxiT", "FyiT", "FziT", "FxlT", "FylT", "FzlT", "XFIn", "YFIn", "ZFIn", "XAIn", "YAIn", "ZAIn"]


@pytest.mark.parametrize("component,prefix", [("nacelle", "NStC"), ("tower", "TStC"), ("platform", "SStC")])
@pytest.mark.parametrize("instance", [1, 4])
def test_channel_names_of_each_component(component, prefix, instance):
    plain = channel_table(component, instance, 1, False)
    assert plain == [("Time", "s")] + [(f"{prefix}{instance}_{s}", u) for s, u in zip(
        STANDARD, ["m", "m/s"] * 3 + ["kN"] * 3 + ["kN-m"] * 3 + ["kN"] * 3 + ["kN-m"] * 3)]
    tmdi = channel_table(component, instance, 1, True)
    assert tmdi[:len(plain)] == plain
    assert [n for n, _ in tmdi[len(plain):]] == [f"{prefix}{instance}_{s}" for s in EXTRA]
    assert [u for _, u in tmdi[len(plain):]] == ["kN"] * 9 + ["m/s^2"] * 3


def test_blade_channels_per_blade():
    tab = channel_table("blade", 2, 3, True)
    names = [n for n, _ in tab]
    assert len(names) == 1 + 3 * (18 + 12)
    assert names[1] == "BStC2_B1_XQ" and names[31] == "BStC2_B2_XQ" and names[-1] == "BStC2_B3_ZAIn"
    assert "BStC2_B2_FxiT" in names and "BStC2_B3_Mzl" in names


@pytest.mark.parametrize("args", [("hub", 1, 1, False), ("tower", 0, 1, False), ("tower", 5, 1, False),
                                  ("tower", 1, 2, False), ("nacelle", 1, 3, True), ("blade", 1, 0, False)])
def test_channel_table_errors(args):
    with pytest.raises(StcError):
        channel_table(*args)


def _fake_result(nk=7, n=3, seed=0):
    rng = np.random.default_rng(seed)
    r = SimpleNamespace(t=0.5 + 0.01 * np.arange(nk), x=rng.normal(size=(nk, n, 6)))
    for name in ("force_p", "moment_p", "force_p_local", "moment_p_local", "force_t", "force_t_local",
                 "inerter_force", "inerter_rel_acc"):
        setattr(r, name, rng.normal(size=(nk, n, 3)) * 1e4)
    return r


def test_channel_data_places_and_scales():
    r = _fake_result()
    names, units, data = channel_data(r, "blade", 1, True)
    col = {n: i for i, n in enumerate(names)}
    np.testing.assert_array_equal(data[:, 0], r.t)
    np.testing.assert_array_equal(data[:, col["BStC1_B2_YQD"]], r.x[:, 1, 3])
    np.testing.assert_allclose(data[:, col["BStC1_B3_Myi"]], 1e-3 * r.moment_p[:, 2, 1])
    np.testing.assert_allclose(data[:, col["BStC1_B1_Fzl"]], 1e-3 * r.force_p_local[:, 0, 2])
    np.testing.assert_allclose(data[:, col["BStC1_B2_FyiT"]], 1e-3 * r.force_t[:, 1, 1])
    np.testing.assert_allclose(data[:, col["BStC1_B3_FxlT"]], 1e-3 * r.force_t_local[:, 2, 0])
    np.testing.assert_allclose(data[:, col["BStC1_B1_ZFIn"]], 1e-3 * r.inerter_force[:, 0, 2])
    np.testing.assert_array_equal(data[:, col["BStC1_B2_XAIn"]], r.inerter_rel_acc[:, 1, 0])
    assert units[col["BStC1_B2_XAIn"]] == "m/s^2" and units[col["BStC1_B1_Mxl"]] == "kN-m"
    r1 = _fake_result(n=1)
    names, _, data = channel_data(r1, "tower", 3, False)
    assert names[1] == "TStC3_XQ" and data.shape == (7, 19)
    with pytest.raises(StcError):
        channel_data(_fake_result(n=2), "tower", 1, True)
    bad = _fake_result(n=1)
    bad.inerter_force = bad.inerter_force[:-1]
    with pytest.raises(StcError):
        channel_data(bad, "tower", 1, True)


# -- writers ------------------------------------------------------------------------------------
def _record(names, nt=500, t0=2.0, dt=0.0005, seed=3):
    rng = np.random.default_rng(seed)
    scales = 10.0 ** rng.uniform(-4, 6, len(names) - 1)
    data = rng.normal(size=(nt, len(names) - 1)) * scales + rng.normal(size=len(names) - 1) * scales
    data[:, 0] = 0.0                      # a constant channel
    data[:, 1] = 123.25                   # a constant non-zero channel
    return np.column_stack([t0 + dt * np.arange(nt), data])


def _write(path, names, units, data, chunk=123, **kw):
    with OutWriter(path, names, units, n_rows=len(data), description="a test run", **kw) as w:
        for s in range(0, len(data), chunk):
            w.write(data[s:s + chunk])
    return w


def _table(component="tower", n=1, tmdi=True):
    tab = channel_table(component, 1, n, tmdi)
    return [a for a, _ in tab], [b for _, b in tab]


def test_text_out_reads_back_with_openfast_io(tmp_path):
    names, units = _table()
    data = _record(names)
    p = tmp_path / "run.out"
    _write(p, names, units, data)
    n2, u2, d2, info = ofio_read(p)
    assert n2 == names and u2 == units and info["description"] == "a test run"
    np.testing.assert_allclose(d2[:, 0], data[:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(d2, data, rtol=5e-9, atol=1e-300)
    # and OpenFAST's header layout: tab-separated names on line 7, units on line 8
    lines = p.read_text().splitlines()
    assert lines[6].split("\t") == names and lines[7].split("\t")[1] == "(m)"
    assert lines[2].startswith("Status: complete, 500 rows")
    # fewer digits: the stated precision, and no better
    p3 = tmp_path / "run3.out"
    _write(p3, names, units, data, digits=4)
    d3 = ofio_read(p3)[2]
    np.testing.assert_allclose(d3[:, 1:], data[:, 1:], rtol=5e-4)
    assert np.abs(d3[:, 2:] - data[:, 2:]).max() > 0


def test_outb_fileid3_is_exact(tmp_path):
    names, units = _table(tmdi=False)       # every name fits 10 characters
    data = _record(names)
    p = tmp_path / "run.outb"
    w = _write(p, names, units, data)
    assert w.file_id == 3 and _fid(p) == 3
    n2, u2, d2, info = ofio_read(p)
    assert n2 == names and u2 == units
    np.testing.assert_array_equal(d2[:, 1:], data[:, 1:])
    np.testing.assert_allclose(d2[:, 0], data[:, 0], rtol=0, atol=1e-12)
    assert info["description"].startswith("a test run | Status: complete, 500 rows")
    n3, u3, d3 = read_out(p)
    assert n3 == names and np.array_equal(d3, d2)


@pytest.mark.parametrize("component,n", [("tower", 1), ("nacelle", 1), ("platform", 1)])
def test_outb_of_a_tmdi_off_the_blades_is_exact_fileid3(tmp_path, component, n):
    names, units = _table(component, n, True)   # every name fits 10 characters (TStC1_XFIn)
    assert max(len(x) for x in names) <= 10
    data = _record(names)
    p = tmp_path / "run.outb"
    w = _write(p, names, units, data)
    assert w.file_id == 3 and _fid(p) == 3
    n2, u2, d2, _ = ofio_read(p)
    assert n2 == names
    np.testing.assert_array_equal(d2[:, 1:], data[:, 1:])          # channels bit for bit
    np.testing.assert_allclose(d2[:, 0], data[:, 0], rtol=0, atol=1e-12)  # time: t0 + k dt


@pytest.mark.parametrize("component,n", [("blade", 3)])
def test_outb_fileid4_long_names(tmp_path, component, n):
    names, units = _table(component, n, True)   # BStC1_B1_XQD: longer than 10
    data = _record(names)
    p = tmp_path / "run.outb"
    w = _write(p, names, units, data)
    assert w.file_id == 4 and _fid(p) == 4
    n2, u2, d2, _ = ofio_read(p)
    assert n2 == names and u2 == units
    span = data.max(axis=0) - data.min(axis=0)
    tol = span / 65535 + 3e-7 * np.abs(data).max(axis=0)
    assert np.all(np.abs(d2[:, 1:] - data[:, 1:]) <= tol[1:])
    np.testing.assert_allclose(d2[:, 0], data[:, 0], rtol=0, atol=1e-12)
    assert np.all(d2[:, 1] == 0.0)                                   # constant channels survive
    assert np.abs(d2[:, 2] - 123.25).max() <= 3e-7 * 123.25
    np.testing.assert_array_equal(read_out(p)[2], d2)


def test_fileid_choice(tmp_path):
    names, units = _table("blade", 3, tmdi=True)
    with pytest.raises(StcError, match="10-character"):
        OutWriter(tmp_path / "x.outb", names, units, fmt="outb", file_id=3)
    assert not os.path.exists(tmp_path / "x.outb")
    names, units = _table(tmdi=False)
    data = _record(names, nt=50)
    p = tmp_path / "packed.outb"
    _write(p, names, units, data, fmt="outb", file_id=4)
    assert _fid(p) == 4


@pytest.mark.parametrize("fmt,tmdi", [("out", True), ("outb", False), ("outb", True)])
def test_interrupted_write_reads_back(tmp_path, fmt, tmdi):
    names, units = _table(tmdi=tmdi)
    data = _record(names, nt=400)
    p = tmp_path / f"run.{fmt}"
    w = OutWriter(p, names, units, fmt=fmt, n_rows=1000)
    w.write(data[:150])
    w.write(data[150:260])
    # a crash before close: the file on disk is already complete and valid (FileID 3 while streaming)
    n2, _, d2, _ = ofio_read(p)
    assert d2.shape == (260, len(names))
    np.testing.assert_allclose(d2, data[:260], rtol=5e-9)
    assert "INCOMPLETE" in read_out(p, info=True)[3]["status"]
    # a half-written chunk (killed mid-write) is cut off on close
    with open(p, "ab") as f:
        f.write(b"1.0\t2.0\t3")
    w.close()
    _, _, d3, info = ofio_read(p)
    assert d3.shape == (260, len(names))
    status = read_out(p, info=True)[3]["status"]
    assert status.startswith("Status: INCOMPLETE - 260 of 1000 planned rows")
    if fmt == "outb":
        assert info["description"].endswith(status)


@pytest.mark.parametrize("fmt", ["out", "outb"])
def test_context_manager_keeps_rows_on_interrupt_and_abort_removes_empty(tmp_path, fmt):
    names, units = _table(tmdi=False)
    data = _record(names, nt=60)
    p = tmp_path / f"run.{fmt}"
    with pytest.raises(KeyboardInterrupt):
        with OutWriter(p, names, units, fmt=fmt) as w:
            w.write(data[:40])
            raise KeyboardInterrupt
    d = ofio_read(p)[2]
    assert d.shape[0] == 40
    assert "then stopped: KeyboardInterrupt" in read_out(p, info=True)[3]["status"]
    # nothing written: no file left behind
    q = tmp_path / f"empty.{fmt}"
    with pytest.raises(StcError):
        with OutWriter(q, names, units, fmt=fmt):
            raise StcError("bad motion file")
    assert not q.exists()
    w = OutWriter(q, names, units, fmt=fmt)
    w.abort("motion file rejected")
    assert not q.exists()


def test_writer_rejects_bad_rows_and_names(tmp_path):
    names, units = _table(tmdi=False)
    data = _record(names, nt=20)
    p = tmp_path / "r.outb"
    w = OutWriter(p, names, units, fmt="outb")
    w.write(data[:10])
    with pytest.raises(StcError, match="uniform"):
        bad = data[10:].copy()
        bad[3, 0] += 0.3 * 0.0005
        w.write(bad)
    with pytest.raises(StcError, match="increase"):
        w.write(data[:5])
    with pytest.raises(StcError, match="shape"):
        w.write(data[10:, :5])
    w.close()
    assert ofio_read(p)[2].shape[0] == 10          # the rejected chunks were not written
    with pytest.raises(StcError):
        w.write(data[10:])
    for bad_names in (["Time", "A B"], ["Time", "A", "a"], ["Time"]):
        with pytest.raises(StcError):
            OutWriter(tmp_path / "z.out", bad_names, ["s"] * len(bad_names))
    with pytest.raises(StcError):
        OutWriter(tmp_path / "z.out", ["Time", "A"], ["s"])
    with pytest.raises(StcError):
        OutWriter(tmp_path / "z.txt", ["Time", "A"], ["s", "m"], fmt="csv")


def test_read_out_errors(tmp_path):
    names, units = _table(tmdi=False)
    data = _record(names, nt=30)
    p = tmp_path / "r.outb"
    _write(p, names, units, data, fmt="outb")
    raw = p.read_bytes()
    q = tmp_path / "cut.outb"
    q.write_bytes(raw[:-100])
    with pytest.raises(StcError, match="truncated"):
        read_out(q)
    with pytest.raises(StcError, match="cannot read"):
        read_out(tmp_path / "absent.out")
    (tmp_path / "junk.out").write_text("hello\nworld\n")
    with pytest.raises(StcError, match="names line"):
        read_out(tmp_path / "junk.out")


@pytest.mark.parametrize("fid", [1, 2])
def test_read_out_reads_other_openfast_fileids(tmp_path, fid):
    # a file as OpenFAST's WrBinFAST writes FileID 1 (packed time) or 2 (start and step)
    rng = np.random.default_rng(fid)
    nt, n = 40, 3
    t = 1.0 + 0.025 * np.arange(nt)
    vals = rng.normal(size=(nt, n)) * [1.0, 50.0, 1e-3]
    scl = (65535.0 / (vals.max(0) - vals.min(0))).astype(np.float32)
    off = (np.float32(-32768.0) - scl * vals.min(0).astype(np.float32)).astype(np.float32)
    packed = np.clip(np.rint(scl.astype(float) * vals + off.astype(float)), -32768, 32767).astype("<i2")
    names = [s.ljust(10).encode() for s in ("Time", "A", "B", "C")]
    units = [s.ljust(10).encode() for s in ("(s)", "(m)", "(kN)", "(-)")]
    out = struct.pack("<hii", fid, n, nt)
    if fid == 1:
        tscl = (2 ** 32 - 1) / (t[-1] - t[0])
        toff = -2147483648.0 - tscl * t[0]
        out += struct.pack("<dd", tscl, toff)
    else:
        out += struct.pack("<dd", t[0], t[1] - t[0])
    desc = b"written like OpenFAST"
    out += scl.astype("<f4").tobytes() + off.astype("<f4").tobytes() + struct.pack("<i", len(desc)) + desc
    out += b"".join(names) + b"".join(units)
    if fid == 1:
        out += np.clip(np.rint(tscl * t + toff), -2147483648, 2147483647).astype("<i4").tobytes()
    out += packed.tobytes()
    p = tmp_path / "of.outb"
    p.write_bytes(out)
    n1, u1, d1, info = read_out(p, info=True)
    n2, u2, d2, _ = ofio_read(p)
    assert n1 == n2 == ["Time", "A", "B", "C"] and u1 == u2 == ["s", "m", "kN", "-"]
    assert info["file_id"] == fid and info["description"] == "written like OpenFAST"
    np.testing.assert_allclose(d1, d2, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(d1[:, 0], t, atol=1e-6)
    np.testing.assert_allclose(d1[:, 1:], vals, atol=(vals.max(0) - vals.min(0)).max() / 65535 + 1e-9)


@pytest.mark.parametrize("keep", [1, 20, 100, "header-1"])
def test_read_out_of_a_file_cut_inside_its_header(tmp_path, capsys, keep):
    names, units = _table(tmdi=False)
    p = tmp_path / "r.outb"
    _write(p, names, units, _record(names, nt=30), fmt="outb")
    raw = p.read_bytes()
    if keep == "header-1":                 # one byte short of the whole header (no rows yet)
        _, _, _, info = read_out(p, info=True)
        keep = len(raw) - 30 * (len(names) - 1) * (8 if info["file_id"] == 3 else 2) - 1
        if info["file_id"] == 1:
            keep -= 30 * 4
    q = tmp_path / "cut.outb"
    q.write_bytes(raw[:keep])
    with pytest.raises(StcError) as err:
        read_out(q)
    msg = str(err.value)
    assert "the file ends inside its header" in msg and not re.search(r"-\d", msg[len(str(q)):])  # no "-4 rows"
    from stc_tmdi.cli import main
    assert main(["plot", str(q), "TStC1_XQ"]) == 2
    err = capsys.readouterr().err
    assert "ends inside its header" in err and "complete rows" not in err


def test_corrupt_binary_header_counts(tmp_path):
    q = tmp_path / "neg.outb"
    q.write_bytes(struct.pack("<hii", 3, -4, 10) + bytes(64))
    with pytest.raises(StcError, match="corrupt binary header: -4 channels"):
        read_out(q)


def test_motion_help_states_the_fmax_limit_and_the_default_step():
    # motion.py's help belongs to the io area; its test sits here with the other io tests
    from stc_tmdi.signals.spec import generate_motion, motion_help
    text = " ".join(motion_help().split())
    assert "capped at 1/(4 dt)" not in text
    assert "below the Nyquist frequency 1/(2 dt)" in text and "lowered to 1/(4 dt)" in text
    assert "dt = 5e-4 s unless --dt is given" in text
    t = 0.05 * np.arange(400)              # 1/(4 dt) = 5 Hz < fmax = 7 Hz < 1/(2 dt) = 10 Hz: accepted
    generate_motion("spectrum:kind=jonswap,hs=1,tp=1,fmax=7", t=t, n_points=1)
    with pytest.raises(StcError, match="Nyquist"):
        generate_motion("spectrum:kind=jonswap,hs=1,tp=1,fmax=10", t=t, n_points=1)
