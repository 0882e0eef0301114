"""The C core's layout rules (tools/check_c_layout.py, docs/c-layout.md): no include or call cycle
among the files of csrc/src, each header declaring its own .c's functions only, and every external
name carrying its file's prefix; and proof that the checker fails on a tree that breaks them."""
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "tools" / "check_c_layout.py"

pytestmark = pytest.mark.skipif(shutil.which("cc") is None or shutil.which("nm") is None,
                                reason="needs a C compiler and nm")


def run(*args):
    return subprocess.run([sys.executable, str(TOOL), *map(str, args)], capture_output=True, text=True)


def write(folder, files):
    for name, text in files.items():
        (folder / name).write_text(text)
    return folder


def test_the_tree_holds_the_rules():
    r = run()
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith("OK: ")
    assert "no cycle" in r.stdout


def test_a_call_cycle_fails(tmp_path):
    """a.c calls b's function and b.c calls a's: a cycle through calls alone (no header names the
    other's file)."""
    write(tmp_path, {
        "stc_a.h": "int stc_a_f(int x);\n",
        "stc_a.c": '#include "stc_a.h"\nint stc_b_g(int x);\nint stc_a_f(int x) { return x > 0 ? stc_b_g(x - 1) : 0; }\n',
        "stc_b.h": "int stc_b_g(int x);\n",
        "stc_b.c": '#include "stc_b.h"\nint stc_a_f(int x);\nint stc_b_g(int x) { return stc_a_f(x); }\n',
    })
    r = run(tmp_path, "--include", tmp_path)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "cycle stc_a -> stc_b -> stc_a" in r.stdout
    assert "stc_a.c uses stc_b_g of stc_b.c" in r.stdout


def test_an_include_cycle_and_a_foreign_declaration_fail(tmp_path):
    """b.c includes a.h, which declares b's function, and a.c calls it: the header of one file
    serving two (a cycle a <-> b, and rule 2)."""
    write(tmp_path, {
        "stc_a.h": "int stc_a_f(void);\nint stc_b_g(void);\n",
        "stc_a.c": '#include "stc_a.h"\nint stc_a_f(void) { return stc_b_g(); }\n',
        "stc_b.c": '#include "stc_a.h"\nint stc_b_g(void) { return 1; }\n',
    })
    r = run(tmp_path, "--include", tmp_path)
    assert r.returncode == 1
    assert "stc_a.h declares stc_b_g, which stc_b.c defines" in r.stdout
    assert "cycle stc_a -> stc_b -> stc_a" in r.stdout


def test_a_misplaced_name_fails(tmp_path):
    """A name whose prefix points at another file, and a header of its own declaring a function."""
    write(tmp_path, {
        "stc_a.h": "int stc_a_f(void);\nint stc_c_h(void);\n",
        "stc_a.c": '#include "stc_a.h"\nint stc_a_f(void) { return 0; }\nint stc_c_h(void) { return 1; }\n',
        "stc_c.h": "static inline int stc_c_inline(void) { return 2; }\nint stc_c_decl(void);\n",
    })
    r = run(tmp_path, "--include", tmp_path)
    assert r.returncode == 1
    assert "stc_c_h is defined in stc_a.c; its prefix says stc_c.c" in r.stdout
    assert "stc_c.h declares stc_c_decl but has no stc_c.c" in r.stdout
    assert "stc_c_inline" not in r.stdout


def test_a_clean_synthetic_tree_passes(tmp_path):
    write(tmp_path, {
        "stc_a.h": "int stc_a_f(void);\n",
        "stc_a.c": '#include "stc_a.h"\n#include "stc_b.h"\nint stc_a_f(void) { return stc_b_g(); }\n',
        "stc_b.h": "int stc_b_g(void);\n",
        "stc_b.c": '#include "stc_b.h"\nint stc_b_g(void) { return 1; }\n',
    })
    r = run(tmp_path, "--include", tmp_path)
    assert r.returncode == 0, r.stdout
