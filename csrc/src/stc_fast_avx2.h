/* The passive mode-1 step with the three axes of a mesh point as the lanes of one AVX2 vector
 * (the fourth lane 0), for functions built for AVX2 (target("avx2")) and chosen at run time where
 * the processor has it (stc_fast_step.c).  Every operation is the scalar code's, lane by lane and
 * in the same order (stc_tmd_coef.h, stc_interp.c), so both give the same numbers
 * (tests/core/test_kernel_paths.py); only the instruction count differs.
 *
 * Numbers are put into vectors element by element and stored in the same widths they are later
 * read in: a wide load of numbers just stored one by one waits for the stores to reach the cache
 * (a failed store-to-load forwarding, which cost a third of a step). */
#ifndef STC_FAST_AVX2_H
#define STC_FAST_AVX2_H

#include "stc_tmd_coef.h"

#if STC_X86_DISPATCH
#include <immintrin.h>

#include "stc_rotation.h"

typedef double stc_v4 __attribute__((vector_size(32)));
typedef int64_t stc_m4 __attribute__((vector_size(32)));
#define STC_AVX2 __attribute__((target("avx2"), always_inline)) static inline

typedef struct {
    stc_v4 mI, kI, cI, bI, zI, psp, nsp, ksI, csI, on;
} stc_axes;

/* The one lane loader: (*a, *b, *c, 0), each number loaded alone (a 32-byte load of numbers just
 * stored one by one would wait for the stores to reach the cache, a failed store-to-load
 * forwarding) and the third put beside a zero by a blend, so that no register move zero-fills
 * (vmovq xmm, xmm, which valgrind 3.19 does not decode and the compiler picks for some registers). */
STC_AVX2 stc_v4 stc_v4_lanes3(const double *a, const double *b, const double *c)
{
    const __m128d lo = _mm_loadh_pd(_mm_load_sd(a), b);
    const __m128d hi = _mm_blend_pd(_mm_setzero_pd(), _mm_loaddup_pd(c), 1);
    return (stc_v4)_mm256_insertf128_pd(_mm256_castpd128_pd256(lo), hi, 1);
}

/* Three consecutive doubles into the first lanes, 0 in the fourth. */
STC_AVX2 stc_v4 stc_v4_load3(const double v[3])
{
    return stc_v4_lanes3(&v[0], &v[1], &v[2]);
}

/* The first three lanes into out[0..3), a 16-byte and an 8-byte store. */
STC_AVX2 void stc_v4_store3(stc_v4 a, double out[3])
{
    _mm_storeu_pd(out, _mm256_castpd256_pd128((__m256d)a));
    _mm_store_sd(out + 2, _mm256_extractf128_pd((__m256d)a, 1));
}

/* stc_axis_of of the three axes, lane by lane: the same products in vector form (built from
 * three stc_axis_of structs this costs 4 % of a step).  A copy kept for speed: tests/c/mode1_copies.c
 * compares it with stc_axis_of bit for bit (docs/c-layout.md, "files that change together"). */
STC_AVX2 void stc_axes_of(const StC_ParameterType *p, stc_axes *a)
{
    const stc_v4 I = stc_v4_load3(p->InvMeff);
    a->mI = stc_v4_load3(p->M) * I;
    a->kI = stc_v4_load3(p->K) * I;
    a->cI = stc_v4_load3(p->C) * I;
    a->bI = stc_v4_load3(p->B) * I;
    const double zero = 0.0, z = p->Z_PreLd * p->InvMeff[2];  /* the Z pre-load on z only */
    a->zI = stc_v4_lanes3(&zero, &zero, &z);
    a->psp = stc_v4_load3(p->P_SP);
    a->nsp = stc_v4_load3(p->N_SP);
    a->ksI = stc_v4_load3(p->K_S) * I;
    a->csI = stc_v4_load3(p->C_S) * I;
    const double on[3] = {p->DOF[0] ? 1.0 : 0.0, p->DOF[1] ? 1.0 : 0.0, p->DOF[2] ? 1.0 : 0.0};
    a->on = stc_v4_load3(on);
}

/* (q0, v0, q1, v1, q2, v2) from the lanes, as three 16-byte stores (which the 16-byte loads of a
 * later copy forward from). */
STC_AVX2 void stc_v4_store_pairs(stc_v4 q, stc_v4 v, double out[6])
{
    const __m256d lo = _mm256_unpacklo_pd((__m256d)q, (__m256d)v);  /* q0 v0 q2 v2 */
    const __m256d hi = _mm256_unpackhi_pd((__m256d)q, (__m256d)v);  /* q1 v1 .. */
    _mm_storeu_pd(out, _mm256_castpd256_pd128(lo));
    _mm_storeu_pd(out + 2, _mm256_castpd256_pd128(hi));
    _mm_storeu_pd(out + 4, _mm256_extractf128_pd(lo, 1));
}

