/* The StC modes other than DOF mode 1 (omni XY and XYZ, TLCD, prescribed and external force) and
 * semi-active control, after OpenFAST's StrucCtrl.f90 (ServoDyn; the paper does not cover them).
 * Internal to the core, not part of the ABI: stc_physics.c dispatches here. */
#ifndef STC_MODES_H
#define STC_MODES_H

#include "stc_internal.h"

/* dx/dt of one mesh point for StC_DOF_MODE 2, 3, 5, 6 or 7 (fills m); STC_ERROR when not finite. */
int stc_modes_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                    StC_MiscVarType *m, double dxdt[6]);

/* Loads of mesh point i (0-based) for those modes at time t (fills m and y); STC_ERROR when not
 * finite. */
int stc_modes_output(double t, int i, const StC_ParameterType *p, const StC_InputType *u,
                     const double x[6], StC_MiscVarType *m, StC_OutputType *y);

/* Semi-active control (StC_GroundHookDamp): m->C_ctrl, m->C_Brake and m->F_fr from the states x,
 * the mass velocities qd (zero on axes without a state equation, as OpenFAST's dxdt) and P's
 * displacement and velocity. */
void stc_ground_hook(const StC_ParameterType *p, const StC_InputType *u, const double *x,
                     const double *qd, StC_MiscVarType *m);

/* Stop spring-damper force and tabulated spring force of axis j (stc_physics.c). */
double stc_stop_force(const StC_ParameterType *p, int j, double q, double v);
double stc_table_force(const StC_ParameterType *p, int j, double q);

#endif
