"""Benchmark (make bench): `stc-tmdi run` of the tower-top TMDI deck, 600 s at dt = 5e-4, every
10th step to .outb (target: within 2 s).  Reported against simulate alone in the same process."""
import os
import tempfile
import time

import numpy as np

import stc_tmdi as st
from stc_tmdi.cli import main
from stc_tmdi.signals.spec import generate_motion
from bench_record import QUICK, record

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DECK = os.path.join(ROOT, "inputs", "TMDI-Twr-FA-SS.dat")
SPEC = "harmonic:f=0.18,ax=0.5,ay=0.25,tr=0.68"
TMAX = 6.0 if QUICK else 600.0


def main_bench():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "bench.outb")
        args = ["run", DECK, "--motion", SPEC, "--tmax", f"{TMAX:g}", "--dt", "5e-4", "--every", "10",
                "-o", out, "-q"]
        walls = []
        for _ in range(3):
            t0 = time.perf_counter()
            assert main(args) == 0
            walls.append(time.perf_counter() - t0)
        size = os.path.getsize(out) / 1e6
    t = np.arange(int(round(TMAX / 5e-4)) + 1) * 5e-4
    t0 = time.perf_counter()
    u = generate_motion(SPEC, t=t)
    gen = time.perf_counter() - t0
    model = st.Model(st.read_deck(DECK))
    t0 = time.perf_counter()
    model.simulate(t, u, every=10)
    sim = time.perf_counter() - t0
    best = min(walls)
    print(f"stc-tmdi run, tower-top TMDI deck, {TMAX:g} s at dt = 5e-4, every 10th step to .outb:")
    print(f"  {best:.2f} s (best of 3; target <= 2 s), {size:.1f} MB written")
    print(f"  of which motion generation {gen:.2f} s and simulate {sim:.2f} s "
          f"(simulate is {sim / best:.0%} of the run)")
    record("run", {"tmax_s": TMAX, "run_s": best, "written_mb": size, "generate_s": gen, "simulate_s": sim})


if __name__ == "__main__":
    main_bench()
