"""The benchmark programs of `make bench` run and record their figures (JSON under the bench
folder), in their quick mode (STC_BENCH_QUICK=1: small sizes, the same code paths).  Not timed:
nothing here looks at how fast anything is, only that each figure is a positive number."""
import json
import os
import subprocess
import sys
import sysconfig

import pytest

from tests.bench.bench_record import ROOT

TESTS = os.path.join(ROOT, "tests")
BENCH = os.path.join(TESTS, "bench")
PY_BENCHES = {"bench_simulate.py": ("rk4_s", "abm4_s", "numpy_loop_s", "speedup_vs_numpy"),
              "bench_run.py": ("run_s", "simulate_s"),
              "bench_threads.py": ("serial_s", "threaded_s", "speedup"),
              "bench_batch.py": ("batch_s", "separate_s", "alone_s", "batch_ns_per_device_step",
                                 "speedup_vs_separate"),
              "bench_sweep.py": ("pool_s", "in_process_s", "one_by_one_s"),
              "bench_study.py": ("appendix_b_s", "openfast_loads_s", "openfast_run_s", "ratio_to_target")}


def env(tmp_path, **extra):
    e = dict(os.environ, STC_BENCH_QUICK="1", STC_BENCH_DIR=str(tmp_path), **extra)
    e["PYTHONPATH"] = os.pathsep.join([ROOT, BENCH] + [p for p in [e.get("PYTHONPATH")] if p])
    return e


def positive(doc, keys):
    for k in keys:
        assert isinstance(doc[k], (int, float)) and doc[k] > 0, (k, doc[k])


def test_bench_core_runs_and_records(tmp_path):
    exe = tmp_path / "bench_core"
    src = [os.path.join(ROOT, "csrc", "src", f) for f in sorted(os.listdir(os.path.join(ROOT, "csrc", "src")))
           if f.endswith(".c")]
    cc = os.environ.get("CC") or sysconfig.get_config_var("CC").split()[0] or "cc"
    subprocess.run([cc, "-O2", "-std=c11", "-pthread", "-I", os.path.join(ROOT, "csrc", "include"), "-I",
                    os.path.join(ROOT, "csrc", "src"), os.path.join(TESTS, "c", "bench_core.c"), *src,
                    "-lm", "-o", str(exe)], check=True)
    out = subprocess.run([str(exe), str(tmp_path / "core.json"), "--quick"], capture_output=True,
                         text=True, check=True).stdout
    doc = json.loads((tmp_path / "core.json").read_text())
    assert doc["quick"] is True
    for kind in ("tmd", "tmdi"):
        positive(doc[kind], ("step_ns", "output_ns", "simulate_s"))
        assert f"{kind}_step_ns {doc[kind]['step_ns']:.3f}" in out
    out = subprocess.run([str(exe), os.devnull, "--quick", "--per-step"], capture_output=True, text=True,
                         check=True).stdout
    assert "tmd_step_ns" in out and "simulate" not in out


@pytest.mark.parametrize("script", sorted(PY_BENCHES))
def test_python_benchmarks_run_and_record(tmp_path, script):
    subprocess.run([sys.executable, os.path.join(BENCH, script)], env=env(tmp_path), check=True,
                   capture_output=True, text=True)
    name = script.removeprefix("bench_").removesuffix(".py")
    doc = json.loads((tmp_path / f"{name}.json").read_text())
    assert doc["benchmark"] == name and doc["quick"] is True
    positive(doc, PY_BENCHES[script])


def test_openfast_benchmark_records_its_figures_or_why_not(tmp_path):
    """With OpenFAST's StC built already (STC_OPENFAST_ROOT, default build/openfast) both codes are
    timed; else the benchmark says why it cannot build it (here: a tarball that is not there), as
    make bench does on a machine without the tarball or gfortran."""
    of_root = os.environ.get("STC_OPENFAST_ROOT", os.path.join(ROOT, "build", "openfast"))
    built = os.path.isfile(os.path.join(of_root, "of", "modules", "servodyn", "libservodynlib.a"))
    core = os.path.join(ROOT, "build", "c", "bench_core")
    script = os.path.join(BENCH, "bench_openfast.py")
    if built and os.path.isfile(core):
        out = subprocess.run([sys.executable, script], env=env(tmp_path, STC_OPENFAST_ROOT=of_root),
                             check=True, capture_output=True, text=True).stdout
        doc = json.loads((tmp_path / "openfast.json").read_text())
        positive(doc, ("openfast_step_ns", "openfast_output_ns", "ours_tmd_step_ns", "ratio_step"))
        assert "OpenFAST" in out
    missing = str(tmp_path / "no-such-openfast.tar.gz")
    out = subprocess.run([sys.executable, script], env=env(tmp_path, STC_OPENFAST_TARBALL=missing),
                         check=True, capture_output=True, text=True).stdout
    assert "OpenFAST StC benchmark skipped: no OpenFAST tarball" in out
    doc = json.loads((tmp_path / "openfast.json").read_text())
    assert "no-such-openfast" in doc["skipped"]
