/* The loads of a passive mode-1 deck on AVX2 lanes (stc_tmd_avx2.c), for a processor with AVX2
 * only; stc_tmd.c chooses. */
#ifndef STC_TMD_AVX2_H
#define STC_TMD_AVX2_H

#include "stc_internal.h"

/* stc_tmd_output and stc_tmd_calc_output of a passive deck (stc_tmd_passive). */
int stc_tmd_avx2_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                        StC_MiscVarType *m, StC_OutputType *y);
int stc_tmd_avx2_calc_output(const StC_ParameterType *p, const StC_InputType *u,
                             const StC_ContinuousStateType *x, StC_MiscVarType *m, StC_OutputType *y);

#endif
