"""``couple``: a ``ModalStructure`` and an StC model integrated together.

The structure's modal equations (``modal``) carry the StC's loads at its points P and T; the StC
takes the motion of those points as its inputs.  The loads depend directly on the points'
accelerations (the inerter's b (a_P - a_T), the mass's m a_P), so each evaluation solves a loop:

* ``method="jacobian"`` (default): RK4 on (q, q', x).  At each stage the StC's loads at zero
  acceleration come from the core (``output``) and their acceleration feedthrough from
  ``jacobian.stc_jacobian`` (the core's analytic Jacobians); the structure's accelerations solve
  (M - L Y_a S) q'' = f - C q' - K q + L y(x, q, q', 0) (the added-mass form), then the core's
  ``deriv`` gets the consistent accelerations.  Any deck the core runs (stops, semi-active);
  three core calls per stage from Python, so a 700 s run at 20 Hz takes about 10 s.
* ``method="loose"``: the StC gets the structure's acceleration of the previous evaluation.
  The lagged loop multiplies an acceleration error by -kappa / M per evaluation, with
  kappa = m b / (m + b) phi_T^2 (phi_T: the mode's value at T; the loads feel the accelerations
  only through the terminal T, dF_T/da_T = -m b / (m + b), nothing from a_P), so it diverges once
  kappa > M, which needs a device mass above the modal mass (m b / (m + b) < m): for the paper's
  TMDIs kappa / M is about 1e-4 and the lag is only a small error per step.
  It is here to show that.
* ``method="linear"``: the fast path for studies.  The StC's linear maps (``stc_jacobian``) and the
  modal equations make one linear system z' = A z + B f, solved exactly for loads linear
  between samples (first-order hold, per eigenvalue by a recursive filter); the StC's outputs
  then come from the core's ``simulate`` driven by the solved motion of P and T.  Exact for
  DOF mode 1 without stops or control, at zero rotation; other decks need "jacobian".

Rotations of the points (the tower's slope) are not passed to the StC: its rotational terms are
of second order for tower-top dampers.
"""
import warnings

import numpy as np
import scipy.signal

from .._blas import one_thread
from ..core.inputs import Inputs
from ..core.model import Model
from ..errors import StcError, StcWarning, shown
from .jacobian import inputs_from, stc_jacobian
from .modal import ModalStructure

METHODS = ("jacobian", "loose", "linear")


class CoupledResult:
    """t (n_t,); q, qd, qdd (n_t, n_modes); x (n_t, 6) the StC states; force_p, force_t,
    inerter_force (n_t, 3): the StC's loads (global, N) and inerter force (local, N); method.
    ``motion(point)`` gives that point's global displacement, velocity, acceleration (n_t, 3)."""

    def __init__(self, structure, t, q, qd, qdd, x, outputs, method):
        self.structure, self.t, self.q, self.qd, self.qdd, self.x = structure, t, q, qd, qdd, x
        self.method = method
        for name, arr in outputs.items():
            setattr(self, name, arr)

    def motion(self, point):
        s = self.structure.point(point)
        return self.q @ s.T, self.qd @ s.T, self.qdd @ s.T


def _array(name, value, shape, what):
    """``value`` as a float array of ``shape``, finite, else StcError naming ``name``."""
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise StcError(f"{name}: expected {what} of shape {shape}, got {shown(value)}", field=name) from None
    if a.shape != shape:
        raise StcError(f"{name}: expected {what} of shape {shape}, got shape {a.shape}", field=name)
    if not np.all(np.isfinite(a)):
        raise StcError(f"{name}: expected finite {what}; got NaN or Inf", field=name)
    return a


