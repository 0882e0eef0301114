/* DOF mode 1's equations of motion (Eqs. 7, 12, 17: rows 2, 4, 6 of Eqs. 20-22) for a passive
 * deck (stc_tmd_passive: no control, no spring table), per axis j:
 *     qdd_j = (mI_j cent_j - kI_j) q_j - cI_j qd_j + mI_j ga_j - bI_j d_j + zI_j + stop_j(q_j, qd_j),
 * the deck's constants over Meff_j = m_j + b_j (mI = m / Meff, kI = K / Meff, ...: stc_axis) and
 * three scalars of the motion at one time (stc_kin): cent_j the centripetal factor, ga = R (g -
 * a_P) = a_G - rddot_P and d = R (a_P - a_T) = rddot_P - rddot_T (T's acceleration with P's DCM,
 * docs/stc-notes.md errata).  Input-only terms are then computed once per input time, not once per
 * RK4 stage, and the axes are independent.  The RK4 kernel of the single-device step
 * (stc_fast_step.c) and of the batch over devices (stc_batch.c); its stages (STC_RK4_STAGES) are
 * also those of the AVX2 kernel (stc_fast_avx2.h), which runs the three axes as vector lanes.  The
 * general derivative (stc_tmd.c) evaluates the same equations with every force.  Each quantity
 * here is the one definition those forms share; the copies kept for speed, and the tests that
 * compare them with it, are docs/c-layout.md's "Files that change together".  Inline: it is the
 * hot path. */
#ifndef STC_TMD_COEF_H
#define STC_TMD_COEF_H

#include "stc_mode_shared.h"

/* The motion's scalars at one time, per axis (the same for every device on the same motion). */
typedef struct {
    _Alignas(32) double cent[4];  /* [3]: always 0, so the three axes load as one vector */
    _Alignas(32) double ga[4];
    _Alignas(32) double d[4];
} stc_kin;

/* One axis' constants over Meff (all zero on a locked axis, where InvMeff is 0); on: 1 on an
 * enabled axis, else 0 (the velocity row, Eq. 20's rows 1, 3, 5). */
typedef struct {
    double mI, kI, cI, bI, zI, psp, nsp, ksI, csI, on;
} stc_axis;

/* The one definition of an axis' constants: the scalar step, the AVX2 lanes (stc_axes_of) and the
 * batch's arrays (stc_batch.c) are all built from it. */
static inline void stc_axis_of(const StC_ParameterType *p, int j, stc_axis *a)
{
    const double I = p->InvMeff[j];
    *a = (stc_axis){p->M[j] * I, p->K[j] * I, p->C[j] * I, p->B[j] * I, j == 2 ? p->Z_PreLd * I : 0.0,
                    p->P_SP[j], p->N_SP[j], p->K_S[j] * I, p->C_S[j] * I, p->DOF[j] ? 1.0 : 0.0};
}

/* Sum of squares of the two rotation rates normal to axis j: the centripetal factor of
 * Eq. 7 (phi_dot^2 + psi_dot^2), Eq. 12 (theta_dot^2 + psi_dot^2), Eq. 17 (theta_dot^2 + phi_dot^2). */
static inline double stc_centripetal(const double w[3], int j)
{
    const double a = w[(j + 1) % 3], b = w[(j + 2) % 3];
    return a * a + b * b;
}

/* The centripetal factors from the local-frame rotation rate R omega_P. */
static inline void stc_kin_cent(const double w[3], stc_kin *k)
{
    for (int j = 0; j < 3; ++j) k->cent[j] = stc_centripetal(w, j);
    k->cent[3] = k->ga[3] = k->d[3] = 0.0;  /* the unused lane */
}

/* The global-frame vectors g - a_P and a_P - a_T (a_P alone without node T: aT NULL). */
static inline void stc_kin_vectors(const double g[3], const double a[3], const double *aT,
                                   double ga[3], double d[3])
{
    for (int c = 0; c < 3; ++c) {
        ga[c] = g[c] - a[c];
        d[c] = aT ? a[c] - aT[c] : a[c];
    }
}

