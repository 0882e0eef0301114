/* StC_Simulate: a whole prescribed-motion history in C, through the same per-step routines a glue
 * code calls (StC_UpdateStates, StC_CalcOutput), writing only the kept records. */
#include <limits.h>

#include "stc_diagnose.h"
#include "stc_dispatch.h"
#include "stc_fields.h"
#include "stc_integrate.h"
#include "stc_series.h"
#include "stc_validate.h"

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

int StC_NumKept(int n_times, int samples_per_step, int every, int *n_keep, char *msg)
{
    stc_clear(msg);
    if (!n_keep) return stc_fail(msg, STC_FATAL, "StC_NumKept: n_keep is required");
    *n_keep = 0;
    if (n_times < 1)
        return stc_fail(msg, STC_SEVERE, "StC_NumKept: %d samples; expected at least 1", n_times);
    if (every < 1) return stc_fail(msg, STC_SEVERE, "StC_NumKept: every = %d; expected >= 1", every);
    if (samples_per_step != 1 && samples_per_step != 2)
        return stc_fail(msg, STC_SEVERE, "StC_NumKept: samples_per_step %d; expected 1 or 2",
                        samples_per_step);
    if (samples_per_step == 2 && n_times % 2 == 0)
        return stc_fail(msg, STC_SEVERE, "StC_NumKept: with two samples per step the number of "
                        "samples must be odd (2 n_steps + 1), got %d", n_times);
    const int n_steps = (n_times - 1) / samples_per_step;
    *n_keep = n_steps / every + 1;
    return STC_OK;
}

int StC_Simulate(const StC_ParameterType *p, const StC_InputSeriesType *u,
                 const StC_ContinuousStateType *x0, int method, int interp_order,
                 int samples_per_step, int every, double *t_out, StC_ContinuousStateType *x_out,
                 StC_OutputType *y_out, StC_ContinuousStateType *x_last, StC_OtherStateType *other,
                 StC_MiscVarType *m, char *msg)
{
    stc_clear(msg);
    if (!p || !u || !other || !m)
        return stc_fail(msg, STC_FATAL, "StC_Simulate: parameters, input series, other states and "
                        "misc are required");
    const int np = p->NumMeshPts;
    if (np < 1 || np > STC_MAX_POINTS)
        return stc_fail(msg, STC_FATAL, "StC_Simulate: parameters not initialised");
    static const char who[] = "StC_Simulate";
    int status = stc_check_run(who, u, method, &interp_order, samples_per_step, every, msg);
    if (status != STC_OK) return status;

    /* every number the run reads is finite (stc_diagnose.h): the parameters and their tables,
     * x0, the history it continues, and each input sample as it is taken (below) */
    status = stc_check_params(p, who, msg);
    if (status == STC_OK && p->StC_DOF_MODE == STC_DOF_MODE_PRESCRIBED)
        status = stc_check_prescribed(p->PrescribedForces, p->NumPrescribed, np, msg);
    if (status == STC_OK && x0) status = stc_check_states(p, x0, who, "x0", -1, u->t0, msg);
    if (status == STC_OK && method == STC_METHOD_ABM4) status = stc_check_history(p, other, who, msg);
    if (status != STC_OK) return status;

    StC_ContinuousStateType x[STC_MAX_POINTS];
    for (int i = 0; i < np; ++i) {
        if (x0) memcpy(x[i].StC_x, x0[i].StC_x, sizeof x[i].StC_x);
        else memcpy(x[i].StC_x, p->X0, sizeof p->X0);
    }
    stc_ring ring;
    stc_ring_init(&ring, p, u);
    stc_kin_cache cache = {0};  /* the scalars of a sample, from one step to the next */
    const StC_InputType *lev[3], *now;
    double lev_t[3];
    const int n_steps = (u->n_times - 1) / samples_per_step;
    const double dt = u->dt * samples_per_step;
    int rec = 0;
    /* the step counter n of StC_UpdateStates: 0 on a fresh history, else on from the last step */
    if (other[0].n_hist && other[0].n_step > INT_MAX - 1 - n_steps)
        return stc_fail(msg, STC_SEVERE, "StC_Simulate: the history's step counter %d cannot go on "
                        "for %d steps", other[0].n_step, n_steps);
    const int n0 = other[0].n_hist ? other[0].n_step + 1 : 0;
    for (int step = 0; step <= n_steps; ++step) {
        const int k = step * samples_per_step;  /* the sample at this step's start */
        const double t = u->t0 + k * u->dt;
        int s;
        if (step % every == 0) {
            if (t_out) t_out[rec] = t;
            if (x_out) memcpy(&x_out[(size_t)rec * np], x, np * sizeof x[0]);
            if (y_out) {  /* StC_CalcOutput on inputs and states checked already */
                if ((s = stc_ring_take(&ring, p, u, k, &now, who, msg))) return s;
                if ((s = stc_check_states(p, x, who, NULL, -1, t, msg))) return s;
                if ((s = stc_outputs(t, p, now, x, m, &y_out[(size_t)rec * np], "StC_CalcOutput", msg)))
                    return s;
            }
            ++rec;
        }
        if (step == n_steps) {
            if (x_last) memcpy(x_last, x, np * sizeof x[0]);
            break;
        }
        if ((s = stc_ring_levels(&ring, p, u, k, samples_per_step, interp_order, lev, lev_t, who, msg)))
            return s;
        /* the arguments of StC_UpdateStates were checked above, once for the whole history */
        s = stc_step(t, n0 + step, dt, lev, lev_t, interp_order, method, p, x, other, m, &cache, msg);
        if (s >= STC_SEVERE) return s;
    }
    return STC_OK;
}
