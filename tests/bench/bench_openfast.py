"""Benchmark (make bench): our C core beside OpenFAST's own StC, per RK4 UpdateStates step and per
CalcOutput call, one mesh point, a three-axis TMD (OpenFAST has no inerter; our TMDI is shown
too), the same moving inputs (tests/c/bench_core.c and tests/c/bench_openfast_stc.f90).

OpenFAST's StC is built here from the OpenFAST tarball (STC_OPENFAST_TARBALL, default
../shared/vendor/openfast-2895884.tar.gz): ServoDyn and the NWTC library only (cmake, make
servodynlib: about a minute, once), in STC_OPENFAST_ROOT (default build/openfast: the source
in openfast-<commit>/, the build in of/); nothing of it is copied into the project.  Without the
tarball, gfortran, cmake or BLAS/LAPACK the benchmark says so and records why.

The two programs run in turn, three times, and each figure is the best of its runs (the cores are
shared).  Figures in build/bench/openfast.json; nothing here asserts a time.
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import tarfile

from bench_record import QUICK, ROOT, record

TARBALL = os.environ.get("STC_OPENFAST_TARBALL",
                         os.path.join(ROOT, "..", "shared", "vendor", "openfast-2895884.tar.gz"))
OF_ROOT = os.environ.get("STC_OPENFAST_ROOT", os.path.join(ROOT, "build", "openfast"))
PROGRAM = os.path.join(ROOT, "tests", "c", "bench_openfast_stc.f90")
CORE = os.path.join(ROOT, "build", "c", "bench_core")
LIBDIRS = ["/usr/lib/x86_64-linux-gnu", "/usr/lib64", "/usr/lib", "/usr/local/lib"]
# bench_core.c's tmd3(): Table 2's TMD on three axes
TMD3 = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_Z_DOF=True,
            **{f"StC_{a}_{k}": v for a in "XYZ" for k, v in
               (("M", 20000.0), ("K", 25600.0), ("C", 2500.0), ("PSP", 10.0), ("NSP", -10.0))})


def find_lib(name):
    """A BLAS or LAPACK shared library (the runtime .so.3 does: no -dev package needed)."""
    for d in LIBDIRS:
        hits = sorted(glob.glob(os.path.join(d, f"lib{name}.so*")))
        if hits:
            return hits[0]
    return None


def missing():
    """Why OpenFAST's StC cannot be built here, or None."""
    if not os.path.isfile(TARBALL):
        return f"no OpenFAST tarball at {os.path.normpath(TARBALL)} (set STC_OPENFAST_TARBALL)"
    for tool in ("gfortran", "cmake", "make"):
        if not shutil.which(tool):
            return f"{tool} not found"
    for lib in ("blas", "lapack"):
        if not find_lib(lib):
            return f"no {lib} library (OpenFAST's NWTC library links LAPACK)"
    return None


def build():
    """OpenFAST's servodynlib (once) and the benchmark program linked to it; returns its path."""
    with tarfile.open(TARBALL) as tar:
        top = tar.getnames()[0].split("/")[0]
        src = os.path.join(OF_ROOT, top)
        if not os.path.isdir(src):
            print(f"  extracting {os.path.basename(TARBALL)} into {OF_ROOT}", flush=True)
            os.makedirs(OF_ROOT, exist_ok=True)
            tar.extractall(OF_ROOT)
    tree = os.path.join(OF_ROOT, "of")
    lib = os.path.join(tree, "modules", "servodyn", "libservodynlib.a")
    nwtc = os.path.join(tree, "modules", "nwtc-library", "libnwtclibs.a")
    blas, lapack = find_lib("blas"), find_lib("lapack")
    if not os.path.isfile(lib):
        print("  building OpenFAST's ServoDyn (cmake, make servodynlib: about a minute)", flush=True)
        os.makedirs(tree, exist_ok=True)
        _run(["cmake", "-DCMAKE_BUILD_TYPE=Release", f"-DBLAS_LIBRARIES={blas}",
              f"-DLAPACK_LIBRARIES={lapack}", src], tree, "cmake.log")
        _run(["make", f"-j{os.cpu_count() or 2}", "servodynlib"], tree, "make.log")
    exe = os.path.join(tree, "bench_openfast_stc")
    if not os.path.isfile(exe) or os.path.getmtime(exe) < os.path.getmtime(PROGRAM):
        _run(["gfortran", "-O3", "-I", os.path.join(tree, "ftnmods"), "-J", tree, PROGRAM, lib, nwtc,
              lapack, blas, "-o", exe], tree, "program.log")
    return exe, tree


