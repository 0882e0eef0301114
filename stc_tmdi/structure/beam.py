"""A clamped Euler-Bernoulli stick (tower, or monopile plus tower) by finite elements, for modes.

Two-node Hermite elements (displacement and slope per node) with consistent mass, lumped masses
with rotary inertia and a rigid vertical offset (the RNA above the tower top), and the
geometric stiffness of the structure's own weight (the axial compression N(z) = g * mass above
z softens bending, as in ElastoDyn's tower stiffness).  One bending plane at a time: fore-aft
and side-side differ only through the stiffness and the lumped masses given.
"""
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from .._blas import one_thread
from ..constants import G
from ..errors import StcError


@dataclass
class Stick:
    """Nodes z (n+1,) from the clamped base up (m); per element EI (N m^2) and mass (kg/m);
    lumped: list of (z, mass (kg), rotary inertia about the bending axis (kg m^2), height of the
    mass's centre above its node (m))."""
    z: np.ndarray
    ei: np.ndarray
    mass: np.ndarray
    lumped: list = field(default_factory=list)

    def __post_init__(self):
        self.z, self.ei, self.mass = (np.asarray(a, dtype=float) for a in (self.z, self.ei, self.mass))
        if self.z.ndim != 1 or len(self.z) < 2 or np.any(np.diff(self.z) <= 0):
            raise StcError("stick nodes must increase", field="z")
        if self.ei.shape != (len(self.z) - 1,) or self.mass.shape != self.ei.shape:
            raise StcError("EI and mass need one value per element", field="ei")
        if np.any(self.ei <= 0) or np.any(self.mass < 0):
            raise StcError("EI must be > 0 and mass >= 0 per element", field="ei")

    def node(self, z):
        k = int(np.argmin(np.abs(self.z - z)))
        if abs(self.z[k] - z) > 1e-6 * max(1.0, abs(z)):
            raise StcError(f"no stick node at z = {z:g} m", field="z")
        return k

    def total_mass(self):
        return float(np.sum(self.mass * np.diff(self.z)) + sum(m for _, m, _, _ in self.lumped))


def refine(z, max_len):
    """The stations z with each interval split into equal pieces no longer than max_len (m)."""
    out = [z[0]]
    for a, b in zip(z[:-1], z[1:]):
        n = max(1, int(np.ceil((b - a) / max_len - 1e-9)))
        out.extend(a + (b - a) * np.arange(1, n + 1) / n)
    return np.array(out)


def _element(ei, mu, n_ax, length):
    """Element stiffness (bending minus geometric, compression n_ax > 0) and consistent mass."""
    L = length
    k = ei / L ** 3 * np.array([[12, 6 * L, -12, 6 * L], [6 * L, 4 * L * L, -6 * L, 2 * L * L],
                                [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L * L, -6 * L, 4 * L * L]])
    kg = n_ax / (30 * L) * np.array([[36, 3 * L, -36, 3 * L], [3 * L, 4 * L * L, -3 * L, -L * L],
                                     [-36, -3 * L, 36, -3 * L], [3 * L, -L * L, -3 * L, 4 * L * L]])
    m = mu * L / 420 * np.array([[156, 22 * L, 54, -13 * L], [22 * L, 4 * L * L, 13 * L, -3 * L * L],
                                 [54, 13 * L, 156, -22 * L], [-13 * L, -3 * L * L, -22 * L, 4 * L * L]])
    return k - kg, m


def matrices(stick, gravity=G):
    """Global stiffness and mass matrices (2(n+1) square: w0, theta0, w1, ...), base not removed."""
    n = len(stick.z) - 1
    lengths = np.diff(stick.z)
    # axial compression at each element's middle: the weight of everything above it
    above = np.cumsum((stick.mass * lengths)[::-1])[::-1] - 0.5 * stick.mass * lengths
    for z0, m, _, _ in stick.lumped:
        above = above + m * (0.5 * (stick.z[:-1] + stick.z[1:]) < z0)
    K = np.zeros((2 * n + 2, 2 * n + 2))
    M = np.zeros_like(K)
    for e in range(n):
        ke, me = _element(stick.ei[e], stick.mass[e], gravity * above[e], lengths[e])
        sl = slice(2 * e, 2 * e + 4)
        K[sl, sl] += ke
        M[sl, sl] += me
    for z0, m, j, h in stick.lumped:
        # a rigid offset h above the node: the mass moves w + h theta
        k = 2 * stick.node(z0)
        M[k:k + 2, k:k + 2] += np.array([[m, m * h], [m * h, m * h * h + j]])
    return K, M


@dataclass
class BeamModes:
    """Modes of a clamped stick: freq (Hz), disp and slope (n_modes, n_nodes) normalised to a
    unit displacement at the top node, generalised mass (kg) for that normalisation."""
    z: np.ndarray
    freq: np.ndarray
    disp: np.ndarray
    slope: np.ndarray
    mass: np.ndarray

    def at(self, z):
        """Mode-shape values (n_modes,) at height z (m), interpolated between nodes."""
        if not self.z[0] - 1e-9 <= z <= self.z[-1] + 1e-9:
            raise StcError(f"height {z:g} m outside the stick [{self.z[0]:g}, {self.z[-1]:g}]", field="z")
        return np.array([np.interp(z, self.z, d) for d in self.disp])


@one_thread
def modes(stick, n_modes=2, gravity=G):
    """The first n_modes bending modes of the stick clamped at its lowest node."""
    K, M = matrices(stick, gravity)
    K, M = K[2:, 2:], M[2:, 2:]
    # The flexibility form M v = (1 / w^2) K v, its largest eigenvalues.  Reducing a generalised
    # problem to a standard one leaves an absolute error of about eps times the largest eigenvalue:
    # for K v = w^2 M v the mesh's highest mode, 1e10 to 1e11 times the first (the IEA 15 MW's
    # first frequency came out 1.5e-6 off, and differently with each BLAS kernel and thread count);
    # here the first mode itself, so the first modes are eps-accurate.
    n = len(K)
    try:
        inv_w2, vec = scipy.linalg.eigh(M, K, subset_by_index=[n - n_modes, n - 1])
    except np.linalg.LinAlgError:  # K not positive definite: its Cholesky factor fails
        inv_w2 = None
    if inv_w2 is None or np.any(inv_w2 <= 0):
        raise StcError("the stick buckles under its own weight (a non-positive eigenvalue)")
    w2, vec = 1.0 / inv_w2[::-1], vec[:, ::-1]
    full = np.vstack([np.zeros((2, n_modes)), vec]).T
    full = full / full[:, -2:-1]                      # unit displacement at the top node
    gen = np.einsum("mi,ij,mj->m", full[:, 2:], M, full[:, 2:])
    return BeamModes(stick.z.copy(), np.sqrt(w2) / (2 * np.pi), full[:, 0::2], full[:, 1::2], gen)
