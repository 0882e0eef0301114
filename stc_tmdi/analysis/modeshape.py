"""First-mode shapes phi1(z) for TMDI tuning: from ElastoDyn tower coefficients or a table.

The tuning of `stc_tmdi.tuning` needs phi1(chi), the first mode shape at the height chi of the
inerter terminal T, normalised so that phi1 = 1 at the tower top (the coordinate of the
generalized SDOF of Section 4.2 is the tower-top displacement).  Three sources:

* a number phi1(chi) given directly (no `ModeShape` needed: pass it to `tuning.tune`);
* ElastoDyn: the tower file's polynomial ``phi(x) = sum_{i=2..6} TwFAM1Sh(i) x^i`` in the
  fraction x of the flexible tower, x = (z - TowerBsHt) / (TowerHt - TowerBsHt), with the
  heights from the ElastoDyn main file (its reference: ground, MSL or seabed, as ElastoDyn
  says); `from_elastodyn`.  ElastoDyn's shapes cover the tower above its base only;
* a table of (height, shape) pairs, interpolated monotonically (PCHIP) and normalised by its
  value at the highest station; `from_table`, `read_table`.

Heights are those of the source (m for ElastoDyn and tables with heights in m; the fraction
of the tower, 0..1, for a tower file read without its main file).  `mac` is Eq. 26.
"""
import os

import numpy as np

from ..errors import DeckError, StcError
from ..io.elastodyn import (MODES, fortran_number, is_main_file, is_tower_file, read_elastodyn,  # noqa: F401
                            read_elastodyn_tower, shape_polynomial)

__all__ = ["ModeShape", "polynomial", "read_elastodyn_tower", "read_elastodyn",
           "from_elastodyn", "from_table", "read_table", "load", "mac", "MODES"]

class ModeShape:
    """A mode shape phi(z) on heights base <= z <= top, with phi(top) = 1.

    Call it on heights (scalar or array); heights outside [base, top] raise StcError.
    Attributes: ``base``, ``top``, ``height`` (top - base), ``source`` (where it came from),
    ``label`` (e.g. "FA1").
    """

    def __init__(self, func, base, top, source="", label=""):
        base, top = float(base), float(top)
        if not (np.isfinite(base) and np.isfinite(top) and top > base):
            raise StcError(f"mode shape range must have base < top, got ({base:g}, {top:g})",
                           field="mode_shape")
        self._func, self.base, self.top = func, base, top
        self.source, self.label = source, label

    @property
    def height(self):
        return self.top - self.base

    def __call__(self, z):
        z = np.asarray(z, dtype=float)
        tol = 1e-9 * self.height            # chosen: round-off of a height given at the ends
        if np.any(~np.isfinite(z)) or np.any(z < self.base - tol) or np.any(z > self.top + tol):
            raise StcError(f"height {z if z.ndim == 0 else z[(z < self.base) | (z > self.top)][:3]} "
                           f"outside the mode shape's range [{self.base:g}, {self.top:g}]"
                           f" ({self.source or 'mode shape'})", field="chi")
        out = self._func(np.clip(z, self.base, self.top))
        return float(out) if np.ndim(out) == 0 else np.asarray(out, dtype=float)

    def fraction(self, x):
        """phi at the fraction x (0 at the base, 1 at the top) of the range."""
        return self(self.base + np.asarray(x, dtype=float) * self.height)

    def sample(self, n=101):
        """(heights, shape) at n equally spaced heights from base to top."""
        z = np.linspace(self.base, self.top, int(n))
        return z, self(z)

    def __repr__(self):
        return (f"ModeShape({self.label or 'mode'}, base={self.base:g}, top={self.top:g}, "
                f"source={self.source!r})")


# ----------------------------------------------------------------------------- ElastoDyn
def polynomial(coeffs, *, base=0.0, top=1.0, normalise=True, source="", label=""):
    """ElastoDyn's tower shape: phi(x) = sum_k coeffs[k] x^(k+2), x = (z - base) / (top - base).

    coeffs: the coefficients of x^2 .. x^6 (TwFAM1Sh(2) .. TwFAM1Sh(6)); normalise divides by
    their sum (ElastoDyn requires it to be 1 already) so that phi(top) = 1.
    """
    c = np.asarray(coeffs, dtype=float).ravel()
    if c.size == 0 or not np.all(np.isfinite(c)):
        raise StcError(f"mode-shape coefficients must be finite numbers, got {coeffs!r}",
                       field="mode_shape")
    total = c.sum()
    if normalise:
        if abs(total) < 1e-12:              # chosen: zero to round-off
            raise StcError("mode-shape coefficients sum to zero: cannot normalise to 1 at the top",
                           field="mode_shape")
        c = c / total
    span = float(top) - float(base)

    def func(z):
        return shape_polynomial(c, (np.asarray(z, dtype=float) - base) / span)

    return ModeShape(func, base, top, source=source, label=label)


