"""Benchmark (make bench): two threads, each simulating its own Model, against the same two runs
one after the other.  The C core releases the GIL for the whole run, so on two free cores the
threads should take about half the time (a ratio near 2); the figure is measured now, on this
machine, and nothing here asserts it (other processes share the cores).
"""
import os
import threading
import time

import numpy as np

import stc_tmdi as st
from bench_record import QUICK, record

M, B, K, C, H = 322.2, 322.2e3, 399.04e3, 42.225e3, 28.9
PARAMS = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=M, StC_Y_M=M, StC_X_K=K,
              StC_Y_K=K, StC_X_C=C, StC_Y_C=C, StC_X_b=B, StC_Y_b=B, StC_T_Z=-H)
DT, T_END = 5e-4, (2.5 if QUICK else 250.0)


def case(f):
    t = np.arange(int(round(T_END / DT)) + 1) * DT
    w = 2 * np.pi * f
    u = st.Inputs(1, n_times=len(t))
    u.acc_p = np.stack([-w ** 2 * 0.4 * np.sin(w * t), -w ** 2 * 0.2 * np.cos(w * t), 0 * t], -1)[:, None, :]
    u.acc_t = 0.68 * u.acc_p
    return st.Model(PARAMS), t, u


def run(job):
    model, t, u = job
    return model.simulate(t, u, every=10)


def serial(jobs):
    t0 = time.perf_counter()
    out = [run(j) for j in jobs]
    return time.perf_counter() - t0, out


def threaded(jobs):
    out = [None] * len(jobs)

    def work(k):
        out[k] = run(jobs[k])

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(jobs))]
    t0, cpu0 = time.perf_counter(), time.process_time()
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    wall = time.perf_counter() - t0
    return wall, out, (time.process_time() - cpu0) / wall


def main():
    jobs = [case(0.18), case(0.9)]
    run(jobs[0])  # warm up
    one = min(serial(jobs)[0] for _ in range(5))
    two, out, busy = min((threaded(jobs) for _ in range(5)), key=lambda r: r[0])
    same = all(np.array_equal(a.x, run(j).x) for a, j in zip(out, jobs))
    print(f"threads, two models of the tower TMDI, {T_END:g} s at dt = {DT:g} each (RK4, every 10th kept), "
          f"{os.cpu_count()} CPUs:")
    print(f"  one after the other {one:.3f} s, two threads {two:.3f} s: speed-up {one / two:.2f}x "
          f"(2 on two free cores); threads give the serial results: {same}")
    print(f"  CPU time / wall time of the threaded run: {busy:.2f} (2: both threads in C at once; "
          f"less when other processes hold a core, os.getloadavg() = {os.getloadavg()[0]:.1f})")
    record("threads", {"serial_s": one, "threaded_s": two, "speedup": one / two, "cpu_over_wall": busy,
                       "same_results": bool(same)})


if __name__ == "__main__":
    main()
