"""The same numbers whatever runs them: a sweep, a study and simulate_many against the same runs in
a child process with another BLAS thread count (bit for bit) and another BLAS kernel family (to
the rounding the problem's conditioning allows); the study path against the sweep's; simulate_many
on 1, 2 and 3 C threads.  The sweep's own schedulers (pool, Dask) are in test_structure_sweep.py."""
import json
import os
import platform
import subprocess
import sys

import numpy as np
import pytest

import stc_tmdi as st
from tests.support.reproducible_run import batch, decoded, study_rows, sweep_rows

SUPPORT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "support")
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(st.__file__)))
CHILD = os.path.join(SUPPORT, "reproducible_run.py")

# Across kernel families (same inputs, other BLAS code: other FMA use and summation orders) the
# rounding differs and bit-equality cannot hold.  Bound: the first frequency comes out of beam.modes
# to about 1e-12 (flexibility form: a few hundred eps; 2e-13 apart seen between kernels), and a
# lightly damped resonant response moves by about 1 / (2 zeta) = 50 times a relative frequency
# change (measured on this sweep's runs), 5e-11; foh's eigenvector solve adds n_z eps cond(V) =
# 12 * 2.2e-16 * 180 = 5e-13.  Seen: 2e-13 (Sandybridge, Nehalem and Prescott against Haswell).
KERNEL_RTOL = 1e-10


@pytest.fixture(scope="module")
def here():
    return sweep_rows(), study_rows(), batch()


def _child(**env):
    e = {**os.environ, **env}
    e["PYTHONPATH"] = os.pathsep.join([ROOT, SUPPORT] + [p for p in [e.get("PYTHONPATH")] if p])
    out = subprocess.run([sys.executable, CHILD], env=e, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    return decoded(data), data["blas"]


def _openblas(blas):
    return [b for b in blas if b[0] == "openblas"]


def test_study_rows_equal_the_sweep_rows(here):
    sweep, study, _ = here
    assert len(sweep) == 5 and study == sweep


def test_simulate_many_threads_and_neighbours_do_not_change_a_bit(here):
    one = here[2]
    assert np.abs(one).max() > 1e-3                        # the devices moved
    for threads in (2, 3):
        np.testing.assert_array_equal(batch(threads), one)
    # a device in another place of another block, with other neighbours
    np.testing.assert_array_equal(batch(1, slice(5, 12)), one[5:12])
    np.testing.assert_array_equal(batch(2, slice(60, 70)), one[60:70])


@pytest.mark.parametrize("threads", ["1", "2"])
def test_blas_threads_do_not_change_a_bit(here, threads):
    (sweep, study, x), blas = _child(OPENBLAS_NUM_THREADS=threads, OMP_NUM_THREADS=threads)
    assert blas and all(b[2] == int(threads) for b in blas)        # the child ran with that count
    assert sweep == here[0] and study == here[1]
    np.testing.assert_array_equal(x, here[2])


def test_other_blas_kernels_agree_to_the_conditioning(here):
    from threadpoolctl import threadpool_info
    own = _openblas([(i["internal_api"], i.get("architecture"), i["num_threads"]) for i in threadpool_info()])
    if not own:
        pytest.skip("numpy's BLAS is not OpenBLAS: OPENBLAS_CORETYPE cannot choose its kernels")
    if platform.machine() != "x86_64":
        pytest.skip(f"OpenBLAS on {platform.machine()}: this test knows other kernel families of x86-64 only")
    other = "Nehalem" if own[0][1] == "Sandybridge" else "Sandybridge"   # as .ci/run chooses
    (sweep, study, x), blas = _child(OPENBLAS_CORETYPE=other)
    assert {b[1] for b in _openblas(blas)} == {other}, blas          # the child used the other kernels
    assert sweep.keys() == here[0].keys() and study.keys() == here[1].keys()
    for got, ref in ((sweep, here[0]), (study, here[1])):
        for k, metrics in ref.items():
            for m, v in metrics.items():
                assert got[k][m] == pytest.approx(v, rel=KERNEL_RTOL, abs=1e-300), (k, m)
    np.testing.assert_array_equal(x, here[2])              # the C core calls no BLAS


def test_one_blas_thread_inside_a_computation_and_the_count_restored_after():
    from threadpoolctl import threadpool_info
    from stc_tmdi._blas import one_thread

    def counts():
        return sorted(i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas")

    before = counts()
    inner = one_thread(counts)
    outer = one_thread(lambda: (inner(), counts()))      # nested: the outer limit holds after the inner
    assert outer() == ([1] * len(before), [1] * len(before))
    assert counts() == before
