"""The real decks in tests/data are unchanged copies of the project's shared originals.

The only test that reads ../shared: the others read the copies, so a fresh clone needs nothing beside
it.  Where ../shared is absent (a fresh clone) there is nothing to compare, and the test says so.
"""
from pathlib import Path

import pytest

from helpers import DATA

ORIGINALS = Path(__file__).resolve().parents[2] / "shared" / "decks"


def _files(root):
    return {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file() and p.name != "README.md"}


@pytest.mark.skipif(not ORIGINALS.is_dir(), reason=f"{ORIGINALS} (the originals of tests/data) is absent: "
                                                   "nothing to compare the copies with")
def test_copies_equal_the_originals():
    assert _files(DATA) == _files(ORIGINALS)
    for name in sorted(_files(DATA)):
        assert (DATA / name).read_bytes() == (ORIGINALS / name).read_bytes(), name


def test_every_copy_is_listed_with_its_provenance():
    """data/README.md names each copy once in its table; a new copy must say where it comes from."""
    text = (DATA / "README.md").read_text()
    rows = [ln for ln in text.splitlines() if ln.startswith("| `")]
    listed = []
    for row in rows:
        copy, source, users = [c.strip() for c in row.strip("|").split("|")]
        listed.append(copy.strip("`"))
        assert source and users.startswith("test_"), row
    assert sorted(listed) == sorted(_files(DATA))
