"""Sweeps: many devices over DLCs and seeds on a local process pool or a Dask cluster.

A device is given by the ratios of Eq. 28 to the structure's first mode (generalised mass M1,
frequency f1): mu = m / M1, beta = b / M1, chi (height of T above the sea / the top's), nu, xi.  Work
is cut into tasks of one (DLC, seed) and a chunk of devices, so each task computes its loads
once; each worker process builds the structure once (cached).  Every task returns rows of
``study.run_case``; ``rows_summary`` adds the reductions.
"""
import csv
import functools
import itertools
import os
import sys
import time
from collections.abc import Iterable, Mapping

from .._blas import one_thread
from ..errors import StcError, shown
from . import devices as dev
from . import study

KEYS = ("mu", "beta", "chi", "nu", "xi")


def grid(**axes):
    """The product of value lists as device dicts: grid(mu=[1e-4], beta=[0.05, 0.1], chi=[0.8],
    nu=[1.0], xi=[0.1]).  Missing keys: beta 0, chi 0.8."""
    unknown = set(axes) - set(KEYS)
    if unknown:
        raise StcError(f"unknown device keys {sorted(unknown)}; expected {', '.join(KEYS)}", field="devices")
    axes = {"beta": [0.0], "chi": [dev.CHI_FRACTION], **axes}
    for k in ("mu", "nu", "xi"):
        if k not in axes:
            raise StcError(f"grid: give {k}", field=k)
    names = list(axes)
    return [dict(zip(names, vals)) for vals in itertools.product(*(list(axes[k]) for k in names))]


@functools.lru_cache(maxsize=4)
def _structure(elastodyn, subdyn):
    return study.iea15(elastodyn, subdyn)


@functools.lru_cache(maxsize=2)
def _loads(elastodyn, subdyn, dlc, seed, duration):
    return study.case_loads(_structure(elastodyn, subdyn), dlc, seed, duration=duration)


@one_thread
def _task(task):
    """Rows of one (DLC, seed) for a chunk of device dicts (None: no device).  Top level: pickled
    to worker processes and Dask workers."""
    (elastodyn, subdyn, duration), dlc, seed, specs = task
    s = _structure(elastodyn, subdyn)
    loads = _loads(elastodyn, subdyn, dlc, seed, duration)
    rows = []
    for spec in specs:
        d = None if spec is None else dev.from_ratios(mass=s.mass[0], f1=s.freq[0], **spec)
        row = study.run_case(s, d, dlc, seed, loads=loads)
        if spec is not None:
            row.update({k: float(spec.get(k, 0.0)) for k in KEYS})
        rows.append(row)
    return rows


def _bar(done, total, start, stream):
    width = 30
    fill = int(width * done / total)
    rate = done / max(time.perf_counter() - start, 1e-9)
    stream.write(f"\r[{'#' * fill}{'.' * (width - fill)}] {done}/{total} runs, {rate:.1f}/s")
    if done == total:
        stream.write("\n")
    stream.flush()


def sweep(devices, *, elastodyn=None, subdyn=None, dlcs=("1.2", "6.1"), seeds=range(2), duration=study.DURATION,
          scheduler=None, workers=None, chunk=10, progress=True):
    """Run every device over every DLC and seed; returns the per-run rows (no device included).

    devices: list of dicts with keys mu, beta, chi, nu, xi (see ``grid``); elastodyn, subdyn:
    the structure's files (None: the IEA 15 MW the package ships); scheduler: None for a local process pool of ``workers`` processes
    (default: the CPU count; 0 runs in this process), or a dask.distributed scheduler address
    ("tcp://host:8786") or Client; progress: a bar on stderr.
    """
    if isinstance(devices, (str, bytes, Mapping)) or not isinstance(devices, Iterable):
        raise StcError(f"devices: expected a list of dicts with keys {', '.join(KEYS)} (see grid), "
                       f"got {type(devices).__name__}", field="devices")
    devices = list(devices)
    for d in devices:
        if not isinstance(d, Mapping):
            raise StcError(f"devices: expected dicts with keys {', '.join(KEYS)}, got {shown(d)}",
                           field="devices")
    devices = [dict(d) for d in devices]
    for d in devices:
        bad = set(d) - set(KEYS)
        if bad or "mu" not in d or "nu" not in d or "xi" not in d:
            raise StcError(f"device {d}: expected keys mu, nu, xi and optionally beta, chi", field="devices")
    files = (os.path.abspath(elastodyn), None if subdyn is None else os.path.abspath(subdyn), float(duration))
    chunks = [[None]] + [devices[i:i + chunk] for i in range(0, len(devices), chunk)]
    tasks = [(files, str(dl), int(sd), c) for dl in dlcs for sd in seeds for c in chunks]
    total = sum(len(t[3]) for t in tasks)
    start, done, rows = time.perf_counter(), 0, []

    def collect(result):
        nonlocal done
        rows.extend(result)
        done += len(result)
        if progress:
            _bar(done, total, start, sys.stderr)

    if scheduler is not None:
        _dask(tasks, scheduler, collect)
    elif workers == 0:
        for t in tasks:
            collect(_task(t))
    else:
        _pool(tasks, workers, collect)
    return rows


# one BLAS thread per worker: a run's matrix products are small, and BLAS threads in every
# process oversubscribe the CPUs (twice the CPU time per run measured with two per process)
_ONE_THREAD = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def _pool(tasks, workers, collect):
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed
    saved = {k: os.environ.get(k) for k in _ONE_THREAD}
    os.environ.update(_ONE_THREAD)          # read by the workers' numpy when they start (spawn)
    try:
        with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            for fut in as_completed([pool.submit(_task, t) for t in tasks]):
                collect(fut.result())
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _dask(tasks, scheduler, collect):
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise StcError("a Dask scheduler needs dask.distributed: pip install 'stc_tmdi[dask]'",
                       field="scheduler") from None
    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    try:
        for fut in as_completed(client.map(_task, tasks, pure=False)):
            collect(fut.result())
    finally:
        if client is not scheduler:
            client.close()


def summary(rows):
    """Per (device, DLC) means over seeds with the reductions against no device (study.summarise),
    the device ratios kept."""
    out = study.summarise(rows)
    ratios = {r["device"]: {k: r[k] for k in KEYS if k in r} for r in rows}
    return [{**r, **ratios.get(r["device"], {})} for r in out]


def write_table(rows, path):
    """Rows to a CSV (.csv) or Parquet (.parquet, needs pandas and pyarrow) file."""
    rows = [{k: v for k, v in r.items() if k != "series"} for r in rows]
    cols = list(dict.fromkeys(k for r in rows for k in r))
    if str(path).lower().endswith(".parquet"):
        try:
            import pandas
            pandas.DataFrame(rows, columns=cols).to_parquet(path)
        except ImportError as exc:
            raise StcError(f"Parquet needs pandas and pyarrow ({exc}); write a .csv instead",
                           field="output") from None
        return path
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    return path