/* 1.0 where the mask is set, else 0.0 (the 0/1 factors of stc_axis_stop). */
STC_AVX2 stc_v4 stc_v4_ones(stc_m4 mask)
{
    const stc_v4 one = {1.0, 1.0, 1.0, 1.0};
    stc_m4 bits;
    memcpy(&bits, &one, sizeof bits);
    bits &= mask;
    stc_v4 r;
    memcpy(&r, &bits, sizeof r);
    return r;
}

/* stc_axis_acc on the lanes: the stop terms only when some lane is beyond a stop. */
STC_AVX2 stc_v4 stc_axes_acc(const stc_axes *a, const stc_v4 b[2], stc_v4 q, stc_v4 v)
{
    const stc_v4 lin = b[0] * q + b[1] - a->cI * v;
    const stc_m4 hi = q > a->psp, lo = q < a->nsp, out = hi | lo;
    if (__builtin_expect(!__builtin_ia32_movmskpd256((stc_v4)out), 1)) return lin;  /* no lane out */
    const stc_v4 zero = {0.0, 0.0, 0.0, 0.0}, H = stc_v4_ones(hi), L = stc_v4_ones(lo);
    const stc_v4 vp = stc_v4_ones(v > zero) * v, vn = stc_v4_ones(v < zero) * v;
    return lin + STC_AXIS_STOP_TERMS(a, q, H, L, vp, vn);
}

/* One RK4 step of the three axes of one mesh point, x (x, xd, y, yd, z, zd) in place, from the
 * scalars at t, t + dt/2 and t + dt; f0 = dx/dt at (t, x) for the ABM4 history.  1 when the new
 * states and f0 are finite (tested in registers), else 0. */
STC_AVX2 int stc_axes_rk4(const stc_axes *a, const stc_kin *k0, const stc_kin *km, const stc_kin *k1,
                           double dt, double x[6], double f0[6])
{
    stc_v4 b[3][2];
    const stc_kin *k[3] = {k0, km, k1};
    for (int s = 0; s < 3; ++s) {  /* stc_axis_block */
        b[s][0] = a->mI * stc_v4_load3(k[s]->cent) - a->kI;
        b[s][1] = a->mI * stc_v4_load3(k[s]->ga) - a->bI * stc_v4_load3(k[s]->d) + a->zI;
    }
    const stc_v4 q = stc_v4_lanes3(&x[0], &x[2], &x[4]), v = stc_v4_lanes3(&x[1], &x[3], &x[5]), on = a->on;
    stc_v4 qn, vn, a1;
#define STC_AXES_ACC(blk, q, v) stc_axes_acc(a, blk, q, v)
    STC_RK4_STAGES(stc_v4, STC_AXES_ACC, q, v, on, dt, b[0], b[1], b[2], qn, vn, a1);
#undef STC_AXES_ACC
    stc_v4_store_pairs(qn, vn, x);
    stc_v4_store_pairs(on * v, a1, f0);
    /* finite lanes: x - x is 0 exactly for a finite x, NaN otherwise */
    const stc_m4 ok = (qn - qn == 0.0) & (vn - vn == 0.0) & (a1 - a1 == 0.0);
    return __builtin_ia32_movmskpd256((stc_v4)ok) == 0xf;
}
/* The lanes turned: (v1, v2, v0) and (v2, v0, v1), the fourth kept. */
STC_AVX2 stc_v4 stc_v4_yzx(stc_v4 v)
{
    return (stc_v4)_mm256_permute4x64_pd((__m256d)v, _MM_SHUFFLE(3, 0, 2, 1));
}

STC_AVX2 stc_v4 stc_v4_zxy(stc_v4 v)
{
    return (stc_v4)_mm256_permute4x64_pd((__m256d)v, _MM_SHUFFLE(3, 1, 0, 2));
}

/* a x b, component by component as the scalar code writes it (a1 b2 - a2 b1, ...). */
STC_AVX2 stc_v4 stc_v4_cross(stc_v4 a, stc_v4 b)
{
    return stc_v4_yzx(a) * stc_v4_zxy(b) - stc_v4_zxy(a) * stc_v4_yzx(b);
}

/* The columns of R: R v = C[0] v0 + C[1] v1 + C[2] v2, lane i summed as stc_matvec's row i. */
STC_AVX2 void stc_v4_columns(const double R[3][3], stc_v4 C[3])
{
    for (int k = 0; k < 3; ++k) C[k] = stc_v4_lanes3(&R[0][k], &R[1][k], &R[2][k]);
}

