"""It installs and works from anywhere: sdist -> wheel (built from the sdist) -> a fresh venv,
then, from an empty folder each, the command, the Python API, a C program through pkg-config and
the Fortran test program through the installed shim sources, against the installed files only.

Slow (one build and one pip install of numpy, scipy, matplotlib for the module: about 35 s alone)
and needs pip access to an index; marked ``packaging`` (``-m "not packaging"`` leaves it out, but
``make test`` and CI run it).
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import zipfile

import pytest

pytestmark = pytest.mark.packaging

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# build artefacts of a checkout, never part of the source
_NOT_SOURCE = {".git", "build", "dist", "__pycache__", ".pytest_cache", ".hypothesis", "verify_out"}


def _ignore(folder, names):
    skip = {n for n in names if n in _NOT_SOURCE or n.endswith((".so", ".o", ".egg-info"))}
    if os.path.abspath(folder) == os.path.join(ROOT, "stc_tmdi"):
        skip |= {"lib", "_core.c"} & set(names)
    return skip


def sh(cmd, cwd, env=None, timeout=900):
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"{cmd} exited {r.returncode}:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return r.stdout


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    """(bin folder of a fresh venv with the wheel installed, sdist path, wheel path)."""
    base = tmp_path_factory.mktemp("packaging")
    src, dist, env_dir = base / "src", base / "dist", base / "venv"
    shutil.copytree(ROOT, src, ignore=_ignore)
    # python -m build without --sdist/--wheel builds the sdist, then the wheel from the unpacked sdist
    sh([sys.executable, "-m", "build", "--outdir", str(dist), str(src)], cwd=base)
    (sdist,), (wheel,) = dist.glob("*.tar.gz"), dist.glob("*.whl")
    sh([sys.executable, "-m", "venv", str(env_dir)], cwd=base)   # plain: the checkout is not visible
    bin_dir = env_dir / "bin"
    sh([str(bin_dir / "pip"), "install", "-q", str(wheel)], cwd=base)
    return bin_dir, sdist, wheel


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PKG_CONFIG_PATH")}
    env.update(extra)
    return env


def installed(venv, *args, cwd):
    return sh([str(venv[0] / args[0]), *args[1:]], cwd=cwd, env=clean_env())


def checkout_files(*folder):
    return sorted(os.listdir(os.path.join(ROOT, *folder)))


def test_sdist_carries_the_sources_and_the_wheel_the_files_callers_need(venv):
    _, sdist, wheel = venv
    with tarfile.open(sdist) as tf:
        in_sdist = {n.split("/", 1)[1] for n in tf.getnames() if "/" in n}
    for folder in (("csrc", "include"), ("csrc", "src"), ("csrc", "fortran"), ("inputs",), ("docs",)):
        for name in checkout_files(*folder):
            assert "/".join(folder + (name,)) in in_sdist
    with zipfile.ZipFile(wheel) as zf:
        in_wheel = set(zf.namelist())
    expected = ([f"stc_tmdi/include/{n}" for n in checkout_files("csrc", "include")]
                + [f"stc_tmdi/fortran/{n}" for n in checkout_files("csrc", "fortran")]
                + [f"stc_tmdi/data/inputs/{n}" for n in checkout_files("inputs")]
                + ["stc_tmdi/lib/libstc_tmdi.so", "stc_tmdi/lib/pkgconfig/stc_tmdi.pc",
                   "stc_tmdi/analysis/tmdi_reference.m", "stc_tmdi/data/iea15mw.json"])
    assert sorted(set(expected) - in_wheel) == []


def test_shared_library_exports_exactly_the_header_api(venv, tmp_path):
    lib = installed(venv, "stc-tmdi", "config", "--library", cwd=tmp_path).strip()
    out = sh(["nm", "-D", "--defined-only", lib], cwd=tmp_path)
    exported = {line.split()[-1] for line in out.splitlines() if line.strip()}
    with open(os.path.join(ROOT, "csrc", "include", "stc_tmdi.h")) as fh:
        declared = set(re.findall(r"^STC_API\b[^(]*?\b(StC_\w+)\s*\(", fh.read(), re.M))
    assert len(declared) >= 10 and exported == declared


def test_verify_runs_from_an_empty_folder(venv, tmp_path):
    out = installed(venv, "stc-tmdi", "verify", "--case", "tower", "--duration", "10", "--out", "v",
                    cwd=tmp_path)
    assert len(re.findall(r"^pass ", out, re.M)) == 3 and "FAIL" not in out
    assert (tmp_path / "v" / "verify_errors.csv").is_file()


def test_examples_copy_out_and_run_from_an_empty_folder(venv, tmp_path):
    installed(venv, "stc-tmdi", "examples", "ex", cwd=tmp_path)
    assert sorted(os.listdir(tmp_path / "ex")) == checkout_files("inputs")
    for name in checkout_files("inputs"):
        with open(tmp_path / "ex" / name, "rb") as a, open(os.path.join(ROOT, "inputs", name), "rb") as b:
            assert a.read() == b.read(), name
    installed(venv, "stc-tmdi", "run", "ex/TMDI-Twr-FA-SS.dat", "--motion", "ex/Twr-DLC16-motion.out",
              "-o", "tower_run", "--format", "out", "-q", cwd=tmp_path)
    with open(tmp_path / "ex" / "Twr-DLC16-motion.out") as fh:   # rows of numbers, after a header
        motion_rows = sum(1 for line in fh if re.match(r"\s*-?\d", line))
    with open(tmp_path / "tower_run.out") as fh:
        lines = fh.read().splitlines()
    head = next(i for i, line in enumerate(lines) if line.split()[:1] == ["Time"])
    assert "TStC1_XFIn" in lines[head].split()
    assert len([line for line in lines[head + 2:] if line.strip()]) == motion_rows
    assert (tmp_path / "tower_run.sum").is_file()


def test_study_runs_the_shipped_iea15_from_an_empty_folder(venv, tmp_path):
    # no --elastodyn: the wheel's IEA 15 MW files; DLC 1.2 on the identified OpenFAST loads,
    # DLC 6.1 on the Appendix B loads where the data has no OpenFAST run of it
    out = installed(venv, "stc-tmdi", "study", "--dlc", "6.1", "--devices", "tmd", "--seeds", "1",
                    "--duration", "200", "--loads", "appendix-b", cwd=tmp_path)
    assert "structure: FE stick of the IEA 15 MW monopile shipped" in out and "6.1  tmd" in out
    out = installed(venv, "stc-tmdi", "study", "--dlc", "1.2", "--devices", "tmd", cwd=tmp_path)
    assert "first-mode loads identified from OpenFAST" in out and "accuracy against OpenFAST (" in out


API_SNIPPET = """
import json, os, numpy as np, stc_tmdi as st
m, b, k, c = 322.2, 322.2e3, 399.04e3, 42.225e3
model = st.Model(dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=m, StC_X_K=k, StC_X_C=c, StC_X_b=b,
                      StC_T_Z=-28.9), n_points=1, gravity=(0, 0, -9.80665))
