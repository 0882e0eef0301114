/* Finiteness of everything a computation reads (parameters, inputs, states, the ABM4 history),
 * checked at the public entry points before anything is computed, so a NaN or an Inf is an error
 * naming its field whatever branch it would have taken (a comparison with NaN is just false). */
#ifndef STC_DIAGNOSE_H
#define STC_DIAGNOSE_H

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
int stc_reads_input(const StC_ParameterType *p, size_t offset);

/* All six states of every point, used or not (a locked axis' state is still an output): "state
 * StC_x 3". */
int stc_check_states(const StC_ParameterType *p, const StC_ContinuousStateType *x, const char *who,
                     const char *label, int index, double t, char *msg);

/* The ABM4 derivative levels the next step reads: "other state xdot_hist 1 4". */
int stc_check_history(const StC_ParameterType *p, const StC_OtherStateType *other, const char *who,
                      char *msg);

/* 1 when the parameters, n_levels levels of inputs (of the mesh points each, as stc_check_inputs
 * reads them) and the states are all finite: one bulk test, for the entry points to run before the
 * checks above, which then run only to name the field. */
int stc_all_finite_call(const StC_ParameterType *p, const StC_InputType *u, int n_levels,
                        const StC_ContinuousStateType *x);

/* The time of a call: STC_SEVERE with "<who>: time t = ... s is not finite" unless finite. */
int stc_check_time(double t, const char *who, char *msg);

/* A call on one level of inputs (StC_CalcContStateDeriv, StC_CalcOutput, the Jacobians): the bulk
 * test, then, when it fails, the parameters, the inputs and the states, to name the first field
 * that is not finite. */
int stc_check_call(const StC_ParameterType *p, const StC_InputType *u, const StC_ContinuousStateType *x,
                   const char *who, double t, char *msg);

#endif
