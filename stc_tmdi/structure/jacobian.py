"""The StC's linear maps for the coupled solve: d(dx/dt) and d(loads) by states and node motion.

The coupled solve needs the loads' feedthrough from the node accelerations (the inerter's
b (a_P - a_T) and the mass's m a_P: the added-mass term of the structure's equation).
``stc_jacobian`` takes them from the core's analytic Jacobians (``model.jacobian``, the C core's
StC_JacobianPInput / StC_JacobianPContState) at rest, picking the columns of U_FIELDS and the rows
of Y_FIELDS by their names; the constant terms are the core's own ``deriv`` and ``output`` at rest.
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


# the core's Jacobian names of U_FIELDS (columns) and Y_FIELDS (rows), three axes each
_U_NAMES = {"disp_p": "P TranslationDisp", "vel_p": "P TranslationVel", "acc_p": "P TranslationAcc",
            "disp_t": "T TranslationDisp", "vel_t": "T TranslationVel", "acc_t": "T TranslationAcc"}
_Y_NAMES = {"force_p": "ForceP", "force_t": "ForceT"}


def stc_jacobian(model, t=0.0):
    """The ``Linear`` maps of a one-point model at rest (x = 0, u = 0), from its analytic Jacobians."""
    x0, u0 = np.zeros(6), np.zeros(18)
    d0, y0 = _evaluate(model, x0, u0, t)
    J = model.jacobian(x0.reshape(1, 6), inputs_from(u0), t=t)
    cols = [J.column(f"{_U_NAMES[f]} {axis}") for f in U_FIELDS for axis in "XYZ"]
    rows = [J.row(f"{_Y_NAMES[f]} {axis}") for f in Y_FIELDS for axis in "XYZ"]
    return Linear(d0, J.dxdt_dx[0], J.dxdt_du[0][:, cols], y0, J.y_dx[0][rows, :],
                  J.y_du[0][np.ix_(rows, cols)])
