/* DOF modes 2 (omni-directional XY) and 3 (omni-directional XYZ), per mesh point.
 *
 * The paper covers only DOF mode 1, so every equation here, and in stc_tlcd.c, stc_forced.c and
 * stc_semi.c, is OpenFAST's, from StrucCtrl.f90 of ServoDyn (the development version with the 5.0
 * mode codes, DOFMode_Omni3 = 3, TLCD = 5, Prescribed = 6, ForceDLL = 7); each comment names the
 * routine and branch it comes from: StC_CalcContStateDeriv (states), StC_CalcOutput (loads),
 * StC_GroundHookDamp (semi-active), SpringForceExtrapInterp (spring table),
 * StC_ActiveCtrl_StiffDamp (commands), and InterpStp of the NWTC library (prescribed series).
 * Notation, all in P's local frame: a_G gravity, rdd P's acceleration, w its rotational velocity,
 * al its rotational acceleration (index 0, 1, 2 = x, y, z; OpenFAST's 1, 2, 3), states
 * x = (x, xd, y, yd, z, zd).
 *
 * Where this core departs from OpenFAST, on purpose, the comment says so:
 * - the spring table force replaces k q in the loads (OpenFAST adds both, the double count of
 *   docs/stc-notes.md; DOF mode 1 does the same in stc_tmd.c);
 * - the measured displacement and velocity are the states in mode 3 as in modes 1 and 2 (OpenFAST
 *   leaves them zero for mode 3, which it added later). */
#include <float.h>

#include "stc_check.h"
#include "stc_mode_shared.h"
#include "stc_nonfinite.h"
#include "stc_omni.h"
#include "stc_semi.h"

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Control, stop and spring-table terms of the omni modes (n = 2 or 3 axes carry the mass). */
static void omni_terms(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                       const double *restrict x, int n, StC_MiscVarType *restrict m)
{
    const int active = stc_is_active(p);
    double r2 = 0.0;
    for (int j = 0; j < n; ++j) r2 += x[2 * j] * x[2 * j];
    /* SpringForceExtrapInterp: omni modes read the table at the radial distance |q| (x, y for
     * mode 2; x, y, z for mode 3) in every axis' columns. */
    const double r = sqrt(r2);
    /* StC_CalcContStateDeriv: F_k = q / |q|, zero when EqualRealNos(|q|, 0) (NWTC_Num, double:
     * |a - b| <= max(|a + b|, 1) 100 eps / 2). */
    const int at_origin = r <= fmax(r, 1.0) * 50.0 * DBL_EPSILON;
    for (int j = 0; j < 3; ++j) {
        stc_gains(p, u, active, j, m);
        if (j >= n) continue;  /* mode 2: z carries no mass state */
        m->F_ext[j] = active ? u->CmdForce[j] : 0.0;
        m->F_stop[j] = p->Use_F_TBL ? 0.0 : stc_stop_force(p, j, x[2 * j], x[2 * j + 1]);
        m->F_table[j] = p->Use_F_TBL ? stc_table_force(p, j, r) : 0.0;
        m->F_k[j] = at_origin ? 0.0 : x[2 * j] / r;
    }
    if (p->StC_CMODE == STC_CMODE_SEMI) {
        /* StC_GroundHookDamp with dxdt(1), dxdt(3), dxdt(5): dxdt(5) = 0 in mode 2 */
        const double qd[3] = {x[1], x[3], n == 3 ? x[5] : 0.0};
        stc_semi_ground_hook(p, u, x, qd, m);
        if (n == 2) m->C_ctrl[2] = m->C_Brake[2] = m->F_fr[2] = 0.0;  /* unused on z in mode 2 */
    }
}

/* StC_CalcContStateDeriv, STC_DOF_MODE_OMNI ("only includes X and Y") and DOFMode_Omni3. */
static void omni_accel(const StC_ParameterType *restrict p, const double *restrict x, int n,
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
        /* STC_DOF_MODE_OMNI: rows 2 and 4; z is off */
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

/* StC_CalcOutput, STC_DOF_MODE_OMNI and DOFMode_Omni3: local force and moment at P. */
static void omni_loads(const StC_ParameterType *restrict p, const double *restrict x, int n,
                       const StC_MiscVarType *restrict m, double *restrict F, double *restrict Mo)
{
    const double q[3] = {x[0], x[2], x[4]}, qd[3] = {x[1], x[3], x[5]};
    for (int j = 0; j < n; ++j)  /* spring, damper, brake, stop, actuator, friction, table */
        F[j] = m->K[j] * q[j] + (m->C_ctrl[j] + m->C_Brake[j]) * qd[j] - m->F_stop[j] - m->F_ext[j]
               - m->F_fr[j] + m->F_table[j] * m->F_k[j];
    if (n == 2) {
        /* STC_DOF_MODE_OMNI: the z reaction of the mass held in the xy plane, F_P(3) = -F_XY_P(3) */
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

static int axes(const StC_ParameterType *p)
{
    return p->StC_DOF_MODE == STC_DOF_MODE_OMNI ? 2 : 3;
}

int stc_omni_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                   StC_MiscVarType *m, double dxdt[6])
{
    stc_local_frame_fresh(p, u, m);
    omni_terms(p, u, x, axes(p), m);
    omni_accel(p, x, axes(p), m, dxdt);
    return stc_finite_sum(dxdt, 6) ? STC_OK : STC_SEVERE;
}

int stc_omni_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                    StC_MiscVarType *m, StC_OutputType *y)
{
    double dxdt[6];
    /* StC_CalcOutput calls StC_CalcContStateDeriv first: it sets the terms in m */
    if (stc_omni_deriv(p, u, x, m, dxdt) != STC_OK) return STC_SEVERE;
    memset(y, 0, sizeof *y);
    double F[3] = {0.0, 0.0, 0.0}, Mo[3] = {0.0, 0.0, 0.0};
    omni_loads(p, x, axes(p), m, F, Mo);
    stc_loads_to_global(u->P.Orientation, F, Mo, y);
    /* StC_CalcOutput: the controller's measured motion are the states in modes 1 and 2 (and 3
     * here) */
    for (int j = 0; j < 3; ++j) {
        y->MeasDisp[j] = x[2 * j];
        y->MeasVel[j] = x[2 * j + 1];
    }
    const int loads = stc_finite_sum(y->ForceP, 3) && stc_finite_sum(y->MomentP, 3);
    return loads && stc_check_outputs_finite(y) ? STC_OK : STC_SEVERE;
}
