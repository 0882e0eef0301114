"""Helpers shared by the core tests (imported by name: pytest puts tests/ on sys.path)."""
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
