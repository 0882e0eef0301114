"""OpenFAST's StC mode equations transcribed in numpy, with the inputs and parameter sets of the
tests of the core's other StC modes (test_core_modes_*.py: omni XY and XYZ, TLCD, prescribed and
external force, semi-active control).

Each ``openfast_*`` function is an independent numpy transcription of OpenFAST's ServoDyn
StrucCtrl.f90 (current development version, 5.0 codes: StC_CalcContStateDeriv, StC_CalcOutput,
StC_GroundHookDamp, StC_CalcStopForce, SpringForceExtrapInterp) and of the NWTC library's
InterpStp; none calls the core.  The core departs from OpenFAST in two places on purpose, and the
transcriptions carry the same change where it applies, marked "core's fix":
- with the spring table, the loads use the table force instead of k q plus the table (OpenFAST adds
  both: the double count of docs/stc-notes.md);
- the Z brake of semi-active mode 3 tests the Z displacement (OpenFAST's reads x(3), the Y one).
Indices: OpenFAST's 1, 2, 3 are 0, 1, 2 here; states x = (x, xd, y, yd, z, zd).
"""
import warnings

import numpy as np

import stc_tmdi as st
from tests.support.helpers import random_rotation

G = np.array([0.0, 0.0, -9.80665])
EPS = np.finfo(float).eps


# ------------------------------------------------------------------------------------------------
# helpers
# ------------------------------------------------------------------------------------------------

def random_inputs(rng, n=1, scale=1.0):
    u = st.Inputs(n)
    for name in ("acc_p", "omega_p", "alpha_p", "vel_p", "disp_p", "cmd_stiff", "cmd_damp",
                 "cmd_brake", "cmd_force", "cmd_moment"):
        setattr(u, name, scale * rng.normal(size=(n, 3)))
    u.cmd_stiff = 1e4 * np.abs(u.cmd_stiff) + 1e3
    u.cmd_damp = 1e3 * np.abs(u.cmd_damp)
    u.cmd_brake = 1e2 * np.abs(u.cmd_brake)
    u.cmd_force = 1e3 * u.cmd_force
    u.orient_p = np.stack([random_rotation(rng) for _ in range(n)])
    return u



def vec(p, fmt):
    return np.array([float(p.get(fmt.format(a), 0.0)) for a in "XYZ"])


def local_motion(u, i, gravity):
    R = u.orient_p[i]
    return (R, R @ gravity, R @ u.acc_p[i], R @ u.omega_p[i], R @ u.alpha_p[i], R @ u.disp_p[i],
            R @ u.vel_p[i])


def preload(p, mass, gravity):
    text = str(p.get("StC_Z_PreLd", "none")).lower()
    if text == "gravity":
        return -gravity[2] * mass
    return 0.0 if text == "none" else float(text)


def openfast_stop_force(p, x):
    """StC_CalcStopForce."""
    PSP, NSP, KS, CS = vec(p, "StC_{}_PSP"), vec(p, "StC_{}_NSP"), vec(p, "StC_{}_KS"), vec(p, "StC_{}_CS")
    F = np.zeros(3)
    for i in range(3):
        q, v = x[2 * i], x[2 * i + 1]
        if q > PSP[i]:
            fk = KS[i] * (PSP[i] - q)
        elif q < NSP[i]:
            fk = KS[i] * (NSP[i] - q)
        else:
            fk = 0.0
        if q > PSP[i] and v > 0:
            fd = -CS[i] * v
        elif q < NSP[i] and v < 0:
            fd = -CS[i] * v
        else:
            fd = 0.0
        F[i] = fk + fd
    return F


def openfast_spring_table(tbl, disp):
    """SpringForceExtrapInterp: nearest row (MINLOC), then the slope of the segment beside it."""
    n = len(tbl)
    F = np.zeros(3)
    for i in range(3):
        X, Fx, d = tbl[:, 2 * i], tbl[:, 2 * i + 1], disp[i]
        M = int(np.argmin(np.abs(X - d)))
        if (d > X[M] and M != n - 1) or (d < X[M] and M == 0):
            slope = (Fx[M + 1] - Fx[M]) / (X[M + 1] - X[M])
        elif (d < X[M] and M != 0) or (d > X[M] and M == n - 1):
            slope = (Fx[M] - Fx[M - 1]) / (X[M] - X[M - 1])
        else:
            slope = 0.0
        F[i] = Fx[M] + slope * (d - X[M])
    return F


