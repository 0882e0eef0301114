/* DOF modes 2 (omni-directional XY), 3 (omni-directional XYZ), 5 (TLCD), 6 (prescribed force and
 * moment time series) and 7 (force from an external controller), and semi-active ground-hook
 * control, per mesh point.
 *
 * The paper covers only DOF mode 1, so every equation here is OpenFAST's, from StrucCtrl.f90 of
 * ServoDyn (the development version with the 5.0 mode codes, DOFMode_Omni3 = 3, TLCD = 5,
 * Prescribed = 6, ForceDLL = 7); each comment names the routine and branch it comes from:
 * StC_CalcContStateDeriv (states), StC_CalcOutput (loads), StC_GroundHookDamp (semi-active),
 * SpringForceExtrapInterp (spring table), StC_ActiveCtrl_StiffDamp (commands), and InterpStp of
 * the NWTC library (prescribed series).  Notation, all in P's local frame: a_G gravity, rdd P's
 * acceleration, w its rotational velocity, al its rotational acceleration (index 0, 1, 2 = x, y,
 * z; OpenFAST's 1, 2, 3), states x = (x, xd, y, yd, z, zd).
 *
 * Where this core departs from OpenFAST, on purpose, the comment says so:
 * - the spring table force replaces k q in the loads (OpenFAST adds both, the double count of
 *   stc-notes.md; DOF mode 1 does the same in stc_physics.c);
 * - the Z brake of semi-active mode 3 tests the Z displacement (OpenFAST tests Y's, an index slip);
 * - the measured displacement and velocity are the states in mode 3 as in modes 1 and 2 (OpenFAST
 *   leaves them zero for mode 3, which it added later).
 * The TLCD equations are OpenFAST's as written, although some terms look doubtful (see tlcd_*). */
#include <float.h>

#include "stc_modes.h"

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* StC_CalcContStateDeriv: gravity, acceleration, rotational velocity and acceleration of P in the
 * local frame (v_L = R v_G); the forces of the last evaluation start at zero. */
static void kinematics(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                       StC_MiscVarType *restrict m)
{
    const double (*R)[3] = u->P.Orientation;
    memset(m, 0, sizeof *m);
    stc_matvec(R, p->Gravity, m->a_G);
    stc_matvec(R, u->P.TranslationAcc, m->rddot_P);
    stc_matvec(R, u->P.RotationVel, m->omega_P);
    stc_matvec(R, u->P.RotationAcc, m->alpha_P);
}

static int finite_sum(const double *v, int n)
{
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += v[k];
    return isfinite(s);
}

/* ------------------------------------------------------------------------------------------ */
/* Semi-active control                                                                        */
/* ------------------------------------------------------------------------------------------ */

/* StC_GroundHookDamp, phase difference algorithm: the four cases (a)-(d) in which P and the mass
 * move out of phase; returns the sign of OpenFAST's friction force (modes 4 and 5 share the
 * cases), 0 outside them. */
static int phase_case(double dP, double vP, double q, double qd)
{
    if (dP > 0 && vP < 0 && q > 0 && qd < 0) return 1;   /* (a) */
    if (dP < 0 && vP > 0 && q < 0 && qd > 0) return -1;  /* (b) */
    if (dP < 0 && vP < 0 && q > 0 && qd > 0) return -1;  /* (c) */
    if (dP > 0 && vP > 0 && q < 0 && qd < 0) return 1;   /* (d), unlabelled in OpenFAST */
    return 0;
}

