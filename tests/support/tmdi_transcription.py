"""An independent numpy transcription of the paper's TMDI equations, Eqs. 19-24 (mode 1, b >= 0).

Written from the paper (Sections 2.3-2.6; cited in docs/README.md) and the errata and choices
of docs/stc-notes.md, not from the C core, so that the core can be checked against it
(tests/core/test_tmdi_transcription.py).  One mesh point; states are Eq. 19's
R = (x, x_dot, y, y_dot, z, z_dot) of the three masses relative to P, local frame.

Frames.  The mesh gives every input in the global frame with P's direction cosine matrix R_L/G
(v_L = R v_G).  Everything is brought into P's local frame with it: P's translational acceleration
(x_ddot_P, ...), its angular velocity (theta_dot, phi_dot, psi_dot) and angular acceleration
(theta_ddot, ...), gravity (a_G), and -- the choice of docs/stc-notes.md -- node T's acceleration too
(x_ddot_T, ...), with P's matrix, not T's own orientation: the inerter acts along the damper's
axis, which is fixed in P's frame.  Loads go back to global with R^T (Eqs. 23 and 24).

Gravity.  It enters each mass as m a_G (Eqs. 4, 9, 14), i.e. the mass m_i only: the inerter is
massless, so gravity is divided by m_i + b_i in Eq. 22 but multiplied by m_i alone.  The z pre-load
F_Z,PreLoad (Eq. 14), which the paper names but does not define, is docs/stc-notes.md's: "gravity" is
-g_z m_z with g_z the GLOBAL gravity z-component (not the local one), "none" is 0, a number is
that force (N).

Rotation terms.  Each axis has its own mass moving along its own local axis (mode 1: three
independent absorbers).  In the equation of motion of the x mass only the x-projection of Eq. 3's
rotational terms survives: the centripetal m (phi_dot^2 + psi_dot^2) x of Eq. 7 (Eq. 21's A);
the tangential and Coriolis terms have no x-component (Eq. 6).  Their y and z components are the
constraint reactions (Eqs. 8, 13, 18), which load P (Eq. 23) and give it a moment about P through
the mass's offset (Eq. 23).  Errata applied (docs/stc-notes.md): Eq. 13 prints +2 psi_dot y_dot in
F_X,TMDI_Y, which is -2 psi_dot y_dot; Eq. 6 prints +phi_ddot x for the z-component of alpha x r,
which is -phi_ddot x (Eq. 8, used here, is right).

Stop springs.  F_StopFrc (Eqs. 4, 9, 14) is named but not defined by the paper; this is
docs/stc-notes.md's (OpenFAST's) rule: K_S (P_SP - q) beyond the positive stop, K_S (N_SP - q) beyond the
negative one, plus -C_S v while beyond a stop and moving further out.

What the paper leaves open (and what this transcription therefore assumes):
- the pre-load and the stop force, above;
- F_ext: "in passive mode this force is zero" -- here passive mode only (StC_CMODE 0), so the
  controller's commanded force is ignored whatever it is;
- the frame of a_T (P's, above); T's orientation, velocity and angular motion are not used;
- the inerter's relative acceleration is taken as Eqs. 22 and 24 write it, x_ddot + x_ddot_P -
  x_ddot_T along P's local axis, without the rotational terms of Eq. 3 (the paper's assumption that
  the inerter acts along one translational degree of freedom only);
- the inerter force loads T only (Eq. 24); the force at P (Eq. 23) has no inerter term, and the
  moment at T is zero (Eq. 24).
"""
import numpy as np


def stop_force(q, v, k_s, c_s, p_sp, n_sp):
    """F_StopFrc of Eqs. 4, 9, 14 for one axis (docs/stc-notes.md, 'Stop springs')."""
    spring = k_s * (p_sp - q) if q > p_sp else k_s * (n_sp - q) if q < n_sp else 0.0
    damping = -c_s * v if (q > p_sp and v > 0) or (q < n_sp and v < 0) else 0.0
    return spring + damping


def preload(value, m_z, g_global):
    """F_Z,PreLoad of Eq. 14 (docs/stc-notes.md, 'Pre-load')."""
    if value == "gravity":
        return -g_global[2] * m_z
    if value == "none":
        return 0.0
    return float(value)