def equal_real_nos(a, b):
    """NWTC_Num EqualRealNos (double)."""
    return abs(a - b) <= max(abs(a + b), 1.0) * 100.0 * EPS / 2.0


def openfast_ground_hook(p, x, qd, dP, vP, z_brake_slip=False):
    """StC_GroundHookDamp: (C_ctrl, C_Brake, F_fr); C_ctrl and F_fr keep Init_Misc's zero where a
    mode does not set them.  z_brake_slip=True: OpenFAST as written (SA mode 3 reads x(3))."""
    SA = int(p["StC_SA_MODE"])
    HI, LO, BR = vec(p, "StC_{}_C_HIGH"), vec(p, "StC_{}_C_LOW"), vec(p, "StC_{}_C_BRAKE")
    PSP, NSP = vec(p, "StC_{}_PSP"), vec(p, "StC_{}_NSP")
    C, Cb, Ff = np.zeros(3), np.zeros(3), np.zeros(3)
    for i in range(3):
        q, v, d = x[2 * i], x[2 * i + 1], qd[i]
        if SA == 1:
            C[i] = HI[i] if d * vP[i] <= 0 else LO[i]
        elif SA == 2:
            C[i] = HI[i] if d * vP[i] >= 0 else LO[i]
        elif SA == 3:
            C[i] = HI[i] if d * dP[i] <= 0 else LO[i]
        elif SA in (4, 5):
            if dP[i] > 0 and vP[i] < 0 and q > 0 and d < 0:        # (a)
                f = HI[i]
            elif dP[i] < 0 and vP[i] > 0 and q < 0 and d > 0:      # (b)
                f = -HI[i]
            elif dP[i] < 0 and vP[i] < 0 and q > 0 and d > 0:      # (c)
                f = -HI[i]
            elif dP[i] > 0 and vP[i] > 0 and q < 0 and d < 0:
                f = HI[i]
            else:
                f = None
            if SA == 4:
                Ff[i] = LO[i] if f is None else f
            else:
                C[i] = LO[i] if f is None else HI[i]
        qn = x[2] if (z_brake_slip and SA == 3 and i == 2) else q
        if q > PSP[i] - 0.2 and v > 0:
            Cb[i] = BR[i]
        elif qn < NSP[i] + 0.2 and v < 0:
            Cb[i] = BR[i]
    return C, Cb, Ff


def openfast_controls(p, u, i, x, qd, dP, vP):
    """The K (of the loads), C_ctrl, C_Brake, F_ext, F_fr of StC_CalcContStateDeriv's CMODE branches."""
    cm = int(p.get("StC_CMODE", 0))
    K, C = vec(p, "StC_{}_K"), vec(p, "StC_{}_C")
    zero = np.zeros(3)
    if cm == 0:
        return K, C, zero, zero, zero
    if cm == 1:
        Cc, Cb, Ff = openfast_ground_hook(p, x, qd, dP, vP)
        return K, Cc, Cb, zero, Ff
    # StC_ActiveCtrl_StiffDamp (the commands of this mesh point's channel)
    return u.cmd_stiff[i].copy(), u.cmd_damp[i].copy(), u.cmd_brake[i].copy(), u.cmd_force[i].copy(), zero


def cross(a, b):
    return np.cross(a, b)