u = st.Inputs(n_points=1)
u.acc_p = [[0.5, 0, 0]]
u.acc_t = [[0.3, 0, 0]]
dxdt = model.deriv(np.array([[0.1, 0.2, 0, 0, 0, 0]]), u)
print(json.dumps(dict(file=st.__file__, xdd=float(dxdt[0, 1]), include=st.get_include(),
                      library=st.get_library(), fortran=st.get_fortran_sources(), data=st.data_dir())))
"""


def test_python_api_from_an_empty_folder_is_the_installed_package(venv, tmp_path):
    got = json.loads(installed(venv, "python", "-c", API_SNIPPET, cwd=tmp_path))
    site = str(venv[0].parent)
    assert all(str(p).startswith(site) for p in (got["file"], got["include"], got["library"], got["data"]))
    m, b, k, c = 322.2, 322.2e3, 399.04e3, 42.225e3
    expected = (-k * 0.1 - c * 0.2 - m * 0.5 - b * (0.5 - 0.3)) / (m + b)     # Eq. 7, no rotation
    assert got["xdd"] == pytest.approx(expected, rel=1e-12)
    assert os.path.isfile(os.path.join(got["include"], "stc_tmdi.h"))
    assert sorted(os.path.basename(p) for p in got["fortran"]) == checkout_files("csrc", "fortran")


C_PROGRAM = r"""
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "stc_tmdi.h"

