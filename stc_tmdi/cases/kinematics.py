"""Prescribed kinematics of the paper's three validation cases (Section 3), reproducible (seeded).

``tower_case``, ``blade_case`` and ``semisub_case`` return a ``Kinematics``: the motion of node P
(spring-damper attachment) and node T (inerter terminal) of every mesh point as analytic sums of
sinusoids, so that velocity and acceleration are the exact time derivatives of the displacement
and the motion can be evaluated at any time (in particular at every RK4 stage time, with no
interpolation).  All vectors are in the global frame (z up); ``orient`` is the direction cosine
matrix R with v_local = R v_global, ``omega``/``alpha`` the global rotational velocity and
acceleration, as OpenFAST's meshes give them.

The cases are built by stc_tmdi.cases.tower, .blade and .semisub.

Random phases come from ``numpy.random.default_rng`` seeded with (seed, case), so a seed gives
the same history on every machine.  ``Kinematics.kin(times)`` is vectorised and chunked; for a
uniform grid of times it uses the exact angle-addition e^{iw(t_b + j h)} = e^{iw t_b} e^{iw j h}
per block, which turns the sum into one matrix product per block of times.
"""
import numpy as np

from ..constants import GRAVITY as _GRAVITY
from ..core.inputs import Inputs
from ..errors import StcError

GRAVITY = np.array(_GRAVITY)
KIN_FIELDS = ("disp_p", "orient_p", "vel_p", "omega_p", "acc_p", "alpha_p",
              "disp_t", "orient_t", "vel_t", "omega_t", "acc_t", "alpha_t")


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

    CHUNK = 2 ** 15         # times per assembly pass (chosen: keeps the temporaries in cache)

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

    def axis_samples(self, times, axis, point=0, chunk=2 ** 18):      # chunk chosen: bounded memory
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
        from ..io.motion_write import write_motion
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
