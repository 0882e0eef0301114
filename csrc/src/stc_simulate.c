/* StC_Simulate: a whole prescribed-motion history in C, through the same per-step routines a glue
 * code calls (StC_UpdateStates, StC_CalcOutput), writing only the kept records. */
#include <limits.h>

#include "stc_check.h"
#include "stc_dispatch.h"
#include "stc_integrate.h"
#include "stc_ring.h"
#include "stc_validate.h"

int StC_NumKept(int n_times, int samples_per_step, int every, int *n_keep, char *msg)
{
    stc_clear(msg);
    if (!n_keep) return stc_fail(msg, STC_FATAL, "StC_NumKept: n_keep is required");
    *n_keep = 0;
    if (n_times < 1)
        return stc_fail(msg, STC_SEVERE, "StC_NumKept: %d samples; expected at least 1", n_times);
    return stc_check_sampling("StC_NumKept", n_times, samples_per_step, every, n_keep, msg);
}

/* The arguments of a run (stc_check_run; *interp_order the order it uses), and every number it
 * reads before its samples: the parameters and their tables, x0, the history it continues (each
 * input sample is checked as the ring takes it). */
static int check_run(const StC_ParameterType *p, const StC_InputSeriesType *u, const StC_ContinuousStateType *x0,
                     int method, int *interp_order, int samples_per_step, int every,
                     const StC_OtherStateType *other, char *msg)
{
    static const char who[] = "StC_Simulate";
    int status = stc_check_ready(p, who, msg);
    if (status == STC_OK)
        status = stc_check_run(who, u, method, interp_order, samples_per_step, every, NULL, msg);
    if (status == STC_OK) status = stc_check_params(p, who, msg);
    if (status == STC_OK && p->StC_DOF_MODE == STC_DOF_MODE_PRESCRIBED)
        status = stc_validate_prescribed(p->PrescribedForces, p->NumPrescribed, p->NumMeshPts, msg);
    if (status == STC_OK && x0) status = stc_check_states(p, x0, who, "x0", -1, u->t0, msg);
    if (status == STC_OK && method == STC_METHOD_ABM4) status = stc_check_history(p, other, who, msg);
    return status;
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
    static const char who[] = "StC_Simulate";
    const int status = check_run(p, u, x0, method, &interp_order, samples_per_step, every, other, msg);
    if (status != STC_OK) return status;
    const int np = p->NumMeshPts;

    StC_ContinuousStateType x[STC_MAX_POINTS];
    for (int i = 0; i < np; ++i) {
        if (x0) memcpy(x[i].StC_x, x0[i].StC_x, sizeof x[i].StC_x);
        else memcpy(x[i].StC_x, p->X0, sizeof p->X0);
    }
    stc_ring ring;
    stc_ring_init(&ring, p, u);
    stc_fast_step_cache cache = {0};  /* the scalars of a sample, from one step to the next */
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
                if ((s = stc_dispatch_outputs(t, p, now, x, m, &y_out[(size_t)rec * np], "StC_CalcOutput", msg)))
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
        s = stc_integrate_step(t, n0 + step, dt, lev, lev_t, interp_order, method, p, x, other, m, &cache, msg);
        if (s >= STC_SEVERE) return s;
    }
    return STC_OK;
}
