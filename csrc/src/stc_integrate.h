/* One integrator step without its argument checks (stc_integrate.c), for StC_Simulate. */
#ifndef STC_INTEGRATE_H
#define STC_INTEGRATE_H

#include "stc_fast_step.h"

/* One step of StC_UpdateStates without its argument checks, for callers that made them once
 * (StC_Simulate); interp_order + 1 levels at distinct times (level k's points at lev[k]), dt > 0.
 * A passive mode-1 deck takes the fast path (stc_fast_step.c), which leaves m as it was; every
 * other deck fills m as StC_CalcContStateDeriv does.  cache: NULL, or the run's (the levels of a
 * time must then be the same numbers at every step that uses them). */
int stc_integrate_step(double t, int n, double dt, const StC_InputType *const lev[3], const double *u_times,
                       int interp_order, int method, const StC_ParameterType *p, StC_ContinuousStateType *x,
                       StC_OtherStateType *other, StC_MiscVarType *m, stc_fast_step_cache *cache, char *msg);

#endif