def _run(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as fh:
        if subprocess.run(cmd, cwd=cwd, stdout=fh, stderr=subprocess.STDOUT).returncode:
            raise SystemExit(f"bench_openfast: {' '.join(cmd[:2])} failed; see {os.path.join(cwd, log)}")


def figures(text):
    """The "name value" lines a program prints."""
    return {k: float(v) for k, v in re.findall(r"^(\w+)\s+([-+0-9.eE]+)\s*$", text, re.M)}


def main():
    import stc_tmdi as st
    reason = missing()
    if reason:
        print(f"OpenFAST StC benchmark skipped: {reason}")
        record("openfast", {"skipped": reason})
        return 0
    if not os.path.isfile(CORE):
        raise SystemExit(f"bench_openfast: {CORE} not built (make bench builds it first)")
    exe, tree = build()
    deck = os.path.join(tree, "bench_tmd3.dat")
    st.write_deck(st.new_deck(**TMD3), deck)
    n_of, n_ours, rounds = (2000, 20000, 1) if QUICK else (100000, 2000000, 3)
    of, ours = {}, {}
    for _ in range(rounds):  # in turn: a busy spell of the machine hits both
        out = subprocess.run([exe, deck, str(n_of), "3"], cwd=tree, capture_output=True, text=True,
                             check=True).stdout
        for k, v in figures(out).items():
            of[k] = min(of.get(k, v), v)
        out = subprocess.run([CORE, os.devnull, "--per-step"] + (["--quick"] if QUICK else []),
                             capture_output=True, text=True, check=True).stdout
        for k, v in figures(out).items():
            ours[k] = min(ours.get(k, v), v)
    ratio_step, ratio_out = of["step_ns"] / ours["tmd_step_ns"], of["output_ns"] / ours["tmd_output_ns"]
    print("OpenFAST's StC (built from the tarball, gfortran -O3) beside ours (cc -O3), one mesh "
          f"point, best of {rounds} runs in turn:")
    print(f"  RK4 UpdateStates, TMD 3 axes: OpenFAST {of['step_ns']:8.1f} ns   ours "
          f"{ours['tmd_step_ns']:6.1f} ns   {ratio_step:5.1f}x   (target >= 40x); our TMDI "
          f"{ours['tmdi_step_ns']:.1f} ns")
    print(f"  CalcOutput,       TMD 3 axes: OpenFAST {of['output_ns']:8.1f} ns   ours "
          f"{ours['tmd_output_ns']:6.1f} ns   {ratio_out:5.1f}x;              our TMDI "
          f"{ours['tmdi_output_ns']:.1f} ns")
    record("openfast", {"openfast_step_ns": of["step_ns"], "openfast_output_ns": of["output_ns"],
                        "ours_tmd_step_ns": ours["tmd_step_ns"], "ours_tmd_output_ns": ours["tmd_output_ns"],
                        "ours_tmdi_step_ns": ours["tmdi_step_ns"],
                        "ours_tmdi_output_ns": ours["tmdi_output_ns"], "ratio_step": ratio_step,
                        "ratio_output": ratio_out, "rounds": rounds})
    return 0


if __name__ == "__main__":
    sys.exit(main())