void stc_ground_hook(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                     const double *restrict x, const double *restrict qd, StC_MiscVarType *restrict m)
{
    double dP[3], vP[3];  /* StC_CalcContStateDeriv: rdisp_P, rdot_P (for StC_GroundHookDamp) */
    stc_matvec(u->P.Orientation, u->P.TranslationDisp, dP);
    stc_matvec(u->P.Orientation, u->P.TranslationVel, vP);
    for (int j = 0; j < 3; ++j) {
        const double q = x[2 * j], v = x[2 * j + 1], hi = p->C_High[j], lo = p->C_Low[j];
        /* OpenFAST never sets C_ctrl in SA mode 4 nor F_fr in the others: both stay at the zero
         * of Init_Misc. */
        double c = 0.0, f = 0.0;
        switch (p->StC_SA_MODE) {
        case 1:  /* SA_CMODE_GH_vel: velocity-based ground hook */
            c = qd[j] * vP[j] <= 0 ? hi : lo;
            break;
        case 2:  /* SA_CMODE_GH_invVel: inverse velocity-based ground hook */
            c = qd[j] * vP[j] >= 0 ? hi : lo;
            break;
        case 3:  /* SA_CMODE_GH_disp: displacement-based ground hook */
            c = qd[j] * dP[j] <= 0 ? hi : lo;
            break;
        case 4: {  /* SA_CMODE_Ph_FF: phase difference with friction force (+-C_HIGH, else C_LOW) */
            const int s = phase_case(dP[j], vP[j], q, qd[j]);
            f = s ? s * hi : lo;
            break;
        }
        case 5:  /* SA_CMODE_Ph_DF: phase difference with damping force */
            c = phase_case(dP[j], vP[j], q, qd[j]) ? hi : lo;
            break;
        default:
            break;
        }
        m->C_ctrl[j] = c;
        m->F_fr[j] = f;
        /* Every SA mode: the brake within 0.2 m of a stop while moving towards it (stc-notes.md).
         * OpenFAST's mode 3 tests y for the Z negative stop; z is meant and used here. */
        m->C_Brake[j] = ((q > p->P_SP[j] - 0.2 && v > 0) || (q < p->N_SP[j] + 0.2 && v < 0))
                            ? p->C_Brake[j] : 0.0;
    }
}

/* ------------------------------------------------------------------------------------------ */
/* DOF modes 2 and 3: omni-directional mass                                                   */
/* ------------------------------------------------------------------------------------------ */

/* Control, stop and spring-table terms of the omni modes (n = 2 or 3 axes carry the mass). */
static void omni_terms(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                       const double *restrict x, int n, StC_MiscVarType *restrict m)
{
    const int active = p->StC_CMODE == CMODE_ActiveEXTERN || p->StC_CMODE == CMODE_ActiveDLL;
    double r2 = 0.0;
    for (int j = 0; j < n; ++j) r2 += x[2 * j] * x[2 * j];
    /* SpringForceExtrapInterp: omni modes read the table at the radial distance |q| (x, y for
     * mode 2; x, y, z for mode 3) in every axis' columns. */
    const double r = sqrt(r2);
    /* StC_CalcContStateDeriv: F_k = q / |q|, zero when EqualRealNos(|q|, 0) (NWTC_Num, double:
     * |a - b| <= max(|a + b|, 1) 100 eps / 2). */
    const int at_origin = r <= fmax(r, 1.0) * 50.0 * DBL_EPSILON;
    for (int j = 0; j < 3; ++j) {
        /* StC_CalcContStateDeriv: K (zero with the table), C_ctrl = C, C_Brake = 0 for CMODE 0;
         * StC_ActiveCtrl_StiffDamp for CMODE 3 and 5 (the commands, per mesh point here). */
        m->K[j] = p->Use_F_TBL ? 0.0 : (active ? u->CmdStiff[j] : p->K[j]);
        m->C_ctrl[j] = active ? u->CmdDamp[j] : p->C[j];
        m->C_Brake[j] = active ? u->CmdBrake[j] : 0.0;
        if (j >= n) continue;  /* mode 2: z carries no mass state */
        m->F_ext[j] = active ? u->CmdForce[j] : 0.0;
        m->F_stop[j] = p->Use_F_TBL ? 0.0 : stc_stop_force(p, j, x[2 * j], x[2 * j + 1]);
        m->F_table[j] = p->Use_F_TBL ? stc_table_force(p, j, r) : 0.0;
        m->F_k[j] = at_origin ? 0.0 : x[2 * j] / r;
    }
    if (p->StC_CMODE == CMODE_Semi) {
        /* StC_GroundHookDamp with dxdt(1), dxdt(3), dxdt(5): dxdt(5) = 0 in mode 2 */
        const double qd[3] = {x[1], x[3], n == 3 ? x[5] : 0.0};
        stc_ground_hook(p, u, x, qd, m);
        if (n == 2) m->C_ctrl[2] = m->C_Brake[2] = m->F_fr[2] = 0.0;  /* unused on z in mode 2 */
    }
}

