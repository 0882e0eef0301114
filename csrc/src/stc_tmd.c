/* DOF mode 1, the TMD(I) of the paper: the continuous-state derivative (Eqs. 19-22) and the loads
 * at P (Eq. 23) and T (Eq. 24), per mesh point, with the errata of docs/stc-notes.md (Eq. 13's Coriolis
 * sign; node T's acceleration taken into the local frame with P's direction cosine matrix).
 * With b = 0 these are OpenFAST's TMD equations of StrucCtrl.f90 term by term. */
#include "stc_check_bulk.h"
#include "stc_tmd.h"
#include "stc_tmd_avx2.h"
#include "stc_semi.h"
#include "stc_tmd_coef.h"

/* Local-frame kinematics, control and the forces on the mass (fills m).  The rotational
 * acceleration enters only the constraint reactions of the loads (Eqs. 8, 13, 18), so the
 * derivative leaves alpha_P unset (with_alpha 0). */
static inline void local_terms(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                               const double *restrict x, StC_MiscVarType *restrict m, int with_alpha)
{
    stc_local_frame(p, u, m, with_alpha);
    const int active = stc_is_active(p);
    for (int j = 0; j < 3; ++j) {
        const double q = x[2 * j], v = x[2 * j + 1];
        stc_gains(p, u, active, j, m);
        m->F_fr[j] = m->F_k[j] = 0.0;  /* semi-active friction (point_terms); omni factors unused */
        if (!p->DOF[j]) {  /* a locked axis carries no spring, stop or actuator force */
            m->F_ext[j] = m->F_stop[j] = m->F_table[j] = 0.0;
            continue;
        }
        m->F_ext[j] = active ? u->CmdForce[j] : 0.0;
        m->F_stop[j] = p->Use_F_TBL ? 0.0 : stc_stop_force(p, j, q, v);
        m->F_table[j] = p->Use_F_TBL ? stc_table_force(p, j, q) : 0.0;
    }
}

/* Local terms (into m) and the mass accelerations qdd (Eqs. 7, 12, 17) of one mesh point; restrict:
 * no store into m aliases the inputs, so they stay in registers. */
static inline int point_terms(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                              const double *restrict x, StC_MiscVarType *restrict m,
                              double *restrict qdd, int with_alpha)
{
    local_terms(p, u, x, m, with_alpha);
    const int semi = p->StC_CMODE == STC_CMODE_SEMI;
    if (semi) {
        /* StC_GroundHookDamp (stc_semi.c) replaces C_ctrl and C_Brake and adds the friction
         * force; its dxdt(1), dxdt(3), dxdt(5) are zero on locked axes, which get no friction. */
        double qd[3];
        for (int j = 0; j < 3; ++j) qd[j] = p->DOF[j] ? x[2 * j + 1] : 0.0;
        stc_semi_ground_hook(p, u, x, qd, m);
        for (int j = 0; j < 3; ++j) if (!p->DOF[j]) m->F_fr[j] = 0.0;
    }
    double Cd[3];
    for (int j = 0; j < 3; ++j) Cd[j] = m->C_ctrl[j] + m->C_Brake[j];
    stc_coef c;
    stc_tmd_coef(p, m->K, Cd, m->omega_P, m->rddot_P, m->rddot_T, m->a_G, &c);
    double check = 0.0;
    for (int j = 0; j < 3; ++j) {
        if (!p->DOF[j]) {
            qdd[j] = 0.0;
            continue;
        }
        const double q = x[2 * j], v = x[2 * j + 1];
        double forces = m->F_ext[j] + m->F_stop[j] - m->F_table[j];
        if (semi) forces += m->F_fr[j];     /* OpenFAST StC_CalcContStateDeriv: + F_fr / M */
        qdd[j] = (c.A[j] * q + c.D[j] * v + c.B[j] + forces) * p->InvMeff[j];  /* Eqs. 7, 12, 17 */
        check += qdd[j] + v;
    }
    return isfinite(check) ? STC_OK : STC_SEVERE;
}

