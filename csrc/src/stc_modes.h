/* The entry points of the DOF-mode files, per mesh point, for the dispatch (stc_dispatch.c) and
 * the Jacobians (stc_jac_*.c).
 * Each derivative fills m and dxdt; each output fills m and y (the derivative's terms first, as
 * OpenFAST's StC_CalcOutput does).  All return STC_SEVERE when a result is not finite: an output
 * returns it when any of its outputs is (mode 1 tests its results in registers; the others call
 * stc_outputs_finite, stc_dispatch.c). */
#ifndef STC_MODES_H
#define STC_MODES_H

#include "stc_internal.h"

/* 1 when every output of one mesh point is finite. */
int stc_outputs_finite(const StC_OutputType *y);

/* DOF mode 1, the TMD(I) of the paper (stc_tmd.c). */
int stc_tmd_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                  StC_MiscVarType *m, double dxdt[6]);
int stc_tmd_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                   StC_MiscVarType *m, StC_OutputType *y);

/* StC_CalcOutput of one mesh point in mode 1 after its argument checks: STC_NOT_FINITE (nothing
 * computed) when a parameter, an input it reads or a state is not finite, for the caller to name
 * the field; else stc_tmd_output's status. */
enum { STC_NOT_FINITE = -1 };
int stc_tmd_calc_output(const StC_ParameterType *p, const StC_InputType *u, const StC_ContinuousStateType *x,
                        StC_MiscVarType *m, StC_OutputType *y);

/* stc_tmd_output and stc_tmd_calc_output of a passive deck (stc_tmd_passive) on AVX2 lanes
 * (stc_tmd_avx2.c), for a processor with AVX2 only. */
int stc_tmd_passive_output_avx2(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                                StC_MiscVarType *m, StC_OutputType *y);
int stc_tmd_passive_calc_output_avx2(const StC_ParameterType *p, const StC_InputType *u,
                                     const StC_ContinuousStateType *x, StC_MiscVarType *m, StC_OutputType *y);

/* DOF modes 2 and 3, omni-directional XY and XYZ (stc_omni.c). */
int stc_omni_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                   StC_MiscVarType *m, double dxdt[6]);
int stc_omni_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                    StC_MiscVarType *m, StC_OutputType *y);

/* DOF mode 5, tuned liquid column dampers (stc_tlcd.c). */
int stc_tlcd_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                   StC_MiscVarType *m, double dxdt[6]);
int stc_tlcd_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                    StC_MiscVarType *m, StC_OutputType *y);

/* DOF modes 6 and 7, prescribed and external force: no states (stc_force.c).  The prescribed
 * loads are those of mesh point i (0-based) at time t. */
int stc_force_deriv(const StC_ParameterType *p, const StC_InputType *u, StC_MiscVarType *m,
                    double dxdt[6]);
int stc_prescribed_output(double t, int i, const StC_ParameterType *p, const StC_InputType *u,
                          StC_MiscVarType *m, StC_OutputType *y);
int stc_external_output(const StC_ParameterType *p, const StC_InputType *u, StC_MiscVarType *m,
                        StC_OutputType *y);

#endif