/* StC_CalcContStateDeriv, DOFMode_Omni ("only includes X and Y") and DOFMode_Omni3. */
static void omni_deriv(const StC_ParameterType *restrict p, const double *restrict x, int n,
                       StC_MiscVarType *restrict m, double *restrict dxdt)
{
    const double *aG = m->a_G, *rdd = m->rddot_P, *w = m->omega_P, *al = m->alpha_P;
    const double iM = p->InvMeff[0];  /* 1 / StC_Omni_M */
    double acc[3];
    /* Aggregate acceleration terms: -rdd + a_G + (F_ext + F_stop - F_table F_k) / M */
    for (int j = 0; j < 3; ++j)
        acc[j] = j < n ? -rdd[j] + aG[j] + iM * (m->F_ext[j] + m->F_stop[j] - m->F_table[j] * m->F_k[j])
                       : 0.0;
    if (n == 2) {
        /* DOFMode_Omni: rows 2 and 4; z is off */
        dxdt[0] = x[1];
        dxdt[1] = (w[1] * w[1] + w[2] * w[2] - m->K[0] * iM) * x[0] - m->C_ctrl[0] * iM * x[1]
                  - m->C_Brake[0] * iM * x[1] + acc[0] + iM * m->F_fr[0]
                  - (w[0] * w[1] - al[2]) * x[2] + 2 * w[2] * x[3];
        dxdt[2] = x[3];
        dxdt[3] = (w[0] * w[0] + w[2] * w[2] - m->K[1] * iM) * x[2] - m->C_ctrl[1] * iM * x[3]
                  - m->C_Brake[1] * iM * x[3] + acc[1] + iM * m->F_fr[1]
                  - (w[0] * w[1] + al[2]) * x[0] - 2 * w[2] * x[1];
        dxdt[4] = dxdt[5] = 0.0;
        return;
    }
    /* DOFMode_Omni3: qdd = (-K q - (C_ctrl + C_Brake) qd + F_fr) / M + Acc
     *                      - w x (w x q) - al x q - 2 w x qd,  with Acc_z += PreLd / M */
    acc[2] += p->Z_PreLd * iM;
    const double q[3] = {x[0], x[2], x[4]}, qd[3] = {x[1], x[3], x[5]};
    double wq[3], wwq[3], aq[3], wqd[3];
    cross(w, q, wq);
    cross(w, wq, wwq);
    cross(al, q, aq);
    cross(w, qd, wqd);
    for (int j = 0; j < 3; ++j) {
        dxdt[2 * j] = qd[j];
        dxdt[2 * j + 1] = iM * (-m->K[j] * q[j] - (m->C_ctrl[j] + m->C_Brake[j]) * qd[j] + m->F_fr[j])
                          + acc[j] - wwq[j] - aq[j] - 2.0 * wqd[j];
    }
}

/* StC_CalcOutput, DOFMode_Omni and DOFMode_Omni3: local force and moment at P. */
static void omni_loads(const StC_ParameterType *restrict p, const double *restrict x, int n,
                       const StC_MiscVarType *restrict m, double *restrict F, double *restrict Mo)
{
    const double q[3] = {x[0], x[2], x[4]}, qd[3] = {x[1], x[3], x[5]};
    for (int j = 0; j < n; ++j)  /* spring, damper, brake, stop, actuator, friction, table */
        F[j] = m->K[j] * q[j] + (m->C_ctrl[j] + m->C_Brake[j]) * qd[j] - m->F_stop[j] - m->F_ext[j]
               - m->F_fr[j] + m->F_table[j] * m->F_k[j];
    if (n == 2) {
        /* DOFMode_Omni: the z reaction of the mass held in the xy plane, F_P(3) = -F_XY_P(3) */
        const double *aG = m->a_G, *rdd = m->rddot_P, *w = m->omega_P, *al = m->alpha_P;
        const double FXY3 = -p->M[0] * (aG[2] - rdd[2] - (al[0] + w[1] * w[2]) * x[2]
                                        + (al[1] - w[0] * w[2]) * x[0] - 2 * w[0] * x[3]
                                        + 2 * w[1] * x[1]);
        F[2] = -FXY3;
    } else {
        F[2] -= p->Z_PreLd;  /* DOFMode_Omni3: the Z pre-load */
    }
    cross(q, F, Mo);  /* M_P = q x F_P (both omni modes) */
}

/* ------------------------------------------------------------------------------------------ */
/* DOF mode 5: tuned liquid column dampers along x (fore-aft) and y (side-side)               */
/* ------------------------------------------------------------------------------------------ */

typedef struct {
    double L, B, A, r, xi, rho;
} tlcd_t;

