"""Running the OpenFAST campaign: the model, the wind fields, the cases; resumable, in parallel.

The work folder (outside any checkout; ``--work``) holds

    bin/openfast, bin/turbsim, bin/versions.json   the executables the campaign runs, pinned by
                                                   copy at setup (their sha256 recorded)
    model/                                         iea15_model.build_model
    wind/DLC<d>_seed<s>.inp|.bts|.done             TurbSim's input, field, and its completion mark
    cases/DLC<d>/<device>/seed<s>/                 cases.build_case, plus the run's openfast.log,
                                                   IEA15.outb and metrics.json (or failed.json)

A wind field or case is finished only when its mark (``.done``, ``metrics.json``) exists (and, for
a case, its case.json is what ``cases.case_meta`` gives now: a case of an older builder is redone); the
marks are written last and atomically (rename), so an interrupted run leaves none and is redone
from scratch, never read half-written.  A failed case records OpenFAST's last message in
``failed.json`` and the others go on.
"""
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time

from ..errors import StcError
from . import cases as cs
from . import iea15_model, results, turbsim
from .dlcs import DLCS, seeds

LOG_TAIL = 1500          # characters of OpenFAST's log kept in failed.json


def atomic_json(path, obj):
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(obj, fh, indent=1)
    os.replace(tmp, path)


def _sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def setup(work, *, openfast, turbsim_exe, wheel=None):
    """Pin the executables into work/bin and build work/model; returns work/bin/versions.json's dict."""
    for exe, what in ((openfast, "openfast"), (turbsim_exe, "turbsim")):
        if not exe or not os.path.isfile(exe) or not os.access(exe, os.X_OK):
            raise StcError(f"{what} executable {exe!r} not found: build it with `make iea15` "
                           f"(or pass --{what})", field=what)
    os.makedirs(os.path.join(work, "bin"), exist_ok=True)
    versions = {}
    for exe, name in ((openfast, "openfast"), (turbsim_exe, "turbsim")):
        dest = os.path.join(work, "bin", name)
        if os.path.abspath(exe) != os.path.abspath(dest):
            shutil.copy2(exe, dest + ".tmp")
            os.replace(dest + ".tmp", dest)
        versions[name] = {"from": os.path.abspath(exe), "sha256": _sha256(dest)}
    atomic_json(os.path.join(work, "bin", "versions.json"), versions)
    iea15_model.build_model(work, wheel=wheel)
    return versions


def _exe(work, name):
    path = os.path.join(work, "bin", name)
    if not os.path.isfile(path):
        raise StcError(f"{path} does not exist: run `stc-tmdi openfast-study setup --work {work}` first",
                       field="work")
    return path