def _loads(loads, t, n_modes):
    if loads is None:
        return np.zeros((len(t), n_modes))
    try:
        f = np.asarray(loads, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise StcError(f"loads: expected finite modal forces of shape ({len(t)}, {n_modes}) (N), "
                       f"got {shown(loads)}", field="loads") from None
    if f.shape != (len(t), n_modes) or not np.all(np.isfinite(f)):
        raise StcError(f"loads: expected finite modal forces of shape ({len(t)}, {n_modes}) (N), "
                       f"got {f.shape}", field="loads")
    return f


def _kinds(structure, model):
    if not isinstance(structure, ModalStructure):
        raise StcError(f"structure: expected a stc_tmdi.ModalStructure, got {type(structure).__name__}",
                       field="structure")
    if not isinstance(model, Model):
        raise StcError(f"model: expected a stc_tmdi.Model (st.Model(deck)), got {type(model).__name__}",
                       field="model")


def _check(structure, model, at, terminal):
    _kinds(structure, model)
    if model.n_points != 1:
        raise StcError(f"couple: the model has {model.n_points} mesh points; expected 1", field="model")
    sp = structure.point(at)
    st_ = structure.point(terminal) if terminal is not None else sp
    h = structure.heights
    if model.is_tmdi and terminal is None:
        raise StcError("couple: the deck has an inerter; name its terminal's point (terminal=...)",
                       field="terminal")
    if model.is_tmdi and at in h and terminal in h:
        span = h[terminal] - h[at]
        if abs(span - model.t_offset[2]) > 1e-3 * max(1.0, abs(span)):
            warnings.warn(f"the deck's StC_T_Z = {model.t_offset[2]:g} m but the points {at!r} and "
                          f"{terminal!r} are {span:g} m apart", StcWarning, stacklevel=3)
    return sp, st_


@one_thread
def couple(structure, model, t, *, loads=None, at="top", terminal=None, method="jacobian", q0=None, x0=None):
    """Integrate ``structure`` (a ModalStructure) and ``model`` (a one-point st.Model) together.

    t : uniform sample times (s); loads : (n_t, n_modes) modal forces (N) at the samples (linear
    in between), default none; at, terminal : the points of P and T (terminal needed for a
    TMDI); method : "jacobian", "loose" or "linear" (see the module); q0 : initial modal
    coordinates and velocities (2, n_modes), x0 : the StC's initial states (6,); default rest.
    Returns a ``CoupledResult``.
    """
    _kinds(structure, model)
    try:
        t = np.asarray(t, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise StcError(f"t: expected increasing sample times (s), got {shown(t)}", field="t") from None
    if t.ndim != 1 or len(t) < 2 or not np.all(np.isfinite(t)) or not np.all(np.diff(t) > 0):
        raise StcError("t: expected increasing finite sample times (s), at least two", field="t")
    dt = (t[-1] - t[0]) / (len(t) - 1)
    if np.max(np.abs(np.diff(t) - dt)) > 1e-6 * dt:
        raise StcError("t: expected uniform sample times", field="t")
    if method not in METHODS:
        raise StcError(f"method {method!r}; expected one of {', '.join(METHODS)}", field="method")
    f = _loads(loads, t, structure.n_modes)
    sp, st_ = _check(structure, model, at, terminal)
    lin = stc_jacobian(model, float(t[0]))
    n = structure.n_modes
    z0 = np.zeros((2, n)) if q0 is None else _array(
        "q0", q0, (2, n), "initial modal coordinates and velocities (m, m/s)")
    x0 = np.zeros(6) if x0 is None else _array("x0", x0, (6,), "initial StC states")
    run = _linear if method == "linear" else _stepping
    return run(structure, model, t, dt, f, sp, st_, lin, (z0, x0), method)


def _maps(structure, sp, st_, lin):
    """Input rows per (q, q', q''), load projection L, and the added-mass matrix."""
    n = structure.n_modes
    uq, uv, ua = (np.zeros((18, n)) for _ in range(3))
    for base, s in ((0, sp), (9, st_)):
        uq[base:base + 3], uv[base + 3:base + 6], ua[base + 6:base + 9] = s, s, s
    L = np.hstack([sp.T, st_.T])                            # (n, 6): modal force of the loads
    M, C, K = structure.matrices()
    return uq, uv, ua, L, M - L @ lin.y_du @ ua, C, K


def _stepping(structure, model, t, dt, f, sp, st_, lin, z0, method):
    uq, uv, ua, L, m_eff, C, K = _maps(structure, sp, st_, lin)
    M = structure.matrices()[0]
    solve_m = np.linalg.inv(M if method == "loose" else m_eff)
    n, nt = structure.n_modes, len(t)
    (q, v), x = z0[0].copy(), z0[1].copy()
    a_prev = np.zeros(n)
    out = {k: np.zeros((nt, 3)) for k in ("force_p", "force_t", "inerter_force")}
    Q, V, A, X = (np.zeros((nt, n)), np.zeros((nt, n)), np.zeros((nt, n)), np.zeros((nt, 6)))

    def evaluate(tk, fk, q, v, x, keep=None):
        nonlocal a_prev
        u = uq @ q + uv @ v + (ua @ a_prev if method == "loose" else 0.0)
        y = model.output(x.reshape(1, 6), inputs_from(u), tk)
        loads = np.concatenate([y.force_p[0], y.force_t[0]])
        a = solve_m @ (fk - C @ v - K @ q + L @ loads)
        if method == "jacobian":
            u = u + ua @ a
            y = model.output(x.reshape(1, 6), inputs_from(u), tk)
        ud = inputs_from(u)
        dx = model.deriv(x.reshape(1, 6), ud, tk).ravel()
        if keep is not None:
            for name in out:
                out[name][keep] = getattr(y, name)[0]
            A[keep] = a
        a_prev = a
        return v, a, dx

    h = dt
    for k in range(nt):
        Q[k], V[k], X[k] = q, v, x
        k1 = evaluate(t[k], f[k], q, v, x, keep=k)
        if k == nt - 1:
            break
        fm = 0.5 * (f[k] + f[k + 1])
        k2 = evaluate(t[k] + h / 2, fm, q + h / 2 * k1[0], v + h / 2 * k1[1], x + h / 2 * k1[2])
        k3 = evaluate(t[k] + h / 2, fm, q + h / 2 * k2[0], v + h / 2 * k2[1], x + h / 2 * k2[2])
        k4 = evaluate(t[k + 1], f[k + 1], q + h * k3[0], v + h * k3[1], x + h * k3[2])
        q = q + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        v = v + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        x = x + h / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2])
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(x)) and np.max(np.abs(q)) < 1e12):
            Q[k + 1:], V[k + 1:], A[k + 1:], X[k + 1:] = np.nan, np.nan, np.nan, np.nan
            break       # diverged (method "loose" past its limit): the rest is NaN
    return CoupledResult(structure, t, Q, V, A, X, out, method)