/* Loads of one mesh point (Eqs. 23-24) from the states, the misc terms and the derivative;
 * STC_SEVERE when one is not finite.  The test is on the results in registers (0 * v is 0 for
 * every finite v, NaN otherwise): the outputs are stored one by one, and a wide load of them
 * right after would wait for the stores (a failed store-to-load forwarding). */
static inline int loads_of_point(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                                 const double *restrict x, const StC_MiscVarType *restrict m,
                                 const double *restrict qdd, StC_OutputType *restrict y)
{
    for (int j = 0; j < 3; ++j) {
        y->MeasDisp[j] = x[2 * j];
        y->MeasVel[j] = x[2 * j + 1];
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
         * force replaces k q (OpenFAST adds both: the double count of docs/stc-notes.md, not copied). */
        F[j] = m->K[j] * q + (m->C_ctrl[j] + m->C_Brake[j]) * v - m->F_stop[j] - m->F_ext[j]
               - react[j] + m->F_table[j];
        if (p->StC_CMODE == STC_CMODE_SEMI) F[j] -= m->F_fr[j];  /* OpenFAST StC_CalcOutput: - F_fr */
        if (p->B[j] > 0.0) {  /* an inertance only on an enabled axis (StC_Init) */
            rel[j] = qdd[j] + rdd[j] - m->rddot_T[j];
            FT[j] = p->B[j] * rel[j];  /* Eq. 24 */
        }
    }
    F[2] -= p->Z_PreLd;  /* Eq. 23 */
    M[0] = -FYz * yq + FZy * zq;  /* Eq. 23, moment */
    M[1] = FXz * xq - FZx * zq;
    M[2] = -FXy * xq + FYx * yq;

    const double (*R)[3] = u->P.Orientation;
    double FG[3], MG[3], FTG[3];
    stc_matTvec(R, F, FG);  /* the loads in global coordinates */
    stc_matTvec(R, M, MG);
    stc_matTvec(R, FT, FTG);  /* Eq. 24: rotated back with P's DCM; M_T = 0 */
    /* The global loads are finite only when the local ones are (R^T v is Inf or NaN for every
     * non-finite v, whatever R), and FT = b rel with b > 0: nine numbers test every output.  Summed
     * as a tree, so the test waits for few dependent additions. */
    const double zero = ((0.0 * FG[0] + 0.0 * FG[1]) + (0.0 * FG[2] + 0.0 * MG[0])) +
                        ((0.0 * MG[1] + 0.0 * MG[2]) + (0.0 * FTG[0] + 0.0 * FTG[1])) + 0.0 * FTG[2];
    memcpy(y->ForceP, FG, sizeof FG);
    memcpy(y->MomentP, MG, sizeof MG);
    memcpy(y->ForcePLocal, F, sizeof F);
    memcpy(y->MomentPLocal, M, sizeof M);
    memcpy(y->ForceTLocal, FT, sizeof FT);
    memcpy(y->InerterForce, FT, sizeof FT);
    memcpy(y->InerterRelAcc, rel, sizeof rel);
    memset(y->MomentT, 0, sizeof y->MomentT);  /* Eq. 24: force only */
    memcpy(y->ForceT, FTG, sizeof FTG);
    return zero == 0.0 ? STC_OK : STC_SEVERE;  /* MeasDisp, MeasVel: the states, tested on entry */
}

int stc_tmd_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                  StC_MiscVarType *m, double dxdt[6])
{
    double qdd[3];
    const int status = point_terms(p, u, x, m, qdd, 0);
    for (int j = 0; j < 3; ++j) {
        dxdt[2 * j] = p->DOF[j] ? x[2 * j + 1] : 0.0;  /* Eq. 20, rows 1, 3, 5 */
        dxdt[2 * j + 1] = qdd[j];
    }
    return status;
}

