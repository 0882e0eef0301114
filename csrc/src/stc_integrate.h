/* One integrator step (stc_integrate.c), for StC_Simulate. */
#ifndef STC_INTEGRATE_H
#define STC_INTEGRATE_H

#include "stc_tmd_coef.h"

/* The passive mode-1 scalars of the last level of a step (its time tau), which the next step of a
 * run over one series starts from: a run keeps one (valid 0 at first) and passes it to every step. */
typedef struct {
    int valid, cur;  /* kin[cur] holds the scalars at tau */
    double tau;
    stc_kin kin[2][STC_MAX_POINTS];
} stc_kin_cache;

/* One step of StC_UpdateStates without its argument checks, for callers that made them once
 * (StC_Simulate); interp_order + 1 levels at distinct times (level k's points at lev[k]), dt > 0.
 * A passive mode-1 deck takes the fast path (stc_tmd_coef.h, stc_fast_avx2.h), which leaves m as it
 * was; every other deck fills m as StC_CalcContStateDeriv does.  cache: NULL, or the run's (the
 * levels of a time must then be the same numbers at every step that uses them). */
int stc_step(double t, int n, double dt, const StC_InputType *const lev[3], const double *u_times,
             int interp_order, int method, const StC_ParameterType *p, StC_ContinuousStateType *x,
             StC_OtherStateType *other, StC_MiscVarType *m, stc_kin_cache *cache, char *msg);

/* The index of the level at tau, when tau is one of the levels ("is" allows for the rounding of
 * t + dt against the level's own time), else -1. */
static inline int stc_level_index(const double *times, int n, double tau)
{
    const double tol = 1e-9 * fabs(times[1] - times[0]);
    for (int k = 0; k < n; ++k)
        if (fabs(tau - times[k]) <= tol) return k;
    return -1;
}

/* The passive mode-1 step of stc_step (stc_fast_step.c): x and f0 as stc_step's step() leaves
 * them, abm4 when the step is ABM4's (push: whether f0 will be a new history level); 1 when the
 * new states are finite.  The run's cache, or NULL. */
int stc_fast_step(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                  int nl, double t, double dt, int abm4, int push, const StC_OtherStateType *other,
                  stc_kin_cache *cache, double (*x)[6], double (*f0)[6]);

/* The passive mode-1 kinematics (stc_tmd_coef.h) of every mesh point at tau from the levels: the
 * level itself when tau is one, else the inputs interpolated (stc_interp_passive). */
void stc_kin_at(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                int n, double tau, stc_kin *kin);

#endif
