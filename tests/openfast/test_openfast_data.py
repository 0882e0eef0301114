"""tests/openfast-ref: the case files are unchanged copies of shared/vendor/openfast-cases (against the
originals when ../shared is here, else against the digests its README records), and every case of
tests/support/openfast_cases.py has its reference output.  Runs without any OpenFAST build."""
import hashlib
import re
from pathlib import Path

from tests.support.openfast_cases import CASES
from tests.support.openfast_helpers import REF

ORIGINALS = Path(__file__).resolve().parents[3] / "shared" / "vendor" / "openfast-cases"


def _digests():
    block = re.search(r"```\n(.*?)```", (REF / "README.md").read_text(), re.S).group(1)
    return {name: digest for digest, name in (line.split() for line in block.splitlines())}


def test_case_files_are_copies_of_the_vendored_case():
    recorded = _digests()
    assert sorted(recorded) == sorted(p.name for p in REF.iterdir() if p.suffix in (".dat", ".fst"))
    for name, digest in recorded.items():
        assert hashlib.sha256((REF / name).read_bytes()).hexdigest() == digest, f"{name} was edited"
        if ORIGINALS.is_dir():
            assert (REF / name).read_bytes() == (ORIGINALS / name).read_bytes(), name


def test_every_case_has_a_reference_output():
    outs = sorted(p.stem for p in REF.glob("*.out"))
    assert outs == sorted(CASES)
    for name in CASES:
        lines = (REF / f"{name}.out").read_text().splitlines()
        header = next(ln for ln in lines if ln.split()[:1] == ["Time"])
        assert "TTDspFA" in header.split()
        assert len(lines) > 1200   # 60 s every 0.05 s
