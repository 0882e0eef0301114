"""The C core's other StC modes (omni XY and XYZ, TLCD, prescribed and external force, semi-active
control) against OpenFAST's equations, transcribed here, and against first principles.

Each ``openfast_*`` function is an independent numpy transcription of OpenFAST's ServoDyn
StrucCtrl.f90 (current development version, 5.0 codes: StC_CalcContStateDeriv, StC_CalcOutput,
StC_GroundHookDamp, StC_CalcStopForce, SpringForceExtrapInterp) and of the NWTC library's
InterpStp; none calls the core.  The core departs from OpenFAST in two places on purpose, and the
transcriptions carry the same change where it applies, marked "core's fix":
- with the spring table, the loads use the table force instead of k q plus the table (OpenFAST adds
  both: the double count of stc-notes.md);
- the Z brake of semi-active mode 3 tests the Z displacement (OpenFAST's reads x(3), the Y one).
Indices: OpenFAST's 1, 2, 3 are 0, 1, 2 here; states x = (x, xd, y, yd, z, zd).
"""
import warnings

import numpy as np
import pytest

import stc_tmdi as st
from helpers import DATA, random_rotation, rel_err

G = np.array([0.0, 0.0, -9.80665])
STC_DECKS = sorted(p for p in DATA.rglob("*.dat")
                   if "STRUCTURAL CONTROL" in p.read_text(errors="replace").splitlines()[0].upper())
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


# ------------------------------------------------------------------------------------------------
# DOF modes 2 and 3 against OpenFAST
# ------------------------------------------------------------------------------------------------
OMNI_CASES = {
    "passive": {},
    "table": dict(Use_F_TBL=True, NKInpSt=len(NONLINEAR_TABLE), F_TBL=NONLINEAR_TABLE),
    "active-dll": dict(StC_CMODE=5, StC_CChan=[1]),
    "active-user": dict(StC_CMODE=3),
    "active-table": dict(StC_CMODE=5, StC_CChan=[1], Use_F_TBL=True, NKInpSt=len(NONLINEAR_TABLE),
                         F_TBL=NONLINEAR_TABLE),
    "preload-number": dict(StC_Z_PreLd="1234.5"),
}


@pytest.mark.parametrize("mode", [2, 3])
@pytest.mark.parametrize("case", list(OMNI_CASES))
@pytest.mark.parametrize("seed", range(6))
def test_omni_modes_are_openfast(mode, case, seed):
    rng = np.random.default_rng(100 * seed + mode)
    p = omni_params(mode, **OMNI_CASES[case])
    model = st.Model(p)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.6
    d_ref, f_ref, m_ref, f_loc = openfast_omni(p, u, x[0])
    assert rel_err(model.deriv(x, u)[0], d_ref) < 1e-12
    y = model.output(x, u)
    assert rel_err(y.force_p[0], f_ref) < 1e-12
    assert rel_err(y.moment_p[0], m_ref) < 1e-12
    assert rel_err(y.force_p_local[0], f_loc) < 1e-12
    np.testing.assert_array_equal(y.meas_disp[0], x[0, 0::2])
    assert np.all(y.force_t == 0) and model.num_nodes == 1


@pytest.mark.parametrize("mode", [2, 3])
def test_omni_direction_factors_vanish_at_the_origin(mode):
    """F_k = q / |q| is 0 at |q| = 0 (EqualRealNos): the table force of a table with F(0) != 0
    then does not act, and nothing divides by zero."""
    table = NONLINEAR_TABLE.copy()
    table[:, 1::2] += 500.0  # F(0) = 500 N on every axis
    p = omni_params(mode, Use_F_TBL=True, NKInpSt=len(table), F_TBL=table)
    model = st.Model(p, gravity=(0, 0, 0))
    x = np.zeros((1, 6))
    d = model.deriv(x, st.Inputs(1))
    assert np.all(d == 0)
    assert np.all(model.misc[0]["F_k"] == 0) and model.misc[0]["F_table"][0] == pytest.approx(500.0)
    x[0, 0] = 1e-3  # off the origin the direction factor is 1 along x
    d_ref = openfast_omni(p, st.Inputs(1), x[0], gravity=np.zeros(3))[0]
    assert rel_err(model.deriv(x, st.Inputs(1))[0], d_ref) < 1e-12
    assert model.misc[0]["F_k"][0] == 1.0


