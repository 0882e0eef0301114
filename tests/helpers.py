"""Helpers common to the tests (imported by name: pytest puts tests/ on sys.path)."""
from pathlib import Path

import numpy as np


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
DATA = Path(__file__).resolve().parent / "data"
