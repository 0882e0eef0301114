/* DOF mode 1, the TMD(I) of the paper, per mesh point (stc_tmd.c), for the dispatch and the
 * Jacobian.  The derivative fills m and dxdt; the output fills m and y (the derivative's terms
 * first, as OpenFAST's StC_CalcOutput does) and returns STC_SEVERE when a load is not finite
 * (tested in registers). */
#ifndef STC_TMD_H
#define STC_TMD_H

#include "stc_internal.h"

int stc_tmd_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                  StC_MiscVarType *m, double dxdt[6]);
int stc_tmd_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                   StC_MiscVarType *m, StC_OutputType *y);

/* StC_CalcOutput of one mesh point in mode 1 after its argument checks: STC_NOT_FINITE (nothing
 * computed) when a parameter, an input it reads or a state is not finite, for the caller to name
 * the field; else stc_tmd_output's status. */
int stc_tmd_calc_output(const StC_ParameterType *p, const StC_InputType *u, const StC_ContinuousStateType *x,
                        StC_MiscVarType *m, StC_OutputType *y);

#endif
