"""Shared pieces of the OpenFAST linearization tests (tests/openfast/test_openfast_linear.py): the closed-loop tower
case (tests/support/openfast_cases.py) set up to linearize, and the modes identified from a free decay.

Every linearized case here has gravity off and starts at rest at the undeformed state (TTDspFA = TTDspSS = 0), so the
linearization's operating point is the static equilibrium and the model is that of small motions about it.
"""
from pathlib import Path

import numpy as np

from tests.support.openfast_cases import _ed, build_case
from tests.support.openfast_helpers import WORK, read_out, run
from stc_tmdi.analysis.linear_modes import modes, read_lin
from stc_tmdi.cli.openfast_modes import set_keys

OURS = WORK / "stc" / "glue-codes" / "openfast" / "openfast"
ORIG = WORK / "orig" / "glue-codes" / "openfast" / "openfast"


def case(folder, deck=None, *, bare=False, ed=None, tmax=0.02, lin=True, channels=()):
    """The tower case in `folder` with `deck` as its tower StC (the stored TMD without one; none if bare),
    gravity off, ElastoDyn changes `ed`, linearizing at t = 0 when `lin`; the .fst path."""
    fst = build_case("tower_tmd", folder, deck=deck, tmax=tmax, gravity=0.0, extra_channels=channels)
    _ed(folder, {"TTDspFA": 0.0, "TTDspSS": 0.0, **(ed or {})})
    if lin:
        lin_setup(fst)
    if bare:
        set_keys(Path(folder) / "SrvD.dat", {"NumTStC": "0"})
    return fst


def lin_setup(fst):
    """Linearize at t = 0 (only A: no inputs or outputs); no generator torque control, whose simple
    variable-speed law is refused at the parked rotor's zero speed when ServoDyn's Jacobian perturbs it."""
    set_keys(fst, {"Linearize": "True", "NLinTimes": "1", "LinTimes": "0", "LinInputs": "0", "LinOutputs": "0"})
    set_keys(Path(fst).parent / "SrvD.dat", {"VSContrl": "0"})


def linearize(exe, folder, deck=None, **kw):
    """The modes (stc_tmdi.analysis.linear_modes.modes) and the LinearModel of the case linearized by `exe`."""
    fst = case(folder, deck, **kw)
    rc, log = run(exe, [fst.name], folder)
    assert rc == 0, log[-3000:]
    model = read_lin(Path(folder) / f"{fst.stem}.1.lin")
    return modes(model), model


def free_decay(exe, folder, deck, top, *, tmax=60.0):
    """The nonlinear run from a tower-top fore-aft offset `top` (m): (names, values) of its outputs."""
    fst = case(folder, deck, ed={"TTDspFA": top}, tmax=tmax, lin=False)
    rc, log = run(exe, [fst.name], folder)
    assert rc == 0, log[-3000:]
    return read_out(Path(folder) / f"{fst.stem}.out")


def era(y, dt, order, rows=None):
    """Poles (continuous time, 1/s) of a free decay y (samples x channels) by the eigensystem realisation
    algorithm: the order-`order` truncated SVD of the block Hankel matrix of y and its one-step shift."""
    y = np.atleast_2d(np.asarray(y, dtype=float).T).T
    n, p = y.shape
    rows = rows or n // 4
    cols = n - rows - 1
    h0 = np.vstack([y[i:i + cols].T for i in range(rows)])
    h1 = np.vstack([y[i + 1:i + 1 + cols].T for i in range(rows)])
    u, s, vt = np.linalg.svd(h0, full_matrices=False)
    u, s, vt = u[:, :order], s[:order], vt[:order]
    w = np.diag(s ** -0.5)
    ad = w @ u.T @ h1 @ vt.T @ w
    return np.log(np.linalg.eigvals(ad).astype(complex)) / dt
