"""Analytic Jacobians of one StC instance (the C core's StC_JacobianPInput and StC_JacobianPContState).

``Model.jacobian(x, u, t)`` returns a ``Jacobian``: per mesh point, the derivatives of the state
derivative dx/dt and of the outputs y with respect to the states x and the inputs u.  Rows and
columns are named (``x_names``, ``u_names``, ``y_names``, from the registry through the C core);
an orientation input is three columns, a small rotation about each local axis,
R -> (I - [dtheta]x) R.  Only DOF modes 1, 2 and 3 have Jacobians; other modes raise StcError.
"""
import numpy as np

from .. import _checks as checks
from .._core import ffi, lib
from . import binding as core

NU, NY, NX = lib.STC_JAC_NU, lib.STC_JAC_NY, lib.STC_JAC_NX


def _names(table, n):
    name = ffi.new("const char **")
    msg = ffi.new("char[]", core.MSG_LEN)
    out = []
    for k in range(n):
        core.check(lib.StC_JacobianName(table, k, name, msg), msg)
        out.append(ffi.string(name[0]).decode())
    return tuple(out)


U_NAMES = _names(lib.STC_JAC_TABLE_U, NU)
Y_NAMES = _names(lib.STC_JAC_TABLE_Y, NY)
X_NAMES = _names(lib.STC_JAC_TABLE_X, NX)


class Jacobian:
    """Jacobians at one operating point (x, u, t), each with a leading mesh-point axis.

    dxdt_dx (n_points, 6, 6), dxdt_du (n_points, 6, NU), y_dx (n_points, NY, 6),
    y_du (n_points, NY, NU): row-major, rows the differentiated quantity, columns the variable.
    Units are those of the quantities (e.g. ``y_du`` of "ForceT X" by "T TranslationAcc X" in kg).
    x_names, u_names, y_names: the names of the states, input columns and output rows.
    """

    x_names, u_names, y_names = X_NAMES, U_NAMES, Y_NAMES

    def __init__(self, dxdt_dx, dxdt_du, y_dx, y_du):
        self.dxdt_dx, self.dxdt_du, self.y_dx, self.y_du = dxdt_dx, dxdt_du, y_dx, y_du

    def column(self, name):
        """Index of the input column ``name`` (e.g. "T TranslationAcc X")."""
        return self.u_names.index(name)

    def row(self, name):
        """Index of the output row ``name`` (e.g. "ForceT X")."""
        return self.y_names.index(name)

    def __repr__(self):
        return f"<Jacobian n_points={self.y_du.shape[0]}, {NY} outputs, {NU} inputs, {NX} states>"


def evaluate(model, x, u, t=0.0):
    """The Jacobians of ``model`` at states x (n_points, 6), inputs u (one-level Inputs), time t (s)."""
    t = checks.real("t", t)  # a finite time (s), as deriv and output take it
    x = model._states(x)
    n = model.n_points
    dxdt_dx, dxdt_du = np.empty((n, NX, NX)), np.empty((n, NX, NU))
    y_dx, y_du = np.empty((n, NY, NX)), np.empty((n, NY, NU))
    up, xp = model._inputs(u), core.ptr("StC_ContinuousStateType *", x)
    work, msg = model._scratch()  # per call: the C calls run without the GIL (thread-safe Model)
    misc = core.ptr("StC_MiscVarType *", work)
    status = lib.StC_JacobianPInput(float(t), up, model._p, xp, misc, core.ptr("double *", y_du),
                                    core.ptr("double *", dxdt_du), msg)
    core.check(status, msg)
    status = lib.StC_JacobianPContState(float(t), up, model._p, xp, misc, core.ptr("double *", y_dx),
                                        core.ptr("double *", dxdt_dx), msg)
    core.check(status, msg)
    return Jacobian(dxdt_dx, dxdt_du, y_dx, y_du)
