"""Benchmark of `stc-tmdi study`'s full run: the paper's two DLCs, no device and the six Table 2
devices, six seeds of Appendix B loads (84 runs of 700 s), and the same devices on the loads
identified from the OpenFAST campaign (its seeds).  The target: the 2-DLC, 7-device, 6-seed study
under 30 s on 2 cores; reported as the ratio to it, and against the OpenFAST runs it stands in for
(their measured wall times, docs/openfast-study.json).  Nothing asserted.

    python3 tests/bench/bench_study.py
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

from stc_tmdi.structure import devices, identified, study    # noqa: E402
from bench_record import QUICK, ROOT, record                 # noqa: E402

TARGET_S = 30.0
NAMES = ["none", "tmd", "tmdi:0.05", "tmdi:0.1", "tmdi:0.2", "tmdi:0.3", "tmdi:0.4"]


def _openfast_wall(path=os.path.join(ROOT, "docs", "openfast-study.json")):
    with open(path) as fh:
        runs = json.load(fh)["runs"]
    walls = sorted(r["wall_s"] for r in runs if "wall_s" in r)
    return walls[len(walls) // 2] if walls else float("nan")


def main():
    seeds, dlcs = (range(1), ("1.2",)) if QUICK else (range(6), ("1.2", "6.1"))
    s = study.iea15()
    todo = devices.parse(NAMES)
    t0 = time.perf_counter()
    rows = study.run(s, todo, dlcs, seeds)
    appendix_b = time.perf_counter() - t0
    data = identified.load()
    have = [d for d in dlcs if data.seeds(d)]
    t0 = time.perf_counter()
    rows_of = [r for d in have for r in study.run(s, todo, [d], data.seeds(d), identified=data)]
    from_openfast = time.perf_counter() - t0
    n, n_of = len(rows), len(rows_of)
    per_run_openfast = _openfast_wall()
    print(f"study: {n} runs of {study.DURATION:g} s (Appendix B loads, {len(dlcs)} DLCs x {len(NAMES)} devices x "
          f"{len(seeds)} seeds) on {os.cpu_count()} CPUs")
    print(f"  Appendix B loads  {appendix_b:8.2f} s  ({1e3 * appendix_b / n:6.1f} ms/run)  "
          f"x{appendix_b / TARGET_S:.2f} of the {TARGET_S:g} s target")
    per_run = 1e3 * from_openfast / max(n_of, 1)
    print(f"  OpenFAST loads    {from_openfast:8.2f} s  ({n_of} runs, {per_run:6.1f} ms/run)")
    print(f"  one OpenFAST run  {per_run_openfast:8.0f} s (median of the campaign): a surrogate run is "
          f"x{per_run_openfast / (appendix_b / n):.0f} faster")
    record("study", {"n_runs": n, "appendix_b_s": appendix_b, "target_s": TARGET_S,
                     "ratio_to_target": appendix_b / TARGET_S, "n_runs_openfast_loads": n_of,
                     "openfast_loads_s": from_openfast, "openfast_run_s": per_run_openfast})


if __name__ == "__main__":
    main()
