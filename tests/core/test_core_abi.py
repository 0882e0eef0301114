"""The C ABI as a host sees it: the ABI check, status-and-message on every function, the exported
symbols, and Fortran names that do not clash with OpenFAST's StrucCtrl / StrucCtrl_Types."""
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi._core import ffi, lib
from stc_tmdi._registry import TYPES
from stc_tmdi.core import binding

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def read(*path):
    with open(os.path.join(ROOT, *path)) as fh:
        return fh.read()


def api_names():
    """The functions the header declares between its STC_API markers."""
    api = read("csrc", "include", "stc_tmdi.h").split("/* STC_API_BEGIN */")[1].split("/* STC_API_END */")[0]
    return set(re.findall(r"^STC_API [^(]*?\b(StC_\w+)\(", api, re.M))


def check_abi(major=lib.STC_VERSION_MAJOR, minor=lib.STC_VERSION_MINOR, sizes=None):
    sizes = [ffi.sizeof(f"StC_{t}") for t in TYPES] if sizes is None else sizes
    msg = ffi.new("char[]", lib.STC_MSG_LEN)
    status = lib.StC_CheckABI(major, minor, len(sizes), ffi.new("size_t[]", sizes), msg)
    return status, ffi.string(msg).decode()


def test_abi_check_passes_the_sizes_the_header_gives():
    assert lib.STC_N_TYPES == len(TYPES)
    assert check_abi() == (lib.STC_OK, "")


def test_abi_check_names_the_first_struct_that_differs():
    sizes = [ffi.sizeof(f"StC_{t}") for t in TYPES]
    k = list(TYPES).index("ParameterType")
    sizes[k] += 8
    status, msg = check_abi(sizes=sizes)
    assert status == lib.STC_FATAL
    assert f"StC_ParameterType is {sizes[k]} bytes in the caller, {sizes[k] - 8} in the library" in msg


@pytest.mark.parametrize("major, minor", [(lib.STC_VERSION_MAJOR + 1, lib.STC_VERSION_MINOR),
                                          (lib.STC_VERSION_MAJOR, lib.STC_VERSION_MINOR + 1)])
def test_abi_check_refuses_another_version_while_major_is_zero(major, minor):
    assert lib.STC_VERSION_MAJOR == 0  # every minor version is its own ABI until 1.0
    status, msg = check_abi(major, minor)
    assert status == lib.STC_FATAL and f"built for stc_tmdi {major}.{minor}" in msg


def test_abi_check_refuses_another_number_of_structs():
    status, msg = check_abi(sizes=[ffi.sizeof(f"StC_{t}") for t in TYPES][:-1])
    assert status == lib.STC_FATAL and f"knows {len(TYPES) - 1} structs" in msg


def test_binding_runs_the_abi_check_on_its_own_tables(monkeypatch):
    """A Python table that disagrees with the compiled core (regen without rebuild) fails the import."""
    real = binding.dtype

    def stale(tname):
        dt = real(tname)
        return np.dtype({"names": list(dt.names), "formats": [dt.fields[n][0] for n in dt.names],
                         "offsets": [dt.fields[n][1] for n in dt.names], "itemsize": dt.itemsize + 8}) \
            if tname == "OtherStateType" else dt

    monkeypatch.setattr(binding, "dtype", stale)
    with pytest.raises(ImportError, match="StC_OtherStateType is"):
        binding._check_abi()
    monkeypatch.setattr(binding, "dtype", real)
    binding._check_abi()


def test_num_kept_returns_a_status_and_the_count_through_its_argument():
    n_keep = ffi.new("int *", -1)
    msg = ffi.new("char[]", lib.STC_MSG_LEN)
    assert lib.StC_NumKept(2001, 2, 10, n_keep, msg) == lib.STC_OK and n_keep[0] == 1000 // 10 + 1
    assert lib.StC_NumKept(2000, 2, 1, n_keep, msg) == lib.STC_SEVERE and n_keep[0] == 0
    assert "odd" in ffi.string(msg).decode()
    assert lib.StC_NumKept(11, 1, 0, n_keep, msg) == lib.STC_SEVERE and "every = 0" in ffi.string(msg).decode()
    assert lib.StC_NumKept(11, 1, 1, ffi.NULL, msg) == lib.STC_FATAL
    with pytest.raises(st.StcError, match="every = 0"):
        st.Model(dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_X_M=1.0, StC_X_K=1.0)).simulate(
            np.arange(3.0), st.Inputs(1, n_times=3), every=0)


def test_series_sample_returns_a_status_and_a_message():
    series = ffi.new("StC_InputSeriesType *")
    series.n_times, series.dt = 3, 0.1
    acc = np.arange(9.0).reshape(3, 1, 3)
    series.acc_p = binding.ptr("double *", acc)
    out = ffi.new("StC_InputType[1]")
    msg = ffi.new("char[]", lib.STC_MSG_LEN)
    assert lib.StC_SeriesSample(series, 1, 2, out, msg) == lib.STC_OK and list(out[0].P.TranslationAcc) == [6, 7, 8]
    assert list(out[0].P.Orientation[1]) == [0, 1, 0]  # a NULL orientation is the identity
    assert lib.StC_SeriesSample(series, 1, 3, out, msg) == lib.STC_SEVERE
    assert "sample 3 of 3" in ffi.string(msg).decode()


def test_field_name_buffer_is_its_documented_constant():
    header = read("csrc", "include", "stc_tmdi.h")
    assert "STC_FIELD_LEN bytes (64)" in header and "STC_MSG_LEN bytes (1024)" in header
    assert (lib.STC_FIELD_LEN, lib.STC_MSG_LEN) == (64, 1024)
    longest = max(len(f[0]) for f in TYPES["InputFile"])
    assert longest < lib.STC_FIELD_LEN


@pytest.mark.skipif(shutil.which("nm") is None, reason="nm (binutils) is not installed")
def test_shared_library_exports_exactly_the_api():
    out = subprocess.run(["make", "-s", "lib"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    nm = subprocess.run(["nm", "-D", "--defined-only", os.path.join(ROOT, "build", "c", "libstc_tmdi.so")],
                        capture_output=True, text=True, check=True).stdout
    exported = {line.split()[-1] for line in nm.splitlines() if line.split()[1] in "TDBR"}
    names = api_names()
    assert {"StC_CheckABI", "StC_UpdateStates", "StC_NumKept", "StC_SeriesSample"} <= names
    assert exported == names


def test_fortran_names_are_stcc_not_openfast_own():
    """Fortran is case-insensitive: a type or procedure named StC_* would clash with OpenFAST's
    StrucCtrl_Types (StC_InputFile, StC_ParameterType, ...) or StrucCtrl (StC_Init, ...)."""
    text = read("csrc", "fortran", "stc_tmdi_c_types.f90") + read("csrc", "fortran", "stc_tmdi_c.f90")
    modules = re.findall(r"^\s*module\s+(\w+)\s*$", text, re.M | re.I)
    types = re.findall(r"^\s*type, bind\(C\) :: (\w+)", text, re.M)
    procs = re.findall(r"^\s*(?:integer\(c_int\) )?(?:function|subroutine)\s+(\w+)", text, re.M | re.I)
    assert modules == ["stc_tmdi_c_types", "stc_tmdi_c"]
    assert len(types) == len(TYPES) and len(procs) > 10
    for name in types + procs:
        assert not name.lower().startswith("stc_"), name
    bound = set(re.findall(r'bind\(C, name="(\w+)"\)', text))
    assert bound == api_names() - {"StC_Version"}
