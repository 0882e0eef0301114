/* The TMD(I) equations of DOF mode 1: the continuous-state derivative (Eqs. 19-22) and the loads at
 * P (Eq. 23) and T (Eq. 24), per mesh point, with the errata of stc-notes.md (Eq. 13's Coriolis
 * sign; node T's acceleration taken into the local frame with P's direction cosine matrix).
 * With b = 0 these are OpenFAST's TMD equations of StrucCtrl.f90 term by term. */
#include <stddef.h>

#include "stc_internal.h"
#include "stc_modes.h"  /* DOF modes 2, 3, 5, 6, 7 and semi-active control (OpenFAST's equations) */

/* Stop spring and damper (stc-notes.md): on beyond a stop, damping only while moving further out. */
static double stop_force(const StC_ParameterType *p, int j, double q, double v)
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

/* Tabulated spring force at q on axis j: linear interpolation, linear extrapolation beyond the ends. */
static double table_force(const StC_ParameterType *p, int j, double q)
{
    const double *t = p->F_TBL;
    const int n = p->NKInpSt, cx = 2 * j, cf = 2 * j + 1;
    int r = 1;
    while (r < n - 1 && q > t[6 * r + cx]) ++r;
    const double x0 = t[6 * (r - 1) + cx], x1 = t[6 * r + cx];
    const double f0 = t[6 * (r - 1) + cf], f1 = t[6 * r + cf];
    return f0 + (f1 - f0) * (q - x0) / (x1 - x0);
}

/* The two above for the other DOF modes (stc_modes.c). */
double stc_stop_force(const StC_ParameterType *p, int j, double q, double v) { return stop_force(p, j, q, v); }
double stc_table_force(const StC_ParameterType *p, int j, double q) { return table_force(p, j, q); }

/* Local-frame kinematics, control and the forces on the mass (fills m).  The rotational
 * acceleration enters only the constraint reactions of the loads (Eqs. 8, 13, 18), so the
 * derivative leaves alpha_P unset (with_alpha 0). */
static inline void local_terms(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                               const double *restrict x, StC_MiscVarType *restrict m, int with_alpha)
{
    const double (*R)[3] = u->P.Orientation;
    stc_matvec(R, p->Gravity, m->a_G);
    stc_matvec(R, u->P.TranslationAcc, m->rddot_P);
    stc_matvec(R, u->P.RotationVel, m->omega_P);
    if (with_alpha) stc_matvec(R, u->P.RotationAcc, m->alpha_P);
    if (p->NumNodes == 2)
        stc_matvec(R, u->T.TranslationAcc, m->rddot_T);  /* P's DCM: stc-notes.md errata */
    else
        memset(m->rddot_T, 0, sizeof m->rddot_T);          /* no node T: never read it */

    const int active = p->StC_CMODE == CMODE_ActiveEXTERN || p->StC_CMODE == CMODE_ActiveDLL;
    if (!active && !p->Use_F_TBL) {  /* the passive TMD(I): deck values, stops only */
        for (int j = 0; j < 3; ++j) {
            m->K[j] = p->K[j];
            m->C_ctrl[j] = p->C[j];
            m->C_Brake[j] = m->F_fr[j] = m->F_k[j] = m->F_ext[j] = m->F_table[j] = 0.0;
            m->F_stop[j] = p->DOF[j] ? stop_force(p, j, x[2 * j], x[2 * j + 1]) : 0.0;
        }
        return;
    }
    for (int j = 0; j < 3; ++j) {
        const double q = x[2 * j], v = x[2 * j + 1];
        m->K[j] = p->Use_F_TBL ? 0.0 : (active ? u->CmdStiff[j] : p->K[j]);
        m->C_ctrl[j] = active ? u->CmdDamp[j] : p->C[j];
        m->C_Brake[j] = active ? u->CmdBrake[j] : 0.0;
        m->F_fr[j] = m->F_k[j] = 0.0;  /* semi-active friction (point_terms); omni factors unused */
        if (!p->DOF[j]) {  /* a locked axis carries no spring, stop or actuator force */
            m->F_ext[j] = m->F_stop[j] = m->F_table[j] = 0.0;
            continue;
        }
        m->F_ext[j] = active ? u->CmdForce[j] : 0.0;
        m->F_stop[j] = p->Use_F_TBL ? 0.0 : stop_force(p, j, q, v);
        m->F_table[j] = p->Use_F_TBL ? table_force(p, j, q) : 0.0;
    }
}

