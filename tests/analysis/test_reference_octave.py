"""tmdi_reference.m (MATLAB/GNU Octave) equals the Python reference model of Eq. 25."""
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import stc_tmdi
from stc_tmdi.cases import semisub_case, tower_case
from stc_tmdi.analysis.reference import (CSV_RESULTS, half_step_times, read_reference_output,
                                simulate_network_sampled, write_reference_input)

M_FILE = Path(stc_tmdi.__file__).resolve().parent / "analysis" / "tmdi_reference.m"
OCTAVE = shutil.which("octave-cli")
needs_octave = pytest.mark.skipif(OCTAVE is None, reason="octave-cli is not on PATH (Debian package octave)")


def run_octave(code, cwd):
    cmd = [OCTAVE, "--quiet", "--norc", "--no-history", "--eval",
           f"addpath('{M_FILE.parent.as_posix()}'); {code}"]
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, f"octave failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    return proc


def close(a, b):
    """max |a - b| relative to the column's scale."""
    return np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300)


def case_samples(kin, axis, dt, n, **params):
    t = np.arange(n) * dt
    s = kin.axis_samples(half_step_times(t), axis)
    return t, dict(params, u1=s["u1"], v1=s["v1"], a2=s["a2"], g=s["g"])


@needs_octave
@pytest.mark.parametrize("name", ["tower", "semisub"])
def test_octave_file_mode_equals_python(tmp_path, name):
    if name == "tower":       # tower-top TMDI of Sec. 3, FA axis, rotations off (constant axis)
        t, args = case_samples(tower_case(duration=1.0, rotations=False), 0, 5e-4, 2001,
                               m=322.2, b=322.2e3, k=399.04e3, c=42.225e3)
        args["g"] = 0.0
    else:                     # column TMDI of Sec. 3, heave with gravity and no pre-load
        t, args = case_samples(semisub_case(duration=0.2), 2, 1e-4, 2001,
                               m=137.23, b=137.23e3, k=23.0e3, c=1.72e3)
    write_reference_input(tmp_path / "in.csv", t, **args)
    run_octave("tmdi_reference('in.csv', 'out.csv');", tmp_path)
    oct_res = read_reference_output(tmp_path / "out.csv")
    py = simulate_network_sampled(t, **args)
    assert len(oct_res["t"]) == len(t)
    for key in CSV_RESULTS:
        assert close(oct_res[key], py[key]) <= 1e-12, key
    assert np.max(np.abs(py["inerter_force"])) > 0


@needs_octave
def test_octave_array_mode_equals_python(tmp_path):
    t = np.arange(301) * 1e-3
    th = half_step_times(t)
    u1, v1, a2 = 0.1 * np.sin(2.0 * th), 0.2 * np.cos(2.0 * th), -0.5 * np.sin(3.0 * th)
    np.savetxt(tmp_path / "s.txt", np.column_stack([th, u1, v1, a2]), fmt="%.17g")
    code = ("d = load('s.txt'); p = struct('m', 6.84, 'b', 6840, 'k', 75180, 'c', 5650, 'g', -9.80665, "
            "'um0', 0.01, 'vm0', -0.02); r = tmdi_reference(d(1:2:end,1), d(:,2), d(:,3), d(:,4), p); "
            "fid = fopen('r.txt', 'w'); fprintf(fid, '%.17g %.17g\\n', [r.u_m, r.inerter_force].'); fclose(fid);")
    run_octave(code, tmp_path)
    got = np.loadtxt(tmp_path / "r.txt")
    d = np.loadtxt(tmp_path / "s.txt")
    py = simulate_network_sampled(d[0::2, 0], m=6.84, b=6840.0, k=75180.0, c=5650.0, u1=d[:, 1], v1=d[:, 2],
                                  a2=d[:, 3], g=-9.80665, um0=0.01, vm0=-0.02)
    assert close(got[:, 0], py["u_m"]) <= 1e-12
    assert close(got[:, 1], py["inerter_force"]) <= 1e-12


@needs_octave
def test_octave_reports_bad_input(tmp_path):
    cmd = [OCTAVE, "--quiet", "--norc", "--no-history", "--eval",
           f"addpath('{M_FILE.parent.as_posix()}'); tmdi_reference(1:3, 1:4, 1:5, 1:5, struct('m',1,'b',1,'k',1,'c',0))"]
    proc = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0
    assert "half-step samples" in proc.stderr


def test_m_file_is_plain_matlab():
    """No Octave-only syntax, so the file runs unchanged in MATLAB too."""
    code = "\n".join(line.split("%", 1)[0] for line in M_FILE.read_text().splitlines())
    for token in ("#", "!=", "endfunction", "endif", "endfor", "endwhile", "+=", "-=", "++", "printf(",
                  '"', "unwind_protect", "!"):
        assert token not in code.replace("fprintf(", "fPRINTF("), f"Octave-only syntax {token!r} in {M_FILE.name}"
    assert re.match(r"function res = tmdi_reference\(", M_FILE.read_text())
