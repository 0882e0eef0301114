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
 * A passive mode-1 deck takes the coefficient-block path (stc_tmd_coef.h), which leaves m as it
 * was; every other deck fills m as StC_CalcContStateDeriv does.  cache: NULL, or the run's (the
 * levels of a time must then be the same numbers at every step that uses them). */
int stc_step(double t, int n, double dt, const StC_InputType *const lev[3], const double *u_times,
             int interp_order, int method, const StC_ParameterType *p, StC_ContinuousStateType *x,
             StC_OtherStateType *other, StC_MiscVarType *m, stc_kin_cache *cache, char *msg);

/* The passive mode-1 kinematics (stc_tmd_coef.h) of every mesh point at tau from the levels: the
 * level itself when tau is one, else the inputs interpolated (stc_interp_passive). */
void stc_kin_at(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                int n, double tau, stc_kin *kin);

#endif
