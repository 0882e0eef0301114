/* Internal helpers shared by the C core's files; not part of the ABI. */
#ifndef STC_INTERNAL_H
#define STC_INTERNAL_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "stc_tmdi.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Writes a formatted message into msg (STC_MSG_LEN bytes) unless msg is NULL; returns status. */
static inline int stc_fail(char *msg, int status, const char *fmt, ...)
{
    if (msg) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(msg, STC_MSG_LEN, fmt, ap);
        va_end(ap);
    }
    return status;
}

static inline void stc_clear(char *msg)
{
    if (msg) msg[0] = '\0';
}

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

/* Rotation-vector (logarithmic map) interpolation of direction cosine matrices (stc_rotation.c). */
void stc_dcm_logmap(const double R[3][3], double lambda[3]);
void stc_dcm_expmap(const double lambda[3], double R[3][3]);

/* Physics of one mesh point (stc_physics.c); the entry points loop over mesh points. */
int stc_deriv_point(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                    StC_MiscVarType *m, double dxdt[6]);

/* One step of StC_UpdateStates without its argument checks, for callers that made them once
 * (StC_Simulate); interp_order + 1 levels at distinct times, dt > 0 (stc_integrate.c). */
int stc_step(double t, double dt, const StC_InputType *u, const double *u_times, int interp_order,
             int method, const StC_ParameterType *p, StC_ContinuousStateType *x,
             StC_OtherStateType *other, StC_MiscVarType *m, char *msg);

#endif