@pytest.mark.parametrize("mode", [2, 3])
@pytest.mark.parametrize("seed", range(4))
def test_omni_loads_are_the_momentum_balance_of_the_mass(mode, seed):
    """First principles: a point mass M at q (local) whose only other force is gravity loads the
    structure with F = M (a_G - a_abs), a_abs = rdd_P + al x q + w x (w x q) + 2 w x qd + qdd, at
    the mass: about P the moment is q x F.  In mode 2 the mass is held in the xy plane (zdd = 0):
    OpenFAST's F_P(3) is that constraint's reaction."""
    rng = np.random.default_rng(seed)
    p = omni_params(mode, StC_Z_PreLd="none")
    model = st.Model(p)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.6
    if mode == 2:
        x[0, 4:] = 0.0
    d = model.deriv(x, u)[0]
    R, aG, rdd, w, al, *_ = local_motion(u, 0, G)
    q, v, qdd = x[0, 0::2], x[0, 1::2], d[1::2]
    a_abs = rdd + np.cross(al, q) + np.cross(w, np.cross(w, q)) + 2 * np.cross(w, v) + qdd
    F = p["StC_Omni_M"] * (aG - a_abs)
    y = model.output(x, u)
    assert rel_err(y.force_p_local[0], F) < 1e-11
    assert rel_err(y.moment_p_local[0], np.cross(q, F)) < 1e-11


@pytest.mark.parametrize("seed", range(3))
def test_omni_xy_equals_mode1_with_equal_masses_without_rotation(seed):
    """Without rotation the omni mass's x and y motions decouple into mode 1's X and Y TMDs with
    the same mass: the same states under the same base motion, stops included."""
    rng = np.random.default_rng(seed)
    omni = st.Model(omni_params(2))
    p1 = omni_params(1, StC_X_DOF=True, StC_Y_DOF=True, StC_Z_DOF=False, StC_X_M=2.0e4, StC_Y_M=2.0e4,
                     StC_Z_M=0.0, StC_Z_PreLd="none")
    indep = st.Model(p1)
    t = np.arange(0, 4.0001, 0.01)
    u = st.Inputs(1, n_times=len(t))
    f = rng.uniform(0.2, 0.8, size=3)
    u.acc_p = (np.sin(2 * np.pi * f[None, :] * t[:, None]) * rng.uniform(1, 3, size=3))[:, None, :]
    a, b = omni.simulate(t, u), indep.simulate(t, u)
    assert np.abs(a.x).max() > 0.5  # the stops at 0.5-0.8 m are reached
    np.testing.assert_allclose(a.x[..., :4], b.x[..., :4], rtol=0, atol=1e-12 * np.abs(b.x).max())
    # the in-plane loads are the spring-damper-stop forces of both; mode 1 adds the reactions of
    # its two separate masses (F_Y_P(1), F_X_P(2)), the single omni mass has none
    m = 2.0e4
    acc_rel = G[:2] - u.acc_p[:, 0, :2]
    np.testing.assert_allclose(a.force_p[:, 0, :2], b.force_p[:, 0, :2] - m * acc_rel,
                               rtol=0, atol=1e-9 * np.abs(b.force_p).max())


@pytest.mark.parametrize("mode", [2, 3])
@pytest.mark.parametrize("seed", range(3))
def test_omni_with_a_linear_spring_table_is_the_linear_spring(mode, seed):
    """The table is read at |q| and applied along q / |q| (F_k): a linear table F = k r gives
    k q on every axis, i.e. the deck's linear spring (with the stops off, as the table turns them off)."""
    rng = np.random.default_rng(seed)
    k = 3.0e4
    r = np.array([0.0, 0.5, 1.0, 2.0, 3.0])
    table = np.column_stack([r, k * r] * 3)
    lin = omni_params(mode, StC_X_K=k, StC_Y_K=k, StC_Z_K=k, StC_X_KS=0, StC_Y_KS=0, StC_Z_KS=0,
                      StC_X_CS=0, StC_Y_CS=0, StC_Z_CS=0)
    tab = dict(lin, Use_F_TBL=True, NKInpSt=len(table), F_TBL=table)
    a, b = st.Model(lin), st.Model(tab)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.8
    np.testing.assert_allclose(b.deriv(x, u), a.deriv(x, u), rtol=1e-12, atol=1e-12 * np.abs(a.deriv(x, u)).max())
    ya, yb = a.output(x, u), b.output(x, u)
    for name in ("force_p", "moment_p"):
        ref = getattr(ya, name)
        np.testing.assert_allclose(getattr(yb, name), ref, rtol=0, atol=1e-11 * np.abs(ref).max())


