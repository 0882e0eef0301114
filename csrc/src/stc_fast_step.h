/* The passive mode-1 step (stc_fast_step.c: the equations of stc_tmd_coef.h, on AVX2 lanes through
 * stc_fast_avx2.h where the processor has them) and the motion's scalars at a stage time, for the
 * general step (stc_integrate.c) and the batch (stc_batch.c). */
#ifndef STC_FAST_STEP_H
#define STC_FAST_STEP_H

#include "stc_tmd_coef.h"

/* The passive mode-1 scalars of the last level of a step (its time tau), which the next step of a
 * run over one series starts from: a run keeps one (valid 0 at first) and passes it to every step. */
typedef struct {
    int valid, cur;  /* kin[cur] holds the scalars at tau */
    double tau;
    stc_kin kin[2][STC_MAX_POINTS];
} stc_fast_step_cache;

/* The passive mode-1 step: x and f0 as the general step leaves them, abm4 when the step is ABM4's
 * (push: whether f0 will be a new history level); 1 when the new states are finite.  The run's
 * cache, or NULL. */
int stc_fast_step(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                  int nl, double t, double dt, int abm4, int push, const StC_OtherStateType *other,
                  stc_fast_step_cache *cache, double (*x)[6], double (*f0)[6]);

/* The passive mode-1 kinematics (stc_tmd_coef.h) of every mesh point at tau from the levels: the
 * level itself when tau is one, else the inputs interpolated (stc_interp_kin). */
void stc_fast_step_kin(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                       int n, double tau, stc_kin *kin);

#endif
