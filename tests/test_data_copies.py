"""The real decks in tests/data are unchanged copies of the project's shared originals.

The only test that reads ../shared: the others read the copies, so a fresh clone needs nothing beside
it.  The originals' SHA-256 digests, recorded in data/README.md when the copies were made, stand in
for the originals where ../shared is absent (a fresh clone, CI), so the check runs everywhere.
"""
import hashlib
import re
from pathlib import Path

from helpers import DATA

ORIGINALS = Path(__file__).resolve().parents[2] / "shared" / "decks"
README = (DATA / "README.md").read_text()


def _files(root):
    return {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file() and p.name != "README.md"}


def _sha256(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _recorded_digests():
    """name -> digest of the original, from the sha256sum block of data/README.md."""
    block = re.search(r"```\n(.*?)```", README, re.S).group(1)
    return {name: digest for digest, name in (line.split() for line in block.splitlines())}


def test_copies_equal_the_originals():
    recorded = _recorded_digests()
    assert set(recorded) == _files(DATA)
    for name in sorted(recorded):
        assert _sha256(DATA / name) == recorded[name], f"tests/data/{name} was edited"
    if ORIGINALS.is_dir():                               # the originals themselves, when they are here
        assert _files(ORIGINALS) == _files(DATA)
        for name in sorted(recorded):
            assert (DATA / name).read_bytes() == (ORIGINALS / name).read_bytes(), name


def test_every_copy_is_listed_with_its_provenance():
    """data/README.md names each copy once in its table, with its upstream source and its tests."""
    listed = []
    for row in (ln for ln in README.splitlines() if ln.startswith("| `")):
        copy, source, users = [c.strip() for c in row.strip("|").split("|")]
        listed.append(copy.strip("`"))
        assert source and users.startswith("test_"), row
    assert sorted(listed) == sorted(_files(DATA))