/* The scalars of one input level (v_local = R v_global, R P's orientation). */
static inline void stc_kin_level(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                                 stc_kin *restrict k)
{
    const double (*R)[3] = u->P.Orientation;
    double ga[3], d[3], w[3];
    stc_kin_vectors(p->Gravity, u->P.TranslationAcc, p->NumNodes == 2 ? u->T.TranslationAcc : NULL, ga, d);
    stc_matvec(R, ga, k->ga);
    if (p->NumNodes == 2) stc_matvec(R, d, k->d);
    else k->d[0] = k->d[1] = k->d[2] = 0.0;  /* b = 0 without node T: d is not read */
    stc_matvec(R, u->P.RotationVel, w);
    stc_kin_cent(w, k);
}

/* Stop spring and damper over Meff (stc_stop_force divided by Meff, docs/stc-notes.md) with 0/1
 * factors instead of branches: hi and lo are 1 beyond the positive and the negative stop, vp and vn
 * the velocity's positive and negative parts.  One expression for an axis (stc_axis_stop) and for
 * the three axes on AVX2 lanes (stc_axes_acc, stc_fast_avx2.h: a has the same fields there);
 * off the stops every term is zero. */
#define STC_AXIS_STOP_TERMS(a, q, hi, lo, vp, vn) \
    ((a)->ksI * ((hi) * ((a)->psp - (q)) + (lo) * ((a)->nsp - (q))) - (a)->csI * ((hi) * (vp) + (lo) * (vn)))

/* The stop terms of one axis; no branch, so a loop over devices vectorises. */
static inline double stc_axis_stop(const stc_axis *a, double q, double v)
{
    const double hi = q > a->psp ? 1.0 : 0.0, lo = q < a->nsp ? 1.0 : 0.0;
    const double vp = v > 0.0 ? v : 0.0, vn = v < 0.0 ? v : 0.0;
    return STC_AXIS_STOP_TERMS(a, q, hi, lo, vp, vn);
}

/* An axis' block at one time from its scalars {cent, ga, d} (Eqs. 7, 12, 17): qdd = blk[0] q +
 * blk[1] - cI qd + stop, blk[0] = mI cent - kI and blk[1] = mI ga - bI d + zI depending on the
 * inputs only. */
static inline void stc_axis_block(const stc_axis *a, double cent, double ga, double d, double blk[2])
{
    blk[0] = a->mI * cent - a->kI;
    blk[1] = a->mI * ga - a->bI * d + a->zI;
}

/* qdd on one axis at (q, v) from its block at one time.  vector (a constant): the stop force with
 * 0/1 factors, for a loop over devices the compiler vectorises; else behind a branch, off the
 * chain of dependent operations of a single device (the same value either way). */
static inline double stc_axis_acc(const stc_axis *a, const double blk[2], double q, double v,
                                  const int vector)
{
    const double lin = blk[0] * q + blk[1] - a->cI * v;
    if (vector) return lin + stc_axis_stop(a, q, v);
    if (__builtin_expect(q > a->psp || q < a->nsp, 0)) return lin + stc_axis_stop(a, q, v);
    return lin;
}

/* Classical RK4 on (q, v) with q' = on v and v' = ACC(block, q, v), from the blocks at t (b0),
 * t + dt/2 (bm) and t + dt (b1), into (qn, vn), a1 = v' at (t, q, v): the arithmetic of the
 * kernels below, written once (T: double, or a vector of the three axes' lanes). */
#define STC_RK4_STAGES(T, ACC, q, v, on, dt, b0, bm, b1, qn, vn, a1)                     \
    do {                                                                                 \
        const double h_ = 0.5 * (dt);                                                    \
        a1 = ACC(b0, q, v);                                                              \
        const T q2_ = (q) + h_ * (on) * (v), v2_ = (v) + h_ * a1;                        \
        const T a2_ = ACC(bm, q2_, v2_);                                                 \
        const T q3_ = (q) + h_ * (on) * v2_, v3_ = (v) + h_ * a2_;                       \
        const T a3_ = ACC(bm, q3_, v3_);                                                 \
        const T q4_ = (q) + (dt) * (on) * v3_, v4_ = (v) + (dt) * a3_;                   \
        const T a4_ = ACC(b1, q4_, v4_);                                                 \
        qn = (q) + (dt) / 6.0 * (on) * ((v) + 2.0 * v2_ + 2.0 * v3_ + v4_);              \
        vn = (v) + (dt) / 6.0 * (a1 + 2.0 * a2_ + 2.0 * a3_ + a4_);                      \
    } while (0)

