"""The C test program (plain, under AddressSanitizer + UBSan, under valgrind) and the Fortran shim's
program."""
import os
import shutil
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def make(target):
    out = subprocess.run(["make", "-s", target], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, f"make {target} failed:\n{out.stdout}\n{out.stderr}"
    return out.stdout


def test_c_program():
    assert " 0 failed" in make("test-c")


def test_c_program_under_address_and_undefined_sanitizers():
    out = make("test-asan")
    assert " 0 failed" in out and "runtime error" not in out


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind is not installed (CI installs it)")
def test_c_program_under_valgrind_memcheck():
    """Uninitialised reads and leaks: valgrind exits 1 on any (make test-valgrind)."""
    assert " 0 failed" in make("test-valgrind")


@pytest.mark.skipif(shutil.which("gfortran") is None, reason="gfortran is not installed (CI installs it)")
def test_fortran_program_through_the_generated_bind_c_types():
    assert " 0 failed" in make("fortran")