@one_thread
def linear_system(structure, model, *, at="top", terminal=None, t=0.0):
    """The coupled linear system z' = A z + B f + c of z = (q, q', x_kept): a dict of A, B, c, keep
    (the StC states of the enabled axes; the others never move) and R, Rf, r with
    q'' = R z + Rf f + r, the structure's accelerations."""
    sp, st_ = _check(structure, model, at, terminal)
    return _system(structure, model, sp, st_, stc_jacobian(model, t))


def foh(A, g, dt, z0):
    """z at the samples (n_t, n_z) of z' = A z + g(t), g linear between samples (n_t, n_z), exactly.

    In eigen-coordinates eta' = lam eta + h(t): eta_{k+1} = E eta_k + w0 h_k + w1 h_{k+1} with
    E = exp(lam dt), w1 = (E - 1 - lam dt) / (lam^2 dt), w0 = (E - 1) / lam - w1 (the exact
    integral of exp(lam (dt - s)) times the linear h), run as a first-order recursive filter.
    """
    lam, V = np.linalg.eig(A)
    if np.any(np.abs(lam) * dt < 1e-6):
        raise StcError("foh: an eigenvalue near zero (a free rigid mode?)", field="structure")
    Vi = np.linalg.inv(V)
    h = Vi @ g.T
    E = np.exp(lam * dt)
    w1 = (E - 1 - lam * dt) / (lam ** 2 * dt)
    w0 = (E - 1) / lam - w1
    e0 = Vi @ z0
    eta = np.empty_like(h)
    for i in range(len(lam)):
        eta[i], _ = scipy.signal.lfilter([w1[i], w0[i]], [1.0, -E[i]], h[i], zi=[e0[i] - w1[i] * h[i, 0]])
    return (V @ eta).real.T


def _linear(structure, model, t, dt, f, sp, st_, lin, z0, method):
    if int(model.p[0]["StC_DOF_MODE"]) != 1 or int(model.p[0]["StC_CMODE"]) != 0:
        raise StcError("method 'linear' needs a passive DOF mode 1 deck; use method='jacobian'",
                       field="method")
    sys = _system(structure, model, sp, st_, lin)
    n = structure.n_modes
    (q0, v0), x0 = z0
    z = foh(sys["A"], f @ sys["B"].T + sys["c"], dt, np.concatenate([q0, v0, x0[sys["keep"]]]))
    q, qd = z[:, :n], z[:, n:2 * n]
    qdd = z @ sys["R"].T + f @ sys["Rf"].T + sys["r"]
    x = np.zeros((len(t), 6))
    x[:, sys["keep"]] = z[:, 2 * n:]
    # the StC's outputs from the core, driven by the solved motion of P and T
    u = Inputs(1, n_times=len(t))
    for name, s in (("p", sp), ("t", st_)):
        for field, arr in (("disp", q), ("vel", qd), ("acc", qdd)):
            setattr(u, f"{field}_{name}", np.ascontiguousarray((arr @ s.T)[:, None, :]))
    res = model.simulate(t, u, x0=x0.reshape(1, 6))
    out = {name: getattr(res, name)[:, 0, :].copy() for name in ("force_p", "force_t", "inerter_force")}
    return CoupledResult(structure, t, q, qd, qdd, x, out, method)


def _system(structure, model, sp, st_, lin):
    n = structure.n_modes
    # q'' = inv (f - C q' - K q + L (y0 + Yx x + Yu (Uq q + Uv q'))), the added mass on the left;
    # x' = x0' + Xx x + Xu (Uq q + Uv q' + Ua q'')
    uq, uv, ua, L, m_eff, C, K = _maps(structure, sp, st_, lin)
    keep = np.flatnonzero(np.repeat(model.dof, 2))
    inv = np.linalg.inv(m_eff)
    R = inv @ np.hstack([L @ lin.y_du @ uq - K, L @ lin.y_du @ uv - C, L @ lin.y_dx[:, keep]])
    Rf, r = inv, inv @ L @ lin.y0
    Xu = lin.dxdt_du[keep]
    Ax = np.hstack([Xu @ uq, Xu @ uv, lin.dxdt_dx[np.ix_(keep, keep)]]) + Xu @ ua @ R
    top = np.hstack([np.zeros((n, n)), np.eye(n), np.zeros((n, len(keep)))])
    return {"A": np.vstack([top, R, Ax]), "B": np.vstack([np.zeros((n, n)), Rf, Xu @ ua @ Rf]),
            "c": np.concatenate([np.zeros(n), r, lin.dxdt0[keep] + Xu @ ua @ r]),
            "keep": keep, "R": R, "Rf": Rf, "r": r}
