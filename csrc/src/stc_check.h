/* The checks of the public entry points (stc_check.c): an initialised instance, the arguments of a
 * run, and the finiteness of everything a computation reads (parameters, inputs, states, the ABM4
 * history, the results), before anything is computed, so a NaN or an Inf is an error naming its
 * field whatever branch it would have taken (a comparison with NaN is just false).  The deck's
 * own rules are stc_validate.c's. */
#ifndef STC_CHECK_H
#define STC_CHECK_H

#include <stddef.h>

#include "stc_internal.h"

/* Each returns STC_OK, or STC_SEVERE with "<who>: <where>, mesh point i: <field> is not finite"
 * in msg.  <where> is "t = ... s", or "<label> <index> (t = ... s)" for a label (index < 0: none),
 * so a caller can say "input level 2" or "sample 17". */

/* The parameter struct's numbers (stc_fields.h) and the spring table: "parameter K 2". */
int stc_check_params(const StC_ParameterType *p, const char *who, char *msg);

/* The inputs of p->NumMeshPts points that p's mode reads: node P always (every mode but 0 reads
 * it, and one rule for all is simpler than an exception for a mode that computes nothing); node T's
 * acceleration with an inerter (p->NumNodes 2: the inerter's terminal, the only field of T an
 * equation reads); the commands under active control or in DOF mode 7.  "P Orientation". */
int stc_check_inputs(const StC_ParameterType *p, const StC_InputType *u, const char *who,
                     const char *label, int index, double t, char *msg);

/* 1 when stc_check_inputs tests the input field at this byte offset of StC_InputType (node P,
 * node T's acceleration with an inerter, the commands when the mode reads them). */
int stc_check_reads_input(const StC_ParameterType *p, size_t offset);

/* All six states of every point, used or not (a locked axis' state is still an output): "state
 * StC_x 3". */
int stc_check_states(const StC_ParameterType *p, const StC_ContinuousStateType *x, const char *who,
                     const char *label, int index, double t, char *msg);

/* The ABM4 derivative levels the next step reads: "other state xdot_hist 1 4". */
int stc_check_history(const StC_ParameterType *p, const StC_OtherStateType *other, const char *who,
                      char *msg);

/* 1 when the parameters, n_levels levels of inputs (of the mesh points each, as stc_check_inputs
 * reads them) and the states are all finite: one bulk test (stc_check_bulk.h), for stc_check_call
 * and the runs. */
int stc_check_all_finite(const StC_ParameterType *p, const StC_InputType *u, int n_levels,
                         const StC_ContinuousStateType *x);

/* The time of a call: STC_SEVERE with "<who>: time t = ... s is not finite" unless finite. */
int stc_check_time(double t, const char *who, char *msg);

/* Parameters set by StC_Init: STC_FATAL "<who>: parameters not initialised (NumMeshPts = n)" unless
 * 1 <= NumMeshPts <= STC_MAX_POINTS (the caller has tested p against NULL). */
int stc_check_ready(const StC_ParameterType *p, const char *who, char *msg);

/* The check of every entry point that computes (StC_CalcContStateDeriv, StC_CalcOutput, the
 * Jacobians, StC_UpdateStates) on n_levels levels of inputs (level k's mesh points at
 * u + k NumMeshPts, at u_times[k]; u_times NULL for one level at t): t finite, then the bulk test,
 * and only when that fails the parameters, each level and the states (stc_check_fields), to name
 * the first field that is not finite ("input level k" in the message when there are levels). */
int stc_check_fields(const StC_ParameterType *p, const StC_InputType *u, int n_levels, const double *u_times,
                     const StC_ContinuousStateType *x, const char *who, double t, char *msg);
static inline int stc_check_call(const StC_ParameterType *p, const StC_InputType *u, int n_levels,
                                 const double *u_times, const StC_ContinuousStateType *x, const char *who,
                                 double t, char *msg)
{
    if (isfinite(t) && stc_check_all_finite(p, u, n_levels, x)) return STC_OK;  /* inline: every step */
    return stc_check_fields(p, u, n_levels, u_times, x, who, t, msg);
}

/* 1 when every output of one mesh point is finite (the mode files' test of their loads). */
int stc_check_outputs_finite(const StC_OutputType *y);

/* The sampling of a run of n_times samples: every >= 1, samples_per_step 1 or 2, an odd number of
 * samples with two per step; *n_keep the records kept (steps 0, every, 2 every, ...).  The rules
 * of StC_NumKept, StC_Simulate and StC_SimulateBatch. */
int stc_check_sampling(const char *who, int n_times, int samples_per_step, int every, int *n_keep,
                       char *msg);

/* The series, the method and the sampling of a run (at least two samples, t0 and dt > 0 finite,
 * stc_check_sampling); *interp_order becomes the order the run uses (2 with two samples per step,
 * 1 for a series of two samples) and *n_keep the records kept (n_keep may be NULL). */
int stc_check_run(const char *who, const StC_InputSeriesType *u, int method, int *interp_order,
                  int samples_per_step, int every, int *n_keep, char *msg);

#endif
