/* The Jacobian of DOF modes 2 and 3 over the local variables of stc_jac_local.h (stc_jac_omni.c). */
#ifndef STC_JAC_OMNI_H
#define STC_JAC_OMNI_H

#include "stc_jac_local.h"

/* Fills m and y (the mode's output routine, stc_omni.c) and J, zeroed by the caller.  STC_SEVERE
 * when the output is not finite. */
int stc_jac_omni(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                  StC_MiscVarType *m, StC_OutputType *y, stc_jac_local *J);

#endif
