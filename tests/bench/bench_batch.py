"""Benchmark (make bench): 1,000 TMDI designs (the tower-top TMDI of the paper, stiffness, damping
and inertance varied) on one 600 s tower-top motion at dt = 0.01 s, in one st.simulate_many call,
against the same designs in separate Model.simulate calls and against one design's run alone.
Figures are ns per device-step, measured now on this machine (best of a few runs; the cores are
shared); nothing here asserts a time.  Figures in build/bench/batch.json.
"""
import time
import warnings

import numpy as np

import stc_tmdi as st
from bench_record import QUICK, record

M, B, K, C, H = 322.2, 322.2e3, 399.04e3, 42.225e3, 28.9
N_DEV, T_END, DT = (40, 60.0, 0.01) if QUICK else (1000, 600.0, 0.01)
N_ALONE = 10 if QUICK else 100  # separate calls timed, scaled to N_DEV


def designs(n, seed=0):
    rng = np.random.default_rng(seed)
    f, z, beta = rng.uniform(0.8, 1.2, n), rng.uniform(0.5, 1.5, n), rng.uniform(0.5, 2.0, n)
    return [dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=M, StC_Y_M=M,
                 StC_X_K=K * fk, StC_Y_K=K * fk, StC_X_C=C * zk, StC_Y_C=C * zk, StC_X_b=B * bk,
                 StC_Y_b=B * bk, StC_T_Z=-H) for fk, zk, bk in zip(f, z, beta)]


def motion():
    t = np.arange(int(round(T_END / DT)) + 1) * DT
    w1, w2 = 2 * np.pi * 0.18, 2 * np.pi * 1.2
    u = st.Inputs(1, n_times=len(t))
    ax = -w1 ** 2 * 0.4 * np.sin(w1 * t) - w2 ** 2 * 0.02 * np.sin(w2 * t + 0.3)
    ay = -w1 ** 2 * 0.2 * np.sin(w1 * t + 1.0)
    u.acc_p = np.stack([ax, ay, 0 * t], -1)[:, None, :]
    u.acc_t = 0.68 * u.acc_p
    return t, u


def best(fn, n=3):
    walls = []
    for _ in range(n):
        t0 = time.perf_counter()
        out = fn()
        walls.append(time.perf_counter() - t0)
    return min(walls), out


def main():
    decks = designs(N_DEV)
    t, u = motion()
    steps = len(t) - 1
    models = [st.Model(d) for d in decks]
    batch, res = best(lambda: st.simulate_many(models, t, u, every=10, outputs=False))
    batch2, _ = best(lambda: st.simulate_many(models, t, u, every=10, outputs=False, threads=2))
    batch_y, _ = best(lambda: st.simulate_many(models, t, u, every=10), n=2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        one, ref = best(lambda: models[0].simulate(t, u, every=10), n=5)
        sep, _ = best(lambda: [m.simulate(t, u, every=10) for m in models[:N_ALONE]], n=2)
    sep *= N_DEV / N_ALONE
    agree = np.abs(res.x[0] - ref.x).max() / np.abs(ref.x).max()
    per = lambda s: s / (N_DEV * steps) * 1e9  # noqa: E731
    print(f"simulate_many: {N_DEV} TMDI designs, {T_END:g} s at dt = {DT:g} ({steps} steps), every 10th kept:")
    print(f"  one call, states only   {batch:6.2f} s  {per(batch):6.1f} ns per device-step")
    print(f"  one call, two threads   {batch2:6.2f} s  {per(batch2):6.1f} ns per device-step")
    print(f"  one call, with loads    {batch_y:6.2f} s  {per(batch_y):6.1f} ns per device-step")
    print(f"  {N_DEV} separate calls    {sep:6.2f} s  {per(sep):6.1f} ns per device-step (from "
          f"{N_ALONE} calls): the batch is {sep / batch:.1f}x faster")
    print(f"  one design alone        {one:6.3f} s  {one / steps * 1e9:6.1f} ns per step: the batch's "
          f"device-step is {one / steps * 1e9 / per(batch):.1f}x cheaper (states agree to {agree:.0e})")
    record("batch", {"n_dev": N_DEV, "n_steps": steps, "batch_s": batch, "batch_threads2_s": batch2,
                     "batch_outputs_s": batch_y, "separate_s": sep, "alone_s": one,
                     "batch_ns_per_device_step": per(batch), "separate_ns_per_device_step": per(sep),
                     "alone_ns_per_step": one / steps * 1e9, "speedup_vs_separate": sep / batch,
                     "agree": agree})


if __name__ == "__main__":
    main()
