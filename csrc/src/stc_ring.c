/* The ring of a run's input levels (stc_ring.h) and StC_SeriesSample, which fills its slots. */
#include <stddef.h>

#include "stc_check.h"
#include "stc_fields.h"
#include "stc_ring.h"

/* n doubles of sample `at` of a series field into dst; NULL means zeros, or the identity for an
 * orientation (n = 9). */
static void copy_sample(double *dst, const double *src, size_t at, int n)
{
    if (src) {
        memcpy(dst, src + (size_t)n * at, n * sizeof(double));
        return;
    }
    for (int k = 0; k < n; ++k) dst[k] = n == 9 ? (k % 4 == 0) : 0.0;
}

int StC_SeriesSample(const StC_InputSeriesType *u, int np, int k, StC_InputType *out, char *msg)
{
    stc_clear(msg);
    if (!u || !out) return stc_fail(msg, STC_FATAL, "StC_SeriesSample: the series and the output are required");
    if (np < 1 || np > STC_MAX_POINTS)
        return stc_fail(msg, STC_SEVERE, "StC_SeriesSample: %d mesh points; expected 1 to %d", np,
                        STC_MAX_POINTS);
    if (k < 0 || k >= u->n_times)
        return stc_fail(msg, STC_SEVERE, "StC_SeriesSample: sample %d of %d; expected 0 to %d", k,
                        u->n_times, u->n_times - 1);
    for (int i = 0; i < np; ++i) {
        const size_t at = (size_t)k * np + i;
        StC_InputType *o = &out[i];
#define COPY(series, field, n) copy_sample((double *)&o->field, u->series, at, n);
        STC_INPUTSERIESTYPE_TARGETS(COPY)
#undef COPY
    }
    return STC_OK;
}

#define ONE(series, field, len) +1
_Static_assert(0 STC_INPUTSERIESTYPE_TARGETS(ONE) <= (int)(sizeof ((stc_ring *)0)->src / sizeof(double *)),
               "the ring lists every series field");
#undef ONE

void stc_ring_init(stc_ring *r, const StC_ParameterType *p, const StC_InputSeriesType *u)
{
    r->n_fields = 0;
#define FIELD(series, field, len)                                                       \
    if (u->series && stc_check_reads_input(p, offsetof(StC_InputType, field))) {              \
        r->src[r->n_fields] = u->series;                                                \
        r->at[r->n_fields] = (int)(offsetof(StC_InputType, field) / sizeof(double));    \
        r->n[r->n_fields++] = len;                                                      \
    }
    STC_INPUTSERIESTYPE_TARGETS(FIELD)
#undef FIELD
    for (int s = 0; s < 3; ++s) {
        r->sample[s] = -1;
        StC_SeriesSample(u, p->NumMeshPts, 0, r->slot[s], NULL);  /* the fields not given */
    }
}

/* One field of every mesh point of a sample (n doubles each, at double offset `at` of the inputs)
 * into the slot, its numbers' non-finite bits (stc_nonfinite_bits) ORed into *carry one by one:
 * three or nine numbers are too few for a vector loop's set-up and reduction to pay. */
static inline void take_field(StC_InputType *slot, int np, int at, const double *src, const int n,
                              uint64_t *carry)
{
    for (int i = 0; i < np; ++i) {
        memcpy((double *)&slot[i] + at, src + i * n, n * sizeof(double));
        for (int e = 0; e < n; ++e) {
            uint64_t b;
            memcpy(&b, &src[i * n + e], sizeof b);
            *carry |= (b & UINT64_C(0x7fffffffffffffff)) + UINT64_C(0x0010000000000000);
        }
    }
}

int stc_ring_fill(stc_ring *r, const StC_ParameterType *p, const StC_InputSeriesType *u, int k,
                  const char *who, char *msg)
{
    const int slot = k % 3, np = p->NumMeshPts;
    uint64_t bits = 0;
    r->sample[slot] = -1;
    for (int f = 0; f < r->n_fields; ++f) {
        const double *src = r->src[f] + (size_t)k * np * r->n[f];
        /* a vector or a matrix: constant sizes, so no library call and an unrolled test */
        if (r->n[f] == 3) take_field(r->slot[slot], np, r->at[f], src, 3, &bits);
        else take_field(r->slot[slot], np, r->at[f], src, 9, &bits);
    }
    if (bits >> 63) {  /* name the field */
        const int s = stc_check_inputs(p, r->slot[slot], who, "sample", k, u->t0 + k * u->dt, msg);
        if (s != STC_OK) return s;
    }
    r->sample[slot] = k;
    return STC_OK;
}

int stc_ring_levels(stc_ring *r, const StC_ParameterType *p, const StC_InputSeriesType *u, int k,
                    int samples_per_step, int interp_order, const StC_InputType *lev[3],
                    double lev_t[3], const char *who, char *msg)
{
    int first = k;
    if (samples_per_step == 1 && interp_order == 2) first = k == 0 ? 0 : k - 1;
    for (int l = 0; l < interp_order + 1; ++l) {
        const int s = stc_ring_take(r, p, u, first + l, &lev[l], who, msg);
        if (s != STC_OK) return s;
        lev_t[l] = u->t0 + (first + l) * u->dt;
    }
    return STC_OK;
}
