/* The loads of a passive mode-1 deck (Eqs. 23-24: stc_tmd.c's passive_terms and loads_of_point)
 * with the three axes as the lanes of one AVX2 vector, for StC_CalcOutput and StC_Simulate's
 * records where the processor has AVX2 (stc_tmd.c chooses).  Every lane does the scalar formula's
 * operations in its order (a - b as a + (-b), a sign flipped exactly), so both give the same
 * numbers but for the sign of a zero (tests/core/test_kernel_paths.py compares a build without this
 * file's code, -DSTC_NO_SIMD_CLONES).  Vectors are built element by element and stored in halves
 * (stc_fast_avx2.h: no wide load of numbers just stored one by one). */
#include "stc_check_bulk.h"
#include "stc_fast_avx2.h"
#include "stc_tmd_avx2.h"

#if STC_X86_DISPATCH

/* Every lane of v set to lane k of a. */
#define LANE(a, k) ((stc_v4)_mm256_permute4x64_pd((__m256d)(a), (k) * 0x55))
/* The sign flipped where the mask is set. */
#define FLIP(mask, v) ((stc_v4)((stc_m4)(v) ^ (mask)))
/* The lanes of v where the mask is set, +0 elsewhere. */
#define KEEP(mask, v) ((stc_v4)((stc_m4)(v) & (mask)))
#define PERM(v, i, j, k) __builtin_shuffle((v), (stc_m4){i, j, k, 3})

