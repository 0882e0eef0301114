"""The real decks in tests/data and the design documents in docs/ are unchanged copies of the
project's shared originals.

The only test that reads ../shared: the others read the copies, so a fresh clone needs nothing beside
it.  The originals' SHA-256 digests, recorded in data/README.md and docs/README.md when the copies
were made, stand in for the originals where ../shared is absent (a fresh clone, CI), so the check
runs everywhere.
"""
import hashlib
import re
from pathlib import Path

from tests.support.helpers import DATA

SHARED = Path(__file__).resolve().parents[3] / "shared"
ORIGINALS = SHARED / "decks"
README = (DATA / "README.md").read_text()
DOCS = Path(__file__).resolve().parents[2] / "docs"
DOC_ORIGINALS = {"DESIGN.md": SHARED / "DESIGN.md", "stc-notes.md": SHARED / "reference" / "stc-notes.md"}


def _files(root):
    return {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file() and p.name != "README.md"}


def _sha256(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _recorded_digests(readme=README):
    """name -> digest of the original, from the sha256sum block of a README."""
    block = re.search(r"```\n(.*?)```", readme, re.S).group(1)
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


def test_design_documents_equal_the_originals():
    """docs/DESIGN.md and docs/stc-notes.md, which the code cites, are the shared documents."""
    recorded = _recorded_digests((DOCS / "README.md").read_text())
    assert set(recorded) == set(DOC_ORIGINALS)
    for name, original in DOC_ORIGINALS.items():
        assert _sha256(DOCS / name) == recorded[name], f"docs/{name} was edited"
        if original.is_file():
            assert (DOCS / name).read_bytes() == original.read_bytes(), name


def test_the_code_cites_the_documents_in_docs():
    """Every citation of a design document in the code, tests and README is of its docs/ copy (a
    fresh clone has no ../shared), and those copies exist.  (Results that a run writes into docs/
    may be cited before they are there, so only the design documents are required.)"""
    root = DOCS.parent
    files = [root / "README.md"] + [p for d in ("csrc", "openfast", "stc_tmdi", "tests", "tools")
                                    for p in (root / d).rglob("*")
                                    if p.suffix in (".py", ".c", ".h", ".f90", ".md", ".m") and "data" not in p.parts]
    cited, bare = set(), []
    for path in files:
        if path.name == Path(__file__).name:
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        cited |= set(re.findall(r"docs/([\w.-]+\.(?:md|py|png))", text))
        bare += [f"{path.relative_to(root)}: {m}" for m in
                 re.findall(r"(?<![\w/.-])(?:stc-notes\.md|DESIGN\.md|tmdi-paper\.md)|/work/shared", text)]
    design = {"DESIGN.md", "stc-notes.md", "README.md"}
    assert design <= cited
    assert all((DOCS / name).is_file() for name in design)
    assert not bare, bare