@pytest.mark.parametrize("mode", [2, 3])
def test_undamped_omni_keeps_its_jacobi_integral_under_constant_spin(mode):
    """First principles for the rotation terms: with constant w, no base translation, no gravity,
    no damping and no stops, E = M |qd|^2 / 2 + sum k q^2 / 2 - M |w x q|^2 / 2 is conserved
    (Coriolis forces do no work); mode 2 holds the mass in the plane, which keeps it too."""
    p = omni_params(mode, StC_X_C=0, StC_Y_C=0, StC_Z_C=0, StC_X_KS=0, StC_Y_KS=0, StC_Z_KS=0,
                    StC_X_CS=0, StC_Y_CS=0, StC_Z_CS=0, StC_Z_PreLd="none")
    model = st.Model(p, gravity=(0, 0, 0))
    t = np.arange(0, 20.0001, 0.002)
    u = st.Inputs(1, n_times=len(t))
    w = np.array([0.13, -0.21, 0.37])
    u.omega_p = np.broadcast_to(w, (len(t), 1, 3)).copy()
    res = model.simulate(t, u, x0=np.array([[0.4, 0.0, -0.3, 0.1, 0.2 if mode == 3 else 0, 0.0]]), every=50)
    q, v = res.x[:, 0, 0::2], res.x[:, 0, 1::2]
    K, M = vec(p, "StC_{}_K"), p["StC_Omni_M"]
    E = 0.5 * M * np.sum(v ** 2, 1) + 0.5 * np.sum(K * q ** 2, 1) - 0.5 * M * np.sum(np.cross(w, q) ** 2, 1)
    assert np.ptp(q[:, 0]) > 0.5  # it moves
    assert np.ptp(E) < 1e-8 * E[0]


# ------------------------------------------------------------------------------------------------
# semi-active control (modes 1, 2 and 3)
# ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("sa_mode", [1, 2, 3, 4, 5])
@pytest.mark.parametrize("dof_mode", [1, 2, 3])
@pytest.mark.parametrize("seed", range(8))
def test_semi_active_ground_hook_is_openfast(sa_mode, dof_mode, seed):
    rng = np.random.default_rng(1000 * seed + 10 * sa_mode + dof_mode)
    over = dict(StC_CMODE=1, StC_SA_MODE=sa_mode)
    p = tmd_params(**over) if dof_mode == 1 else omni_params(dof_mode, **over)
    model = st.Model(p)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.5  # within 0.2 m of the stops, beyond them and inside
    if dof_mode == 1:
        d_ref, f_ref, m_ref = openfast_indept(p, u, x[0])
    else:
        d_ref, f_ref, m_ref, _ = openfast_omni(p, u, x[0])
    assert rel_err(model.deriv(x, u)[0], d_ref) < 1e-12
    y = model.output(x, u)
    assert rel_err(y.force_p[0], f_ref) < 1e-12
    assert rel_err(y.moment_p[0], m_ref) < 1e-12


def test_semi_active_cases_are_all_reached():
    """The random states of the test above reach every branch: high and low damping, both friction
    signs, and the brake (counted here on the same draws for mode 1)."""
    seen = set()
    for seed in range(8):
        for sa in (1, 2, 3, 4, 5):
            rng = np.random.default_rng(1000 * seed + 10 * sa + 1)
            p = tmd_params(StC_CMODE=1, StC_SA_MODE=sa)
            u = random_inputs(rng)
            x = rng.normal(size=(1, 6)) * 0.5
            model = st.Model(p)
            model.deriv(x, u)
            m = model.misc[0]
            hi = vec(p, "StC_{}_C_HIGH")
            for j in range(3):
                seen.add((sa, "high" if m["C_ctrl"][j] == hi[j] or abs(m["F_fr"][j]) == hi[j] else "low"))
                if m["C_Brake"][j] > 0:
                    seen.add("brake")
                if sa == 4 and m["F_fr"][j] < 0:
                    seen.add("friction<0")
    for sa in (1, 2, 3, 4, 5):
        assert (sa, "high") in seen and (sa, "low") in seen
    assert "brake" in seen and "friction<0" in seen


