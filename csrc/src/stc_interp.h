/* The inputs between time levels (stc_interp.c), for the integrators: whole inputs, and the passive
 * mode-1 scalars of stc_tmd_coef.h. */
#ifndef STC_INTERP_H
#define STC_INTERP_H

#include "stc_tmd_coef.h"

/* Lagrange weights of the n time levels at tau (n = 1, 2 or 3). */
static inline void stc_lagrange(const double *times, int n, double tau, double w[3])
{
    for (int k = 0; k < n; ++k) {
        w[k] = 1.0;
        for (int l = 0; l < n; ++l)
            if (l != k) w[k] *= (tau - times[l]) / (times[k] - times[l]);
    }
}

/* The index of the level at tau, when tau is one of the levels ("is" allows for the rounding of
 * t + dt against the level's own time), else -1. */
static inline int stc_interp_level_index(const double *times, int n, double tau)
{
    const double tol = 1e-9 * fabs(times[1] - times[0]);
    for (int k = 0; k < n; ++k)
        if (fabs(tau - times[k]) <= tol) return k;
    return -1;
}

/* Inputs of every mesh point at tau from the first n levels (2 or 3) at distinct times, level k's
 * points at lev[k]; without node T its fields are neither read nor interpolated (they are zeroed). */
void stc_interp_inputs(const StC_ParameterType *p, const StC_InputType *const lev[3],
                       const double *times, int n, double tau, StC_InputType *out);

/* The passive mode-1 scalars (stc_tmd_coef.h) of every mesh point at tau, between the first n
 * levels (2 or 3). */
void stc_interp_kin(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                    int n, double tau, stc_kin *kin);

#endif
