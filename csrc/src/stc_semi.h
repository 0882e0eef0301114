/* Semi-active control (OpenFAST's StC_GroundHookDamp), shared by DOF modes 1, 2 and 3. */
#ifndef STC_SEMI_H
#define STC_SEMI_H

#include "stc_internal.h"

/* m->C_ctrl, m->C_Brake and m->F_fr from the states x, the mass velocities qd (zero on axes
 * without a state equation, as OpenFAST's dxdt) and P's displacement and velocity. */
void stc_semi_ground_hook(const StC_ParameterType *p, const StC_InputType *u, const double *x,
                          const double *qd, StC_MiscVarType *m);

#endif
