"""The lookups of stc_tmdi._paths in a checkout, `stc-tmdi examples` and `stc-tmdi config`, and the
one-line hint when the compiled core is missing (fast; the installed layout is test_packaging.py's)."""
import os
import shutil
import subprocess
import sys

import pytest

import stc_tmdi as st
from stc_tmdi.cli import main

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_import_without_the_compiled_core_says_how_to_build_it(tmp_path):
    shutil.copytree(os.path.join(ROOT, "stc_tmdi"), tmp_path / "stc_tmdi",
                    ignore=shutil.ignore_patterns("*.so", "lib", "__pycache__"))
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    # -S: no site-packages, whose copy of stc_tmdi (an editable install's finder) would lend its _core
    r = subprocess.run([sys.executable, "-S", "-c", "import stc_tmdi"], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=60)
    last = r.stderr.strip().splitlines()[-1]
    assert r.returncode != 0 and last.startswith("ImportError: ")
    assert "stc_tmdi._core" in last and "pip install -e ." in last and "make setup" in last


def test_checkout_lookups_name_the_checkout_files():
    assert st.data_dir() == os.path.join(ROOT, "inputs")
    assert st.get_include() == os.path.join(ROOT, "csrc", "include")
    assert os.path.isfile(os.path.join(st.get_include(), "stc_tmdi.h"))
    assert sorted(st.get_fortran_sources()) == sorted(
        os.path.join(ROOT, "csrc", "fortran", n) for n in os.listdir(os.path.join(ROOT, "csrc", "fortran"))
        if n.endswith(".f90"))
    assert os.path.basename(st.get_library()) == "libstc_tmdi.so"   # build_ext --inplace made it
    with open(os.path.join(st.get_pkgconfig_dir(), "stc_tmdi.pc")) as fh:
        assert f"Version: {st.__version__}" in fh.read()


def test_config_prints_each_item_alone_or_all(capsys):
    assert main(["config", "--include"]) == 0
    assert capsys.readouterr().out == os.path.join(ROOT, "csrc", "include") + "\n"
    assert main(["config"]) == 0
    names = [line.split(":")[0] for line in capsys.readouterr().out.splitlines()]
    assert names == ["include", "library", "libdir", "pkgconfig-dir", "fortran-sources", "data-dir"]


def test_examples_copies_the_decks_and_motion_files_and_keeps_existing_ones(tmp_path, capsys):
    inputs = sorted(os.listdir(os.path.join(ROOT, "inputs")))
    assert main(["examples", str(tmp_path / "ex")]) == 0
    assert sorted(os.listdir(tmp_path / "ex")) == inputs
    (tmp_path / "ex" / "TMDI-Twr-FA-SS.dat").write_text("edited")
    assert main(["examples", str(tmp_path / "ex")]) == 2
    assert "--force" in capsys.readouterr().err
    assert (tmp_path / "ex" / "TMDI-Twr-FA-SS.dat").read_text() == "edited"
    assert main(["examples", str(tmp_path / "ex"), "--force"]) == 0
    with open(os.path.join(ROOT, "inputs", "TMDI-Twr-FA-SS.dat")) as fh:
        assert (tmp_path / "ex" / "TMDI-Twr-FA-SS.dat").read_text() == fh.read()


@pytest.mark.parametrize("item", ["--library", "--pkgconfig-dir"])
def test_a_missing_build_is_one_error_line_naming_the_fix(monkeypatch, capsys, item):
    from stc_tmdi import _paths
    monkeypatch.setattr(_paths, "_HERE", "/nonexistent/stc_tmdi")
    monkeypatch.setattr(_paths, "_ROOT", "/nonexistent")
    assert main(["config", item]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "build_ext --inplace" in err[0]


def test_pyproject_lists_every_subpackage_of_the_checkout():
    """A subpackage missing from pyproject's explicit list installs from a checkout (editable) but is
    absent from the wheel; the wheel test would only notice for the commands it runs."""
    import tomllib  # Python 3.11+; the test environment has it
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    with open(os.path.join(root, "pyproject.toml"), "rb") as fh:
        listed = set(tomllib.load(fh)["tool"]["setuptools"]["packages"])
    found = set()
    for folder, _, files in os.walk(os.path.join(root, "stc_tmdi")):
        if "__init__.py" in files:
            found.add(os.path.relpath(folder, root).replace(os.sep, "."))
    assert found <= listed, f"not in pyproject's packages: {sorted(found - listed)}"
