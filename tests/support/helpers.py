"""Helpers common to the tests (from tests.support.helpers import ...)."""
import importlib.util
import shutil
import warnings
from pathlib import Path

import numpy as np

from stc_tmdi.errors import StcWarning
from stc_tmdi.io.deck import read_deck


def random_rotation(rng):
    """A uniformly random proper rotation matrix."""
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] *= -1
    return q


def rel_err(a, b):
    """Largest absolute difference relative to the largest magnitude of b."""
    return np.max(np.abs(np.asarray(a) - np.asarray(b))) / max(np.max(np.abs(b)), 1e-300)


# The real decks the tests read: copies of decks written by others (provenance in data/README.md), so that a
# fresh clone runs every test with nothing beside it.
DATA = Path(__file__).resolve().parents[1] / "data"


def read_quiet(path, **kw):
    """read_deck with its StcWarnings (older mode codes, the core's checks) silenced."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StcWarning)
        return read_deck(path, **kw)


def copy_deck(src, tmp_path):
    """A writable copy of a real deck with the force files of its folder."""
    for f in src.parent.iterdir():
        shutil.copy(f, tmp_path / f.name)
    return tmp_path / src.name


HAVE_CORE = importlib.util.find_spec("stc_tmdi._core") is not None