static tlcd_t tlcd(const StC_ParameterType *p, int axis)
{
    tlcd_t c;
    if (axis == 0) {
        c.L = p->L_X, c.B = p->B_X, c.A = p->area_X, c.r = p->area_ratio_X;
        c.xi = p->headLossCoeff_X, c.rho = p->rho_X;
    } else {
        c.L = p->L_Y, c.B = p->B_Y, c.A = p->area_Y, c.r = p->area_ratio_Y;
        c.xi = p->headLossCoeff_Y, c.rho = p->rho_Y;
    }
    return c;
}

/* StC_CalcContStateDeriv, DOFMode_TLCD: liquid acceleration of the TLCD along x (axis 0: rotation
 * terms about y) or y (axis 1: about x), with s the rise of the liquid in one vertical column.
 * Denominator rho A L_eff, L_eff = L - B + r B.  As written in OpenFAST; doubtful: the vertical
 * acceleration of P enters as +2 rho A s rdd_z, the opposite sign of its gravity term 2 rho A s
 * a_G,z (a rising P should stiffen the column), and the centrifugal terms carry 2 (L - B) where
 * the column potential gives (L - B). */
static double tlcd_accel(const tlcd_t *c, int axis, double s, double sd, const StC_MiscVarType *m)
{
    const double *aG = m->a_G, *rdd = m->rddot_P, *w = m->omega_P, *al = m->alpha_P;
    const double rA = c->rho * c->A, h = (c->L - c->B) / 2;
    const int a = axis, o = 1 - axis;  /* a: the TLCD's axis; o: the other horizontal axis */
    /* X: rho A B al_y h - rho A B w_x w_z h;  Y: rho A B al_x h - rho A B w_y w_z h */
    const double rot = rA * c->B * al[o] * h - rA * c->B * w[a] * w[2] * h;
    const double num = 2 * rA * s * rdd[2] + rot + 2 * rA * w[0] * w[0] * s * (c->L - c->B)
                       + 2 * rA * w[1] * w[1] * s * (c->L - c->B) + 2 * rA * s * aG[2]
                       - rA * c->B * rdd[a] + rA * c->B * aG[a]
                       - 0.5 * rA * c->xi * c->r * c->r * sd * fabs(sd);
    return num / (rA * (c->L - c->B + c->r * c->B));
}

/* StC_CalcOutput, DOFMode_TLCD: the column reactions of both TLCDs and the local loads at P.
 * xdd, ydd: the liquid accelerations of this state (dxdt(2), dxdt(4)). */
