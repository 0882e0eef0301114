/* DOF modes 2 and 3, omni-directional XY and XYZ, per mesh point (stc_omni.c).  The derivative
 * fills m and dxdt; the output fills m and y (the derivative's terms first, as OpenFAST's
 * StC_CalcOutput does) and returns STC_SEVERE when an output is not finite. */
#ifndef STC_OMNI_H
#define STC_OMNI_H

#include "stc_internal.h"

int stc_omni_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                   StC_MiscVarType *m, double dxdt[6]);
int stc_omni_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                    StC_MiscVarType *m, StC_OutputType *y);

#endif
