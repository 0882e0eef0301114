"""Prescribed kinematics of the paper's three validation cases (Section 3), reproducible (seeded).

``tower_case``, ``blade_case`` and ``semisub_case`` return a ``Kinematics``: the motion of node P
(spring-damper attachment) and node T (inerter terminal) of every mesh point as analytic sums of
sinusoids, so that velocity and acceleration are the exact time derivatives of the displacement
and the motion can be evaluated at any time (in particular at every RK4 stage time, with no
interpolation).  All vectors are in the global frame (z up); ``orient`` is the direction cosine
matrix R with v_local = R v_global, ``omega``/``alpha`` the global rotational velocity and
acceleration, as OpenFAST's meshes give them.

Cases (the values used and their sources are in ``Kinematics.description``):

* tower: IEA 15 MW on monopile in DLC 1.6 (Appendix B, Table B.1): rotor loads from the rated
  wind (10.59 m/s, normal turbulence, Kaimal Eq. B.1) and wave loads from the extreme sea
  (Hs = 9.25 m, Tp = 15.79 s, gamma = 1.708, JONSWAP Eqs. B.2-B.4) drive the first two fore-aft
  and side-side tower modes (ElastoDyn mode shapes of decks/rosco-iea15); P at the tower top,
  T 28.9 m below it; rotations from the mode-shape slopes.
* blade: rotor at the rated 7.56 rpm; P at each blade root (hub radius 3.97 m), T 28.9 m out
  along the blade; flap and edge motion of the first flap (0.555 Hz) and edge (0.642 Hz) modes.
* semisub: OC4 DeepCwind heave in a JONSWAP sea (Hs = 1.79 m, Tp = 10 s, gamma = 1), one point
  per offset column, T at P, gravity along the damper axis (the start-up of the paper's Fig. 7).

Random phases come from ``numpy.random.default_rng`` seeded with (seed, case), so a seed gives
the same history on every machine.  ``Kinematics.kin(times)`` is vectorised and chunked; for a
uniform grid of times it uses the exact angle-addition e^{iw(t_b + j h)} = e^{iw t_b} e^{iw j h}
per block, which turns the sum into one matrix product per block of times.
"""
import math

import numpy as np

from ..errors import StcError
from ..core.inputs import Inputs
from ..io.motion import jonswap, kaimal

G = 9.80665
GRAVITY = np.array([0.0, 0.0, -G])
KIN_FIELDS = ("disp_p", "orient_p", "vel_p", "omega_p", "acc_p", "alpha_p",
              "disp_t", "orient_t", "vel_t", "omega_t", "acc_t", "alpha_t")

# -- IEA-15-240-RWT, monopile: ElastoDyn deck of decks/rosco-iea15 -----------------------------
# IEA-15-240-RWT-Monopile_ElastoDyn.dat
IEA15_TOWER_HT = 144.386      # TowerHt (m above MSL)
IEA15_TOWER_BS_HT = 15.0      # TowerBsHt (m above MSL)
IEA15_HUB_RAD = 3.97          # HubRad (m)
IEA15_TIP_RAD = 120.97        # TipRad (m)
IEA15_RNA_MASS = 69131.0 + 644857.0 + 28249.0 + 3 * 68400.0   # HubMass + NacMass + YawBrMass + 3 blades (paper: 68.4 Mg)
# IEA-15-240-RWT-Monopile_ElastoDyn_tower.dat: TwFAM1Sh(2..6), TwFAM2Sh, TwSSM1Sh, TwSSM2Sh
TOWER_MODE_COEFFS = {
    "fa1": (1.0377660838683098, 0.14367497067740218, -0.6087342932947762, 0.6050321437920416, -0.17773890504297743),
    "fa2": (3.6619703942585584, -0.6362329125709312, -3.352338066111203, 1.862441256493459, -0.5358406720698833),
    "ss1": (1.0355977303127373, 0.144262544887795, -0.6068380268777367, 0.6037336433475208, -0.1767558916703165),
    "ss2": (3.1034243537167785, -0.453171119027356, -2.7211379356509307, 1.5961868269627295, -0.5253021260012212),
}
# ... its distributed properties: HtFract, TMassDen (kg/m), for the generalized (modal) masses
TOWER_MASS_DEN = np.array([
    (0.000000000000000E+00, 1.031484441173360E+04), (1.004745490238510E-01, 1.031484441173360E+04),
    (1.004822778353140E-01, 9.523818531177400E+03), (2.009490980477020E-01, 9.453084405718950E+03),
    (2.009568268591660E-01, 8.761306059261840E+03), (3.014236470715530E-01, 8.333524388530640E+03),
    (3.014313758830170E-01, 7.943339505959190E+03), (4.018981960954040E-01, 7.428459476674180E+03),
    (4.019059249068680E-01, 7.087214160266680E+03), (5.023727451192560E-01, 6.538098082624470E+03),
    (5.023804739307190E-01, 6.197174861548130E+03), (6.028472941431070E-01, 5.616516314866140E+03),
    (6.028550229545700E-01, 5.253477923437150E+03), (7.033218431669580E-01, 4.910275969995680E+03),
    (7.033295719784210E-01, 4.334167603205980E+03), (8.037963921908090E-01, 4.232816565257490E+03),
    (8.038041210022720E-01, 3.673387789838780E+03), (9.042709412146600E-01, 3.577282612388080E+03),
    (9.042786700261230E-01, 4.120141253172980E+03), (1.000000000000000E+00, 4.074837331422720E+03)])
# IEA-15-240-RWT_ElastoDyn_blade.dat (IEAWindTask37/IEA-15-240-RWT, OpenFAST/IEA-15-240-RWT):
# BldFl1Sh(2..6), BldEdgSh(2..6); BldFlDmp1 = BldEdDmp1 = 3 %
BLADE_MODE_COEFFS = {
    "flap": (0.013253949170547142, 2.0969905409500766, -2.1551003508095734, 1.7659262841662073, -0.7210704234772579),
    "edge": (-0.017374330365441948, 3.0497818094928792, -3.7004075077120575, 2.5651437910431514, -0.8971437624585316),
}
# ... and from its BMassDen over the 117 m span: generalized mass int(mu phi^2) and
# int(mu phi) (kg) of the two modes (trapezoidal rule, 4001 points)
BLADE_MODAL_MASS = {"flap": 1880.3, "edge": 2325.0}
BLADE_MODAL_LOAD = {"flap": 5031.0, "edge": 5803.7}


def mode_shape(coeffs, x, derivative=0):
    """ElastoDyn polynomial mode shape phi(x) = sum_{i=2..6} a_i x^i (or its 1st/2nd derivative in x)."""
    x = np.asarray(x, dtype=float)
    out = np.zeros_like(x)
    for i, a in enumerate(coeffs, start=2):
        if derivative == 0:
            out = out + a * x ** i
        elif derivative == 1:
            out = out + a * i * x ** (i - 1)
        else:
            out = out + a * i * (i - 1) * x ** (i - 2)
    return out


def read_elastodyn_values(path):
    """The ``VALUE NAME - description`` lines of an ElastoDyn file as {NAME: VALUE string}."""
    values = {}
    with open(path, "r", encoding="utf-8", errors="replace") as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 2 and not line.lstrip().startswith(("---", "!", "#")):
                values.setdefault(parts[1], parts[0])
    return values


