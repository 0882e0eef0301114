"""Benchmark of `st.sweep`: 1000 device-seed runs of 700 s (100 devices x 2 DLCs x 5 seeds) on a
local process pool, against the same runs in this process and against one-by-one runs (each
`study.run_case` computing its own loads).  Times as ratios; nothing asserted.

    python3 tests/bench/bench_sweep.py [N_DEVICES]   (default 100: 1000 runs)
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

import stc_tmdi as st                                   # noqa: E402
from stc_tmdi.structure import devices, study, sweep    # noqa: E402
from bench_record import QUICK, record                  # noqa: E402

DATA = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "data", "rosco-iea15")
ED = os.path.join(DATA, "IEA-15-240-RWT-Monopile_ElastoDyn.dat")
SD = os.path.join(DATA, "IEA-15-240-RWT-Monopile_SubDyn.dat")


def main():
    n_dev = int(sys.argv[1]) if len(sys.argv) > 1 else (1 if QUICK else 100)
    grid = sweep.grid(mu=[1e-4], beta=[0.05, 0.1, 0.2, 0.3, 0.4], nu=[0.9, 0.95, 1.0, 1.05, 1.1],
                      xi=[0.05, 0.1, 0.2, 0.3])[:n_dev]
    seeds, dlcs = (range(1), ("1.2",)) if QUICK else (range(5), ("1.2", "6.1"))
    n_runs = len(grid) * len(seeds) * len(dlcs)
    kw = dict(elastodyn=ED, subdyn=SD, dlcs=dlcs, seeds=seeds, progress=False)
    t0 = time.perf_counter()
    st.sweep(grid, **kw)                                # local process pool, one per CPU
    pool = time.perf_counter() - t0
    t0 = time.perf_counter()
    st.sweep(grid, workers=0, **kw)                     # this process, loads shared per task
    inproc = time.perf_counter() - t0
    s = study.iea15(ED, SD)
    t0 = time.perf_counter()
    for spec in grid:
        for dl in dlcs:
            for sd in seeds:
                study.run_case(s, devices.from_ratios(mass=s.mass[0], f1=s.freq[0], **spec), dl, sd)
    single = time.perf_counter() - t0
    print(f"sweep: {n_runs} device-seed runs of {study.DURATION:g} s on {os.cpu_count()} CPUs")
    print(f"  process pool      {pool:8.1f} s  ({1e3 * pool / n_runs:6.1f} ms/run)")
    print(f"  in one process    {inproc:8.1f} s  ({1e3 * inproc / n_runs:6.1f} ms/run)  pool speed-up x{inproc / pool:.2f}")
    print(f"  one by one        {single:8.1f} s  ({1e3 * single / n_runs:6.1f} ms/run)  pool speed-up x{single / pool:.2f}")
    record("sweep", {"n_runs": n_runs, "pool_s": pool, "in_process_s": inproc, "one_by_one_s": single})


if __name__ == "__main__":
    main()