/* point_terms of a passive deck (stc_tmd_passive), straight-line: the deck's K and C, and no brake,
 * actuator, spring table or friction, so the forces on a mass are its stops alone; qdd (zeroed by
 * the caller) only with an inerter. */
static inline void passive_terms(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                                 const double *restrict x, StC_MiscVarType *restrict m, double *restrict qdd)
{
    stc_local_frame(p, u, m, 1);
    stc_passive_gains(p, m);
    for (int j = 0; j < 3; ++j) m->F_stop[j] = p->DOF[j] ? stc_stop_force(p, j, x[2 * j], x[2 * j + 1]) : 0.0;
    if (p->NumNodes != 2) return;  /* the loads read qdd only for the inerter (Eq. 24) */
    stc_coef c;
    for (int j = 0; j < 3; ++j) {  /* Eqs. 7, 12, 17 */
        if (!p->DOF[j]) continue;
        stc_tmd_coef_axis(p, j, p->K, p->C, m->omega_P, m->rddot_P, m->rddot_T, m->a_G, &c);
        qdd[j] = (c.A[j] * x[2 * j] + c.D[j] * x[2 * j + 1] + c.B[j] + m->F_stop[j]) * p->InvMeff[j];
    }
}

/* The loads, every one tested (loads_of_point); a passive deck has its own terms. */
static inline int tmd_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                             StC_MiscVarType *m, StC_OutputType *y)
{
    double qdd[3] = {0.0, 0.0, 0.0};
    if (stc_tmd_passive(p)) {
        passive_terms(p, u, x, m, qdd);
    } else {
        point_terms(p, u, x, m, qdd, 1);  /* its result is tested with the loads */
    }
    return loads_of_point(p, u, x, m, qdd, y);
}

/* Built for any x86-64 and for AVX2 (three-operand instructions: no register copies), the loader
 * choosing by the processor (STC_SIMD_CLONES); flatten: every helper inlined into each build.
 * Static, with plain wrappers: the resolver of an external clone would be exported. */
STC_SIMD_CLONES __attribute__((flatten)) static int tmd_output_built(const StC_ParameterType *p,
                                                                    const StC_InputType *u, const double x[6],
                                                                    StC_MiscVarType *m, StC_OutputType *y)
{
    return tmd_output(p, u, x, m, y);
}

#if STC_X86_DISPATCH
/* A passive deck on AVX2 lanes where the processor has them (stc_tmd_avx2.c). */
static inline int lanes(const StC_ParameterType *p)
{
    return stc_tmd_passive(p) && __builtin_cpu_supports("avx2");
}
#endif

int stc_tmd_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                   StC_MiscVarType *m, StC_OutputType *y)
{
#if STC_X86_DISPATCH
    if (lanes(p)) return stc_tmd_avx2_output(p, u, x, m, y);
#endif
    return tmd_output_built(p, u, x, m, y);
}

/* StC_CalcOutput's work for one mesh point: the bulk test and the loads in one function of each
 * build, with no call between them. */
STC_SIMD_CLONES __attribute__((flatten)) static int tmd_calc_output(const StC_ParameterType *p,
                                                                   const StC_InputType *u,
                                                                   const StC_ContinuousStateType *x,
                                                                   StC_MiscVarType *m, StC_OutputType *y)
{
    if (stc_tmd_passive(p) ? !stc_passive_point_finite(p, u, x) : !stc_all_finite_inline(p, u, 1, x))
        return STC_NOT_FINITE;
    return tmd_output(p, u, x->StC_x, m, y);
}

int stc_tmd_calc_output(const StC_ParameterType *p, const StC_InputType *u, const StC_ContinuousStateType *x,
                        StC_MiscVarType *m, StC_OutputType *y)
{
#if STC_X86_DISPATCH
    if (lanes(p)) return stc_tmd_avx2_calc_output(p, u, x, m, y);
#endif
    return tmd_calc_output(p, u, x, m, y);
}
