"""The passive mode-1 RK4 runs the three axes as the lanes of one AVX2 vector where the processor has
AVX2, and a scalar kernel elsewhere (csrc/src/stc_tmd_coef.h); mode 1's loads are built for AVX2
and for any x86-64 from one source (csrc/src/stc_tmd.c).  Both do the same operations, so a build
without the AVX2 code (-DSTC_NO_SIMD_CLONES) must give the same states and loads: the suite's other
tests check only the build this machine runs.  Both builds count the calls of the AVX2 kernels
(-DSTC_TRACE_KERNELS), so the test knows the vector path ran in the one and not in the other; on a
processor without AVX2 only the scalar path can run, and the test skips saying so (a failure
where skips are: STC_TMDI_NO_SKIP, CI)."""
import glob
import os
import shutil
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CC = os.environ.get("CC", "cc")


KERNELS = ("avx2_rk4", "avx2_output", "avx2_calc_output")


def run(tmp_path, *flags):
    """The program's (name, value) lines, and its "kernel" lines as a dict of ints."""
    exe = tmp_path / ("kernel" + "".join(f.strip("-").replace("=", "_") for f in flags))
    sources = sorted(glob.glob(os.path.join(ROOT, "csrc", "src", "*.c")))
    cmd = [CC, "-O3", "-std=c11", "-pthread", "-DSTC_TRACE_KERNELS", *flags,
           "-I" + os.path.join(ROOT, "csrc", "include"), "-I" + os.path.join(ROOT, "csrc", "src"),
           os.path.join(ROOT, "tests", "c", "kernel_paths.c"), *sources, "-lm", "-o", str(exe)]
    subprocess.run(cmd, check=True, capture_output=True, timeout=300)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True, timeout=60).stdout
    lines = [line.rsplit(" ", 1) for line in out.splitlines()]
    kernels = {name.split()[1]: int(v) for name, v in lines if name.startswith("kernel ")}
    return [(name, v) for name, v in lines if not name.startswith("kernel ")], kernels


@pytest.mark.skipif(shutil.which(CC) is None, reason="no C compiler")
def test_the_vector_and_scalar_kernels_give_the_same_states_and_loads(tmp_path):
    (vector, ran), (scalar, ran_scalar) = run(tmp_path), run(tmp_path, "-DSTC_NO_SIMD_CLONES")
    assert set(ran) == set(ran_scalar) == {"cpu_avx2", *KERNELS}
    assert all(ran_scalar[k] == 0 for k in KERNELS), ran_scalar     # no AVX2 code in that build
    if not ran["cpu_avx2"]:
        pytest.skip("this processor has no AVX2: only the scalar kernels can run here, so the "
                    "vector path is not compared")
    assert all(ran[k] > 0 for k in KERNELS), ran                    # the vector path ran
    assert len(vector) == len(scalar) == 6 * (81 * (6 + 33) + 6 + 9 * 33)
    assert [name for name, _ in vector] == [name for name, _ in scalar]
    moved = [float(v) for name, v in vector if "state 4" in name and name.startswith("deck 0")]
    assert max(abs(v) for v in moved) > 0.5  # the z mass went past its stop: the stop terms ran
    spun = [float(v) for name, v in vector if "state 4" in name and name.startswith("deck 3")]
    assert max(abs(v) for v in spun) > 1e-4  # gravity swings round in the spinning blade frame
    force_t = [float(v) for name, v in vector if name.startswith("deck 5") and "output 6" in name]
    assert max(abs(v) for v in force_t) > 1.0  # the semi-active TMDI's inerter pulls on node T
    for (name, a), (_, b) in zip(vector, scalar):
        assert float(a) == float(b), name  # the same operations: the same numbers (but the sign of 0)
    # StC_CalcOutput (the bulk test and the loads in one function) gives StC_Simulate's records
    kept = dict(vector)
    calc = [(name, v) for name, v in vector if " calc output " in name]
    assert len(calc) == 6 * 9 * 33
    for name, v in calc:
        deck, r, e = name.split()[1], name.split()[4], name.split()[5]
        assert float(v) == float(kept[f"deck {deck} record {r} output {e}"]), name