# -- sums of sinusoids with exact derivatives --------------------------------------------------
class HarmonicSum:
    """q_j(t) = Re sum_n C[n, j] exp(i w_n t) for M signals j, with exact 1st and 2nd derivatives.

    ``omega`` (N,) rad/s, ``coef`` (N, M) complex.  Calling it with times (n,) returns
    (q, qd, qdd), each (n, M).  Work is chunked (memory bounded by ~``chunk`` points at a time).
    """

    BLOCK = 2048

    def __init__(self, omega, coef, chunk=2 ** 18):
        self.omega = np.asarray(omega, dtype=float).reshape(-1)
        coef = np.asarray(coef, dtype=complex)
        self.coef = coef.reshape(len(self.omega), -1)
        self.chunk = int(chunk)
        w = self.omega[:, None]
        # derivative coefficients: d/dt e^{iwt} = i w e^{iwt}
        self._d = np.concatenate([self.coef, 1j * w * self.coef, -(w ** 2) * self.coef], axis=1)
        self._table = None

    @property
    def n_signals(self):
        return self.coef.shape[1]

    def variance(self):
        """Time-average variance of each signal, sum |C|^2 / 2 (distinct frequencies)."""
        return 0.5 * np.sum(np.abs(self.coef) ** 2, axis=0)

    def __call__(self, times, fast=True):
        t = np.asarray(times, dtype=float).reshape(-1)
        n, m = len(t), self.n_signals
        out = np.empty((n, 3 * m))
        if n == 0:
            return out[:, :m], out[:, m:2 * m], out[:, 2 * m:]
        h = self._uniform_step(t) if fast else None
        if h is not None:
            self._fast(t, h, out)
        else:
            self._direct(t, out)
        return out[:, :m], out[:, m:2 * m], out[:, 2 * m:]

    def _uniform_step(self, t):
        """The step h when t is uniform so that e^{iw j h} may stand for e^{iw (t_j - t_0)}."""
        if len(t) < 2 * self.BLOCK:
            return None
        h = (t[-1] - t[0]) / (len(t) - 1)
        if not h > 0:
            return None
        if self._table is not None and abs(self._table[0] - h) <= 1e-12 * h:
            h = self._table[0]       # the cached table's step (chunks of one grid differ by rounding)
        dev = np.max(np.abs(t - (t[0] + h * np.arange(len(t)))))
        # phase error of the angle addition below: w_max * 2 dev (rad); keep it below 1e-10
        if np.max(np.abs(self.omega)) * 2.0 * dev > 1e-10:
            return None
        return h

    def _direct(self, t, out):
        step = max(1, 2 ** 21 // max(1, len(self.omega)))
        d = self._d
        w_cs = np.concatenate([d.real, -d.imag], axis=0)           # Re(D e^{iθ}) = cos θ D_r - sin θ D_i
        for s in range(0, len(t), step):
            th = np.multiply.outer(t[s:s + step], self.omega)
            out[s:s + step] = np.concatenate([np.cos(th), np.sin(th)], axis=1) @ w_cs

    def _fast(self, t, h, out):
        L = self.BLOCK
        if self._table is None or self._table[0] != h:
            e = np.exp(1j * np.multiply.outer(h * np.arange(L), self.omega))  # e^{i w j h}
            self._table = (h, np.ascontiguousarray(e.real), np.ascontiguousarray(e.imag))
        _, er, ei = self._table
        n = len(t)
        nm = self._d.shape[1]
        per = max(1, self.chunk // L)          # blocks per matrix product
        starts = np.arange(0, n, L)
        for g0 in range(0, len(starts), per):
            sb = starts[g0:g0 + per]
            # block coefficients D e^{i w t_b}, (N, K, 3M) -> (N, K*3M)
            rot = np.exp(1j * np.multiply.outer(self.omega, t[sb]))
            b = (self._d[:, None, :] * rot[:, :, None]).reshape(len(self.omega), -1)
            res = (er @ b.real - ei @ b.imag).reshape(L, len(sb), nm)
            for k, s in enumerate(sb):
                e = min(n, s + L)
                out[s:e] = res[:e - s, k, :]


def _bins(f_lo, f_hi, n_log, dense):
    """Frequency bin edges (Hz): log-spaced over [f_lo, f_hi] plus linear ones over dense ranges."""
    edges = [np.geomspace(f_lo, f_hi, n_log + 1)]
    for a, b, n in dense:
        a, b = max(a, f_lo), min(b, f_hi)
        if b > a and n > 0:
            edges.append(np.linspace(a, b, n + 1))
    e = np.unique(np.concatenate(edges))
    keep = np.concatenate([[True], np.diff(e) > 1e-9 * e[1:]])
    return e[keep]


def _components(rng, edges):
    """One frequency per bin, uniform within it (no two sums share a period); returns f, df (Hz)."""
    lo, hi = edges[:-1], edges[1:]
    return lo + rng.random(len(lo)) * (hi - lo), hi - lo


def _phasors(rng, n):
    return np.exp(1j * rng.uniform(0.0, 2.0 * math.pi, n))


def _sdof(f, fn, zeta):
    """Dynamic amplification 1 / (1 - r^2 + 2 i zeta r) of a mode for forcing e^{i w t}."""
    r = np.asarray(f) / fn
    return 1.0 / (1.0 - r * r + 2j * zeta * r)


def wavenumber(f, depth, g=G):
    """Linear-wave number k (rad/m) of frequency f (Hz) in water of ``depth`` (m): w^2 = g k tanh(k d)."""
    w2 = (2.0 * math.pi * np.asarray(f, dtype=float)) ** 2
    k = w2 / g / np.sqrt(np.tanh(w2 * depth / g))      # Eckart's approximation, then Newton
    for _ in range(4):
        th = np.tanh(k * depth)
        k = k - (g * k * th - w2) / (g * th + g * k * depth * (1.0 - th * th))
    return k


# -- rotations -----------------------------------------------------------------------------------
# Vectors are kept component-major, (3, n), while they are computed (contiguous elementwise work);
# the outputs are (n, n_points, 3).
def _rot(axis, ang):
    """Active rotation matrix about coordinate axis 0/1/2 by the angle ``ang`` (rad) -> (3, 3)."""
    c, s = math.cos(ang), math.sin(ang)
    r = np.eye(3)
    i, j = ((1, 2), (2, 0), (0, 1))[axis]
    r[i, i] = r[j, j] = c
    r[i, j] = -s
    r[j, i] = s
    return r


def _cross(a, b):
    """Cross product of component-major vectors (3, ...)."""
    return np.stack([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _chain(steps, n):
    """Columns of Q = A_1(th_1) A_2(th_2) ... (active elementary rotations) and its exact rates.

    ``steps``: (axis, th, th', th'') with arrays (n,) or scalars.  Returns (cols, omega, alpha),
    each component-major (3, n): cols[r] = Q e_r is local axis r in global coordinates,
    omega = sum_k th_k' u_k with u_k = Q_{<k} e_{a_k} and alpha = sum_k (th_k'' u_k + th_k' omega_{<k} x u_k).
    """
    cols = [np.broadcast_to(e[:, None], (3, n)) for e in np.eye(3)]
    w = np.zeros((3, n))
    a = np.zeros((3, n))
    for axis, th, d1, d2 in steps:
        th, d1, d2 = (np.broadcast_to(np.asarray(x, dtype=float), (n,)) for x in (th, d1, d2))
        u = cols[axis]
        a = a + d2 * u + d1 * _cross(w, u)
        w = w + d1 * u
        i, j = ((1, 2), (2, 0), (0, 1))[axis]
        c, s = np.cos(th), np.sin(th)
        # Q A_axis(th) mixes only columns i and j: (Q A) e_i = c Q e_i + s Q e_j, (Q A) e_j = c Q e_j - s Q e_i
        cols[i], cols[j] = cols[i] * c + cols[j] * s, cols[j] * c - cols[i] * s
    return cols, w, a


def _dcm(cols):
    """R = Q^T (v_local = R v_global) as (n, 3, 3) from the columns of Q: row r of R is Q e_r."""
    return np.ascontiguousarray(np.stack(cols).transpose(2, 0, 1))


def rotation_chain(steps, n):
    """Orientation and exact rates of Q = A_1(th_1) A_2(th_2) ... (active rotations, local to global).

    ``steps``: list of (axis, th, th', th'') with arrays (n,) or scalars.  Returns R = Q^T (the
    DCM, v_local = R v_global) (n, 3, 3), omega and alpha (global, (n, 3)).
    """
    cols, w, a = _chain(steps, n)
    return _dcm(cols), w.T.copy(), a.T.copy()


# -- the Kinematics object ---------------------------------------------------------------------
def _times(times):
    t = np.asarray(times, dtype=float)
    if t.ndim == 0:
        t = t.reshape(1)
    if t.ndim != 1:
        raise StcError(f"kinematics: times must be a 1-D array (s), got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise StcError("kinematics: times contain non-finite values")
    return t


def _slice(mq, s, e):
    return {k: tuple(a[s:e] for a in v) for k, v in mq.items()}


class Kinematics:
    """Prescribed motion of P and T for ``n_points`` mesh points.

    Attributes: ``name``, ``n_points``, ``t_offset`` (T relative to P in the local frame, (3,) m),
    ``gravity`` (global, (3,) m/s^2), ``rotations`` (False: constant reference orientation,
    zero rotational rates, same translations), ``duration`` (s, the nominal length),
    ``params`` (the values used), ``description`` (the values and their sources),
    ``ref_pos_p``/``ref_pos_t`` (reference positions, global, (n_points, 3)),
    ``ref_orient`` (reference DCM of P, (n_points, 3, 3)).
    """

    CHUNK = 2 ** 15         # times per assembly pass (keeps the temporaries in cache)

    def __init__(self, *, name, n_points, t_offset, params, description, rotations, duration,
                 evaluate, modal, ref_pos_p, ref_orient, ref_pos_t, gravity=GRAVITY):
        self.name = name
        self.n_points = int(n_points)
        self.t_offset = np.asarray(t_offset, dtype=float)
        self.gravity = np.asarray(gravity, dtype=float)
        self.params = dict(params)
        self.description = description
        self.rotations = bool(rotations)
        self.duration = float(duration)
        self.ref_pos_p = np.asarray(ref_pos_p, dtype=float)
        self.ref_pos_t = np.asarray(ref_pos_t, dtype=float)
        self.ref_orient = np.asarray(ref_orient, dtype=float)
        self._evaluate = evaluate
        self._modal = modal

    def __repr__(self):
        return (f"<Kinematics {self.name}: {self.n_points} point(s), rotations={self.rotations}, "
                f"duration={self.duration:g} s>")

    def kin(self, times, fields=None, points=None):
        """Motion at ``times`` (s): {field: array} with (n, n_points, 3) or (n, n_points, 3, 3).

        ``fields``: names among disp_p, orient_p, vel_p, omega_p, acc_p, alpha_p and the same
        with _t (default all).  ``points``: indices of the mesh points to return (default all;
        the arrays then have len(points) points).  Memory is about 8 n n_points (9 per
        orientation, 3 per vector) bytes: evaluate very long histories by slices of times.
        """
        t = _times(times)
        pts = list(range(self.n_points)) if points is None else [int(i) for i in np.atleast_1d(points)]
        if not pts or any(not 0 <= i < self.n_points for i in pts):
            raise StcError(f"kinematics: points must be indices in 0..{self.n_points - 1}, got {points!r}")
        if fields is None:
            want = set(KIN_FIELDS)
        else:
            want = set([fields] if isinstance(fields, str) else fields)
            bad = sorted(want - set(KIN_FIELDS))
            if bad:
                raise StcError(f"kinematics: unknown field(s) {', '.join(bad)}; fields: {', '.join(KIN_FIELDS)}")
        names = [k for k in KIN_FIELDS if k in want]
        mq = self._modal(t)
        if len(t) <= self.CHUNK:
            out = self._evaluate(t, want, mq, pts)
            return {k: out[k] for k in names}
        out = {k: np.empty((len(t), len(pts), 3, 3) if k.startswith("orient") else (len(t), len(pts), 3))
               for k in names}
        for s in range(0, len(t), self.CHUNK):
            e = min(len(t), s + self.CHUNK)
            part = self._evaluate(t[s:e], want, _slice(mq, s, e), pts)
            for k in names:
                out[k][s:e] = part[k]
        return out

    __call__ = kin

    def inputs(self, times):
        """An ``Inputs(n_points, n_times=len(times))`` history with every motion field set."""
        t = _times(times)
        u = Inputs(self.n_points, n_times=len(t))
        for name, arr in self.kin(t).items():
            setattr(u, name, np.ascontiguousarray(arr))
        return u

    def modal(self, times):
        """The modal coordinates driving the case: {name: (q, q', q'')}, arrays (n,) or (n, n_points)."""
        return self._modal(_times(times))

    def axis_samples(self, times, axis, point=0, chunk=2 ** 18):
        """Motion of P and T along local axis ``axis`` (0/1/2 or "x"/"y"/"z") of mesh point ``point``.

        The local axis is row ``axis`` of P's orientation at each time (the constant reference
        orientation when rotations=False); returns {u1, v1, a1, u2, v2, a2, g} arrays (n,): the
        projections of P's (terminal 1) and T's (terminal 2) global displacement, velocity and
        acceleration, and of gravity, on that axis: the terminals of the Eq. 25 reference model.
        """
        ax = self._axis(axis)
        if not 0 <= int(point) < self.n_points:
            raise StcError(f"kinematics: point must be in 0..{self.n_points - 1}, got {point}")
        t = _times(times)
        names = ("u1", "v1", "a1", "u2", "v2", "a2")
        out = {k: np.empty(len(t)) for k in names + ("g",)}
        fields = ("disp_p", "vel_p", "acc_p", "disp_t", "vel_t", "acc_t")
        for s in range(0, len(t), chunk):
            sl = slice(s, s + chunk)
            if self.rotations:
                d = self.kin(t[sl], fields + ("orient_p",), points=[point])
                e = d["orient_p"][:, 0, ax, :]
                for key, f in zip(names, fields):
                    out[key][sl] = np.einsum("ij,ij->i", e, d[f][:, 0, :])
                out["g"][sl] = e @ self.gravity
            else:                    # constant orientation: the reference one
                d = self.kin(t[sl], fields, points=[point])
                e = self.ref_orient[point, ax]
                for key, f in zip(names, fields):
                    out[key][sl] = d[f][:, 0, :] @ e
                out["g"][sl] = e @ self.gravity
        return out

    def terminals(self, axis, point=0):
        """(terminal1, terminal2) callables ``times -> (u, v, a)`` for ``reference.simulate_network``
        (see ``axis_samples``; the samples of the last times asked are cached for the other)."""
        cache = {}

        def samples(times):
            t = _times(times)
            if "t" not in cache or cache["t"].shape != t.shape or not np.array_equal(cache["t"], t):
                cache.update(t=t.copy(), s=self.axis_samples(t, axis, point))
            return cache["s"]

        def terminal1(times):
            s = samples(times)
            return s["u1"], s["v1"], s["a1"]

        def terminal2(times):
            s = samples(times)
            return s["u2"], s["v2"], s["a2"]

        return terminal1, terminal2

    def gravity_along(self, axis, point=0, times=None):
        """Gravity component (m/s^2) along local axis ``axis`` of P's frame: a float for the
        reference orientation (rotations=False, or times=None), else an array over ``times``."""
        ax = self._axis(axis)
        if times is None or not self.rotations:
            return float(self.ref_orient[point, ax] @ self.gravity)
        return self.axis_samples(times, ax, point)["g"]

    def time_grid(self, dt, duration=None):
        """Uniform times 0, dt, ..., duration (s)."""
        dur = self.duration if duration is None else float(duration)
        if not dt > 0:
            raise StcError(f"kinematics: dt must be > 0, got {dt!r}")
        return np.arange(int(round(dur / dt)) + 1) * float(dt)

    def write_motion(self, path, times, **kwargs):
        """Write the motion at ``times`` as a motion file (``stc_tmdi.motion.write_motion``):
        the file ``stc-tmdi run --motion`` reads."""
        from ..io.motion import write_motion
        t = _times(times)
        kwargs.setdefault("description", self.description.splitlines()[0])
        write_motion(path, t, self.inputs(t), **kwargs)

    @staticmethod
    def _axis(axis):
        if isinstance(axis, str) and axis.lower() in ("x", "y", "z"):
            return "xyz".index(axis.lower())
        if axis in (0, 1, 2):
            return int(axis)
        raise StcError(f"kinematics: axis must be 0, 1, 2 or x, y, z; got {axis!r}")


def _merge_params(defaults, overrides, case):
    bad = sorted(set(overrides) - set(defaults))
    if bad:
        raise StcError(f"{case}: unknown parameter(s) {', '.join(bad)}; parameters: {', '.join(defaults)}")
    p = dict(defaults)
    for k, v in overrides.items():
        if isinstance(defaults[k], (bool, str, tuple)):
            p[k] = v
            continue
        try:
            p[k] = float(v)
        except (TypeError, ValueError):
            raise StcError(f"{case}: parameter {k} must be a number, got {v!r}") from None
        if not math.isfinite(p[k]):
            raise StcError(f"{case}: parameter {k} must be finite, got {v!r}")
    return p


def _positive(p, case, *names):
    for k in names:
        if not p[k] > 0:
            raise StcError(f"{case}: parameter {k} must be > 0, got {p[k]!r}")


def _count(p, case, *names):
    for k in names:
        if not (p[k] == int(p[k]) and p[k] >= 1):
            raise StcError(f"{case}: parameter {k} must be a positive integer, got {p[k]!r}")
        p[k] = int(p[k])


def _zeros(want, n, npt):
    return {k: np.zeros((n, npt, 3, 3) if k.startswith("orient") else (n, npt, 3)) for k in want}


# -- tower: IEA 15 MW on monopile, DLC 1.6 -------------------------------------------------------
TOWER_DEFAULTS = {
    "tower_height": IEA15_TOWER_HT, "tower_base": IEA15_TOWER_BS_HT, "h": 28.9,
    "f_fa1": 0.179, "f_fa2": 1.225, "f_ss1": 0.175, "f_ss2": 1.276,
    "zeta_fa1": 0.05, "zeta_fa2": 0.01, "zeta_ss1": 0.01, "zeta_ss2": 0.01,
    "rna_mass": IEA15_RNA_MASS,
    "u_hub": 10.59, "turb": "ntm", "rotor_radius": IEA15_TIP_RAD, "rho_air": 1.225, "ct": 0.8,
    "rated_power": 15.0e6, "rotor_rpm": 7.56,
    "hs": 9.25, "tp": 15.79, "gamma": 1.708, "water_depth": 30.0, "pile_diameter": 10.0,
    "cm": 2.0, "rho_water": 1025.0, "wave_participation": 0.03, "wave_ss_fraction": 0.3,
    "std_fa": 0.30, "std_ss": 0.15, "mean_fa": 0.0, "mean_ss": 0.0,
    "f_min": 0.004, "f_max": 3.0, "n_log": 80, "n_peak": 40, "n_wave": 30,
}
TOWER_MODES = ("fa1", "fa2", "ss1", "ss2")


def tower_modal_mass(coeffs, length, rna_mass, n=2001):
    """Generalized mass (kg) of a tower mode: int mu phi^2 dz over the deck's TMassDen plus the RNA."""
    x = np.linspace(0.0, 1.0, n)
    mu = np.interp(x, TOWER_MASS_DEN[:, 0], TOWER_MASS_DEN[:, 1])
    phi = mode_shape(coeffs, x)
    return float(np.trapezoid(mu * phi ** 2, x * length) + rna_mass * mode_shape(coeffs, 1.0) ** 2)


def tower_case(seed=0, duration=500.0, rotations=True, **overrides):
    """Tower-top TMDI of the paper's Fig. 5: IEA 15 MW on monopile in DLC 1.6.

    P is the tower top (TowerHt above MSL), T is ``h`` = 28.9 m below it; local axes = global
    (x fore-aft, y side-side, z up) at rest.  Loads shaped by the Appendix B spectra drive the
    first two fore-aft (FA) and side-side (SS) tower modes:

    * rotor: thrust dT = rho A C_T U u' (FA) and aerodynamic torque dQ = 2 (P/Omega) u'/U
      (SS, through the mode-shape slope at the top), with u' the rotor-averaged longitudinal
      turbulence: Kaimal S_x of Eq. B.1 (normal turbulence) times the admittance
      1/(1 + (2 f sqrt(A)/U)^(4/3))^2 of the rotor disc of area A;
    * waves: JONSWAP (Eqs. B.2-B.4) elevation through the linear-wave inertia (Morison) force
      on the monopile, rho_w C_M (pi D^2/4) g tanh(k d) per metre of elevation, times the
      participation ``wave_participation`` in each mode; SS sees ``wave_ss_fraction`` of it
      from an independent sea (spreading and misalignment);
    * each mode q_j = F_j / (m_j w_j^2 (1 - r^2 + 2 i zeta_j r)), m_j from the deck's mass
      distribution and the RNA mass; the FA and SS sums are then scaled to the tower-top
      standard deviations ``std_fa`` and ``std_ss``.

    The displacement at height fraction x of the flexible tower is sum_j phi_j(x) q_j (phi_j(1)
    = 1); rotations from the slopes: the frame at P or T is Ry(theta_FA) Rx(-theta_SS) with
    theta = sum_j phi_j'(x) q_j / L.  ``overrides``: any key of ``TOWER_DEFAULTS``.
    """
    case = "tower_case"
    p = _merge_params(TOWER_DEFAULTS, overrides, case)
    _positive(p, case, "tower_height", "h", "f_fa1", "f_fa2", "f_ss1", "f_ss2", "zeta_fa1", "zeta_fa2",
              "zeta_ss1", "zeta_ss2", "u_hub", "rotor_radius", "hs", "tp", "gamma", "water_depth",
              "pile_diameter", "std_fa", "std_ss", "f_min", "f_max")
    _count(p, case, "n_log", "n_peak", "n_wave")
    length = p["tower_height"] - p["tower_base"]
    if not 0 < p["h"] < length:
        raise StcError(f"{case}: h must be in (0, {length:g}) m (the flexible tower), got {p['h']:g}")
    if p["turb"] not in ("ntm", "etm"):
        raise StcError(f"{case}: turb must be ntm or etm, got {p['turb']!r}")
    x_t = 1.0 - p["h"] / length
    rng = np.random.default_rng([int(seed), 1])
    fn = {j: p[f"f_{j}"] for j in TOWER_MODES}
    zeta = {j: p[f"zeta_{j}"] for j in TOWER_MODES}

    # frequencies: log bins, plus dense bins over +-8 zeta of each resonance and the wave peak
    dense = [(fn[j] * (1 - 8 * zeta[j]), fn[j] * (1 + 8 * zeta[j]), p["n_peak"]) for j in TOWER_MODES]
    fp = 1.0 / p["tp"]
    dense.append((0.5 * fp, 3.0 * fp, p["n_wave"]))
    f, df = _components(rng, _bins(p["f_min"], p["f_max"], p["n_log"], dense))
    ph_u, ph_w, ph_ws = _phasors(rng, len(f)), _phasors(rng, len(f)), _phasors(rng, len(f))

    # source amplitudes (one-sided spectra: a = sqrt(2 S df)) and their gains
    area = math.pi * p["rotor_radius"] ** 2
    chi = 1.0 / (1.0 + (2.0 * f * math.sqrt(area) / p["u_hub"]) ** (4.0 / 3.0))
    a_u = np.sqrt(2.0 * kaimal(f, u_hub=p["u_hub"], comp="x", turb=p["turb"]) * df) * chi   # Eq. B.1
    a_eta = np.sqrt(2.0 * jonswap(f, hs=p["hs"], tp=p["tp"], gamma=p["gamma"]) * df)      # Eqs. B.2-B.4
    thrust_gain = p["rho_air"] * area * p["ct"] * p["u_hub"]                                # N per m/s
    torque_gain = 2.0 * p["rated_power"] / (p["rotor_rpm"] * math.pi / 30.0) / p["u_hub"]   # N m per m/s
    kd = wavenumber(f, p["water_depth"]) * p["water_depth"]
    wave_gain = p["rho_water"] * p["cm"] * math.pi * p["pile_diameter"] ** 2 / 4.0 * G * np.tanh(kd)

    coef, wind_part = {}, {}
    for j in TOWER_MODES:
        cj = TOWER_MODE_COEFFS[j]
        hj = _sdof(f, fn[j], zeta[j]) / (tower_modal_mass(cj, length, p["rna_mass"]) * (2 * math.pi * fn[j]) ** 2)
        if j.startswith("fa"):
            wind = mode_shape(cj, 1.0) * thrust_gain * a_u * ph_u
            wave = p["wave_participation"] * wave_gain * a_eta * ph_w
        else:
            wind = mode_shape(cj, 1.0, 1) / length * torque_gain * a_u * ph_u
            wave = p["wave_participation"] * p["wave_ss_fraction"] * wave_gain * a_eta * ph_ws
        wind_part[j] = hj * wind
        coef[j] = hj * (wind + wave)
    stats = {}
    for d in ("fa", "ss"):
        j1, j2 = d + "1", d + "2"
        scale = p[f"std_{d}"] / math.sqrt(0.5 * np.sum(np.abs(coef[j1] + coef[j2]) ** 2))   # phi_j(1) = 1
        coef[j1], coef[j2] = coef[j1] * scale, coef[j2] * scale
        stats[d] = {"wind": 0.5 * np.sum(np.abs(scale * (wind_part[j1] + wind_part[j2])) ** 2) / p[f"std_{d}"] ** 2,
                    "mode2": 0.5 * np.sum(np.abs(coef[j2]) ** 2) / p[f"std_{d}"] ** 2}
    hsum = HarmonicSum(2 * math.pi * f, np.stack([coef[j] for j in TOWER_MODES], axis=1))
    phi = {"p": {j: 1.0 for j in TOWER_MODES},
           "t": {j: float(mode_shape(TOWER_MODE_COEFFS[j], x_t)) for j in TOWER_MODES}}
    slope = {"p": {j: float(mode_shape(TOWER_MODE_COEFFS[j], 1.0, 1)) / length for j in TOWER_MODES},
             "t": {j: float(mode_shape(TOWER_MODE_COEFFS[j], x_t, 1)) / length for j in TOWER_MODES}}
    mean = {"fa1": p["mean_fa"], "fa2": 0.0, "ss1": p["mean_ss"], "ss2": 0.0}

    def modal(t):
        q, qd, qdd = hsum(t)
        return {j: (q[:, i] + mean[j], qd[:, i], qdd[:, i]) for i, j in enumerate(TOWER_MODES)}

    def evaluate(t, want, mq, pts):
        n = len(t)
        out = _zeros(want, n, 1)
        for node in ("p", "t"):
            ph, sl = phi[node], slope[node]
            for o, name in enumerate(("disp", "vel", "acc")):
                if f"{name}_{node}" in want:
                    out[f"{name}_{node}"][:, 0, 0] = ph["fa1"] * mq["fa1"][o] + ph["fa2"] * mq["fa2"][o]
                    out[f"{name}_{node}"][:, 0, 1] = ph["ss1"] * mq["ss1"][o] + ph["ss2"] * mq["ss2"][o]
            if not rotations:
                if f"orient_{node}" in want:
                    out[f"orient_{node}"][:] = np.eye(3)
                continue
            if want & {f"orient_{node}", f"omega_{node}", f"alpha_{node}"}:
                th_fa = [sl["fa1"] * mq["fa1"][o] + sl["fa2"] * mq["fa2"][o] for o in range(3)]
                th_ss = [-(sl["ss1"] * mq["ss1"][o] + sl["ss2"] * mq["ss2"][o]) for o in range(3)]
                cols, w, a = _chain([(1, *th_fa), (0, *th_ss)], n)
                if f"orient_{node}" in want:
                    out[f"orient_{node}"][:, 0] = _dcm(cols)
                if f"omega_{node}" in want:
                    out[f"omega_{node}"][:, 0] = w.T
                if f"alpha_{node}" in want:
                    out[f"alpha_{node}"][:, 0] = a.T
        return out

    top = np.array([0.0, 0.0, p["tower_height"]])
    w2 = (2 * math.pi * f) ** 2
    acc_std = {d: math.sqrt(0.5 * np.sum(np.abs(w2 * (coef[d + "1"] + coef[d + "2"])) ** 2)) for d in ("fa", "ss")}
    t_std = {d: math.sqrt(0.5 * np.sum(np.abs(phi["t"][d + "1"] * coef[d + "1"] + phi["t"][d + "2"] * coef[d + "2"]) ** 2))
             for d in ("fa", "ss")}
    sig_u = 0.096 * (0.75 * p["u_hub"] + 5.6) if p["turb"] == "ntm" else 0.11 * p["u_hub"]
    pt = phi["t"]
    desc = f"""\
tower: IEA 15 MW on monopile, DLC 1.6 (paper Appendix B, Table B.1), seed {seed}, rotations={rotations}
  P: tower top, {p['tower_height']:g} m above MSL (ElastoDyn TowerHt; TowerBsHt {p['tower_base']:g} m, flexible length L = {length:g} m);
  T: h = {p['h']:g} m below P (paper Sec. 3), height fraction x_T = {x_t:.4f}; local axes = global (x FA, y SS, z up).
  Mode shapes: ElastoDyn tower polynomials TwFAM1Sh, TwFAM2Sh, TwSSM1Sh, TwSSM2Sh (decks/rosco-iea15);
    phi at T: FA1 {pt['fa1']:.4f}, FA2 {pt['fa2']:.4f}, SS1 {pt['ss1']:.4f}, SS2 {pt['ss2']:.4f}.
  Frequencies (paper Table 1, OpenFAST column): FA1 {fn['fa1']:g} Hz, FA2 {fn['fa2']:g} Hz, SS1 {fn['ss1']:g} Hz, SS2 {fn['ss2']:g} Hz.
  Damping ratios: FA1 {zeta['fa1']:g} (deck TwrFADmp 1 % plus assumed aerodynamic damping at rated), FA2 {zeta['fa2']:g},
    SS1 {zeta['ss1']:g}, SS2 {zeta['ss2']:g} (deck TwrFADmp/TwrSSDmp 1 %).
  Generalized masses: deck TMassDen with the mode shapes plus the RNA mass {p['rna_mass']:.0f} kg at the top
    (HubMass + NacMass + YawBrMass of the deck + 3 blades of 68.4 Mg, paper Sec. 3).
  Wind: U = {p['u_hub']:g} m/s (rated), {p['turb'].upper()} sigma_u = {sig_u:.3f} m/s, Kaimal S_x (Eq. B.1),
    rotor-disc admittance 1/(1+(2 f sqrt(A)/U)^(4/3))^2, R = {p['rotor_radius']:g} m (TipRad); thrust rho A C_T U u' (C_T = {p['ct']:g}, assumed);
    SS from the torque 2 (P/Omega) u'/U (P = {p['rated_power'] / 1e6:g} MW, {p['rotor_rpm']:g} rpm) through the slope at the top.
  Waves: JONSWAP Hs = {p['hs']:g} m, Tp = {p['tp']:g} s, gamma = {p['gamma']:g} (Eqs. B.2-B.4); linear-wave inertia force on the
    {p['pile_diameter']:g} m monopile in {p['water_depth']:g} m of water (paper Sec. 4.1), C_M = {p['cm']:g}; modal participation
    {p['wave_participation']:g} (assumed: a mudline-clamped first mode near the wave-load centroid); SS: {p['wave_ss_fraction']:g} of it, independent sea.
  Scaled to tower-top std FA {p['std_fa']:g} m, SS {p['std_ss']:g} m (assumed realistic for DLC 1.6; mean FA {p['mean_fa']:g} m, SS {p['mean_ss']:g} m);
    variance shares: FA wind {stats['fa']['wind']:.2f}, 2nd mode {stats['fa']['mode2']:.4f}; SS wind {stats['ss']['wind']:.2f}, 2nd mode {stats['ss']['mode2']:.4f}.
  Result: P acceleration std FA {acc_std['fa']:.3f} m/s^2, SS {acc_std['ss']:.3f} m/s^2; T displacement std FA {t_std['fa']:.3f} m, SS {t_std['ss']:.3f} m.
  {len(f)} sinusoids, {f.min():.4f} to {f.max():.3f} Hz (log bins plus dense bins over each resonance and the wave peak)."""
    return Kinematics(name="tower", n_points=1, t_offset=(0.0, 0.0, -p["h"]), params=p,
                      description=desc, rotations=rotations, duration=duration, evaluate=evaluate,
                      modal=modal, ref_pos_p=top[None], ref_orient=np.eye(3)[None],
                      ref_pos_t=(top - [0.0, 0.0, p["h"]])[None])


# -- blades: IEA 15 MW rotor at rated speed ------------------------------------------------------
BLADE_DEFAULTS = {
    "rotor_rpm": 7.56, "hub_radius": IEA15_HUB_RAD, "blade_length": IEA15_TIP_RAD - IEA15_HUB_RAD,
    "h": 28.9, "n_blades": 3, "azimuth0": 0.0, "hub_height": IEA15_TOWER_HT,
    "f_flap": 0.555, "f_edge": 0.642, "zeta_flap": 0.10, "zeta_edge": 0.03,
    "std_flap_tip": 1.0, "std_edge_tip": 0.2, "edge_gravity": True,
    "u_hub": 10.59, "turb": "ntm",
    "f_min": 0.01, "f_max": 4.0, "n_log": 60, "n_peak": 40,
}


def blade_case(seed=0, duration=100.0, rotations=True, **overrides):
    """Blade-root TMDIs of the paper's Fig. 6: IEA 15 MW rotor spinning at the rated 7.56 rpm.

    Rotor axis along global x (downwind), hub fixed at (0, 0, hub_height), no tilt or precone.
    Blade k (k = 0, 1, 2) has azimuth psi_k = azimuth0 + 2 pi k / 3 + Omega t (psi = 0: pointing
    up); its frame is Q_k = Rx(psi_k): local z along the span, x flapwise (along the rotor axis,
    downwind), y edgewise (z x x; the blade moves towards -y).  P is the blade root (hub radius),
    T is ``h`` = 28.9 m out along the span, where the first flap and edge modes (ElastoDyn blade
    polynomials) deflect it by phi(x_T) q in local x and y and tilt it by their slopes.

    The modal coordinates q (tip deflections) respond as single modes (first flap and edge
    frequencies, damping zeta) to the longitudinal turbulence (Kaimal S_x, Eq. B.1, one
    independent realisation per blade), scaled to the tip standard deviations
    ``std_flap_tip`` and ``std_edge_tip``; the edge mode also carries the deterministic 1P
    response to gravity, g int(mu phi) sin(psi) / (m w^2 (1 - r^2 + 2 i zeta r)) with the blade's
    generalized mass and load (unscaled).  ``overrides``: any key of ``BLADE_DEFAULTS``.
    """
    case = "blade_case"
    p = _merge_params(BLADE_DEFAULTS, overrides, case)
    _positive(p, case, "rotor_rpm", "hub_radius", "blade_length", "h", "f_flap", "f_edge", "zeta_flap",
              "zeta_edge", "u_hub", "f_min", "f_max")
    _count(p, case, "n_blades", "n_log", "n_peak")
    if not 0 < p["h"] < p["blade_length"]:
        raise StcError(f"{case}: h must be in (0, {p['blade_length']:g}) m (the blade span), got {p['h']:g}")
    if p["turb"] not in ("ntm", "etm"):
        raise StcError(f"{case}: turb must be ntm or etm, got {p['turb']!r}")
    nb = p["n_blades"]
    big_omega = p["rotor_rpm"] * math.pi / 30.0
    length = p["blade_length"]
    x_t = p["h"] / length
    rng = np.random.default_rng([int(seed), 2])
    dense = [(p["f_flap"] * (1 - 8 * p["zeta_flap"]), p["f_flap"] * (1 + 8 * p["zeta_flap"]), p["n_peak"]),
             (p["f_edge"] * (1 - 8 * p["zeta_edge"]), p["f_edge"] * (1 + 8 * p["zeta_edge"]), p["n_peak"])]
    f, df = _components(rng, _bins(p["f_min"], p["f_max"], p["n_log"], dense))
    a_u = np.sqrt(2.0 * kaimal(f, u_hub=p["u_hub"], comp="x", turb=p["turb"]) * df)        # Eq. B.1
    h_fl = _sdof(f, p["f_flap"], p["zeta_flap"])
    h_ed = _sdof(f, p["f_edge"], p["zeta_edge"])
    psi0 = math.radians(p["azimuth0"]) + 2.0 * math.pi * np.arange(nb) / nb
    # 1P edgewise gravity: gravity along local y is -g sin(psi) = Re(i g e^{i psi}); the mode's
    # static response per unit acceleration is int(mu phi) / (m w^2)
    w_e = 2 * math.pi * p["f_edge"]
    grav = (G * BLADE_MODAL_LOAD["edge"] / (BLADE_MODAL_MASS["edge"] * w_e ** 2)
            * complex(_sdof(big_omega / (2 * math.pi), p["f_edge"], p["zeta_edge"]))) if p["edge_gravity"] else 0j
    coef = np.zeros((len(f) + 1, 2 * nb), dtype=complex)
    for k in range(nb):
        ph = _phasors(rng, len(f))                       # one turbulence history per blade
        cf, ce = h_fl * a_u * ph, h_ed * a_u * ph
        coef[:-1, k] = cf * p["std_flap_tip"] / math.sqrt(0.5 * np.sum(np.abs(cf) ** 2))
        coef[:-1, nb + k] = ce * p["std_edge_tip"] / math.sqrt(0.5 * np.sum(np.abs(ce) ** 2))
        coef[-1, nb + k] = 1j * grav * np.exp(1j * psi0[k])
    hsum = HarmonicSum(np.concatenate([2 * math.pi * f, [big_omega]]), coef)
    phi_fl, phi_ed = (float(mode_shape(BLADE_MODE_COEFFS[m], x_t)) for m in ("flap", "edge"))
    sl_fl, sl_ed = (float(mode_shape(BLADE_MODE_COEFFS[m], x_t, 1)) / length for m in ("flap", "edge"))
    r_p = p["hub_radius"]
    r_t = p["hub_radius"] + p["h"]
    hub = np.array([0.0, 0.0, p["hub_height"]])
    q_ref = [_rot(0, a) for a in psi0]
    wvec = np.array([big_omega, 0.0, 0.0])[:, None]

    def modal(t):
        q, qd, qdd = hsum(t)
        return {"flap": (q[:, :nb], qd[:, :nb], qdd[:, :nb]), "edge": (q[:, nb:], qd[:, nb:], qdd[:, nb:])}

    def evaluate(t, want, mq, pts):
        n = len(t)
        out = _zeros(want, n, len(pts))
        for ik, k in enumerate(pts):
            psi = psi0[k] + big_omega * t
            cb, wb, _ = _chain([(0, psi, big_omega, 0.0)], n)          # Q = Rx(psi), omega = Omega e_x
            e_ref = q_ref[k][:, 2:3]                                   # span axis at the reference azimuth
            rp = cb[2] * r_p                                           # P - hub, rigid; Omega constant
            if "disp_p" in want:
                out["disp_p"][:, ik] = (rp - e_ref * r_p).T
            if "vel_p" in want:
                out["vel_p"][:, ik] = _cross(wvec, rp).T
            if "acc_p" in want:
                out["acc_p"][:, ik] = _cross(wvec, _cross(wvec, rp)).T
            qf = [mq["flap"][o][:, k] for o in range(3)]
            qe = [mq["edge"][o][:, k] for o in range(3)]
            # T - hub = Q s, s = (phi_fl q_f, phi_ed q_e, r_t) local; its derivatives Q s', Q s''
            sg = [cb[0] * (phi_fl * qf[o]) + cb[1] * (phi_ed * qe[o]) for o in range(3)]
            sg[0] = sg[0] + cb[2] * r_t
            if "disp_t" in want:
                out["disp_t"][:, ik] = (sg[0] - e_ref * r_t).T
            if "vel_t" in want:       # w x Q s + Q s'
                out["vel_t"][:, ik] = (_cross(wvec, sg[0]) + sg[1]).T
            if "acc_t" in want:       # w x (w x Q s) + 2 w x Q s' + Q s''
                out["acc_t"][:, ik] = (_cross(wvec, _cross(wvec, sg[0])) + 2.0 * _cross(wvec, sg[1]) + sg[2]).T
            if not rotations:
                for node in ("p", "t"):
                    if f"orient_{node}" in want:
                        out[f"orient_{node}"][:, ik] = q_ref[k].T
                continue
            if "orient_p" in want:
                out["orient_p"][:, ik] = _dcm(cb)
            if "omega_p" in want:
                out["omega_p"][:, ik] = wb.T                            # alpha_p = 0: Omega is constant
            if want & {"orient_t", "omega_t", "alpha_t"}:
                th_f = [sl_fl * qf[o] for o in range(3)]
                th_e = [-sl_ed * qe[o] for o in range(3)]
                ct, wt, at = _chain([(0, psi, big_omega, 0.0), (1, *th_f), (0, *th_e)], n)
                if "orient_t" in want:
                    out["orient_t"][:, ik] = _dcm(ct)
                if "omega_t" in want:
                    out["omega_t"][:, ik] = wt.T
                if "alpha_t" in want:
                    out["alpha_t"][:, ik] = at.T
        return out

    desc = f"""\
blade: IEA 15 MW rotor at rated speed, one history per blade, seed {seed}, rotations={rotations}
  Rotor speed {p['rotor_rpm']:g} rpm (Omega = {big_omega:.5f} rad/s; IEA 15 MW rated, Gaertner et al. 2020), rotor axis global x,
    hub fixed at (0, 0, {p['hub_height']:g}) m (tower top), no tilt, precone or pitch; blades at azimuth {p['azimuth0']:g} + {360 / nb:g} k deg.
  P: blade root at the hub radius {r_p:g} m (ElastoDyn HubRad); T: {p['h']:g} m out along the span (paper Sec. 3),
    span fraction x_T = {x_t:.4f} of the {length:g} m blade (TipRad - HubRad).
  Frames: local z along the span, x flapwise (downwind), y edgewise; Q = Rx(psi); omega includes Omega e_x,
    gravity (0, 0, -g) rotates in the blade frame (local y component -g sin psi).
  First flap {p['f_flap']:g} Hz and first edge {p['f_edge']:g} Hz: isolated-blade frequencies of Gaertner et al. (2020, Table 2.1)
    (Rayleigh quotient of the ElastoDyn blade file's mode shapes and stiffness: 0.559 and 0.653 Hz).
  Mode shapes: ElastoDyn blade polynomials BldFl1Sh, BldEdgSh of IEA-15-240-RWT_ElastoDyn_blade.dat
    (IEAWindTask37/IEA-15-240-RWT); at T phi_flap = {phi_fl:.5f}, phi_edge = {phi_ed:.5f}.
  Damping: flap {p['zeta_flap']:g} (BldFlDmp1 3 % plus assumed aerodynamic flap damping), edge {p['zeta_edge']:g} (BldEdDmp1 3 %).
  Forcing: Kaimal S_x (Eq. B.1, U = {p['u_hub']:g} m/s, {p['turb'].upper()}), independent per blade, scaled to tip std
    flap {p['std_flap_tip']:g} m, edge {p['std_edge_tip']:g} m (assumed); plus 1P edgewise gravity, tip amplitude {abs(grav):.3f} m
    (generalized mass {BLADE_MODAL_MASS['edge']:g} kg and load {BLADE_MODAL_LOAD['edge']:g} kg of the blade file's BMassDen).
  {len(f)} sinusoids per signal, {f.min():.4f} to {f.max():.3f} Hz, plus the 1P line."""
    ref_orient = np.stack([q.T for q in q_ref])
    return Kinematics(name="blade", n_points=nb, t_offset=(0.0, 0.0, p["h"]), params=p, description=desc,
                      rotations=rotations, duration=duration, evaluate=evaluate, modal=modal,
                      ref_pos_p=hub + np.stack([q[:, 2] * r_p for q in q_ref]), ref_orient=ref_orient,
                      ref_pos_t=hub + np.stack([q[:, 2] * r_t for q in q_ref]))


# -- semi-submersible columns: OC4 DeepCwind heave -----------------------------------------------
SEMISUB_DEFAULTS = {
    "hs": 1.79, "tp": 10.0, "gamma": 1.0,
    "f_heave": 0.0578, "zeta_heave": 0.05, "draft": 20.0, "water_depth": 200.0,
    "column_radius": 28.87, "p_z": 0.0, "columns": (1, 2, 3),
    "f_min": 0.02, "f_max": 0.5, "n_log": 80, "n_peak": 40,
}


def semisub_case(seed=0, duration=500.0, rotations=True, **overrides):
    """Column TMDIs of the paper's Fig. 7: OC4 DeepCwind semi-submersible in heave.

    Heave z(t) = Re sum X(f) a_n e^{i(w t + phi)} from a JONSWAP sea (Eqs. B.2-B.4) through the
    heave response X(f) = [cosh(k (d - T)) / cosh(k d)] / (1 - r^2 + 2 i zeta r): the wave pressure
    at the draft T over a single heave mode (natural frequency f_heave, damping zeta).  One point
    per offset column (``columns``: 1 upwind at azimuth 180 deg, 2 and 3 at -60 and +60 deg, radius
    ``column_radius``), P at z = ``p_z`` (12 m below the column top), T at P; local = global, the
    damper axis z up, gravity along -z.  No rotations (``rotations`` is accepted and ignored).
    The start-up transient of Fig. 7 is the TMDI's: released at rest on P at t = 0 under its
    weight with no pre-load.  ``overrides``: any key of ``SEMISUB_DEFAULTS``.
    """
    case = "semisub_case"
    p = _merge_params(SEMISUB_DEFAULTS, overrides, case)
    _positive(p, case, "hs", "tp", "gamma", "f_heave", "zeta_heave", "water_depth", "column_radius",
              "f_min", "f_max")
    _count(p, case, "n_log", "n_peak")
    cols = tuple(int(c) for c in np.atleast_1d(p["columns"]))
    if not cols or any(c not in (1, 2, 3) for c in cols):
        raise StcError(f"{case}: columns must be a subset of (1, 2, 3), got {p['columns']!r}")
    p["columns"] = cols
    if not 0 <= p["draft"] < p["water_depth"]:
        raise StcError(f"{case}: draft must be in [0, water_depth), got {p['draft']!r}")
    rng = np.random.default_rng([int(seed), 3])
    fp = 1.0 / p["tp"]
    dense = [(p["f_heave"] * (1 - 8 * p["zeta_heave"]), p["f_heave"] * (1 + 8 * p["zeta_heave"]), p["n_peak"]),
             (0.6 * fp, 2.0 * fp, p["n_peak"])]
    f, df = _components(rng, _bins(p["f_min"], p["f_max"], p["n_log"], dense))
    k = wavenumber(f, p["water_depth"])
    depth_factor = np.cosh(k * (p["water_depth"] - p["draft"])) / np.cosh(k * p["water_depth"])
    rao = depth_factor * _sdof(f, p["f_heave"], p["zeta_heave"])
    a_eta = np.sqrt(2.0 * jonswap(f, hs=p["hs"], tp=p["tp"], gamma=p["gamma"]) * df)       # Eqs. B.2-B.4
    coef = (rao * a_eta * _phasors(rng, len(f)))[:, None]
    hsum = HarmonicSum(2 * math.pi * f, coef)
    npt = len(cols)
    az = {1: math.pi, 2: -math.pi / 3, 3: math.pi / 3}
    ref = np.array([[p["column_radius"] * math.cos(az[c]), p["column_radius"] * math.sin(az[c]), p["p_z"]]
                    for c in cols])

    def modal(t):
        q, qd, qdd = hsum(t)
        return {"heave": (q[:, 0], qd[:, 0], qdd[:, 0])}

    def evaluate(t, want, mq, pts):
        out = _zeros(want, len(t), len(pts))
        z = mq["heave"]
        for o, name in enumerate(("disp", "vel", "acc")):
            for node in ("p", "t"):                                 # T at P
                if f"{name}_{node}" in want:
                    out[f"{name}_{node}"][:, :, 2] = z[o][:, None]
        for node in ("p", "t"):
            if f"orient_{node}" in want:
                out[f"orient_{node}"][:] = np.eye(3)
        return out

    std = math.sqrt(hsum.variance()[0])
    acc_std = math.sqrt(0.5 * np.sum(np.abs((2 * math.pi * f) ** 2 * coef[:, 0]) ** 2))
    desc = f"""\
semisub: OC4 DeepCwind semi-submersible, heave, columns {cols}, seed {seed}
  Sea: JONSWAP Hs = {p['hs']:g} m, Tp = {p['tp']:g} s, gamma = {p['gamma']:g} (paper Sec. 3, Eqs. B.2-B.4), linear waves in {p['water_depth']:g} m of water.
  Heave response: single mode at {p['f_heave']:g} Hz (OC4 DeepCwind heave natural frequency, OC4 Phase II, Robertson et al.),
    damping ratio {p['zeta_heave']:g} (assumed, linearised heave-plate drag), excited by the wave pressure at the {p['draft']:g} m draft.
  Result: heave std {std:.4f} m, heave acceleration std {acc_std:.4f} m/s^2.
  Points: offset columns at radius {p['column_radius']:g} m (OC4: 50 m apart), P {p['p_z']:g} m above SWL (12 m below the column top),
    T at P (h = 0); local = global, damper axis z (up), gravity (0, 0, -{G:g}) m/s^2 along it.
  Start-up (Fig. 7): the TMDI mass is released at rest on P at t = 0 under its weight with no pre-load.
  {len(f)} sinusoids, {f.min():.4f} to {f.max():.3f} Hz."""
    return Kinematics(name="semisub", n_points=npt, t_offset=(0.0, 0.0, 0.0), params=p, description=desc,
                      rotations=False, duration=duration, evaluate=evaluate, modal=modal,
                      ref_pos_p=ref, ref_orient=np.broadcast_to(np.eye(3), (npt, 3, 3)).copy(), ref_pos_t=ref)