def tmdi(p, x, acc_p, omega_p, alpha_p, acc_t, orient_p, gravity):
    """Eqs. 19-24 for one mesh point.

    p: dict of deck fields (StC_X_M, StC_X_b, StC_X_K, StC_X_C, stops, StC_Z_PreLd; kg, N/m, N s/m);
    x: the 6 states of Eq. 19 (m, m/s); acc_p, omega_p, alpha_p, acc_t: node motion, global
    (m/s^2, rad/s, rad/s^2); orient_p: P's DCM; gravity: global (m/s^2).
    Returns dict: dxdt (6), force_p, moment_p (global, N, N-m), force_p_local, force_t (global, N),
    inerter_force (local, per axis, N), inerter_rel_acc (m/s^2).
    """
    R = np.asarray(orient_p)
    ddx_P, ddy_P, ddz_P = R @ acc_p                  # r_ddot_P/O_L
    th_d, ph_d, ps_d = R @ omega_p                   # omega_L/O_L = [theta_dot phi_dot psi_dot] (Eq. 2)
    th_dd, ph_dd, ps_dd = R @ alpha_p                # alpha_L/O_L
    ddx_T, ddy_T, ddz_T = R @ acc_t                  # a_T in P's frame (docs/stc-notes.md)
    aGx, aGy, aGz = R @ gravity                      # a_G/O_L
    xq, xd, yq, yd, zq, zd = x                       # Eq. 19
    mx, my, mz = p["StC_X_M"], p["StC_Y_M"], p["StC_Z_M"]
    bx, by, bz = p["StC_X_b"], p["StC_Y_b"], p["StC_Z_b"]
    kx, ky, kz = p["StC_X_K"], p["StC_Y_K"], p["StC_Z_K"]
    cx, cy, cz = p["StC_X_C"], p["StC_Y_C"], p["StC_Z_C"]
    Fext_x = Fext_y = Fext_z = 0.0                   # passive mode (Eq. 4's text)
    Fs_x = stop_force(xq, xd, p["StC_X_KS"], p["StC_X_CS"], p["StC_X_PSP"], p["StC_X_NSP"])
    Fs_y = stop_force(yq, yd, p["StC_Y_KS"], p["StC_Y_CS"], p["StC_Y_PSP"], p["StC_Y_NSP"])
    Fs_z = stop_force(zq, zd, p["StC_Z_KS"], p["StC_Z_CS"], p["StC_Z_PSP"], p["StC_Z_NSP"])
    F_pre = preload(p["StC_Z_PreLd"], mz, gravity)

    # Eq. 21: the system matrix (rows 2, 4, 6; rows 1, 3, 5 are the kinematic identities)
    A = np.zeros((6, 6))
    A[0, 1] = A[2, 3] = A[4, 5] = 1.0
    A[1, 0] = (mx * (ph_d ** 2 + ps_d ** 2) - kx) / (mx + bx)
    A[1, 1] = -(cx / (mx + bx))
    A[3, 2] = (my * (th_d ** 2 + ps_d ** 2) - ky) / (my + by)
    A[3, 3] = -(cy / (my + by))
    A[5, 4] = (mz * (th_d ** 2 + ph_d ** 2) - kz) / (mz + bz)
    A[5, 5] = -(cz / (mz + bz))
    # Eq. 22: the input vector
    B = np.zeros(6)
    B[1] = (-mx * ddx_P - bx * (ddx_P - ddx_T)) / (mx + bx) + mx / (mx + bx) * aGx + (Fext_x + Fs_x) / (mx + bx)
    B[3] = (-my * ddy_P - by * (ddy_P - ddy_T)) / (my + by) + my / (my + by) * aGy + (Fext_y + Fs_y) / (my + by)
    B[5] = ((-mz * ddz_P - bz * (ddz_P - ddz_T)) / (mz + bz) + mz / (mz + bz) * aGz
            + (Fext_z + Fs_z + F_pre) / (mz + bz))
    dxdt = A @ np.asarray(x, dtype=float) + B        # Eq. 20
    xdd, ydd, zdd = dxdt[1], dxdt[3], dxdt[5]

    # Eq. 8: constraint reactions on the x mass
    FY_x = mx * (-aGy + ddy_P + (ps_dd + th_d * ph_d) * xq + 2 * ps_d * xd)
    FZ_x = mx * (-aGz + ddz_P - (ph_dd - th_d * ps_d) * xq - 2 * ph_d * xd)
    # Eq. 13 (with the erratum: -2 psi_dot y_dot in F_X,TMDI_Y)
    FX_y = my * (-aGx + ddx_P - (ps_dd - th_d * ph_d) * yq - 2 * ps_d * yd)
    FZ_y = my * (-aGz + ddz_P + (th_dd + ph_d * ps_d) * yq + 2 * th_d * yd)
    # Eq. 18
    FX_z = mz * (-aGx + ddx_P + (ph_dd + th_d * ps_d) * zq + 2 * ph_d * zd)
    FY_z = mz * (-aGy + ddy_P - (th_dd - ph_d * ps_d) * zq - 2 * th_d * zd)

    # Eq. 23: force and moment at P, local bracket then global
    F_P_L = np.array([kx * xq + cx * xd - Fext_x - Fs_x - FX_y - FX_z,
                      ky * yq + cy * yd - Fext_y - Fs_y - FY_x - FY_z,
                      kz * zq + cz * zd - Fext_z - Fs_z - F_pre - FZ_x - FZ_y])
    M_P_L = np.array([-FZ_y * yq + FY_z * zq,
                      FZ_x * xq - FX_z * zq,
                      -FY_x * xq + FX_y * yq])
    # Eq. 24: the inerter's force on T, along P's local axes, then global; no moment at T
    rel = np.array([xdd + ddx_P - ddx_T, ydd + ddy_P - ddy_T, zdd + ddz_P - ddz_T])
    F_T_L = np.array([bx, by, bz]) * rel
    return dict(dxdt=dxdt, force_p=R.T @ F_P_L, moment_p=R.T @ M_P_L, force_p_local=F_P_L,
                moment_p_local=M_P_L, force_t=R.T @ F_T_L, moment_t=R.T @ np.zeros(3),
                inerter_force=F_T_L, inerter_rel_acc=rel)