def wind_task(work, dlc, seed, *, analysis_time=turbsim.ANALYSIS_TIME):
    """TurbSim's field of (dlc, seed), unless already done; returns its wall time (s, 0 if done).
    ``analysis_time`` (s): shorter fields for smoke tests."""
    root = cs.wind_path(work, dlc, seed)
    if os.path.isfile(root + ".done"):
        return 0.0
    os.makedirs(os.path.dirname(root), exist_ok=True)
    for ext in (".bts", ".sum", ".done"):
        if os.path.exists(root + ext):
            os.remove(root + ext)
    with open(root + ".inp", "w") as fh:
        fh.write(turbsim.input_file(DLCS[dlc], seeds(dlc, seed)[0], analysis_time=analysis_time))
    t0 = time.perf_counter()
    res = subprocess.run([_exe(work, "turbsim"), os.path.basename(root) + ".inp"], cwd=os.path.dirname(root),
                         capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if res.returncode != 0 or not os.path.isfile(root + ".bts"):
        raise StcError(f"TurbSim failed on {root}.inp: {(res.stdout + res.stderr).strip()[-LOG_TAIL:]}")
    atomic_json(root + ".done", {"wall_s": wall, "seed": seeds(dlc, seed)[0]})
    return wall


def _run_openfast(work, folder):
    """Run ``openfast IEA15.fst`` in ``folder`` (its log in openfast.log): (returncode, wall time
    in s, the log's tail)."""
    t0 = time.perf_counter()
    # gfortran buffers a redirected stdout: unbuffered, openfast.log shows the run's progress as it goes
    env = dict(os.environ, GFORTRAN_UNBUFFERED_PRECONNECTED="y")
    with open(os.path.join(folder, "openfast.log"), "w") as log:
        rc = subprocess.run([_exe(work, "openfast"), "IEA15.fst"], cwd=folder, stdout=log,
                            stderr=subprocess.STDOUT, env=env).returncode
    wall = time.perf_counter() - t0
    with open(os.path.join(folder, "openfast.log"), errors="replace") as fh:
        tail = fh.read()[-LOG_TAIL:]
    if rc == 0 and not os.path.isfile(os.path.join(folder, "IEA15.outb")):
        rc = -1
    return rc, wall, tail.strip()


def _finished(folder, mark, meta):
    """Whether ``folder`` holds a finished run of the case ``meta`` describes: its mark exists and
    its case.json is ``meta`` (a case built by an older builder is not finished)."""
    return os.path.isfile(os.path.join(folder, mark)) and cs.read_meta(folder) == meta


def case_finished(work, dlc, device, seed):
    """Whether case (dlc, device, seed) of the work folder has finished."""
    folder = os.path.join(work, "cases", cs.case_name(dlc, device, seed))
    return _finished(folder, "metrics.json", cs.case_meta(dlc, device, seed))


def case_task(work, dlc, device, seed):
    """Build and run one case unless it has finished; returns its result dict
    (``results.metrics`` plus wall time) or {"failed": message}."""
    folder = os.path.join(work, "cases", cs.case_name(dlc, device, seed))
    done = os.path.join(folder, "metrics.json")
    if _finished(folder, "metrics.json", cs.case_meta(dlc, device, seed)):
        with open(done) as fh:
            return json.load(fh)
    folder = cs.build_case(work, dlc, device, seed)
    rc, wall, tail = _run_openfast(work, folder)
    if rc != 0:
        fail = {"dlc": dlc, "device": device, "seed": seed, "returncode": rc, "failed": tail}
        atomic_json(os.path.join(folder, "failed.json"), fail)
        return fail
    row = results.metrics(os.path.join(folder, "IEA15.outb"), dlc=dlc, device=device, seed=seed)
    row["wall_s"] = wall
    atomic_json(done, row)
    return row


def decay_task(work, dlc):
    """Build and run DLC ``dlc``'s free-decay case unless it has finished; returns the path of its
    IEA15.outb (its mark is done.json, written last)."""
    folder = os.path.join(work, "cases", cs.decay_name(dlc))
    if not _finished(folder, "done.json", cs.decay_meta(dlc)):
        folder = cs.build_decay_case(work, dlc)
        rc, wall, tail = _run_openfast(work, folder)
        if rc != 0:
            raise StcError(f"the free-decay case of DLC {dlc} in {folder} failed (rc {rc}): {tail[-400:]}")
        atomic_json(os.path.join(folder, "done.json"), {"dlc": dlc, "wall_s": wall})
    return os.path.join(folder, "IEA15.outb")


def _eta(done, walls, total, start, slots, stream, label):
    """The progress line: ``done`` of ``total`` finished; the ETA from the wall times ``walls`` (s)
    of the cases run so far, ``slots`` at a time.  (Elapsed time over cases finished would count the
    first case's whole wall time against it alone while the other slots were busy too.)"""
    elapsed = time.perf_counter() - start
    left = (total - done) * (sum(walls) / len(walls)) / slots if walls else float("nan")
    eta = "?" if left != left else f"{int(left // 3600)}h{int(left % 3600 // 60):02d}m"
    stream.write(f"\r{label} {done}/{total}, {elapsed / 60:.0f} min so far, ETA {eta}   ")
    if done == total:
        stream.write("\n")
    stream.flush()


def run(work, plan, *, workers=2, scheduler=None, progress=True, on_result=None):
    """Run the wind fields and cases of ``plan`` ((dlc, device, seed) triples) that are not done;
    returns the result of every case of the plan.  workers: local processes; scheduler: a
    dask.distributed address or Client instead (the work folder must be on a file system every
    worker sees).  on_result(result) is called as each case finishes (e.g. to commit rows)."""
    client, pool, slots = _executor(workers, scheduler)
    from concurrent.futures import FIRST_COMPLETED, wait
    # no more tasks submitted than there are slots, a ready case before the next wind field: the
    # first cases start as soon as their field is there, in the plan's order
    winds = list(dict.fromkeys((d, s) for d, _, s in plan))
    ready, pending = [], {}
    out, start, n_done = {}, time.perf_counter(), 0
    # the ETA's rate counts only the cases run now, not those a resumed campaign finds finished
    before = {k for k in plan if case_finished(work, *k)}
    walls = []

    def fill():
        while len(pending) < slots and (ready or winds):
            if ready:
                key = ready.pop(0)
                pending[pool.submit(case_task, work, *key)] = ("case", *key)
            else:
                d, s = winds.pop(0)
                pending[pool.submit(wind_task, work, d, s)] = ("wind", d, s)

    try:
        fill()
        while pending:
            finished, _ = wait(list(pending), return_when=FIRST_COMPLETED)
            for fut in finished:
                kind, *key = pending.pop(fut)
                if kind == "wind":
                    mine = [k for k in plan if (k[0], k[2]) == tuple(key)]
                    failed = _wind_failure(fut)
                    if failed is not None:           # its cases fail
                        for dd, dev, ss in mine:
                            out[(dd, dev, ss)] = {"dlc": dd, "device": dev, "seed": ss, "failed": failed}
                            n_done += 1
                        continue
                    ready.extend(mine)
                else:
                    res = _case_result(fut, key)
                    out[tuple(key)] = res
                    n_done += 1
                    if tuple(key) not in before and "failed" not in res:
                        walls.append(res["wall_s"])
                    if on_result:
                        on_result(res)
                if progress:
                    _eta(n_done, walls, len(plan), start, slots, sys.stderr, "cases")
            fill()
    finally:
        pool.shutdown(wait=True)
        if client is not None and client is not scheduler:
            client.close()
    return [out[k] for k in plan if k in out]


def _executor(workers, scheduler):
    """(client or None, executor, slots): the Dask cluster of ``scheduler`` (an address or a
    Client), else a local pool of ``workers`` threads, each waiting on its own subprocess."""
    if scheduler is not None:
        try:
            from distributed import Client
        except ImportError:
            raise StcError("a Dask scheduler needs dask.distributed: pip install 'stc_tmdi[dask]'",
                           field="scheduler") from None
        client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
        pool = client.get_executor(pure=False)
        slots = max(1, sum(client.nthreads().values()))
    else:
        from concurrent.futures import ThreadPoolExecutor   # each task waits on its own subprocess
        slots = max(1, int(workers))
        client, pool = None, ThreadPoolExecutor(max_workers=slots)
    return client, pool, slots


def _wind_failure(fut):
    """The message of a wind task's failure (TurbSim's, or a full disk), None when it succeeded."""
    try:
        fut.result()
    except Exception as exc:
        return str(exc)
    return None


def _case_result(fut, key):
    """A case task's result, or the row that reports its failure (a bug or a full disk), so that
    the other cases go on."""
    try:
        return fut.result()
    except Exception as exc:
        d, dev, s = key
        return {"dlc": d, "device": dev, "seed": s, "failed": f"{type(exc).__name__}: {exc}"}


def collect(work, plan):
    """The results of the plan's cases that have finished (``case_finished``), without running any."""
    rows = []
    for d, dev, s in plan:
        path = os.path.join(work, "cases", cs.case_name(d, dev, s), "metrics.json")
        if case_finished(work, d, dev, s):
            with open(path) as fh:
                rows.append(json.load(fh))
    return rows