/* Sum of squares of the two rotation rates normal to axis j: the centripetal factor of
 * Eq. 7 (phi_dot^2 + psi_dot^2), Eq. 12 (theta_dot^2 + psi_dot^2), Eq. 17 (theta_dot^2 + phi_dot^2). */
static double centripetal(const double w[3], int j)
{
    const double a = w[(j + 1) % 3], b = w[(j + 2) % 3];
    return a * a + b * b;
}

/* Local terms (into m) and the mass accelerations qdd (Eqs. 7, 12, 17) of one mesh point; restrict:
 * no store into m aliases the inputs, so they stay in registers. */
static inline int point_terms(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                              const double *restrict x, StC_MiscVarType *restrict m,
                              double *restrict qdd, int with_alpha)
{
    local_terms(p, u, x, m, with_alpha);
    const int semi = p->StC_CMODE == CMODE_Semi;
    if (semi) {
        /* StC_GroundHookDamp (stc_modes.c) replaces C_ctrl and C_Brake and adds the friction
         * force; its dxdt(1), dxdt(3), dxdt(5) are zero on locked axes, which get no friction. */
        double qd[3];
        for (int j = 0; j < 3; ++j) qd[j] = p->DOF[j] ? x[2 * j + 1] : 0.0;
        stc_ground_hook(p, u, x, qd, m);
        for (int j = 0; j < 3; ++j) if (!p->DOF[j]) m->F_fr[j] = 0.0;
    }
    double check = 0.0;
    for (int j = 0; j < 3; ++j) {
        if (!p->DOF[j]) {
            qdd[j] = 0.0;
            continue;
        }
        const double q = x[2 * j], v = x[2 * j + 1];
        const double mj = p->M[j], bj = p->B[j];
        double forces = m->F_ext[j] + m->F_stop[j] - m->F_table[j];
        if (j == 2) forces += p->Z_PreLd;  /* Eq. 17: the Z pre-load */
        if (semi) forces += m->F_fr[j];     /* OpenFAST StC_CalcContStateDeriv: + F_fr / M */
        /* Eqs. 7, 12, 17 (rows 2, 4, 6 of Eqs. 20-22): A q + B */
        qdd[j] = ((mj * centripetal(m->omega_P, j) - m->K[j]) * q
                  - (m->C_ctrl[j] + m->C_Brake[j]) * v
                  - mj * m->rddot_P[j] - bj * (m->rddot_P[j] - m->rddot_T[j])
                  + mj * m->a_G[j] + forces) * p->InvMeff[j];
        check += qdd[j] + v;
    }
    return isfinite(check) ? STC_OK : STC_ERROR;
}

int stc_deriv_point(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                    StC_MiscVarType *misc, double dxdt[6])
{
    if (p->StC_DOF_MODE == DOFMode_None) {
        memset(misc, 0, sizeof *misc);
        memset(dxdt, 0, 6 * sizeof(double));
        return STC_OK;
    }
    if (p->StC_DOF_MODE != DOFMode_Indept) return stc_modes_deriv(p, u, x, misc, dxdt);
    double qdd[3];
    const int status = point_terms(p, u, x, misc, qdd, 0);
    for (int j = 0; j < 3; ++j) {
        dxdt[2 * j] = p->DOF[j] ? x[2 * j + 1] : 0.0;  /* Eq. 20, rows 1, 3, 5 */
        dxdt[2 * j + 1] = qdd[j];
    }
    return status;
}

