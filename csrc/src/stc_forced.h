/* DOF modes 6 and 7, prescribed and external force: no states, loads only (stc_forced.c).
 * The derivative fills m and dxdt; each output
 * fills m and y (the derivative's terms first, as OpenFAST's StC_CalcOutput does), and returns
 * STC_SEVERE when one of its outputs is not finite. */
#ifndef STC_FORCED_H
#define STC_FORCED_H

#include "stc_internal.h"

/* The prescribed loads are those of mesh point i (0-based) at time t. */
int stc_forced_deriv(const StC_ParameterType *p, const StC_InputType *u, StC_MiscVarType *m,
                    double dxdt[6]);
int stc_forced_prescribed_output(double t, int i, const StC_ParameterType *p, const StC_InputType *u,
                          StC_MiscVarType *m, StC_OutputType *y);
int stc_forced_external_output(const StC_ParameterType *p, const StC_InputType *u, StC_MiscVarType *m,
                        StC_OutputType *y);

#endif