# ------------------------------------------------------------------------------------------------
# transcriptions of OpenFAST's mode equations
# ------------------------------------------------------------------------------------------------
def openfast_indept(p, u, x, i=0, gravity=G):
    """STC_DOF_MODE_INDEPT (TMD, b = 0) with every control mode: (dxdt, F_P global, M_P global)."""
    R, aG, rdd, w, al, dP, vP = local_motion(u, i, gravity)
    DOF = [bool(p.get(f"StC_{a}_DOF")) for a in "XYZ"]
    M = vec(p, "StC_{}_M")
    F_stop = openfast_stop_force(p, x)
    F_table = np.zeros(3)
    pre = preload(p, M[2], gravity) if DOF[2] else 0.0
    qd = np.array([x[1] if DOF[0] else 0.0, x[3] if DOF[1] else 0.0, x[5] if DOF[2] else 0.0])
    K, Cc, Cb, F_ext, F_fr = openfast_controls(p, u, i, x, qd, dP, vP)
    F_fr = np.where(DOF, F_fr, 0.0)  # core's fix: a locked axis gets no friction force
    Acc = -rdd + aG + (F_ext + F_stop - F_table) / M
    Acc[2] += pre / M[2]
    d = np.zeros(6)
    d[0::2] = qd
    if DOF[0]:
        d[1] = (w[1] ** 2 + w[2] ** 2 - K[0] / M[0]) * x[0] - Cc[0] / M[0] * x[1] - Cb[0] / M[0] * x[1] \
            + Acc[0] + F_fr[0] / M[0]
    if DOF[1]:
        d[3] = (w[0] ** 2 + w[2] ** 2 - K[1] / M[1]) * x[2] - Cc[1] / M[1] * x[3] - Cb[1] / M[1] * x[3] \
            + Acc[1] + F_fr[1] / M[1]
    if DOF[2]:
        d[5] = (w[0] ** 2 + w[1] ** 2 - K[2] / M[2]) * x[4] - Cc[2] / M[2] * x[5] - Cb[2] / M[2] * x[5] \
            + Acc[2] + F_fr[2] / M[2]
    FX2 = -M[0] * (aG[1] - rdd[1] - (al[2] + w[0] * w[1]) * x[0] - 2 * w[2] * x[1])
    FX3 = -M[0] * (aG[2] - rdd[2] + (al[1] - w[0] * w[2]) * x[0] + 2 * w[1] * x[1])
    FY1 = -M[1] * (aG[0] - rdd[0] + (al[2] - w[0] * w[1]) * x[2] + 2 * w[2] * x[3])
    FY3 = -M[1] * (aG[2] - rdd[2] - (al[0] + w[1] * w[2]) * x[2] - 2 * w[0] * x[3])
    FZ1 = -M[2] * (aG[0] - rdd[0] - (al[1] + w[0] * w[2]) * x[4] - 2 * w[1] * x[5])
    FZ2 = -M[2] * (aG[1] - rdd[1] + (al[0] - w[1] * w[2]) * x[4] + 2 * w[0] * x[5])
    F = np.array([
        K[0] * x[0] + Cc[0] * x[1] + Cb[0] * x[1] - F_stop[0] - F_ext[0] - F_fr[0] - FY1 - FZ1 + F_table[0],
        K[1] * x[2] + Cc[1] * x[3] + Cb[1] * x[3] - F_stop[1] - F_ext[1] - F_fr[1] - FX2 - FZ2 + F_table[1],
        K[2] * x[4] + Cc[2] * x[5] + Cb[2] * x[5] - F_stop[2] - F_ext[2] - F_fr[2] - FX3 - FY3 + F_table[2]
        - pre])
    Mo = np.array([-FY3 * x[2] + FZ2 * x[4], FX3 * x[0] - FZ1 * x[4], -FX2 * x[0] + FY1 * x[2]])
    return d, R.T @ F, R.T @ Mo