/* Names the first non-finite input or state of a mesh point, for the error message (slow path). */
static const char *first_bad(const StC_ParameterType *p, const StC_InputType *u, const double x[6])
{
    for (int k = 0; k < 6; ++k) if (!isfinite(x[k])) return "state StC_x";
    const StC_NodeMotionType *nodes[2] = {&u->P, &u->T};
    static const char *const names[2][6] = {
        {"P TranslationDisp", "P Orientation", "P TranslationVel", "P RotationVel", "P TranslationAcc",
         "P RotationAcc"},
        {"T TranslationDisp", "T Orientation", "T TranslationVel", "T RotationVel", "T TranslationAcc",
         "T RotationAcc"}};
    for (int nd = 0; nd < p->NumNodes; ++nd) {
        const StC_NodeMotionType *s = nodes[nd];
        for (int j = 0; j < 3; ++j) {
            if (!isfinite(s->TranslationDisp[j])) return names[nd][0];
            for (int k = 0; k < 3; ++k) if (!isfinite(s->Orientation[j][k])) return names[nd][1];
            if (!isfinite(s->TranslationVel[j])) return names[nd][2];
            if (!isfinite(s->RotationVel[j])) return names[nd][3];
            if (!isfinite(s->TranslationAcc[j])) return names[nd][4];
            if (!isfinite(s->RotationAcc[j])) return names[nd][5];
        }
    }
    for (int j = 0; j < 3; ++j)
        if (!isfinite(u->CmdStiff[j]) || !isfinite(u->CmdDamp[j]) || !isfinite(u->CmdBrake[j]) ||
            !isfinite(u->CmdForce[j]) || !isfinite(u->CmdMoment[j]))
            return "controller commands";
    return "an intermediate result (overflow)";
}

static int check_args(const StC_ParameterType *p, const void *u, const void *x, const void *m,
                      const void *out, const char *who, char *msg)
{
    if (!p || !u || !x || !m || !out)
        return stc_fail(msg, STC_FATAL, "%s: parameters, inputs, states, misc and result are required", who);
    if (p->NumMeshPts < 1 || p->NumMeshPts > STC_MAX_POINTS)
        return stc_fail(msg, STC_FATAL, "%s: parameters not initialised (NumMeshPts = %d)", who,
                        p->NumMeshPts);
    return STC_OK;
}

int StC_CalcContStateDeriv(double t, const StC_InputType *u, const StC_ParameterType *p,
                           const StC_ContinuousStateType *x, StC_MiscVarType *m,
                           StC_ContinuousStateType *dxdt, char *msg)
{
    int status = check_args(p, u, x, m, dxdt, "StC_CalcContStateDeriv", msg);
    if (status != STC_OK) return status;
    for (int i = 0; i < p->NumMeshPts; ++i)
        if (stc_deriv_point(p, &u[i], x[i].StC_x, &m[i], dxdt[i].StC_x) != STC_OK)
            return stc_fail(msg, STC_ERROR, "StC_CalcContStateDeriv: t = %g s, mesh point %d: %s is "
                            "not finite", t, i + 1, first_bad(p, &u[i], x[i].StC_x));
    stc_clear(msg);
    return STC_OK;
}