def test_semi_active_z_brake_reads_z_not_y():
    """OpenFAST's SA mode 3 tests x(3) (y) for the Z negative stop; the core tests z."""
    p = tmd_params(StC_CMODE=1, StC_SA_MODE=3)
    # y = -0.45 < Z_NSP + 0.2 = -0.4 and z moving down: OpenFAST would brake z, although z = 0 is
    # 0.6 m from its stop
    x = np.array([0.0, 0.0, -0.45, 0.0, 0.0, -0.1])
    u = st.Inputs(1)
    model = st.Model(p)
    model.deriv(x[None], u)
    assert model.misc[0]["C_Brake"][2] == 0.0
    Cb_slip = openfast_ground_hook(p, x, x[1::2], np.zeros(3), np.zeros(3), z_brake_slip=True)[1]
    assert Cb_slip[2] == p["StC_Z_C_BRAKE"]  # the difference this test is about
    x[4] = -0.45
    model.deriv(x[None], u)
    assert model.misc[0]["C_Brake"][2] == p["StC_Z_C_BRAKE"]


def test_semi_active_locked_axis_gets_no_friction():
    p = tmd_params(StC_CMODE=1, StC_SA_MODE=4, StC_Y_DOF=False)
    model = st.Model(p)
    y = model.output(np.zeros((1, 6)), st.Inputs(1))
    assert model.misc[0]["F_fr"][1] == 0.0 and model.misc[0]["F_fr"][0] == p["StC_X_C_LOW"]
    assert y.force_p_local[0, 0] == pytest.approx(-p["StC_X_C_LOW"] - p["StC_Y_M"] * G[0], abs=1e-12)


# ------------------------------------------------------------------------------------------------
# DOF mode 5: TLCD
# ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", range(10))
def test_tlcd_is_openfast(seed):
    rng = np.random.default_rng(seed)
    p = tlcd_params()
    model = st.Model(p)
    u = random_inputs(rng)
    x = rng.normal(size=(1, 6)) * 0.3
    x[0, 4:] = 0.0
    d_ref, f_ref, m_ref = openfast_tlcd(p, u, x[0])
    d = model.deriv(x, u)[0]
    assert rel_err(d, d_ref) < 1e-12
    y = model.output(x, u)
    assert rel_err(y.force_p[0], f_ref) < 1e-12
    assert rel_err(y.moment_p[0], m_ref) < 1e-12
    assert np.all(y.meas_disp == 0)  # OpenFAST measures the states in modes 1 and 2 only


def test_tlcd_small_amplitude_natural_frequency():
    """OpenFAST's TLCD at rest in gravity g, no head loss: s_dd = 2 rho A s a_G,z / (rho A L_eff)
    = -2 g s / L_eff, L_eff = L - B + r B (the vertical columns' length L - B at area A plus the
    horizontal length B whose liquid moves r times faster, r = area ratio vertical/horizontal, so
    its kinetic energy counts r B).  Hence omega = sqrt(2 g / L_eff)."""
    p = tlcd_params(headLossCoeff_X=0.0, headLossCoeff_Y=0.0)
    model = st.Model(p)
    g = -G[2]
    Leff = np.array([p["L_X"] - p["B_X"] + p["area_ratio_X"] * p["B_X"],
                     p["L_Y"] - p["B_Y"] + p["area_ratio_Y"] * p["B_Y"]])
    omega = np.sqrt(2 * g / Leff)
    x = np.array([[0.01, 0.0, -0.02, 0.0, 0.0, 0.0]])
    d = model.deriv(x, st.Inputs(1))[0]
    np.testing.assert_allclose(d[[1, 3]], -omega ** 2 * x[0, [0, 2]], rtol=1e-14)
    # and a free oscillation at that frequency
    t = np.arange(0, 20.0001, 0.005)
    res = model.simulate(t, st.Inputs(1, n_times=len(t)), x0=x)
    np.testing.assert_allclose(res.x[:, 0, 0], 0.01 * np.cos(omega[0] * t), rtol=0, atol=1e-9)
    np.testing.assert_allclose(res.x[:, 0, 2], -0.02 * np.cos(omega[1] * t), rtol=0, atol=1e-9)
    # the head loss (quadratic in the velocity) dissipates: a 0.3 m oscillation decays
    lossy = st.Model(tlcd_params()).simulate(t, st.Inputs(1, n_times=len(t)), x0=30 * x)
    assert np.abs(lossy.x[-400:, 0, 0]).max() < 0.7 * 0.3