STC_AVX2 int passive_output(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                            const double *restrict x, StC_MiscVarType *restrict m, StC_OutputType *restrict y)
{
    /* P's motion in the local frame: R v from R's columns (stc_local_frame) */
    const double (*R)[3] = u->P.Orientation;
    const stc_v4 C[3] = {stc_v4_lanes3(&R[0][0], &R[1][0], &R[2][0]), stc_v4_lanes3(&R[0][1], &R[1][1], &R[2][1]),
                         stc_v4_lanes3(&R[0][2], &R[1][2], &R[2][2])};
    const stc_v4 zero = {0.0, 0.0, 0.0, 0.0};
    const stc_v4 aG = stc_v4_matvec(C, p->Gravity), rdd = stc_v4_matvec(C, u->P.TranslationAcc);
    const stc_v4 w = stc_v4_matvec(C, u->P.RotationVel), al = stc_v4_matvec(C, u->P.RotationAcc);
    const stc_v4 rddT = p->NumNodes == 2 ? stc_v4_matvec(C, u->T.TranslationAcc) : zero;  /* P's DCM */
    stc_v4_store3(aG, m->a_G);
    stc_v4_store3(rdd, m->rddot_P);
    stc_v4_store3(rddT, m->rddot_T);
    stc_v4_store3(w, m->omega_P);
    stc_v4_store3(al, m->alpha_P);
    /* the misc terms of a passive deck: the deck's K and C, the stops alone (kept in registers) */
    double fs[3];
    for (int j = 0; j < 3; ++j) fs[j] = p->DOF[j] ? stc_stop_force(p, j, x[2 * j], x[2 * j + 1]) : 0.0;
    memcpy(m->F_stop, fs, sizeof fs);
    stc_passive_gains(p, m);

    const stc_v4 q = stc_v4_lanes3(&x[0], &x[2], &x[4]), v = stc_v4_lanes3(&x[1], &x[3], &x[5]), Fs = stc_v4_load3(fs);
    const stc_v4 Mv = stc_v4_load3(p->M), Kv = stc_v4_load3(p->K), Cv = stc_v4_load3(p->C), Bv = stc_v4_load3(p->B);
    const double none = 0.0, nzero = -0.0;
    const stc_v4 Z = stc_v4_lanes3(&none, &none, &p->Z_PreLd), Zn = stc_v4_lanes3(&nzero, &nzero, &p->Z_PreLd);
    const stc_m4 inerter = Bv > zero;
    stc_v4 qdd = zero;
    if (p->NumNodes == 2) {  /* Eqs. 7, 12, 17 (stc_tmd_coef_axis), read only for the inerter */
        const stc_v4 a = stc_v4_yzx(w), b = stc_v4_zxy(w);
        const stc_v4 A = Mv * (a * a + b * b) - Kv, D = -Cv;
        const stc_v4 B = -Mv * rdd - Bv * (rdd - rddT) + Mv * aG + Zn;  /* x + (-0) is x */
        const stc_m4 on = {p->DOF[0] ? -1 : 0, p->DOF[1] ? -1 : 0, p->DOF[2] ? -1 : 0, 0};
        qdd = KEEP(on, (A * q + D * v + B + Fs) * stc_v4_load3(p->InvMeff));
    }

    /* Constraint reactions (Eqs. 8, 13, 18, the erratum of Eq. 13), first letter the mass, second
     * the component: U = (FYx, FXy, FXz), V = (FZx, FZy, FYz), lane by lane loads_of_point's
     *   FXy = M0 (-aG1 + rdd1 + (al2 + w0 w1) xq + 2 w2 xd),  FXz = M0 (-aG2 + rdd2 - (al1 - w0 w2) xq - 2 w1 xd)
     *   FYx = M1 (-aG0 + rdd0 - (al2 - w0 w1) yq - 2 w2 yd),  FYz = M1 (-aG2 + rdd2 + (al0 + w1 w2) yq + 2 w0 yd)
     *   FZx = M2 (-aG0 + rdd0 + (al1 + w0 w2) zq + 2 w1 zd),  FZy = M2 (-aG1 + rdd1 - (al0 - w1 w2) zq - 2 w0 zd) */
    const stc_v4 base = rdd - aG, wp = w * stc_v4_yzx(w);  /* -aG + rdd; w0 w1, w1 w2, w2 w0 */
    const stc_m4 sU = {INT64_MIN, 0, INT64_MIN, 0}, sV = {0, INT64_MIN, 0, 0};
    const stc_v4 U = PERM(Mv, 1, 0, 0) *
                     ((base + FLIP(sU, (PERM(al, 2, 2, 1) + FLIP(sU, PERM(wp, 0, 0, 2))) * PERM(q, 1, 0, 0))) +
                      FLIP(sU, (2.0 * PERM(w, 2, 2, 1)) * PERM(v, 1, 0, 0)));
    const stc_v4 V = PERM(Mv, 2, 2, 1) *
                     ((base + FLIP(sV, (PERM(al, 1, 0, 0) + FLIP(sV, PERM(wp, 2, 1, 1))) * PERM(q, 2, 2, 1))) +
                      FLIP(sV, (2.0 * PERM(w, 1, 0, 0)) * PERM(v, 2, 2, 1)));
    /* Eq. 23: force (K q + (C + 0) v - F_stop - 0 - react + 0 of loads_of_point) and moment
     * (-FYz yq + FZy zq, FXz xq - FZx zq, -FXy xq + FYx yq) */
    const stc_v4 F = Kv * q + Cv * v - Fs - (U + V) - Z;  /* x - (+0) is x */
    const stc_v4 Mo = __builtin_shuffle(U, V, (stc_m4){5, 2, 0, 3}) * stc_v4_zxy(q) -
                      __builtin_shuffle(U, V, (stc_m4){6, 4, 1, 3}) * stc_v4_yzx(q);
    const stc_v4 rel = KEEP(inerter, qdd + rdd - rddT), FT = KEEP(inerter, Bv * rel);  /* Eq. 24 */

    /* the loads in global coordinates: R^T v from R's rows (stc_matTvec), T's with P's DCM */
    const stc_v4 W[3] = {stc_v4_load3(R[0]), stc_v4_load3(R[1]), stc_v4_load3(R[2])};
#define GLOBAL(a) (W[0] * LANE(a, 0) + W[1] * LANE(a, 1) + W[2] * LANE(a, 2))
    const stc_v4 FG = GLOBAL(F), MG = GLOBAL(Mo), FTG = GLOBAL(FT);
#undef GLOBAL
    stc_v4_store3(FG, y->ForceP);
    stc_v4_store3(MG, y->MomentP);
    stc_v4_store3(FTG, y->ForceT);
    memset(y->MomentT, 0, sizeof y->MomentT);
    stc_v4_store3(F, y->ForcePLocal);
    stc_v4_store3(Mo, y->MomentPLocal);
    stc_v4_store3(FT, y->ForceTLocal);
    stc_v4_store3(FT, y->InerterForce);
    stc_v4_store3(rel, y->InerterRelAcc);
    stc_v4_store3(q, y->MeasDisp);  /* the states, tested on entry */
    stc_v4_store3(v, y->MeasVel);
    /* every output tested through the global loads (loads_of_point), in registers */
    const stc_m4 ok = (0.0 * FG + 0.0 * MG + 0.0 * FTG) == zero;
    return (__builtin_ia32_movmskpd256((stc_v4)ok) & 7) == 7 ? STC_OK : STC_SEVERE;
}

__attribute__((target("avx2"))) int stc_tmd_avx2_output(const StC_ParameterType *p,
                                                        const StC_InputType *u, const double x[6],
                                                        StC_MiscVarType *m, StC_OutputType *y)
{
    STC_TRACE_AVX2(STC_TRACE_OUTPUT);
    return passive_output(p, u, x, m, y);
}

__attribute__((target("avx2"))) int stc_tmd_avx2_calc_output(const StC_ParameterType *p,
                                                             const StC_InputType *u,
                                                             const StC_ContinuousStateType *x,
                                                             StC_MiscVarType *m, StC_OutputType *y)
{
    STC_TRACE_AVX2(STC_TRACE_CALC_OUTPUT);
    if (!stc_passive_point_finite(p, u, x)) return STC_NOT_FINITE;
    return passive_output(p, u, x->StC_x, m, y);
}

#endif