static void tlcd_loads(const StC_ParameterType *restrict p, const double *restrict x, double xdd,
                       double ydd, const StC_MiscVarType *restrict m, double *restrict F,
                       double *restrict Mo)
{
    const double *aG = m->a_G, *rdd = m->rddot_P, *w = m->omega_P, *al = m->alpha_P;
    const tlcd_t X = tlcd(p, 0), Y = tlcd(p, 1);
    const double s = x[0], sd = x[1], t = x[2], td = x[3];
    const double hX = (X.L - X.B) / 2, hY = (Y.L - Y.B) / 2;
    const double lR = hX + s, lL = hX - s;  /* liquid lengths of the X TLCD's two columns */
    const double lB = hY + t, lF = hY - t;  /* and of the Y TLCD's */
    const double mX = X.rho * X.A, mY = Y.rho * Y.A;

    /* fore-aft TLCD external forces of dependent degrees (WR, WL: columns; WH: horizontal) */
    const double FxWR = mX * lR * (rdd[0] + 2 * w[1] * sd + al[1] * lR - w[1] * w[1] * X.B * .5
                                   - w[2] * w[2] * X.B * .5 + w[2] * w[0] * lR - aG[0]);
    const double FyWR = mX * lR * (rdd[1] - 2 * w[0] * sd + al[2] * X.B * .5 - al[0] * lR
                                   + w[2] * w[1] * lR + w[0] * w[1] * X.B * .5 - aG[1]);
    const double FxWL = mX * lL * (rdd[0] - 2 * w[1] * sd + al[1] * lL + w[1] * w[1] * X.B * .5
                                   + w[2] * w[2] * X.B * .5 + w[2] * w[0] * lL - aG[0]);
    const double FyWL = mX * lL * (rdd[1] + 2 * w[0] * sd - al[2] * X.B * .5 - al[0] * lL
                                   + w[2] * w[1] * lL - w[0] * w[1] * X.B * .5 - aG[1]);
    const double FyWH = mX / X.r * X.B * (rdd[1] + 2 * w[2] * X.r * sd - aG[1]);
    const double FzWH = mX / X.r * X.B * (rdd[2] - 2 * w[1] * X.r * sd - aG[2]);

    /* side-to-side TLCD external forces of dependent degrees (WB, WF: columns; WH: horizontal).
     * As in OpenFAST: WF carries -al_y B/2 where WB has +al_z B/2 (doubtful, kept). */
    const double FxWB = mY * lB * (rdd[0] + 2 * w[1] * td + al[1] * lB + al[2] * Y.B / 2
                                   - w[1] * w[0] * Y.B / 2 + w[2] * w[0] * lB - aG[0]);
    const double FyWB = mY * lB * (rdd[1] - 2 * w[0] * td - al[0] * lB + w[2] * w[1] * lB
                                   + w[2] * w[2] * Y.B / 2 + w[0] * w[0] * Y.B / 2 - aG[1]);
    const double FxWF = mY * lF * (rdd[0] - 2 * w[1] * td + al[1] * lF - al[1] * Y.B / 2
                                   + w[1] * w[0] * Y.B / 2 + w[2] * w[0] * lF - aG[0]);
    const double FyWF = mY * lF * (rdd[1] + 2 * w[0] * td - al[0] * lF + w[2] * w[1] * lF
                                   - w[2] * w[2] * Y.B / 2 - w[0] * w[0] * Y.B / 2 - aG[1]);
    const double FxWHo = mY / Y.r * Y.B * (rdd[0] - 2 * w[2] * Y.r * td - aG[0]);
    const double FzWHo = mY / Y.r * Y.B * (rdd[2] + 2 * w[0] * Y.r * td - aG[2]);

    /* forces and moments in local coordinates (from fore-aft and side-to-side TLCDs) */
    F[0] = -FxWR - FxWL - X.rho * (X.A / X.r) * X.B * xdd * X.r + FxWB + FxWF + FxWHo;
    F[1] = FyWR + FyWL - Y.rho * (Y.A / Y.r) * Y.B * ydd * Y.r + FyWH - FyWB - FyWF;
    F[2] = -FzWH - FzWHo;
    Mo[0] = FyWR * lR + FyWL * lL - FyWB * lB - FyWF * lF;
    Mo[1] = -FxWR * lR - FxWL * lL + FxWB * lB + FxWF * lF;
    Mo[2] = FyWR * X.B * .5 - FyWL * X.B * .5 + FxWB * Y.B * .5 - FxWF * Y.B * .5;
}

/* ------------------------------------------------------------------------------------------ */
/* DOF mode 6: prescribed force and moment time series                                        */
/* ------------------------------------------------------------------------------------------ */

/* InterpStp (NWTC_Num): column col of the (n, 7) series at time t; the first row's value at or
 * before its time, the last row's at or after its time, linear in between on the interval
 * t_k <= t < t_k+1 (so a repeated time steps the value). */
static double interp_stp(const double *tbl, int n, int col, double t)
{
    if (t <= tbl[0]) return tbl[col];
    if (t >= tbl[7 * (n - 1)]) return tbl[7 * (n - 1) + col];
    int lo = 0, hi = n - 1;  /* t_lo <= t < t_hi */
    while (hi - lo > 1) {
        const int mid = lo + (hi - lo) / 2;
        if (tbl[7 * mid] <= t) lo = mid;
        else hi = mid;
    }
    const double *a = tbl + 7 * lo, *b = tbl + 7 * hi;
    return (b[col] - a[col]) * (t - a[0]) / (b[0] - a[0]) + a[col];
}

/* ------------------------------------------------------------------------------------------ */
/* Entry points                                                                               */
/* ------------------------------------------------------------------------------------------ */