def from_elastodyn(path, *, tower_file=None, mode="FA1"):
    """The ElastoDyn tower mode shape as a ModeShape on heights TowerBsHt .. TowerHt (m).

    path: an ElastoDyn main file (heights, and the tower file unless tower_file is given), or
    a tower file alone (then heights are the fraction of the tower, 0..1); mode: "FA1", "FA2",
    "SS1" or "SS2".
    """
    mode = str(mode).upper()
    if mode not in MODES:
        raise StcError(f"mode must be one of {', '.join(MODES)}, got {mode!r}", field="mode")
    if is_tower_file(path):
        tower_file, base, top = path, 0.0, 1.0
    else:
        main = read_elastodyn(path)
        base, top = main["TowerBsHt"], main["TowerHt"]
        tower_file = tower_file or main["TwrFile"]
        if tower_file is None:
            raise DeckError(path, None, "TwrFile", "tower file not found",
                            expected="it next to the main file, or given as tower_file")
    coeffs = read_elastodyn_tower(tower_file)
    if mode not in coeffs:
        raise DeckError(tower_file, None, f"{MODES[mode]}(2)", f"mode {mode} not in the file")
    return polynomial(coeffs[mode], base=base, top=top, source=str(tower_file), label=mode)


# ----------------------------------------------------------------------------- tables
def from_table(heights, shapes, *, source="", label="table"):
    """A ModeShape interpolating (height, shape) pairs (PCHIP), normalised to 1 at the top.

    heights: distinct finite values (any order; sorted here); shapes: the shape at each
    height, not zero at the highest one.
    """
    from scipy.interpolate import PchipInterpolator
    z = np.asarray(heights, dtype=float).ravel()
    p = np.asarray(shapes, dtype=float).ravel()
    if z.size != p.size or z.size < 2:
        raise StcError(f"a mode-shape table needs at least two (height, shape) pairs of equal "
                       f"length, got {z.size} heights and {p.size} values", field="mode_shape")
    if not (np.all(np.isfinite(z)) and np.all(np.isfinite(p))):
        raise StcError("mode-shape table has non-finite values", field="mode_shape")
    order = np.argsort(z)
    z, p = z[order], p[order]
    if np.any(np.diff(z) <= 0):
        raise StcError(f"mode-shape table has repeated heights: {z[1:][np.diff(z) <= 0][:3]}",
                       field="mode_shape")
    if p[-1] == 0:
        raise StcError("mode shape is zero at the highest station: cannot normalise to 1 at the top",
                       field="mode_shape")
    p = p / p[-1]
    interp = PchipInterpolator(z, p, extrapolate=False)
    return ModeShape(interp, z[0], z[-1], source=source, label=label)


def read_table(path, *, label="table"):
    """A ModeShape from a text file of two columns, height and shape (spaces or commas).

    Lines that are empty, start with '#', or do not begin with two numbers (headers) are skipped.
    """
    rows = []
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            for line in fh:
                parts = line.replace(",", " ").split()
                if not parts or parts[0].startswith("#"):
                    continue
                try:
                    rows.append((fortran_number(parts[0]), fortran_number(parts[1])))
                except (ValueError, IndexError):
                    if rows:
                        raise DeckError(path, None, "", f"not two numbers: {line.strip()!r}",
                                        expected="rows of height and shape") from None
    except OSError as exc:
        raise DeckError(path, None, "", f"cannot read: {exc.strerror or exc}") from None
    if len(rows) < 2:
        raise DeckError(path, None, "", f"{len(rows)} (height, shape) rows",
                        expected="at least two rows of height and shape")
    z, p = np.array(rows).T
    return from_table(z, p, source=str(path), label=label)


def load(paths, *, mode="FA1"):
    """A ModeShape from files: an ElastoDyn main file and/or tower file, or a table.

    paths: one path or a list of one or two.  Two paths: an ElastoDyn main file and its tower
    file, in either order.  One path: detected by content (a main file follows its TwrFile).
    """
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    paths = [os.fspath(p) for p in paths]
    for p in paths:
        if not os.path.isfile(p):
            raise DeckError(p, None, "", "no such file")
    if len(paths) == 2:
        towers = [p for p in paths if is_tower_file(p)]
        mains = [p for p in paths if p not in towers]
        if len(towers) != 1 or len(mains) != 1:
            raise StcError(f"two mode-shape files must be an ElastoDyn main file and its tower "
                           f"file, got {paths}", field="mode_shape")
        return from_elastodyn(mains[0], tower_file=towers[0], mode=mode)
    if len(paths) != 1:
        raise StcError(f"give one or two mode-shape files, got {len(paths)}", field="mode_shape")
    path = paths[0]
    if is_tower_file(path) or is_main_file(path):
        return from_elastodyn(path, mode=mode)
    return read_table(path)


def mac(phi_a, phi_b):
    """Modal assurance criterion of two mode-shape vectors sampled at the same points (Eq. 26)."""
    a, b = np.asarray(phi_a, float).ravel(), np.asarray(phi_b, float).ravel()
    if a.size != b.size or a.size == 0:
        raise StcError(f"MAC needs two vectors of equal length, got {a.size} and {b.size}")
    return float(abs(a @ b) ** 2 / ((a @ a) * (b @ b)))        # Eq. 26