def openfast_omni(p, u, x, i=0, gravity=G):
    """STC_DOF_MODE_OMNI (2) and DOFMode_Omni3 (3): (dxdt, F_P global, M_P global, F_P local)."""
    mode = int(p["StC_DOF_MODE"])
    n = 2 if mode == 2 else 3
    R, aG, rdd, w, al, dP, vP = local_motion(u, i, gravity)
    Mo_ = float(p["StC_Omni_M"])
    table = bool(p.get("Use_F_TBL"))
    q, v = x[0::2].copy(), x[1::2].copy()
    if table:
        F_stop = np.zeros(3)
        r = np.sqrt(x[0] ** 2 + x[2] ** 2 + (x[4] ** 2 if n == 3 else 0.0))
        disp = np.array([r, r, r if n == 3 else 0.0])
        F_table = openfast_spring_table(np.asarray(p["F_TBL"], float), disp)
    else:
        F_stop = openfast_stop_force(p, x)
        F_table = np.zeros(3)
    denom = np.sqrt(np.sum(q[:n] ** 2))
    F_k = np.zeros(3)
    if not equal_real_nos(denom, 0.0):
        F_k[:n] = q[:n] / denom
    qd = np.array([x[1], x[3], x[5] if n == 3 else 0.0])  # dxdt(5) = 0 in mode 2
    K, Cc, Cb, F_ext, F_fr = openfast_controls(p, u, i, x, qd, dP, vP)
    Kd = np.zeros(3) if table else K                       # the derivative's K
    Kl = np.zeros(3) if table else K                       # core's fix: loads without k q under the table
    Acc = -rdd + aG + (F_ext + F_stop - F_table * F_k) / Mo_
    d = np.zeros(6)
    if n == 2:
        Acc[2] = 0.0
        d[0], d[2] = x[1], x[3]
        d[1] = (w[1] ** 2 + w[2] ** 2 - Kd[0] / Mo_) * x[0] - Cc[0] / Mo_ * x[1] - Cb[0] / Mo_ * x[1] \
            + Acc[0] + 1 / Mo_ * F_fr[0] - (w[0] * w[1] - al[2]) * x[2] + 2 * w[2] * x[3]
        d[3] = (w[0] ** 2 + w[2] ** 2 - Kd[1] / Mo_) * x[2] - Cc[1] / Mo_ * x[3] - Cb[1] / Mo_ * x[3] \
            + Acc[1] + 1 / Mo_ * F_fr[1] - (w[0] * w[1] + al[2]) * x[0] - 2 * w[2] * x[1]
        FXY3 = -Mo_ * (aG[2] - rdd[2] - (al[0] + w[1] * w[2]) * x[2] + (al[1] - w[0] * w[2]) * x[0]
                       - 2 * w[0] * x[3] + 2 * w[1] * x[1])
        F = np.zeros(3)
        for j in range(2):
            F[j] = Kl[j] * q[j] + Cc[j] * v[j] + Cb[j] * v[j] - F_stop[j] - F_ext[j] - F_fr[j] - 0.0 \
                + F_table[j] * F_k[j]
        F[2] = -FXY3
    else:
        Acc[2] += preload(p, Mo_, gravity) / Mo_
        d[0::2] = v
        d[1::2] = 1.0 / Mo_ * (-Kd * q - (Cc + Cb) * v + F_fr) + Acc - cross(w, cross(w, q)) \
            - cross(al, q) - 2.0 * cross(w, v)
        F = Kl * q + (Cc + Cb) * v - F_stop - F_ext - F_fr + F_table * F_k
        F[2] -= preload(p, Mo_, gravity)
    Mom = cross(q, F)
    return d, R.T @ F, R.T @ Mom, F