STC_AVX2 stc_v4 stc_v4_matvec(const stc_v4 C[3], const double v[3])
{
    return C[0] * v[0] + C[1] * v[1] + C[2] * v[2];
}

/* stc_exp_rotate on the lanes: y + s l x y + c l x (l x y). */
STC_AVX2 stc_v4 stc_v4_exp_rotate(stc_v4 l, double s, double c, stc_v4 y)
{
    const stc_v4 a = stc_v4_cross(l, y);
    return y + s * a + c * stc_v4_cross(l, a);
}

/* The scalars from the local vectors: stc_kin_cent's a^2 + b^2 of the two other rates. */
STC_AVX2 void stc_v4_kin_store(stc_v4 ga, stc_v4 d, stc_v4 w, stc_kin *k)
{
    const stc_v4 ww = w * w, cent = stc_v4_yzx(ww) + stc_v4_zxy(ww);
    memcpy(k->cent, &cent, sizeof cent);
    memcpy(k->ga, &ga, sizeof ga);
    memcpy(k->d, &d, sizeof d);
}

/* stc_kin_level on the lanes. */
STC_AVX2 void stc_v4_kin_level(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                               stc_kin *restrict k)
{
    stc_v4 C[3];
    stc_v4_columns(u->P.Orientation, C);
    double ga[3], d[3];
    stc_kin_vectors(p->Gravity, u->P.TranslationAcc, p->NumNodes == 2 ? u->T.TranslationAcc : NULL, ga, d);
    const stc_v4 zero = {0.0, 0.0, 0.0, 0.0};
    stc_v4_kin_store(stc_v4_matvec(C, ga), p->NumNodes == 2 ? stc_v4_matvec(C, d) : zero,
                     stc_v4_matvec(C, u->P.RotationVel), k);
}

/* kin_interp_point (stc_interp.c) of two levels on the lanes, the same operations in the same
 * order; the rotation log of a turn beyond the small-angle series through stc_rotation_logmap. */
STC_AVX2 void stc_v4_kin_interp2(const StC_ParameterType *restrict p, const StC_InputType *u0,
                                 const StC_InputType *u1, const double w[3], stc_kin *restrict kin)
{
    const int two = p->NumNodes == 2;
    double a[3], om[3], aT[3];
    for (int c = 0; c < 3; ++c) {
        a[c] = w[0] * u0->P.TranslationAcc[c] + w[1] * u1->P.TranslationAcc[c];
        om[c] = w[0] * u0->P.RotationVel[c] + w[1] * u1->P.RotationVel[c];
        aT[c] = two ? w[0] * u0->T.TranslationAcc[c] + w[1] * u1->T.TranslationAcc[c] : 0.0;
    }
    double y0[3], y1[3];
    stc_kin_vectors(p->Gravity, a, two ? aT : NULL, y0, y1);
    stc_v4 C[3];
    stc_v4_columns(u0->P.Orientation, C);
    const stc_v4 zero = {0.0, 0.0, 0.0, 0.0};
    const stc_v4 z0 = stc_v4_matvec(C, y0), z1 = two ? stc_v4_matvec(C, y1) : zero, z2 = stc_v4_matvec(C, om);
    const double (*R1)[3] = u1->P.Orientation;
    stc_v4 rel[3];  /* the rows of R_1 R_0^T */
    for (int r = 0; r < 3; ++r) rel[r] = C[0] * R1[r][0] + C[1] * R1[r][1] + C[2] * R1[r][2];
    double relm[3][3], v[3], f;
    for (int r = 0; r < 3; ++r) memcpy(relm[r], &rel[r], 3 * sizeof(double));
    double s, cc;
    stc_v4 lam, out0, out1, out2;
    if (stc_rotation_logmap_small_parts((const double(*)[3])relm, v, &f)) {
        const double wf = w[1] * f, v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        stc_exp_factors(wf * wf * v2, &s, &cc);
        s = s * wf;  /* sv and cv of kin_interp_point */
        cc = cc * wf * wf;
        lam = stc_v4_load3(v);
    } else {
        double l[3];
        stc_rotation_logmap((const double(*)[3])relm, l);
        const double lm[3] = {0.0 + w[1] * l[0], 0.0 + w[1] * l[1], 0.0 + w[1] * l[2]};
        stc_exp_factors(lm[0] * lm[0] + lm[1] * lm[1] + lm[2] * lm[2], &s, &cc);
        lam = stc_v4_load3(lm);
    }
    out0 = stc_v4_exp_rotate(lam, s, cc, z0);
    out1 = two ? stc_v4_exp_rotate(lam, s, cc, z1) : zero;
    out2 = stc_v4_exp_rotate(lam, s, cc, z2);
    stc_v4_kin_store(out0, out1, out2, kin);
}

#endif

#endif
