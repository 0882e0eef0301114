/* Rotation-vector (logarithmic map) interpolation of direction cosine matrices (stc_rotation.c). */
#ifndef STC_ROTATION_H
#define STC_ROTATION_H

#include "stc_internal.h"

void stc_rotation_logmap(const double R[3][3], double lambda[3]);

/* The logarithmic map of a small rotation (the change of orientation over a time step), inline:
 * 1 with lambda = f v set when R turns by less than 0.01 rad, else 0 (stc_rotation_logmap then); the
 * _parts form gives v (the antisymmetric part of R, 2 sin(theta) times the axis) and f apart.  With
 * s = sin(theta) = |v| / 2 and cos(theta) > 0, theta / (2 sin theta) = asin(s) / (2 s) = (1 +
 * s^2/6 + 3 s^4/40 + 5 s^6/112 + ...) / 2, whose next term (35/1152 s^8) is below 1e-17 for s^2 <
 * 1e-4: no atan2, sqrt or sin on the path every interpolated input takes. */
static inline int stc_rotation_logmap_small_parts(const double R[3][3], double v[3], double *f)
{
    const double tr = R[0][0] + R[1][1] + R[2][2];
    v[0] = R[2][1] - R[1][2];
    v[1] = R[0][2] - R[2][0];
    v[2] = R[1][0] - R[0][1];
    const double s2 = 0.25 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(s2 < 1e-4 && tr > 1.0)) return 0;
    /* Estrin's form: the two halves in parallel (this is on the step's longest chain) */
    *f = (0.5 + s2 * (1.0 / 12.0)) + (s2 * s2) * (3.0 / 80.0 + s2 * (5.0 / 224.0));
    return 1;
}

static inline int stc_rotation_logmap_small(const double R[3][3], double lambda[3])
{
    double v[3], f;
    if (!stc_rotation_logmap_small_parts(R, v, &f)) return 0;
    for (int i = 0; i < 3; ++i) lambda[i] = f * v[i];
    return 1;
}

void stc_rotation_expmap(const double lambda[3], double R[3][3]);

/* sin(theta)/theta and (1 - cos(theta))/theta^2 of theta^2 = t2 (the factors of Rodrigues'
 * formula, exp(lambda) = I + s K + c K^2 with K = skew(lambda)). */
static inline void stc_exp_factors(double t2, double *s, double *c)
{
    if (t2 < 1e-4) {
        /* theta < 0.01: their series, the first term left out below 1e-20; constant coefficients
         * (multiplications: a division at run time is slow) in Estrin's form (the two halves in
         * parallel: this is on the step's longest chain) */
        const double t4 = t2 * t2;
        *s = (1.0 - t2 * (1.0 / 6.0)) + t4 * ((1.0 / 120.0 - t2 * (1.0 / 5040.0)) + t4 * (1.0 / 362880.0));
        *c = (0.5 - t2 * (1.0 / 24.0)) + t4 * ((1.0 / 720.0 - t2 * (1.0 / 40320.0)) + t4 * (1.0 / 3628800.0));
    } else {
        const double theta = sqrt(t2);
        *s = sin(theta) / theta;
        *c = (1.0 - cos(theta)) / t2;
    }
}


/* exp(lambda) y from its factors (stc_exp_factors): y + s lambda x y + c lambda x (lambda x y),
 * without forming the matrix. */
static inline void stc_exp_rotate(const double l[3], double s, double c, const double y[3], double out[3])
{
    const double a[3] = {l[1] * y[2] - l[2] * y[1], l[2] * y[0] - l[0] * y[2], l[0] * y[1] - l[1] * y[0]};
    const double b[3] = {l[1] * a[2] - l[2] * a[1], l[2] * a[0] - l[0] * a[2], l[0] * a[1] - l[1] * a[0]};
    for (int i = 0; i < 3; ++i) out[i] = y[i] + s * a[i] + c * b[i];
}

#endif