def openfast_tlcd(p, u, x, i=0, gravity=G):
    """STC_DOF_MODE_TLCD: (dxdt, F_P global, M_P global)."""
    R, aG, rdd, w, al, dP, vP = local_motion(u, i, gravity)
    LX, BX, AX, rX, xiX, rhoX = (float(p[k]) for k in ("L_X", "B_X", "area_X", "area_ratio_X",
                                                         "headLossCoeff_X", "rho_X"))
    LY, BY, AY, rY, xiY, rhoY = (float(p[k]) for k in ("L_Y", "B_Y", "area_Y", "area_ratio_Y",
                                                         "headLossCoeff_Y", "rho_Y"))
    x1, x2, x3, x4 = x[0], x[1], x[2], x[3]
    d = np.zeros(6)
    d[0], d[2] = x2, x4
    d[1] = (2 * rhoX * AX * x1 * rdd[2] + rhoX * AX * BX * al[1] * ((LX - BX) / 2)
            - rhoX * AX * BX * w[0] * w[2] * ((LX - BX) / 2)
            + 2 * rhoX * AX * w[0] * w[0] * x1 * (LX - BX) + 2 * rhoX * AX * w[1] * w[1] * x1 * (LX - BX)
            + 2 * rhoX * AX * x1 * aG[2] - rhoX * AX * BX * rdd[0] + rhoX * AX * BX * aG[0]
            - .5 * rhoX * AX * xiX * rX * rX * x2 * abs(x2)) / (rhoX * AX * (LX - BX + rX * BX))
    d[3] = (2 * rhoY * AY * x3 * rdd[2] + rhoY * AY * BY * al[0] * ((LY - BY) / 2)
            - rhoY * AY * BY * w[1] * w[2] * ((LY - BY) / 2)
            + 2 * rhoY * AY * x3 * w[0] * w[0] * (LY - BY) + 2 * rhoY * AY * x3 * w[1] * w[1] * (LY - BY)
            + 2 * rhoY * AY * x3 * aG[2] - rhoY * AY * BY * rdd[1] + rhoY * AY * BY * aG[1]
            - .5 * rhoY * AY * xiY * rY * rY * x4 * abs(x4)) / (rhoY * AY * (LY - BY + rY * BY))
    hX, hY = (LX - BX) / 2, (LY - BY) / 2
    FxWR = rhoX * AX * (hX + x1) * (rdd[0] + 2 * w[1] * x2 + al[1] * (hX + x1) - w[1] * w[1] * BX * .5
                                    - w[2] * w[2] * BX * .5 + w[2] * w[0] * (hX + x1) - aG[0])
    FyWR = rhoX * AX * (hX + x1) * (rdd[1] - 2 * w[0] * x2 + al[2] * BX * .5 - al[0] * (hX + x1)
                                    + w[2] * w[1] * (hX + x1) + w[0] * w[1] * BX * .5 - aG[1])
    FxWL = rhoX * AX * (hX - x1) * (rdd[0] - 2 * w[1] * x2 + al[1] * (hX - x1) + w[1] * w[1] * BX * .5
                                    + w[2] * w[2] * BX * .5 + w[2] * w[0] * (hX - x1) - aG[0])
    FyWL = rhoX * AX * (hX - x1) * (rdd[1] + 2 * w[0] * x2 - al[2] * BX * .5 - al[0] * (hX - x1)
                                    + w[2] * w[1] * (hX - x1) - w[0] * w[1] * BX * .5 - aG[1])
    FyWH = rhoX * AX / rX * BX * (rdd[1] + 2 * w[2] * rX * x2 - aG[1])
    FzWH = rhoX * AX / rX * BX * (rdd[2] - 2 * w[1] * rX * x2 - aG[2])
    FxWB = rhoY * AY * (hY + x3) * (rdd[0] + 2 * w[1] * x4 + al[1] * (hY + x3) + al[2] * BY / 2
                                    - w[1] * w[0] * BY / 2 + w[2] * w[0] * (hY + x3) - aG[0])
    FyWB = rhoY * AY * (hY + x3) * (rdd[1] - 2 * w[0] * x4 - al[0] * (hY + x3) + w[2] * w[1] * (hY + x3)
                                    + w[2] * w[2] * BY / 2 + w[0] * w[0] * BY / 2 - aG[1])
    FxWF = rhoY * AY * (hY - x3) * (rdd[0] - 2 * w[1] * x4 + al[1] * (hY - x3) - al[1] * BY / 2
                                    + w[1] * w[0] * BY / 2 + w[2] * w[0] * (hY - x3) - aG[0])
    FyWF = rhoY * AY * (hY - x3) * (rdd[1] + 2 * w[0] * x4 - al[0] * (hY - x3) + w[2] * w[1] * (hY - x3)
                                    - w[2] * w[2] * BY / 2 - w[0] * w[0] * BY / 2 - aG[1])
    FxWHo = rhoY * AY / rY * BY * (rdd[0] - 2 * w[2] * rY * x4 - aG[0])
    FzWHo = rhoY * AY / rY * BY * (rdd[2] + 2 * w[0] * rY * x4 - aG[2])
    F = np.array([-FxWR - FxWL - rhoX * (AX / rX) * BX * d[1] * rX + FxWB + FxWF + FxWHo,
                  +FyWR + FyWL - rhoY * (AY / rY) * BY * d[3] * rY + FyWH - FyWB - FyWF,
                  -FzWH - FzWHo])
    Mo = np.array([FyWR * (hX + x1) + FyWL * (hX - x1) - FyWB * (hY + x3) - FyWF * (hY - x3),
                   -FxWR * (hX + x1) - FxWL * (hX - x1) + FxWB * (hY + x3) + FxWF * (hY - x3),
                   FyWR * BX * .5 - FyWL * BX * .5 + FxWB * BY * .5 - FxWF * BY * .5])
    return d, R.T @ F, R.T @ Mo


