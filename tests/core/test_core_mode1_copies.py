"""Mode 1's quantities that keep a second form for speed (the AVX2 lanes' constants and
accelerations, the branch-free stop terms over Meff, the fast path's accelerations) against their
one definition (tests/c/mode1_copies.c; the list of such copies: docs/c-layout.md)."""
import glob
import os
import re
import shutil
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CC = os.environ.get("CC", "cc")


@pytest.mark.skipif(shutil.which(CC) is None, reason="no C compiler")
def test_every_second_form_of_a_mode1_quantity_matches_its_definition(tmp_path):
    exe = tmp_path / "mode1_copies"
    sources = sorted(glob.glob(os.path.join(ROOT, "csrc", "src", "*.c")))
    subprocess.run([CC, "-O3", "-std=c11", "-pthread", "-I" + os.path.join(ROOT, "csrc", "include"),
                    "-I" + os.path.join(ROOT, "csrc", "src"), os.path.join(ROOT, "tests", "c", "mode1_copies.c"),
                    *sources, "-lm", "-o", str(exe)], check=True, capture_output=True, timeout=300)
    r = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    m = re.search(r"mode1 copies: (\d+) passed, (\d+) failed", r.stdout)
    assert m and int(m.group(2)) == 0 and int(m.group(1)) > 100000, r.stdout
    if "avx2 1" not in r.stdout:
        pytest.skip("this processor has no AVX2: the lane forms were not compared")
