"""Rotations: OpenFAST's EulerConstruct angles and chains of elementary rotations with exact rates.

Conventions (OpenFAST's mesh Orientation): R is the direction cosine matrix that maps a global
vector into the local frame, v_local = R v_global.  A chain Q = A_1(th_1) A_2(th_2) ... of active
elementary rotations maps local to global (its columns are the local axes), so R = Q^T.
"""
import numpy as np


def euler_to_dcm(angles):
    """DCM R (global to local) of rotation angles (rx, ry, rz) in rad, shape (..., 3) -> (..., 3, 3).

    OpenFAST's EulerConstruct: R = Rz(rz) Ry(ry) Rx(rx), passive elementary rotations.
    """
    a = np.asarray(angles, dtype=float)
    cx, cy, cz = np.cos(a[..., 0]), np.cos(a[..., 1]), np.cos(a[..., 2])
    sx, sy, sz = np.sin(a[..., 0]), np.sin(a[..., 1]), np.sin(a[..., 2])
    r = np.empty(a.shape[:-1] + (3, 3))
    r[..., 0, 0] = cy * cz
    r[..., 0, 1] = cx * sz + sx * sy * cz
    r[..., 0, 2] = sx * sz - cx * sy * cz
    r[..., 1, 0] = -cy * sz
    r[..., 1, 1] = cx * cz - sx * sy * sz
    r[..., 1, 2] = sx * cz + cx * sy * sz
    r[..., 2, 0] = sy
    r[..., 2, 1] = -sx * cy
    r[..., 2, 2] = cx * cy
    return r


def dcm_to_euler(dcm):
    """Rotation angles (rx, ry, rz) in rad of a DCM, the inverse of ``euler_to_dcm`` for |ry| < pi/2."""
    r = np.asarray(dcm, dtype=float)
    rx = np.arctan2(-r[..., 2, 1], r[..., 2, 2])
    ry = np.arctan2(r[..., 2, 0], np.hypot(r[..., 2, 1], r[..., 2, 2]))
    rz = np.arctan2(-r[..., 1, 0], r[..., 0, 0])
    return np.stack([rx, ry, rz], axis=-1)

def active(axis, a):
    """Active rotation matrices about coordinate axis 0/1/2 by angles a (rad), shape (...) -> (..., 3, 3)."""
    c, s = np.cos(a), np.sin(a)
    m = np.zeros(np.shape(a) + (3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m[..., axis, axis] = 1.0
    m[..., i, i] = c
    m[..., j, j] = c
    m[..., i, j] = -s
    m[..., j, i] = s
    return m


def cross(a, b):
    """Cross product of component-major vectors (3, ...)."""
    return np.stack([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def chain(steps, n):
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
        a = a + d2 * u + d1 * cross(w, u)
        w = w + d1 * u
        i, j = ((1, 2), (2, 0), (0, 1))[axis]
        c, s = np.cos(th), np.sin(th)
        # Q A_axis(th) mixes only columns i and j: (Q A) e_i = c Q e_i + s Q e_j, (Q A) e_j = c Q e_j - s Q e_i
        cols[i], cols[j] = cols[i] * c + cols[j] * s, cols[j] * c - cols[i] * s
    return cols, w, a


def dcm_of(cols):
    """R = Q^T (v_local = R v_global) as (n, 3, 3) from the columns of Q: row r of R is Q e_r."""
    return np.ascontiguousarray(np.stack(cols).transpose(2, 0, 1))


def rotation_chain(steps, n):
    """Orientation and exact rates of Q = A_1(th_1) A_2(th_2) ... (active rotations, local to global).

    ``steps``: list of (axis, th, th', th'') with arrays (n,) or scalars.  Returns R = Q^T (the
    DCM, v_local = R v_global) (n, 3, 3), omega and alpha (global, (n, 3)).
    """
    cols, w, a = chain(steps, n)
    return dcm_of(cols), w.T.copy(), a.T.copy()


def euler_rates(angles, rates, accels):
    """Rotational velocity and acceleration (global, rad/s and rad/s^2) of the frame whose
    orientation is ``euler_to_dcm(angles)``, given the angles' first and second time derivatives.

    The local axes in global coordinates are Q = R^T = Ax(rx) Ay(ry) Az(rz) (active rotations):
    the chain of ``rotation_chain`` with the steps (x, rx), (y, ry), (z, rz).  All arrays (n, 3).
    """
    th, d1, d2 = (np.asarray(v, dtype=float) for v in (angles, rates, accels))
    _, w, a = chain([(i, th[:, i], d1[:, i], d2[:, i]) for i in range(3)], len(th))
    return w.T.copy(), a.T.copy()
