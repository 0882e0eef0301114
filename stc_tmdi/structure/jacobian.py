"""The StC's linear maps for the coupled solve: d(dx/dt) and d(loads) by states and node motion.

The coupled solve needs the loads' feedthrough from the node accelerations (the inerter's
b (a_P - a_T) and the mass's m a_P: the added-mass term of the structure's equation).  Until
the core's analytic ``model.jacobian(x, u, t)`` is in this tree, ``stc_jacobian`` takes them
by central differences of the core's own ``deriv`` and ``output``: the loads and derivatives of
DOF mode 1 are affine in the states and the translational inputs at zero rotation, so the
differences are exact up to round-off whatever the step.  Switching to the analytic Jacobian is
a change of this one function (pick J.dxdt_dx, J.dxdt_du, J.y_dx, J.y_du's columns U_FIELDS and
rows Y_FIELDS by their names).
"""
from dataclasses import dataclass

import numpy as np

from ..core.inputs import Inputs

# the inputs the structure drives (global, per axis X, Y, Z) and the loads it feels
U_FIELDS = ("disp_p", "vel_p", "acc_p", "disp_t", "vel_t", "acc_t")
Y_FIELDS = ("force_p", "force_t")


@dataclass
class Linear:
    """dxdt = dxdt0 + dxdt_dx x + dxdt_du u and y = y0 + y_dx x + y_du u at one point, with u the
    18 inputs of U_FIELDS (3 each) and y the 6 loads of Y_FIELDS (global, N)."""
    dxdt0: np.ndarray
    dxdt_dx: np.ndarray
    dxdt_du: np.ndarray
    y0: np.ndarray
    y_dx: np.ndarray
    y_du: np.ndarray


def inputs_from(u_vec):
    """One-level Inputs of one mesh point from the 18 numbers of U_FIELDS."""
    u = Inputs(1)
    for k, name in enumerate(U_FIELDS):
        setattr(u, name, np.asarray(u_vec[3 * k:3 * k + 3]).reshape(1, 3))
    return u


def _evaluate(model, x, u_vec, t):
    u = inputs_from(u_vec)
    out = model.output(x.reshape(1, 6), u, t)
    y = np.concatenate([getattr(out, name)[0] for name in Y_FIELDS])
    return model.deriv(x.reshape(1, 6), u, t).ravel(), y


def stc_jacobian(model, t=0.0, step=1e-3):
    """The ``Linear`` maps of a one-point model at rest (x = 0, u = 0), by central differences."""
    x0, u0 = np.zeros(6), np.zeros(18)
    d0, y0 = _evaluate(model, x0, u0, t)
    cols = {"x": [], "u": []}
    for kind, base, n in (("x", x0, 6), ("u", u0, 18)):
        for k in range(n):
            e = np.zeros(n)
            e[k] = step
            args = [(base + e, u0) if kind == "x" else (x0, base + e), (base - e, u0) if kind == "x" else (x0, base - e)]
            (dp, yp), (dm, ym) = (_evaluate(model, xa, ua, t) for xa, ua in args)
            cols[kind].append(((dp - dm) / (2 * step), (yp - ym) / (2 * step)))
    dx = np.array([c[0] for c in cols["x"]]).T, np.array([c[1] for c in cols["x"]]).T
    du = np.array([c[0] for c in cols["u"]]).T, np.array([c[1] for c in cols["u"]]).T
    return Linear(d0, dx[0], du[0], y0, dx[1], du[1])