/* Loads of one mesh point (Eqs. 23-24) from the states, the misc terms and the derivative. */
static void output_point(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                         const double *restrict x, const StC_MiscVarType *restrict m,
                         const double *restrict qdd, StC_OutputType *restrict y)
{
    for (int j = 0; j < 3; ++j) {
        y->MeasDisp[j] = x[2 * j];
        y->MeasVel[j] = x[2 * j + 1];
    }
    if (p->StC_DOF_MODE == DOFMode_None) {
        memset(y, 0, offsetof(StC_OutputType, MeasDisp));  /* every load and the inerter: zero */
        return;
    }
    const double *aG = m->a_G, *rdd = m->rddot_P, *w = m->omega_P, *al = m->alpha_P;
    const double xq = x[0], xd = x[1], yq = x[2], yd = x[3], zq = x[4], zd = x[5];
    /* Constraint reactions on each axis' mass (first index: which mass, second: component);
     * omega = (theta_dot, phi_dot, psi_dot), alpha likewise. */
    const double FXy = p->M[0] * (-aG[1] + rdd[1] + (al[2] + w[0] * w[1]) * xq + 2 * w[2] * xd); /* Eq. 8 */
    const double FXz = p->M[0] * (-aG[2] + rdd[2] - (al[1] - w[0] * w[2]) * xq - 2 * w[1] * xd); /* Eq. 8 */
    const double FYx = p->M[1] * (-aG[0] + rdd[0] - (al[2] - w[0] * w[1]) * yq - 2 * w[2] * yd); /* Eq. 13, erratum */
    const double FYz = p->M[1] * (-aG[2] + rdd[2] + (al[0] + w[1] * w[2]) * yq + 2 * w[0] * yd); /* Eq. 13 */
    const double FZx = p->M[2] * (-aG[0] + rdd[0] + (al[1] + w[0] * w[2]) * zq + 2 * w[1] * zd); /* Eq. 18 */
    const double FZy = p->M[2] * (-aG[1] + rdd[1] - (al[0] - w[1] * w[2]) * zq - 2 * w[0] * zd); /* Eq. 18 */
    const double react[3] = {FYx + FZx, FXy + FZy, FXz + FYz};

    double F[3], M[3], FT[3] = {0.0, 0.0, 0.0}, rel[3] = {0.0, 0.0, 0.0};
    for (int j = 0; j < 3; ++j) {
        const double q = x[2 * j], v = x[2 * j + 1];
        /* Eq. 23, force: spring, damper, stop, actuator and the other masses' reactions; the table
         * force replaces k q (OpenFAST adds both: the double count of stc-notes.md, not copied). */
        F[j] = m->K[j] * q + (m->C_ctrl[j] + m->C_Brake[j]) * v - m->F_stop[j] - m->F_ext[j]
               - react[j] + m->F_table[j];
        if (p->StC_CMODE == CMODE_Semi) F[j] -= m->F_fr[j];  /* OpenFAST StC_CalcOutput: - F_fr */
        if (p->DOF[j] && p->B[j] > 0.0) {
            rel[j] = qdd[j] + rdd[j] - m->rddot_T[j];
            FT[j] = p->B[j] * rel[j];  /* Eq. 24 */
        }
    }
    F[2] -= p->Z_PreLd;  /* Eq. 23 */
    M[0] = -FYz * yq + FZy * zq;  /* Eq. 23, moment */
    M[1] = FXz * xq - FZx * zq;
    M[2] = -FXy * xq + FYx * yq;

    const double (*R)[3] = u->P.Orientation;
    memcpy(y->ForcePLocal, F, sizeof F);
    memcpy(y->MomentPLocal, M, sizeof M);
    memcpy(y->ForceTLocal, FT, sizeof FT);
    memcpy(y->InerterForce, FT, sizeof FT);
    memcpy(y->InerterRelAcc, rel, sizeof rel);
    memset(y->MomentT, 0, sizeof y->MomentT);  /* Eq. 24: force only */
    stc_matTvec(R, F, y->ForceP);
    stc_matTvec(R, M, y->MomentP);
    stc_matTvec(R, FT, y->ForceT);  /* Eq. 24: rotated back with P's DCM; M_T = 0 */
}

int StC_CalcOutput(double t, const StC_InputType *u, const StC_ParameterType *p,
                   const StC_ContinuousStateType *x, StC_MiscVarType *m, StC_OutputType *y,
                   char *msg)
{
    int status = check_args(p, u, x, m, y, "StC_CalcOutput", msg);
    if (status != STC_OK) return status;
    for (int i = 0; i < p->NumMeshPts; ++i) {
        double qdd[3] = {0.0, 0.0, 0.0};
        if (p->StC_DOF_MODE != DOFMode_None && p->StC_DOF_MODE != DOFMode_Indept) {
            if (stc_modes_output(t, i, p, &u[i], x[i].StC_x, &m[i], &y[i]) != STC_OK)
                return stc_fail(msg, STC_ERROR, "StC_CalcOutput: t = %g s, mesh point %d: %s is "
                                "not finite", t, i + 1, first_bad(p, &u[i], x[i].StC_x));
            continue;
        }
        if (p->StC_DOF_MODE == DOFMode_None) memset(&m[i], 0, sizeof m[i]);
        else if (point_terms(p, &u[i], x[i].StC_x, &m[i], qdd, 1) != STC_OK)
            return stc_fail(msg, STC_ERROR, "StC_CalcOutput: t = %g s, mesh point %d: %s is not finite",
                            t, i + 1, first_bad(p, &u[i], x[i].StC_x));
        output_point(p, &u[i], x[i].StC_x, &m[i], qdd, &y[i]);
        /* the rotational acceleration and the commands on locked axes enter only the loads */
        double sum = 0.0;
        for (int j = 0; j < 3; ++j) sum += y[i].ForceP[j] + y[i].MomentP[j] + y[i].ForceT[j];
        if (!isfinite(sum))
            return stc_fail(msg, STC_ERROR, "StC_CalcOutput: t = %g s, mesh point %d: %s is not finite",
                            t, i + 1, first_bad(p, &u[i], x[i].StC_x));
    }
    stc_clear(msg);
    return STC_OK;
}
