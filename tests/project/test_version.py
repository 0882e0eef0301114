"""One version, from the registry's STC_VERSION_* param lines: the C library, the Python package,
the generated C, Fortran and Python files and the installed metadata all say the same."""
import importlib.metadata
import json
import os
import re

import stc_tmdi
from stc_tmdi._core import ffi, lib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PARTS = ("MAJOR", "MINOR", "PATCH")


def read(*path):
    with open(os.path.join(ROOT, *path)) as fh:
        return fh.read()


def registry_version():
    """The version as the registry text states it (its param lines, parsed here on their own)."""
    values = {}
    for line in read("registry", "StrucCtrl_TMDI_Registry.txt").splitlines():
        m = re.match(r"param\s+\S+\s+-\s+IntKi\s+STC_VERSION_(MAJOR|MINOR|PATCH)\s+-\s+(\d+)\s", line)
        if m:
            values[m.group(1)] = m.group(2)
    assert sorted(values) == sorted(PARTS), values
    return ".".join(values[k] for k in PARTS)


def test_registry_states_the_version_of_this_layout():
    assert registry_version() == "0.2.0"


def test_c_library_and_python_package_agree_with_the_registry():
    version = registry_version()
    assert ffi.string(lib.StC_Version()).decode() == version
    assert stc_tmdi.__version__ == version
    assert ".".join(str(getattr(lib, f"STC_VERSION_{k}")) for k in PARTS) == version


def test_generated_files_agree_with_the_registry():
    major, minor, patch = registry_version().split(".")
    header = read("csrc", "include", "stc_types.h")
    fortran = read("csrc", "fortran", "stc_tmdi_c_types.f90")
    for part, value in zip(PARTS, (major, minor, patch)):
        assert re.search(rf"^#define STC_VERSION_{part} {value}$", header, re.M), part
        assert re.search(rf"parameter :: STC_VERSION_{part} = {value}$", fortran, re.M), part
    assert f'__version__ = "{registry_version()}"' in read("stc_tmdi", "_version.py")


def test_installed_metadata_agrees_when_installed_from_this_tree():
    """The metadata of an install made from this checkout says the registry's version.  An
    install from another checkout (a worktree shares the editable install of the main one)
    carries that checkout's version, so the comparison is then with the pyproject's source."""
    assert re.search(r'^dynamic = \["version"\]$', read("pyproject.toml"), re.M)
    assert 'attr = "stc_tmdi._version.__version__"' in read("pyproject.toml")
    try:
        dist = importlib.metadata.distribution("stc_tmdi")
    except importlib.metadata.PackageNotFoundError:
        return
    url = json.loads(dist.read_text("direct_url.json") or "{}").get("url", "")
    if os.path.realpath(url.removeprefix("file://")) == os.path.realpath(ROOT):
        assert importlib.metadata.version("stc_tmdi") == registry_version()