int main(void)
{
    StC_InputFile in;
    StC_InitInputType init;
    StC_ParameterType p;
    StC_ContinuousStateType x[1], dx[1];
    StC_OtherStateType other[1];
    StC_MiscVarType m[1];
    StC_InitOutputType io;
    StC_InputType u[1];
    char msg[STC_MSG_LEN];
    memset(&in, 0, sizeof in);
    in.StC_DOF_MODE = STC_DOF_MODE_INDEPT;
    in.StC_X_DOF = 1;
    in.StC_X_M = 322.2;
    in.StC_X_K = 399.04e3;
    in.StC_X_C = 42.225e3;
    strcpy(in.StC_Z_PreLdC, "none");
    memset(&init, 0, sizeof init);
    init.NumMeshPts = 1;
    init.Gravity[2] = -9.80665;
    for (int j = 0; j < 3; ++j) init.InitRefOrient[0][j][j] = 1.0;
    if (StC_Init(&in, &init, &p, x, other, &io, msg) != STC_OK) { printf("init: %s\n", msg); return 1; }
    memset(u, 0, sizeof u);
    for (int j = 0; j < 3; ++j) u[0].P.Orientation[j][j] = u[0].T.Orientation[j][j] = 1.0;
    u[0].P.TranslationAcc[0] = 0.5;
    x[0].StC_x[0] = 0.1;
    x[0].StC_x[1] = 0.2;
    if (StC_CalcContStateDeriv(0.0, u, &p, x, m, dx, msg) != STC_OK) { printf("deriv: %s\n", msg); return 1; }
    printf("%s %d %.17g\n", StC_Version(), io.NumNodes, dx[0].StC_x[1]);
    return 0;
}
"""


@pytest.mark.skipif(shutil.which("pkg-config") is None, reason="pkg-config is not installed (CI installs it)")
def test_c_program_builds_and_runs_through_pkg_config(venv, tmp_path):
    pcdir = installed(venv, "stc-tmdi", "config", "--pkgconfig-dir", cwd=tmp_path).strip()
    flags = sh(["pkg-config", "--cflags", "--libs", "stc_tmdi"], cwd=tmp_path,
               env=clean_env(PKG_CONFIG_PATH=pcdir)).split()
    (tmp_path / "prog.c").write_text(C_PROGRAM)
    sh([os.environ.get("CC", "cc"), "-std=c11", "prog.c", *flags, "-o", "prog"], cwd=tmp_path)
    version, nodes, xdd = sh(["./prog"], cwd=tmp_path, env=clean_env()).split()   # no LD_LIBRARY_PATH
    from stc_tmdi._version import __version__   # the checkout's, generated from the registry
    assert version == __version__ and nodes == "1"                       # a TMD has node P only
    m, k, c = 322.2, 399.04e3, 42.225e3
    assert float(xdd) == pytest.approx((-k * 0.1 - c * 0.2 - m * 0.5) / m, rel=1e-12)   # Eq. 7, b = 0


@pytest.mark.skipif(shutil.which("gfortran") is None, reason="gfortran is not installed (CI installs it)")
def test_fortran_test_program_builds_against_the_installed_shim(venv, tmp_path):
    sources = installed(venv, "stc-tmdi", "config", "--fortran-sources", cwd=tmp_path).split()
    libdir = installed(venv, "stc-tmdi", "config", "--libdir", cwd=tmp_path).strip()
    objects = []
    for k, path in enumerate(sources):         # in the order given: modules before their users
        objects.append(f"shim{k}.o")
        sh(["gfortran", "-c", path, "-o", objects[-1]], cwd=tmp_path)
    sh(["gfortran", os.path.join(ROOT, "tests", "c", "test_fortran.f90"), *objects, f"-L{libdir}",
        "-lstc_tmdi", f"-Wl,-rpath,{libdir}", "-o", "test_fortran"], cwd=tmp_path)
    assert " 0 failed" in sh(["./test_fortran"], cwd=tmp_path, env=clean_env())
