/* DOF modes 6 (prescribed force and moment series) and 7 (force from an external controller): no
 * states, loads only (stc_forced.c).  The derivative fills m and zeroes dxdt; each output fills m
 * and y and returns STC_SEVERE when an output is not finite. */
#ifndef STC_FORCED_H
#define STC_FORCED_H

#include "stc_internal.h"

int stc_forced_deriv(const StC_ParameterType *p, const StC_InputType *u, StC_MiscVarType *m,
                     double dxdt[6]);

/* Mode 6: the loads of mesh point i (0-based) at time t. */
int stc_forced_prescribed_output(double t, int i, const StC_ParameterType *p, const StC_InputType *u,
                                 StC_MiscVarType *m, StC_OutputType *y);

/* Mode 7: the external controller's force and moment (the commands). */
int stc_forced_external_output(const StC_ParameterType *p, const StC_InputType *u, StC_MiscVarType *m,
                               StC_OutputType *y);

#endif