@pytest.mark.parametrize("change, field", [
    (dict(area_ratio_X=0.0), "area_ratio_X"), (dict(area_Y=-1.0), "area_Y"), (dict(rho_Y=0.0), "rho_Y"),
    (dict(L_X=5.0), "L_X"), (dict(B_Y=-1.0), "B_Y"), (dict(headLossCoeff_X=-0.1), "headLossCoeff_X"),
])
def test_tlcd_rules_name_the_field(change, field):
    with pytest.raises(st.StcError) as exc:
        st.validate_fields(tlcd_params(**change))
    assert exc.value.field == field


# ------------------------------------------------------------------------------------------------
# DOF mode 6: prescribed force and moment series
# ------------------------------------------------------------------------------------------------
def random_series(rng, n_rows):
    t = np.sort(rng.uniform(0, 10, size=n_rows))
    t[n_rows // 2] = t[n_rows // 2 - 1]  # a repeated time: a step
    return np.column_stack([t, rng.normal(size=(n_rows, 6)) * [1e5, 1e5, 1e5, 1e6, 1e6, 1e6]])


@pytest.mark.parametrize("coords", [1, 2])
def test_prescribed_forces_are_openfast(coords):
    rng = np.random.default_rng(coords)
    n = 3
    series = [random_series(rng, k) for k in (5, 9, 2)]  # one per mesh point (blades)
    p = dict(StC_DOF_MODE=6, PrescribedForcesCoordSys=coords, PrescribedForces=series)
    model = st.Model(p, n_points=n)
    u = random_inputs(rng, n)
    x = rng.normal(size=(n, 6))
    assert np.all(model.deriv(x, u) == 0)  # no states to advance
    times = np.concatenate([[-1.0, 0.0, 11.0], rng.uniform(-1, 11, size=40)] +
                           [s[:, 0] for s in series])  # before, after, at every sample time
    for t in times:
        y = model.output(x, u, t=t)
        for i, s in enumerate(series):
            loads = np.array([interp_stp(t, s[:, 0], s[:, c], ind=len(s) // 2) for c in range(1, 7)])
            R = u.orient_p[i]
            F, Mo = loads[:3], loads[3:]
            if coords == 2:
                F, Mo = R.T @ F, R.T @ Mo
            assert rel_err(y.force_p[i], F) < 1e-12 or np.all(F == 0)
            assert rel_err(y.moment_p[i], Mo) < 1e-12 or np.all(Mo == 0)
            assert rel_err(y.force_p_local[i], R @ y.force_p[i]) < 1e-12 or np.all(F == 0)
        assert np.all(y.meas_disp == 0) and np.all(y.force_t == 0)


def test_prescribed_series_is_held_outside_its_range_and_steps_at_a_repeated_time():
    s = np.array([[1.0, 10, 0, 0, 0, 0, 0], [2.0, 20, 0, 0, 0, 0, 0], [2.0, 50, 0, 0, 0, 0, 0],
                  [4.0, 70, 0, 0, 0, 0, -1]])
    model = st.Model(dict(StC_DOF_MODE=6, PrescribedForces=s))
    x, u = np.zeros((1, 6)), st.Inputs(1)
    got = [model.output(x, u, t=t).force_p[0, 0] for t in (0.0, 1.0, 1.5, 1.999, 2.0, 3.0, 4.0, 9.0)]
    np.testing.assert_allclose(got, [10, 10, 15, 19.99, 50, 60, 70, 70], rtol=1e-12)
    # simulate writes the series into its outputs at the record times
    t = np.arange(0, 5.0001, 0.5)
    res = model.simulate(t, st.Inputs(1, n_times=len(t)))
    np.testing.assert_allclose(res.force_p[:, 0, 0], [interp_stp(tt, s[:, 0], s[:, 1]) for tt in t], rtol=1e-12)
    assert np.all(res.x == 0)


def test_prescribed_mode_needs_its_series():
    with pytest.raises(st.StcError, match="needs its time series") as exc:
        st.Model(dict(StC_DOF_MODE=6))
    assert exc.value.field == "PrescribedForcesFile"
    with pytest.raises(st.StcError, match="2 prescribed force series for 3 mesh points"):
        st.Model(dict(StC_DOF_MODE=6, PrescribedForces=[np.zeros((2, 7))] * 2), n_points=3)
    with pytest.raises(st.StcError, match=r"shape \(4, 6\)"):
        st.Model(dict(StC_DOF_MODE=6, PrescribedForces=np.zeros((4, 6))))
    bad = np.zeros((3, 7))
    bad[:, 0] = [0.0, 2.0, 1.0]
    with pytest.raises(st.StcError, match="row 3: time 1 s after 2 s"):
        st.Model(dict(StC_DOF_MODE=6, PrescribedForces=bad))
    bad[:, 0] = [0.0, 1.0, 2.0]
    bad[1, 4] = np.nan
    with pytest.raises(st.StcError, match="row 2, column 5 is not finite"):
        st.Model(dict(StC_DOF_MODE=6, PrescribedForces=bad))


# ------------------------------------------------------------------------------------------------
# DOF mode 7: force from an external controller
# ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("cmode", [3, 5])
def test_external_force_is_the_command_at_p_in_global_coordinates(cmode):
    rng = np.random.default_rng(cmode)
    n = 2
    p = dict(StC_DOF_MODE=7, StC_CMODE=cmode, StC_CChan=[1, 2], PrescribedForcesCoordSys=1)
    model = st.Model(p, n_points=n)
    u = random_inputs(rng, n)
    x = rng.normal(size=(n, 6))
    assert np.all(model.deriv(x, u) == 0)
    y = model.output(x, u)
    np.testing.assert_array_equal(y.force_p, u.cmd_force)  # StC_CalcOutput: y = F_ext, M_ext
    np.testing.assert_array_equal(y.moment_p, u.cmd_moment)
    for i in range(n):
        np.testing.assert_allclose(y.force_p_local[i], u.orient_p[i] @ u.cmd_force[i], rtol=1e-14)
    u.cmd_moment[1, 2] = np.nan
    with pytest.raises(st.StcError, match="mesh point 2: CmdMoment is not finite"):
        model.output(x, u)


# ------------------------------------------------------------------------------------------------
# every StC deck of others runs unchanged
# ------------------------------------------------------------------------------------------------
def _motion(n_points, t, cmode):
    u = st.Inputs(n_points, n_times=len(t))
    s, c = np.sin(2 * np.pi * 0.25 * t), np.cos(2 * np.pi * 0.25 * t)
    w = 2 * np.pi * 0.25
    u.acc_p = np.broadcast_to(np.stack([0.8 * s, 0.5 * c, 0.2 * s], -1)[:, None, :], (len(t), n_points, 3)).copy()
    u.vel_p = np.broadcast_to(np.stack([-0.8 * c / w, 0.5 * s / w, -0.2 * c / w], -1)[:, None, :],
                              (len(t), n_points, 3)).copy()
    u.omega_p = np.broadcast_to(np.stack([0.02 * s, 0.03 * c, 0.01 * s], -1)[:, None, :], (len(t), n_points, 3)).copy()
    if cmode == 5:
        u.cmd_force = np.broadcast_to(np.stack([1e4 * s, 2e3 * c, 0 * s], -1)[:, None, :], (len(t), n_points, 3)).copy()
        u.cmd_moment = np.broadcast_to(np.stack([0 * s, 5e3 * c, 1e3 * s], -1)[:, None, :], (len(t), n_points, 3)).copy()
    return u


@pytest.mark.parametrize("path", STC_DECKS, ids=lambda p: p.name)
@pytest.mark.parametrize("n_points", [None, 3])
def test_every_real_stc_deck_runs(path, n_points):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.StcWarning)
        deck = st.read_deck(path)
    n = n_points or deck.n_points
    model = quiet_model(deck, n_points=n)
    t = np.arange(0, 4.0001, 0.01)
    u = _motion(n, t, deck.cmode)
    res = model.simulate(t, u)
    for name in ("x", "force_p", "moment_p", "force_p_local", "moment_p_local"):
        assert np.all(np.isfinite(getattr(res, name))), name
    assert np.abs(res.force_p).max() > 0  # every deck loads its structure
    mode = deck.dof_mode
    if mode in (1, 2, 3, 5):
        assert np.abs(res.x).max() > 0  # its mass or liquid moves
    if mode == 6:
        s = deck.prescribed_forces[0]
        for k in (0, 150, 400):
            F = [interp_stp(t[k], s[:, 0], s[:, c]) for c in (1, 2, 3)]
            np.testing.assert_allclose(res.force_p_local[k, 0], F, rtol=1e-12)
    if mode == 7:
        np.testing.assert_array_equal(res.force_p, u.cmd_force)
        np.testing.assert_array_equal(res.moment_p, u.cmd_moment)


def test_real_decks_cover_every_mode_that_has_a_deck():
    modes = set()
    for path in STC_DECKS:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", st.StcWarning)
            modes.add(st.read_deck(path).dof_mode)
    assert {1, 2, 5, 6, 7} <= modes
