/* 3-vector algebra in the local frame, row-major 3x3 matrices: R v, R^T v, the Levi-Civita symbol
 * and the skew (cross-product) matrix.  Inline: every mode's hot path uses them. */
#ifndef STC_VEC3_H
#define STC_VEC3_H

#include "stc_internal.h"

/* out = R v  (R row-major). */
static inline void stc_matvec(const double R[3][3], const double v[3], double out[3])
{
    for (int i = 0; i < 3; ++i) out[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
}

/* out = R^T v. */
static inline void stc_matTvec(const double R[3][3], const double v[3], double out[3])
{
    for (int i = 0; i < 3; ++i) out[i] = R[0][i] * v[0] + R[1][i] * v[1] + R[2][i] * v[2];
}

/* The Levi-Civita symbol eps_ijk of three distinct indices. */
static inline double stc_levi(int i, int j, int k)
{
    (void)k;
    return (j - i + 3) % 3 == 1 ? 1.0 : -1.0;
}

/* [a]x b = a x b: entry (i, k) of the skew matrix of a, -eps_ikl a_l (l the third index). */
static inline double stc_skew(const double a[3], int i, int k)
{
    if (i == k) return 0.0;
    const int l = 3 - i - k;
    return -stc_levi(i, k, l) * a[l];
}

#endif
