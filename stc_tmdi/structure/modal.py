"""``ModalStructure``: a structure as uncoupled modes with mode-shape values at named points.

Mode j has natural frequency f_j (Hz), damping ratio zeta_j, generalised mass M_j (kg), a global
direction d_j (unit vector: a bending mode of a tower moves every point along one horizontal
axis) and values phi_j(point) at named points, so a point's displacement is
sum_j phi_j(point) q_j d_j for modal coordinates q (the tower-top displacement of each mode when
the shapes are normalised to 1 at the top).  The equations of motion are
M_j q_j'' + 2 zeta_j w_j M_j q_j' + w_j^2 M_j q_j = f_j, the modal force of a load F at a point
being phi_j(point) d_j . F.
"""
import numpy as np

from ..errors import StcError, shown

AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def _vector(name, value, n):
    try:
        a = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise StcError(f"{name}: expected {n} numbers, got {value!r}", field=name) from None
    if a.size == 1 and n > 1:
        a = np.full(n, a[0])
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise StcError(f"{name}: expected {n} finite numbers, got {value!r}", field=name)
    return a


def _directions(direction, n):
    """(n, 3) unit vectors from ``direction``: one axis name or n of them ("x", "y", "z"), or an
    (n, 3) array (one 3-vector when n is 1) of nonzero finite global directions; else StcError."""
    expected = f"{n} axis names x, y, z or an ({n}, 3) array of nonzero global directions"
    if isinstance(direction, str):
        direction = [direction] * n
    try:
        names = list(direction)
    except TypeError:
        raise StcError(f"direction: expected {expected}, got {shown(direction)}", field="direction") from None
    if names and all(isinstance(d, str) for d in names):
        if len(names) != n:
            raise StcError(f"direction: {len(names)} axis names for {n} modes; expected {n}", field="direction")
        try:
            direction = [AXES[d.lower()] for d in names]
        except KeyError:
            raise StcError(f"direction: expected axis names x, y, z, got {shown(names)}", field="direction") from None
    try:
        d = np.asarray(direction, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise StcError(f"direction: expected {expected}, got {shown(direction)}", field="direction") from None
    if n == 1 and d.shape == (3,):
        d = d.reshape(1, 3)
    if d.shape != (n, 3):
        raise StcError(f"direction: expected {expected}, got shape {d.shape}", field="direction")
    if not np.all(np.isfinite(d)):
        raise StcError("direction: expected finite directions; got NaN or Inf", field="direction")
    norm = np.linalg.norm(d, axis=1, keepdims=True)
    if np.any(norm == 0):
        zero = ", ".join(str(int(j) + 1) for j in np.flatnonzero(norm[:, 0] == 0))
        raise StcError(f"direction: mode {zero}: a zero direction vector; expected a nonzero vector",
                       field="direction")
    return d / norm


class ModalStructure:
    """Modes of a structure given directly or built from files (see ``from_openfast``).

    Parameters
    ----------
    freq : (n,) natural frequencies (Hz), > 0
    zeta : (n,) or one damping ratio (-), >= 0
    mass : (n,) generalised masses (kg), > 0, for the shapes' normalisation
    direction : list of n axis names ("x", "y", "z") or an (n, 3) array of global directions
    shapes : {point name: (n,) mode-shape values}
    heights : {point name: height (m)}, optional, for reports and plots
    labels : n names ("FA1", ...), optional
    profile : optional {"z": (k,), "disp": (n, k), "slope": (n, k)}: the shapes along the
        structure, for distributed loads (waves on a monopile, a moment at the top)
    """

    def __init__(self, freq, zeta, mass, direction, shapes, *, heights=None, labels=None, profile=None):
        self.freq = _vector("freq", freq, np.size(freq))
        n = self.n_modes = len(self.freq)
        self.zeta = _vector("zeta", zeta, n)
        self.mass = _vector("mass", mass, n)
        if np.any(self.freq <= 0) or np.any(self.mass <= 0) or np.any(self.zeta < 0):
            raise StcError("freq and mass must be > 0 and zeta >= 0", field="freq")
        self.direction = _directions(direction, n)
        if not shapes:
            raise StcError("shapes: give the mode-shape values of at least one point", field="shapes")
        self.shapes = {str(k): _vector(f"shapes[{k!r}]", v, n) for k, v in shapes.items()}
        self.heights = dict(heights or {})
        self.labels = list(labels) if labels is not None else [f"mode{j + 1}" for j in range(n)]
        self.profile = profile

    @property
    def omega(self):
        return 2 * np.pi * self.freq

    def matrices(self):
        """Diagonal modal mass, damping and stiffness matrices (n, n)."""
        w = self.omega
        return np.diag(self.mass), np.diag(2 * self.zeta * w * self.mass), np.diag(w * w * self.mass)

    def point(self, name):
        """(3, n): the global displacement of point ``name`` per unit of each modal coordinate."""
        if name not in self.shapes:
            raise StcError(f"no point {name!r}; points: {', '.join(self.shapes)}", field="point")
        return self.direction.T * self.shapes[name]

    def with_damping(self, extra):
        """A copy with extra damping ratios (n,) added (aerodynamic damping, say)."""
        return ModalStructure(self.freq, self.zeta + _vector("extra", extra, self.n_modes), self.mass,
                              self.direction, self.shapes, heights=self.heights, labels=self.labels,
                              profile=self.profile)

    def with_mode(self, label, *, freq, zeta):
        """A copy with mode ``label`` at frequency ``freq`` (Hz) and damping ratio ``zeta`` (its mass
        and shapes kept): a mode identified on another model of the same structure."""
        if label not in self.labels:
            raise StcError(f"no mode {label!r}; modes: {', '.join(self.labels)}", field="modes")
        j = self.labels.index(label)
        f, z = self.freq.copy(), self.zeta.copy()
        f[j], z[j] = freq, zeta
        return ModalStructure(f, z, self.mass, self.direction, self.shapes, heights=self.heights,
                              labels=self.labels, profile=self.profile)

    def with_point(self, name, height):
        """A copy with point ``name`` at ``height`` (m), its shapes interpolated in the profile."""
        if self.profile is None:
            raise StcError(f"point {name!r} by height needs the structure's profile", field="points")
        z = self.profile["z"]
        if not z[0] - 1e-9 <= height <= z[-1] + 1e-9:
            raise StcError(f"point {name!r} at z = {height:g} m is outside [{z[0]:g}, {z[-1]:g}]",
                           field="points")
        shapes = {**self.shapes, name: np.array([np.interp(height, z, d) for d in self.profile["disp"]])}
        return ModalStructure(self.freq, self.zeta, self.mass, self.direction, shapes,
                              heights={**self.heights, name: height}, labels=self.labels, profile=self.profile)

    def select(self, labels):
        """A copy with only the modes named in ``labels``."""
        idx = [self.labels.index(k) for k in labels]
        prof = None if self.profile is None else {
            "z": self.profile["z"], "disp": self.profile["disp"][idx], "slope": self.profile["slope"][idx]}
        return ModalStructure(self.freq[idx], self.zeta[idx], self.mass[idx], self.direction[idx],
                              {k: v[idx] for k, v in self.shapes.items()}, heights=self.heights,
                              labels=[self.labels[i] for i in idx], profile=prof)

    def __repr__(self):
        modes = ", ".join(f"{lab} {f:.3f} Hz" for lab, f in zip(self.labels, self.freq))
        return f"<ModalStructure {modes}; points {', '.join(self.shapes)}>"