def interp_stp(t, X, Y, ind=0):
    """NWTC_Num InterpStp: a stepwise search from ind; end values held outside the range."""
    n = len(X)
    if t <= X[0]:
        return Y[0]
    if t >= X[n - 1]:
        return Y[n - 1]
    ind = max(min(ind, n - 2), 0)
    while True:
        if t < X[ind]:
            ind -= 1
        elif t >= X[ind + 1]:
            ind += 1
        else:
            return (Y[ind + 1] - Y[ind]) * (t - X[ind]) / (X[ind + 1] - X[ind]) + Y[ind]


# ------------------------------------------------------------------------------------------------
# parameter sets
# ------------------------------------------------------------------------------------------------
def omni_params(mode=2, **over):
    p = dict(StC_DOF_MODE=mode, StC_Omni_M=2.0e4, StC_X_M=5.0, StC_Y_M=7.0, StC_Z_M=9.0,
             StC_X_K=2.8e4, StC_Y_K=3.1e4, StC_Z_K=2.5e4, StC_X_C=2.8e3, StC_Y_C=3.0e3, StC_Z_C=2.6e3,
             StC_X_PSP=0.6, StC_X_NSP=-0.7, StC_Y_PSP=0.8, StC_Y_NSP=-0.5, StC_Z_PSP=0.5, StC_Z_NSP=-0.6,
             StC_X_KS=1.5e5, StC_Y_KS=1.2e5, StC_Z_KS=1.1e5, StC_X_CS=1e4, StC_Y_CS=2e4, StC_Z_CS=3e4,
             StC_X_DSP=0.3, StC_Y_DSP=-0.2, StC_Z_DSP=0.1, StC_Z_PreLd="gravity",
             StC_X_C_HIGH=9e3, StC_X_C_LOW=1e3, StC_Y_C_HIGH=8e3, StC_Y_C_LOW=2e3,
             StC_Z_C_HIGH=7e3, StC_Z_C_LOW=3e3, StC_X_C_BRAKE=4e4, StC_Y_C_BRAKE=5e4, StC_Z_C_BRAKE=6e4)
    p.update(over)
    return p


def tmd_params(**over):
    p = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_Z_DOF=True,
             StC_X_M=322.2, StC_Y_M=250.0, StC_Z_M=180.0, StC_X_K=3.99e3, StC_Y_K=3.1e3, StC_Z_K=2.2e3,
             StC_X_C=42.0, StC_Y_C=30.0, StC_Z_C=20.0,
             StC_X_PSP=0.6, StC_X_NSP=-0.7, StC_Y_PSP=0.8, StC_Y_NSP=-0.5, StC_Z_PSP=0.5, StC_Z_NSP=-0.6,
             StC_X_KS=1.5e4, StC_Y_KS=1.2e4, StC_Z_KS=1.1e4, StC_X_CS=1e3, StC_Y_CS=2e3, StC_Z_CS=3e3,
             StC_Z_PreLd="gravity",
             StC_X_C_HIGH=90.0, StC_X_C_LOW=10.0, StC_Y_C_HIGH=80.0, StC_Y_C_LOW=20.0,
             StC_Z_C_HIGH=70.0, StC_Z_C_LOW=30.0, StC_X_C_BRAKE=400.0, StC_Y_C_BRAKE=500.0,
             StC_Z_C_BRAKE=600.0)
    p.update(over)
    return p


def tlcd_params(**over):
    # the values of OpenFAST's r-test deck StC-Twr-TLCD.dat
    p = dict(StC_DOF_MODE=5, L_X=7.9325, B_X=6.5929, area_X=2.0217, area_ratio_X=0.913,
             headLossCoeff_X=2.5265, rho_X=1000.0, L_Y=3.5767, B_Y=2.1788, area_Y=1.2252,
             area_ratio_Y=2.7232, headLossCoeff_Y=0.6433, rho_Y=1000.0)
    p.update(over)
    return p


NONLINEAR_TABLE = np.array([[-2.0, -6.5e4, -2.0, -5e4, -2.0, -4e4], [-0.5, -9e3, -0.4, -8e3, -0.3, -6e3],
                            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.25, 5e3, 0.3, 7e3, 0.2, 3e3],
                            [0.6, 2.2e4, 0.7, 2.5e4, 0.5, 1.4e4], [1.5, 9e4, 1.2, 6e4, 1.0, 4e4]])


def quiet_model(params, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.StcWarning)
        return st.Model(params, **kw)
