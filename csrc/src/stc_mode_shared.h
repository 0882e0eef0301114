/* What every DOF mode shares: P's motion in the local frame, the control gains, the stop and
 * spring-table forces, and the loads taken back to the global frame.  Inline, because each sits
 * in the hot path of every mode (one definition each, included by the mode files). */
#ifndef STC_MODE_SHARED_H
#define STC_MODE_SHARED_H

#include "stc_vec3.h"

/* Gravity, acceleration, rotational velocity and (with_alpha) rotational acceleration of P in the
 * local frame, v_L = R v_G, and node T's acceleration with P's direction cosine matrix
 * (docs/stc-notes.md errata; zero without node T, which is then never read). */
static inline void stc_local_frame(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                                   StC_MiscVarType *restrict m, int with_alpha)
{
    const double (*R)[3] = u->P.Orientation;
    stc_matvec(R, p->Gravity, m->a_G);
    stc_matvec(R, u->P.TranslationAcc, m->rddot_P);
    stc_matvec(R, u->P.RotationVel, m->omega_P);
    if (with_alpha) stc_matvec(R, u->P.RotationAcc, m->alpha_P);
    if (p->NumNodes == 2)
        stc_matvec(R, u->T.TranslationAcc, m->rddot_T);  /* P's DCM: docs/stc-notes.md errata */
    else
        memset(m->rddot_T, 0, sizeof m->rddot_T);
}

/* OpenFAST's modes other than 1 start each evaluation from a zeroed misc (Init_Misc). */
static inline void stc_local_frame_fresh(const StC_ParameterType *restrict p,
                                         const StC_InputType *restrict u, StC_MiscVarType *restrict m)
{
    memset(m, 0, sizeof *m);
    stc_local_frame(p, u, m, 1);
}

static inline int stc_is_active(const StC_ParameterType *p)
{
    return p->StC_CMODE == STC_CMODE_ACTIVE_EXTERN || p->StC_CMODE == STC_CMODE_ACTIVE_DLL;
}

/* Stiffness, damping and brake in use on axis j (OpenFAST StC_CalcContStateDeriv: K, zero with
 * the spring table, C_ctrl = C and C_Brake = 0 when passive; StC_ActiveCtrl_StiffDamp: the
 * commands, per mesh point here, for CMODE 3 and 5).  Semi-active control overrides C_ctrl and
 * C_Brake afterwards (stc_semi.c). */
static inline void stc_gains(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                             int active, int j, StC_MiscVarType *restrict m)
{
    m->K[j] = p->Use_F_TBL ? 0.0 : (active ? u->CmdStiff[j] : p->K[j]);
    m->C_ctrl[j] = active ? u->CmdDamp[j] : p->C[j];
    m->C_Brake[j] = active ? u->CmdBrake[j] : 0.0;
}

/* Stop spring and damper (docs/stc-notes.md): on beyond a stop, damping only while moving further out. */
static inline double stc_stop_force(const StC_ParameterType *p, int j, double q, double v)
{
    double f = 0.0;
    if (q > p->P_SP[j]) {
        f = p->K_S[j] * (p->P_SP[j] - q);
        if (v > 0.0) f -= p->C_S[j] * v;
    } else if (q < p->N_SP[j]) {
        f = p->K_S[j] * (p->N_SP[j] - q);
        if (v < 0.0) f -= p->C_S[j] * v;
    }
    return f;
}

/* d(stc_stop_force)/dq and /dv, the branch in use (one-sided on a stop or at v = 0). */
static inline void stc_stop_slope(const StC_ParameterType *p, int j, double q, double v, double *dq,
                                  double *dv)
{
    const int out = q > p->P_SP[j] ? 1 : (q < p->N_SP[j] ? -1 : 0);
    *dq = out ? -p->K_S[j] : 0.0;
    *dv = (out > 0 && v > 0.0) || (out < 0 && v < 0.0) ? -p->C_S[j] : 0.0;
}

/* Row r of the spring table whose segment (r - 1, r) holds q on axis j, the end segments
 * extended beyond the table (SpringForceExtrapInterp). */
static inline int stc_table_row(const StC_ParameterType *p, int j, double q)
{
    int r = 1;
    while (r < p->NKInpSt - 1 && q > p->F_TBL[6 * r + 2 * j]) ++r;
    return r;
}

/* Tabulated spring force at q on axis j (SpringForceExtrapInterp): linear interpolation, linear
 * extrapolation beyond the ends. */
static inline double stc_table_force(const StC_ParameterType *p, int j, double q)
{
    const double *t = p->F_TBL;
    const int r = stc_table_row(p, j, q), cx = 2 * j, cf = 2 * j + 1;
    const double x0 = t[6 * (r - 1) + cx], x1 = t[6 * r + cx];
    const double f0 = t[6 * (r - 1) + cf], f1 = t[6 * r + cf];
    return f0 + (f1 - f0) * (q - x0) / (x1 - x0);
}

/* d(stc_table_force)/dq: the slope of the segment in use (one-sided at a table row). */
static inline double stc_table_slope(const StC_ParameterType *p, int j, double q)
{
    const double *t = p->F_TBL;
    const int r = stc_table_row(p, j, q), cx = 2 * j, cf = 2 * j + 1;
    return (t[6 * r + cf] - t[6 * (r - 1) + cf]) / (t[6 * r + cx] - t[6 * (r - 1) + cx]);
}

/* The local force F and moment Mo at P into y, and both in global coordinates: R^T times them. */
static inline void stc_loads_to_global(const double R[3][3], const double F[3], const double Mo[3],
                                       StC_OutputType *y)
{
    memcpy(y->ForcePLocal, F, sizeof y->ForcePLocal);
    memcpy(y->MomentPLocal, Mo, sizeof y->MomentPLocal);
    stc_matTvec(R, F, y->ForceP);
    stc_matTvec(R, Mo, y->MomentP);
}

#endif
