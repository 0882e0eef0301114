/* The physics of one mesh point by DOF mode (stc_dispatch.c), for the integrators. */
#ifndef STC_DISPATCH_H
#define STC_DISPATCH_H

#include "stc_internal.h"

/* dx/dt of one mesh point (fills m); STC_SEVERE when not finite. */
int stc_dispatch_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                       StC_MiscVarType *m, double dxdt[6]);

/* The loads of every mesh point (StC_CalcOutput without its checks, for callers that made them):
 * STC_SEVERE naming `who` when a result is not finite. */
int stc_dispatch_outputs(double t, const StC_ParameterType *p, const StC_InputType *u,
                         const StC_ContinuousStateType *x, StC_MiscVarType *m, StC_OutputType *y,
                         const char *who, char *msg);

#endif
