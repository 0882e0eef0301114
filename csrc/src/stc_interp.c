/* Inputs between the glue code's input time levels (OpenFAST's StC_Input_ExtrapInterp): Lagrange
 * weights for every number, rotation vectors for the orientations. */
#include <stddef.h>

#include "stc_fields.h"
#include "stc_interp.h"
#include "stc_rotation.h"

/* The input structs are all doubles (the registry says how many), so their numeric fields
 * interpolate as one flat array. */
_Static_assert(sizeof(StC_InputType) == STC_INPUTTYPE_N_DOUBLES * sizeof(double),
               "StC_InputType is its registry's doubles, without padding");
_Static_assert(sizeof(StC_NodeMotionType) == STC_NODEMOTIONTYPE_N_DOUBLES * sizeof(double),
               "StC_NodeMotionType is its registry's doubles, without padding");

/* R(tau) = exp(sum_k w_k log(R_k R_0^T)) R_0: rotation-vector interpolation relative to level 0,
 * which stays exact at the levels and well away from the half-turn singularity. */
static inline void interp_orientation(const double (*const Rk[3])[3], int n, const double w[3],
                               double out[3][3])
{
    int same = 1;
    for (int k = 1; k < n; ++k) same = same && memcmp(Rk[k], Rk[0], 9 * sizeof(double)) == 0;
    if (same) {
        memcpy(out, Rk[0], 9 * sizeof(double));
        return;
    }
    double lam[3] = {0.0, 0.0, 0.0};
    for (int k = 1; k < n; ++k) {
        double rel[3][3], l[3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                rel[i][j] = Rk[k][i][0] * Rk[0][j][0] + Rk[k][i][1] * Rk[0][j][1] +
                            Rk[k][i][2] * Rk[0][j][2];
        stc_rotation_logmap((const double(*)[3])rel, l);
        for (int i = 0; i < 3; ++i) lam[i] += w[k] * l[i];
    }
    double E[3][3];
    stc_rotation_expmap(lam, E);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out[i][j] = E[i][0] * Rk[0][0][j] + E[i][1] * Rk[0][1][j] + E[i][2] * Rk[0][2][j];
}

/* dst[a..b) = sum_k w_k src_k[a..b) over n = 2 or 3 levels, written out so it vectorises. */
static inline void blend(double *dst, const double *s0, const double *s1, const double *s2, const double w[3],
                  int n, int a, int b)
{
    if (n == 2)
        for (int e = a; e < b; ++e) dst[e] = w[0] * s0[e] + w[1] * s1[e];
    else
        for (int e = a; e < b; ++e) dst[e] = w[0] * s0[e] + w[1] * s1[e] + w[2] * s2[e];
}

/* Inputs of every mesh point at tau from the first `n` levels (2 or 3); the numeric fields as flat
 * arrays.  Of node T only the acceleration is read (the inerter's terminal), so only it is
 * interpolated, with an inerter; the rest of T is zeroed. */
void stc_interp_inputs(const StC_ParameterType *p, const StC_InputType *const lev[3],
                       const double *times, int n, double tau, StC_InputType *out)
{
    const int np = p->NumMeshPts;
    const int t0 = (int)(offsetof(StC_InputType, T) / sizeof(double));
    const int t1 = t0 + STC_NODEMOTIONTYPE_N_DOUBLES;
    const int ta = (int)(offsetof(StC_InputType, T.TranslationAcc) / sizeof(double));
    double w[3];
    stc_lagrange(times, n, tau, w);
    for (int i = 0; i < np; ++i) {
        const double *s0 = (const double *)&lev[0][i], *s1 = (const double *)&lev[1][i];
        const double *s2 = n == 3 ? (const double *)&lev[2][i] : s1;
        double *dst = (double *)&out[i];
        blend(dst, s0, s1, s2, w, n, 0, t0);
        memset(&out[i].T, 0, sizeof out[i].T);
        if (p->NumNodes == 2) blend(dst, s0, s1, s2, w, n, ta, ta + 3);
        blend(dst, s0, s1, s2, w, n, t1, STC_INPUTTYPE_N_DOUBLES);
        const double (*RP[3])[3];
        for (int k = 0; k < n; ++k) RP[k] = (const double(*)[3])lev[k][i].P.Orientation;
        interp_orientation(RP, n, w, out[i].P.Orientation);
    }
}

/* The passive mode-1 scalars (stc_tmd_coef.h) of one mesh point between the levels u[0 .. n) with
 * Lagrange weights w: the vectors blended, taken into level 0's frame, then turned by the
 * interpolated rotation exp(lambda), lambda = sum_k w_k log(R_k R_0^T) (R(tau) = exp(lambda) R_0,
 * as in interp_orientation, without forming R(tau)).  When every level has the same orientation,
 * lambda is exactly 0 and the vectors are R_0's.  n is a constant at each call (stc_interp_kin),
 * so every loop unrolls.  This sits on the longest chain of dependent operations of a step (the
 * middle RK4 stages wait for it), so the small-angle case of two levels, lambda = w_1 f v with
 * log(R_1 R_0^T) = f v (stc_rotation_logmap_small), turns the vectors by the cross products with v,
 * which need not wait for f, and the factors of exp(lambda) from |lambda|^2 = w_1^2 f^2 |v|^2. */
static inline void kin_interp_point(const StC_ParameterType *restrict p, const StC_InputType *const u[3],
                                    const double w[3], const int n, stc_kin *restrict kin)
{
    const int two = p->NumNodes == 2;
    double a[3], aT[3] = {0.0, 0.0, 0.0};
#define BLEND(dst, field) blend(dst, u[0]->field, u[1]->field, u[2]->field, w, n, 0, 3)
    BLEND(a, P.TranslationAcc);
    if (two) BLEND(aT, T.TranslationAcc);
    /* y: g - a_P, a_P - a_T (zero in level 0's frame without node T, where bI = 0 leaves it
     * unread) and omega_P */
    double y[3][3], z[3][3];
    stc_kin_vectors(p->Gravity, a, two ? aT : NULL, y[0], y[1]);
    BLEND(y[2], P.RotationVel);
#undef BLEND
    const double (*R0)[3] = u[0]->P.Orientation;
    for (int r = 0; r < 3; ++r) {
        if (r == 1 && !two) z[1][0] = z[1][1] = z[1][2] = 0.0;
        else stc_matvec(R0, y[r], z[r]);
    }
    double rel[3][3], lam[3] = {0.0, 0.0, 0.0}, v[3], f = 0.0;
    int small = 0;
    for (int k = 1; k < n; ++k) {
        const double (*Rk)[3] = u[k]->P.Orientation;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                rel[r][c] = Rk[r][0] * R0[c][0] + Rk[r][1] * R0[c][1] + Rk[r][2] * R0[c][2];
        if (n == 2 && (small = stc_rotation_logmap_small_parts((const double(*)[3])rel, v, &f))) break;
        double l[3];
        stc_rotation_logmap((const double(*)[3])rel, l);
        for (int c = 0; c < 3; ++c) lam[c] += w[k] * l[c];
    }
    double out[3][3];
    if (small) {
        /* exp(lambda) y = y + s (lambda x y) + c lambda x (lambda x y), lambda = wf v */
        const double wf = w[1] * f, v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        double s, cc;
        stc_exp_factors(wf * wf * v2, &s, &cc);
        const double sv = s * wf, cv = cc * wf * wf;
        for (int r = 0; r < 3; ++r) {
            if (r == 1 && !two) out[1][0] = out[1][1] = out[1][2] = 0.0;
            else stc_exp_rotate(v, sv, cv, z[r], out[r]);
        }
    } else {
        double s, cc;
        stc_exp_factors(lam[0] * lam[0] + lam[1] * lam[1] + lam[2] * lam[2], &s, &cc);
        for (int r = 0; r < 3; ++r) stc_exp_rotate(lam, s, cc, z[r], out[r]);
    }
    for (int c = 0; c < 3; ++c) {
        kin->ga[c] = out[0][c];
        kin->d[c] = out[1][c];
    }
    stc_kin_cent(out[2], kin);
}

void stc_interp_kin(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                    int n, double tau, stc_kin *kin)
{
    double w[3];
    stc_lagrange(times, n, tau, w);
    for (int i = 0; i < p->NumMeshPts; ++i) {
        const StC_InputType *u[3] = {&lev[0][i], &lev[1][i], n == 3 ? &lev[2][i] : &lev[1][i]};
        if (n == 2) kin_interp_point(p, u, w, 2, &kin[i]);
        else kin_interp_point(p, u, w, 3, &kin[i]);
    }
}