/* One RK4 step of one axis, (q, v) in place, from its blocks at t, t + dt/2 and t + dt; *f0v =
 * qdd at (t, q, v), for the ABM4 history (the velocity row is on * v).  vector: 1 in the batch,
 * whose loop over devices of it vectorises. */
static inline void stc_axis_rk4(const stc_axis *a, const double b0[2], const double bm[2],
                                const double b1[2], double dt, double *q_, double *v_, double *f0v,
                                const int vector)
{
#define STC_AXIS_ACC(blk, q, v) stc_axis_acc(a, blk, q, v, vector)
    const double q = *q_, v = *v_, on = a->on;
    double qn, vn, a1;
    STC_RK4_STAGES(double, STC_AXIS_ACC, q, v, on, dt, b0, bm, b1, qn, vn, a1);
    *q_ = qn;
    *v_ = vn;
    *f0v = a1;
#undef STC_AXIS_ACC
}

/* The decks the fast path serves: mode 1 without control (semi-active and active control change
 * the gains with the state or the commands) and without the spring table. */
static inline int stc_tmd_passive(const StC_ParameterType *p)
{
    return p->StC_DOF_MODE == STC_DOF_MODE_INDEPT && p->StC_CMODE == STC_CMODE_NONE && !p->Use_F_TBL;
}

/* The gains and forces of a passive deck's misc terms but the stops (the loads' passive_terms,
 * scalar and on AVX2 lanes, each with its stop forces): the deck's K and C, and no brake,
 * actuator, spring table or friction.  Whole fields, so that neighbouring ones go out in wide
 * stores. */
static inline void stc_passive_gains(const StC_ParameterType *restrict p, StC_MiscVarType *restrict m)
{
    memcpy(m->K, p->K, sizeof m->K);
    memcpy(m->C_ctrl, p->C, sizeof m->C_ctrl);
    memset(m->F_table, 0, sizeof m->F_table);
    memset(m->F_ext, 0, sizeof m->F_ext);
    memset(m->C_Brake, 0, sizeof m->C_Brake);
    memset(m->F_fr, 0, sizeof m->F_fr);
    memset(m->F_k, 0, sizeof m->F_k);
}

/* The blocks of Eqs. 7, 12, 17 for the general derivative (stc_tmd.c), with any stiffness K and
 * damping Cd (control and brake) in use: qdd_j = (A_j q_j + D_j qd_j + B_j + F_j) / Meff_j. */
typedef struct {
    double A[3], D[3], B[3];
} stc_coef;

/* Axis j's A, D, B. */
static inline void stc_tmd_coef_axis(const StC_ParameterType *restrict p, int j, const double K[3],
                                     const double Cd[3], const double w[3], const double rdd[3],
                                     const double rddT[3], const double aG[3], stc_coef *restrict c)
{
    const double mj = p->M[j], bj = p->B[j];
    c->A[j] = mj * stc_centripetal(w, j) - K[j];
    c->D[j] = -Cd[j];
    c->B[j] = -mj * rdd[j] - bj * (rdd[j] - rddT[j]) + mj * aG[j];
    if (j == 2) c->B[2] += p->Z_PreLd;  /* Eq. 17: the Z pre-load */
}

static inline void stc_tmd_coef(const StC_ParameterType *restrict p, const double K[3],
                                const double Cd[3], const double w[3], const double rdd[3],
                                const double rddT[3], const double aG[3], stc_coef *restrict c)
{
    for (int j = 0; j < 3; ++j) stc_tmd_coef_axis(p, j, K, Cd, w, rdd, rddT, aG, c);
}

#endif
