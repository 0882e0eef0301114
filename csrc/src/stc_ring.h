/* The input levels of a run's steps, sliding along a ring of samples (stc_ring.c), for StC_Simulate
 * and StC_SimulateBatch. */
#ifndef STC_RING_H
#define STC_RING_H

#include "stc_internal.h"

/* The samples of the levels in use, three slots: each sample is taken from the series and checked
 * (stc_check_inputs, "sample k") once, and read through pointers, so nothing is copied from slot
 * to slot.  The slots start with every field the series does not give (zeros, the identity for an
 * orientation); a sample then copies and tests only the fields given that the mode reads
 * (stc_check_reads_input: the others are never read, and stay as they started).  Set up with
 * stc_ring_init. */
typedef struct {
    StC_InputType slot[3][STC_MAX_POINTS];
    int sample[3];
    int n_fields;              /* the series' fields given and read: */
    const double *src[32];     /* the field's samples (n doubles per mesh point) */
    int at[32], n[32];         /* its place in StC_InputType (in doubles) and its length */
} stc_ring;

void stc_ring_init(stc_ring *r, const StC_ParameterType *p, const StC_InputSeriesType *u);

/* Sample k into its slot (k % 3) of the ring, checked (stc_ring_take when the slot holds another). */
int stc_ring_fill(stc_ring *r, const StC_ParameterType *p, const StC_InputSeriesType *u, int k,
                  const char *who, char *msg);

/* The mesh points of sample k (*out), taken into the ring unless it holds them already (inline:
 * every step asks for a sample it holds). */
static inline int stc_ring_take(stc_ring *r, const StC_ParameterType *p, const StC_InputSeriesType *u,
                                int k, const StC_InputType **out, const char *who, char *msg)
{
    const int slot = k % 3;  /* a step's levels are at most three consecutive samples */
    if (r->sample[slot] != k) {
        const int s = stc_ring_fill(r, p, u, k, who, msg);
        if (s != STC_OK) return s;
    }
    *out = r->slot[slot];
    return STC_OK;
}

/* The levels of the step that starts at sample k (lev[interp_order + 1], their times lev_t):
 * linear through k, k+1; quadratic through k-1, k, k+1 (k, k+1, k+2 on the first step); with two
 * samples per step through k, k+1, k+2. */
int stc_ring_levels(stc_ring *r, const StC_ParameterType *p, const StC_InputSeriesType *u, int k,
                    int samples_per_step, int interp_order, const StC_InputType *lev[3],
                    double lev_t[3], const char *who, char *msg);

#endif
