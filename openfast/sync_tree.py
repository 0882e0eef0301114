"""Makes a directory tree an exact copy of another, rewriting only the files whose contents differ:
    python3 openfast/sync_tree.py SRC DST [--keep RELPATH ...]
patch_openfast.sh prepares the patched OpenFAST tree in a fresh staging copy and syncs it into the build's
source tree with this, so that a file whose patched contents did not change keeps its timestamp and make does
not recompile it (and everything that uses its modules); a file that did change gets the current time, so make
rebuilds it even when the new contents come from an older source tree.  Files in DST that SRC lacks are
deleted, except the --keep paths (files the build itself generates into the source tree).
"""
import argparse
import filecmp
import os
import shutil
import sys


def same(a, b):
    if os.path.islink(a) or os.path.islink(b):
        return os.path.islink(a) and os.path.islink(b) and os.readlink(a) == os.readlink(b)
    return os.path.isfile(b) and filecmp.cmp(a, b, shallow=False)


def sync(src, dst, keep):
    changed = 0
    wanted = set()
    for root, dirs, files in os.walk(src):
        rel = os.path.relpath(root, src)
        target = os.path.normpath(os.path.join(dst, rel))
        if os.path.lexists(target) and not os.path.isdir(target):
            os.remove(target)
        os.makedirs(target, exist_ok=True)
        wanted.add(os.path.normpath(rel))
        for name in files + [d for d in dirs if os.path.islink(os.path.join(root, d))]:
            a, b = os.path.join(root, name), os.path.join(target, name)
            wanted.add(os.path.normpath(os.path.join(rel, name)))
            if os.path.lexists(b) and same(a, b):
                continue
            if os.path.isdir(b) and not os.path.islink(b):
                shutil.rmtree(b)
            elif os.path.lexists(b):
                os.remove(b)
            if os.path.islink(a):
                os.symlink(os.readlink(a), b)
            else:
                shutil.copyfile(a, b)   # not copy2: the new contents get the current time
                shutil.copymode(a, b)
            changed += 1
    removed = 0
    for root, dirs, files in os.walk(dst, topdown=False):
        rel = os.path.relpath(root, dst)
        for name in files + dirs:
            r = os.path.normpath(os.path.join(rel, name))
            if r in wanted or r in keep:
                continue
            path = os.path.join(root, name)
            if os.path.isdir(path) and not os.path.islink(path):
                if not os.listdir(path):
                    os.rmdir(path)
                    removed += 1
            else:
                os.remove(path)
                removed += 1
    return changed, removed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("src")
    ap.add_argument("dst")
    ap.add_argument("--keep", action="append", default=[], help="a path under DST to keep although SRC lacks it")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.src):
        sys.exit(f"sync_tree.py: {a.src} is not a directory")
    changed, removed = sync(a.src, a.dst, {os.path.normpath(k) for k in a.keep})
    print(f"sync_tree.py: {a.dst}: {changed} files written, {removed} removed")


if __name__ == "__main__":
    main()
