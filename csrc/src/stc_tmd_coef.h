/* DOF mode 1's equations of motion (Eqs. 7, 12, 17: rows 2, 4, 6 of Eqs. 20-22) as, per axis j,
 *     qdd_j = (A_j q_j + D_j qd_j + B_j + F_j) / Meff_j,
 * A, D and B depending on the inputs only (a coefficient block per input time) and F the forces
 * that depend on the state (stops, spring table, friction) or on the controller.  The general
 * derivative (stc_tmd.c) evaluates it with every force; the passive fast path (a deck without
 * control or spring table, stc_integrate.c) computes the blocks once per input time instead of
 * once per RK4 stage, and adds only the stop force.  Inline: it sits in the hot path. */
#ifndef STC_TMD_COEF_H
#define STC_TMD_COEF_H

#include "stc_forces.h"

typedef struct {
    double A[3], D[3], B[3];
} stc_coef;

/* Sum of squares of the two rotation rates normal to axis j: the centripetal factor of
 * Eq. 7 (phi_dot^2 + psi_dot^2), Eq. 12 (theta_dot^2 + psi_dot^2), Eq. 17 (theta_dot^2 + phi_dot^2). */
static inline double stc_centripetal(const double w[3], int j)
{
    const double a = w[(j + 1) % 3], b = w[(j + 2) % 3];
    return a * a + b * b;
}

/* The blocks of Eqs. 7, 12, 17 from the local-frame motion of P (rotation rate w, acceleration
 * rdd, gravity aG), T's acceleration in P's frame (rddT, stc-notes.md errata), the stiffness K and
 * the total damping Cd (control and brake) in use. */
static inline void stc_tmd_coef(const StC_ParameterType *restrict p, const double K[3],
                                const double Cd[3], const double w[3], const double rdd[3],
                                const double rddT[3], const double aG[3], stc_coef *restrict c)
{
    for (int j = 0; j < 3; ++j) {
        const double mj = p->M[j], bj = p->B[j];
        c->A[j] = mj * stc_centripetal(w, j) - K[j];
        c->D[j] = -Cd[j];
        c->B[j] = -mj * rdd[j] - bj * (rdd[j] - rddT[j]) + mj * aG[j];
    }
    c->B[2] += p->Z_PreLd;  /* Eq. 17: the Z pre-load */
}

/* What the blocks read of the inputs at one time: P's rotation rate, acceleration and gravity in
 * the local frame, v_L = R v_G, and T's acceleration with P's direction cosine matrix
 * (stc-notes.md errata; zero without node T).  The same for every device on the same motion. */
typedef struct {
    double w[3], rdd[3], rddT[3], aG[3];
} stc_kin;

static inline void stc_tmd_kin(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                               stc_kin *restrict k)
{
    const double (*R)[3] = u->P.Orientation;
    stc_matvec(R, p->Gravity, k->aG);
    stc_matvec(R, u->P.TranslationAcc, k->rdd);
    stc_matvec(R, u->P.RotationVel, k->w);
    if (p->NumNodes == 2) stc_matvec(R, u->T.TranslationAcc, k->rddT);
    else k->rddT[0] = k->rddT[1] = k->rddT[2] = 0.0;
}

/* The passive deck's blocks at one input time, divided by Meff already (InvMeff is 0 on a locked
 * axis, whose rows then vanish): K and C of the deck. */
static inline void stc_tmd_coef_passive(const StC_ParameterType *restrict p, const stc_kin *restrict k,
                                        stc_coef *restrict c)
{
    stc_tmd_coef(p, p->K, p->C, k->w, k->rdd, k->rddT, k->aG, c);
    for (int j = 0; j < 3; ++j) {
        c->A[j] *= p->InvMeff[j];
        c->D[j] *= p->InvMeff[j];
        c->B[j] *= p->InvMeff[j];
    }
}

/* dx/dt of one mesh point from its passive blocks (Eq. 20: rows 1, 3, 5 the velocities, zero on a
 * locked axis; rows 2, 4, 6 the blocks plus the stop force).  No finiteness test: the caller tests
 * the step's result once. */
static inline void stc_tmd_coef_deriv(const StC_ParameterType *restrict p, const stc_coef *restrict c,
                                      const double *restrict x, double *restrict f)
{
    for (int j = 0; j < 3; ++j) {
        const double q = x[2 * j], v = x[2 * j + 1];
        if (!p->DOF[j]) {
            f[2 * j] = f[2 * j + 1] = 0.0;
            continue;
        }
        double a = c->A[j] * q + c->D[j] * v + c->B[j];
        if (q > p->P_SP[j] || q < p->N_SP[j]) a += stc_stop_force(p, j, q, v) * p->InvMeff[j];
        f[2 * j] = v;
        f[2 * j + 1] = a;
    }
}

/* The decks the fast path serves: mode 1 without control (semi-active and active control change
 * the gains with the state or the commands) and without the spring table. */
static inline int stc_tmd_passive(const StC_ParameterType *p)
{
    return p->StC_DOF_MODE == STC_DOF_MODE_INDEPT && p->StC_CMODE == STC_CMODE_NONE && !p->Use_F_TBL;
}

#endif
