"""openfast/sync_tree.py, which patch_openfast.sh uses to bring a patched OpenFAST tree up to date so that make
recompiles only what changed: unchanged files keep their timestamps, changed ones get the current time (even
when their new contents are older), files the source lacks go except the kept ones."""
import os
import subprocess
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "openfast" / "sync_tree.py"
OLD = 1_000_000_000   # s since the epoch (2001): a timestamp far in the past


def _sync(src, dst, *keep):
    args = [sys.executable, str(SCRIPT), str(src), str(dst)] + [a for k in keep for a in ("--keep", k)]
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout


def _tree(root, files):
    for rel, text in files.items():
        p = Path(root) / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
        os.utime(p, (OLD, OLD))


def test_only_changed_files_are_rewritten(tmp_path):
    src, dst = tmp_path / "src", tmp_path / "dst"
    _tree(src, {"a.f90": "same\n", "sub/b.f90": "old\n", "gone.f90": "x\n"})
    assert "3 files written" in _sync(src, dst)
    _tree(dst, {"sub/Gen_Types.f90": "generated\n"})            # what a build writes into the tree
    for p in dst.rglob("*.f90"):
        os.utime(p, (OLD + 10, OLD + 10))                       # "compiled" after they were written
    _tree(src, {"a.f90": "same\n", "sub/b.f90": "new\n"})       # b changes, with an old timestamp
    (src / "gone.f90").unlink()
    out = _sync(src, dst, "sub/Gen_Types.f90")
    assert "1 files written, 1 removed" in out
    assert (dst / "a.f90").stat().st_mtime == OLD + 10          # untouched: make leaves it
    assert (dst / "sub/b.f90").read_text() == "new\n"
    assert (dst / "sub/b.f90").stat().st_mtime > OLD + 10       # newer than its object: make rebuilds it
    assert not (dst / "gone.f90").exists()
    assert (dst / "sub/Gen_Types.f90").read_text() == "generated\n"
    assert "0 files written, 0 removed" in _sync(src, dst, "sub/Gen_Types.f90")