int stc_modes_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                    StC_MiscVarType *m, double dxdt[6])
{
    kinematics(p, u, m);
    switch (p->StC_DOF_MODE) {
    case DOFMode_Omni:
    case DOFMode_OmniXYZ: {
        const int n = p->StC_DOF_MODE == DOFMode_Omni ? 2 : 3;
        omni_terms(p, u, x, n, m);
        omni_deriv(p, x, n, m, dxdt);
        break;
    }
    case DOFMode_TLCD: {
        const tlcd_t X = tlcd(p, 0), Y = tlcd(p, 1);
        dxdt[0] = x[1];
        dxdt[1] = tlcd_accel(&X, 0, x[0], x[1], m);
        dxdt[2] = x[3];
        dxdt[3] = tlcd_accel(&Y, 1, x[2], x[3], m);
        dxdt[4] = dxdt[5] = 0.0;  /* Z is off */
        break;
    }
    default:  /* DOFMode_Prescribed, DOFMode_ForceDLL: no states to advance */
        memset(dxdt, 0, 6 * sizeof(double));
        if (p->StC_DOF_MODE == DOFMode_ForceDLL) memcpy(m->F_ext, u->CmdForce, sizeof m->F_ext);
        break;
    }
    return finite_sum(dxdt, 6) ? STC_OK : STC_ERROR;
}

int stc_modes_output(double t, int i, const StC_ParameterType *p, const StC_InputType *u,
                     const double x[6], StC_MiscVarType *m, StC_OutputType *y)
{
    double dxdt[6];
    /* StC_CalcOutput calls StC_CalcContStateDeriv first: it sets the terms in m */
    if (stc_modes_deriv(p, u, x, m, dxdt) != STC_OK) return STC_ERROR;
    memset(y, 0, sizeof *y);
    const double (*R)[3] = u->P.Orientation;
    double F[3] = {0.0, 0.0, 0.0}, Mo[3] = {0.0, 0.0, 0.0};
    switch (p->StC_DOF_MODE) {
    case DOFMode_Omni:
    case DOFMode_OmniXYZ:
        omni_loads(p, x, p->StC_DOF_MODE == DOFMode_Omni ? 2 : 3, m, F, Mo);
        break;
    case DOFMode_TLCD:
        tlcd_loads(p, x, dxdt[1], dxdt[3], m, F, Mo);
        break;
    case DOFMode_Prescribed: {
        /* StC_CalcOutput, DOFMode_Prescribed: InterpStp of each column at Time, the series of
         * this mesh point; global coordinates as given, local ones rotated with R^T */
        const double *tbl = p->PrescribedForces + 7 * (size_t)p->PrescribedStart[i];
        const int n = p->NumPrescribed[i];
        for (int j = 0; j < 3; ++j) {
            F[j] = interp_stp(tbl, n, 1 + j, t);
            Mo[j] = interp_stp(tbl, n, 4 + j, t);
        }
        if (p->PrescribedForcesCoordSys == 1) {  /* PRESCRIBED_FORCE_GLOBAL */
            memcpy(y->ForceP, F, sizeof F);
            memcpy(y->MomentP, Mo, sizeof Mo);
            stc_matvec(R, y->ForceP, F);
            stc_matvec(R, y->MomentP, Mo);
            memcpy(y->ForcePLocal, F, sizeof F);
            memcpy(y->MomentPLocal, Mo, sizeof Mo);
            return finite_sum(&y->ForceP[0], 6) ? STC_OK : STC_ERROR;
        }
        break;
    }
    default: /* DOFMode_ForceDLL: y = F_ext, M_ext, global coordinates only (validated) */
        memcpy(y->ForceP, u->CmdForce, sizeof y->ForceP);
        memcpy(y->MomentP, u->CmdMoment, sizeof y->MomentP);
        stc_matvec(R, y->ForceP, y->ForcePLocal);
        stc_matvec(R, y->MomentP, y->MomentPLocal);
        return finite_sum(y->ForceP, 3) && finite_sum(y->MomentP, 3) ? STC_OK : STC_ERROR;
    }
    /* forces and moments in global coordinates: R^T times the local ones */
    memcpy(y->ForcePLocal, F, sizeof F);
    memcpy(y->MomentPLocal, Mo, sizeof Mo);
    stc_matTvec(R, F, y->ForceP);
    stc_matTvec(R, Mo, y->MomentP);
    /* StC_CalcOutput: the controller's measured motion are the states in modes 1 and 2 (and 3
     * here), zero in the others */
    if (p->StC_DOF_MODE == DOFMode_Omni || p->StC_DOF_MODE == DOFMode_OmniXYZ)
        for (int j = 0; j < 3; ++j) {
            y->MeasDisp[j] = x[2 * j];
            y->MeasVel[j] = x[2 * j + 1];
        }
    return finite_sum(y->ForceP, 3) && finite_sum(y->MomentP, 3) ? STC_OK : STC_ERROR;
}
