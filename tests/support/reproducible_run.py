"""The numbers of a small sweep, a study run and a simulate_many call, as JSON on stdout.

Run as a script in a child process with the BLAS environment under test (OPENBLAS_NUM_THREADS,
OPENBLAS_CORETYPE): tests/structure/test_reproducible.py compares what it prints with the same numbers of
its own process.  ``blas`` is what threadpoolctl says the child's BLAS libraries are.
"""
import json
import os
import sys

import numpy as np

import stc_tmdi as st
from stc_tmdi.structure import devices as dev
from stc_tmdi.structure import study, sweep

DATA = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "data", "rosco-iea15")
ED = os.path.join(DATA, "IEA-15-240-RWT-Monopile_ElastoDyn.dat")
SD = os.path.join(DATA, "IEA-15-240-RWT-Monopile_SubDyn.dat")
DEVICES = sweep.grid(mu=[1e-4], beta=[0.05, 0.2], nu=[1.0], xi=[0.1, 0.2])
KW = dict(elastodyn=ED, subdyn=SD, dlcs=["6.1"], seeds=[0], duration=150.0, progress=False)
BATCH_T = np.arange(2001) * 0.01


def key(row):
    return (row["device"], row["dlc"], row["seed"])


def sweep_rows(workers=0, **kw):
    """{(device, dlc, seed): {metric: value}} of the sweep of DEVICES (workers 0: this process)."""
    rows = st.sweep(DEVICES, workers=workers, **{**KW, **kw})
    return {key(r): {m: r[m] for m in study.METRICS} for r in rows}


def study_rows():
    """The same runs through study.run (the `stc-tmdi study` path) on a structure built here."""
    s = study.iea15(ED, SD)
    devs = [dev.from_ratios(mass=s.mass[0], f1=s.freq[0], **spec) for spec in DEVICES]
    rows = study.run(s, devs, KW["dlcs"], KW["seeds"], duration=KW["duration"])
    return {key(r): {m: r[m] for m in study.METRICS} for r in rows}


def batch(threads=1, devices=slice(None)):
    """simulate_many of 70 TMDIs (two blocks of the core's vector loop), or of the slice
    ``devices`` of them, on one motion: states."""
    base = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=322.2, StC_Y_M=322.2,
                StC_X_C=42.225e3, StC_Y_C=42.225e3, StC_X_b=322.2e3, StC_Y_b=322.2e3, StC_T_Z=-28.9)
    decks = [{**base, "StC_X_K": 399.04e3 * f, "StC_Y_K": 399.04e3 * f} for f in np.linspace(0.8, 1.2, 70)]
    u = st.Inputs(1, n_times=len(BATCH_T))
    u.acc_p = np.stack([np.sin(BATCH_T), 0.5 * np.cos(1.3 * BATCH_T), 0 * BATCH_T], -1)[:, None, :]
    u.acc_t = 0.68 * u.acc_p
    return st.simulate_many(decks[devices], BATCH_T, u, every=10, threads=threads).x


def _encoded(rows):
    return [[list(k), {m: v.hex() for m, v in ms.items()}] for k, ms in sorted(rows.items())]


def decoded(data):
    """The child's JSON back as (sweep rows, study rows, batch states)."""
    def rows(items):
        return {tuple(k): {m: float.fromhex(v) for m, v in ms.items()} for k, ms in items}
    return rows(data["sweep"]), rows(data["study"]), np.array(data["batch"]).view(np.float64)


if __name__ == "__main__":
    from threadpoolctl import threadpool_info
    out = {"sweep": _encoded(sweep_rows()), "study": _encoded(study_rows()),
           "batch": batch().view(np.int64).tolist(),
           "blas": [(i["internal_api"], i.get("architecture"), i["num_threads"]) for i in threadpool_info()]}
    json.dump(out, sys.stdout)
