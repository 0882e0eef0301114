"""Benchmark (make bench): a 500 s, dt = 5e-4 RK4 simulate of the tower-top TMDI (two axes) through
Python, against the same equations stepped by a plain numpy loop in this process.

Figures are ratios against that baseline, measured now, on this machine; nothing here asserts a
time.  The numpy loop runs 20,000 steps and its per-step cost is scaled to the full run (running
it all would take minutes); both runs are first checked to give the same states.
"""
import time
import tracemalloc

import numpy as np

import stc_tmdi as st
from bench_record import QUICK, record

M, B, K, C, H = 322.2, 322.2e3, 399.04e3, 42.225e3, 28.9
PARAMS = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=M, StC_Y_M=M, StC_X_K=K,
              StC_Y_K=K, StC_X_C=C, StC_Y_C=C, StC_X_b=B, StC_Y_b=B, StC_T_Z=-H)
DT, T_END = 5e-4, (5.0 if QUICK else 500.0)


def motion(t):
    """Tower-top and inerter-terminal accelerations: two modes at 0.18 Hz and 1.2 Hz."""
    w1, w2 = 2 * np.pi * 0.18, 2 * np.pi * 1.2
    ax = -w1 ** 2 * 0.4 * np.sin(w1 * t) - w2 ** 2 * 0.02 * np.sin(w2 * t + 0.3)
    ay = -w1 ** 2 * 0.2 * np.sin(w1 * t + 1.0) - w2 ** 2 * 0.01 * np.sin(w2 * t)
    acc_p = np.stack([ax, ay, np.zeros_like(t)], axis=-1)[:, None, :]
    acc_t = np.stack([0.68 * ax, 0.68 * ay, np.zeros_like(t)], axis=-1)[:, None, :]
    return acc_p, acc_t


def numpy_loop(t, acc_p, acc_t, n_steps):
    """RK4 of Eqs. 7 and 12 (no rotation, no gravity along x, y) with linearly interpolated inputs."""
    m, b = np.array([M, M]), np.array([B, B])
    k, c = np.array([K, K]), np.array([C, C])
    x = np.zeros((2, 2))  # (axis, [q, v])

    def f(x, ap, at):
        qdd = (-k * x[:, 0] - c * x[:, 1] - m * ap - b * (ap - at)) / (m + b)
        return np.stack([x[:, 1], qdd], axis=-1)

    for i in range(n_steps):
        ap0, at0 = acc_p[i, 0, :2], acc_t[i, 0, :2]
        ap1, at1 = acc_p[i + 1, 0, :2], acc_t[i + 1, 0, :2]
        apm, atm = 0.5 * (ap0 + ap1), 0.5 * (at0 + at1)
        k1 = f(x, ap0, at0)
        k2 = f(x + 0.5 * DT * k1, apm, atm)
        k3 = f(x + 0.5 * DT * k2, apm, atm)
        k4 = f(x + DT * k3, ap1, at1)
        x = x + DT / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


def main():
    n = int(round(T_END / DT)) + 1
    t = np.arange(n) * DT
    acc_p, acc_t = motion(t)
    model = st.Model(PARAMS)
    u = st.Inputs(1, n_times=n)
    u.acc_p, u.acc_t = acc_p, acc_t

    best = min(_timed(lambda: model.simulate(t, u, every=10)) for _ in range(3))
    abm4 = min(_timed(lambda: model.simulate(t, u, every=10, method="abm4")) for _ in range(2))

    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    res = model.simulate(t, u, every=10)
    peak = tracemalloc.get_traced_memory()[1] - before
    tracemalloc.stop()
    inputs_mb = (acc_p.nbytes + acc_t.nbytes) / 1e6

    n_loop = 200 if QUICK else 20000
    t0 = time.perf_counter()
    x_np = numpy_loop(t, acc_p, acc_t, n_loop)
    loop = (time.perf_counter() - t0) / n_loop * (n - 1)
    check = model.simulate(t[: n_loop + 1], _head(u, n_loop + 1))
    agree = np.abs(check.x[-1, 0, :4].reshape(2, 2) - x_np).max() / np.abs(x_np).max()

    print(f"simulate, {T_END:g} s at dt = 5e-4 ({n:,} samples, TMDI x and y, every 10th kept):")
    print(f"  RK4  {best:.3f} s   (target <= 0.12 s for 1,000,001 samples)")
    print(f"  ABM4 {abm4:.3f} s")
    print(f"  numpy loop of the same equations: {loop:.1f} s (from {n_loop} steps; states agree to "
          f"{agree:.1e} relative)")
    print(f"  speed-up over numpy: {loop / best:.0f}x   (target >= 50x)")
    print(f"  peak memory of the simulate call: {peak / 1e6:.1f} MB, plus {inputs_mb:.1f} MB of "
          f"prescribed inputs (target < 100 MB); {len(res.t)} records kept")
    record("simulate", {"n_samples": n, "rk4_s": best, "abm4_s": abm4, "numpy_loop_s": loop,
                        "speedup_vs_numpy": loop / best, "peak_mb": peak / 1e6, "agree": agree})


def _head(u, n):
    h = st.Inputs(u.n_points, n_times=n)
    for name, arr in u.series_arrays().items():
        setattr(h, name, arr[:n])
    return h


def _timed(fn):
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


if __name__ == "__main__":
    main()
