/* One integrator step (stc_integrate.c), for StC_Simulate. */
#ifndef STC_INTEGRATE_H
#define STC_INTEGRATE_H

#include "stc_internal.h"

/* One step of StC_UpdateStates without its argument checks, for callers that made them once
 * (StC_Simulate); interp_order + 1 levels at distinct times, dt > 0. */
int stc_step(double t, int n, double dt, const StC_InputType *u, const double *u_times,
             int interp_order, int method, const StC_ParameterType *p, StC_ContinuousStateType *x,
             StC_OtherStateType *other, StC_MiscVarType *m, char *msg);

#endif
