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

/* Lagrange weights of the n time levels at tau (n = 1, 2 or 3). */
static inline void lagrange(const double *times, int n, double tau, double w[3])
{
    for (int k = 0; k < n; ++k) {
        w[k] = 1.0;
        for (int l = 0; l < n; ++l)
            if (l != k) w[k] *= (tau - times[l]) / (times[k] - times[l]);
    }
}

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
        stc_dcm_logmap((const double(*)[3])rel, l);
        for (int i = 0; i < 3; ++i) lam[i] += w[k] * l[i];
    }
    double E[3][3];
    stc_dcm_expmap(lam, E);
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
 * arrays.  Without node T its fields are neither read nor interpolated (they are zeroed). */
void stc_interp_inputs(const StC_ParameterType *p, const StC_InputType *const lev[3],
                       const double *times, int n, double tau, StC_InputType *out)
{
    const int np = p->NumMeshPts;
    const int t0 = (int)(offsetof(StC_InputType, T) / sizeof(double));
    const int t1 = t0 + STC_NODEMOTIONTYPE_N_DOUBLES;
    double w[3];
    lagrange(times, n, tau, w);
    for (int i = 0; i < np; ++i) {
        const double *s0 = (const double *)&lev[0][i], *s1 = (const double *)&lev[1][i];
        const double *s2 = n == 3 ? (const double *)&lev[2][i] : s1;
        double *dst = (double *)&out[i];
        blend(dst, s0, s1, s2, w, n, 0, t0);
        if (p->NumNodes == 2) blend(dst, s0, s1, s2, w, n, t0, t1);
        else memset(&out[i].T, 0, sizeof out[i].T);
        blend(dst, s0, s1, s2, w, n, t1, STC_INPUTTYPE_N_DOUBLES);
        const double (*RP[3])[3], (*RT[3])[3];
        for (int k = 0; k < n; ++k) {
            RP[k] = (const double(*)[3])lev[k][i].P.Orientation;
            RT[k] = (const double(*)[3])lev[k][i].T.Orientation;
        }
        interp_orientation(RP, n, w, out[i].P.Orientation);
        if (p->NumNodes == 2) interp_orientation(RT, n, w, out[i].T.Orientation);
    }
}

/* Only the fields the passive mode-1 derivative reads (stc_tmd_coef_passive): P's orientation,
 * acceleration and rotation rate, and T's acceleration with node T; the rest of out is not set. */
void stc_interp_passive(const StC_ParameterType *p, const StC_InputType *const lev[3],
                        const double *times, int n, double tau, StC_InputType *out)
{
    double w[3];
    lagrange(times, n, tau, w);
    const int acc = (int)(offsetof(StC_NodeMotionType, TranslationAcc) / sizeof(double));
    const int rot = (int)(offsetof(StC_NodeMotionType, RotationVel) / sizeof(double));
    _Static_assert(offsetof(StC_NodeMotionType, TranslationAcc) ==
                   offsetof(StC_NodeMotionType, RotationVel) + 3 * sizeof(double),
                   "RotationVel and TranslationAcc are one run of six doubles");
    for (int i = 0; i < p->NumMeshPts; ++i) {
        const StC_InputType *u0 = &lev[0][i], *u1 = &lev[1][i], *u2 = n == 3 ? &lev[2][i] : u1;
        blend((double *)&out[i].P, (const double *)&u0->P, (const double *)&u1->P,
              (const double *)&u2->P, w, n, rot, acc + 3);
        if (p->NumNodes == 2)
            blend((double *)&out[i].T, (const double *)&u0->T, (const double *)&u1->T,
                  (const double *)&u2->T, w, n, acc, acc + 3);
        const double (*RP[3])[3] = {(const double(*)[3])u0->P.Orientation,
                                    (const double(*)[3])u1->P.Orientation,
                                    (const double(*)[3])u2->P.Orientation};
        interp_orientation(RP, n, w, out[i].P.Orientation);
    }
}
