/* StC_UpdateStates: one step of classical RK4 or ABM4, with the inputs interpolated between the
 * glue code's input time levels (OpenFAST's StC_RK4 / StC_ABM4; the interpolation in
 * stc_interp.c), and the step counter n of OpenFAST's UpdateStates(t, n, ...). */
#include "stc_check.h"
#include "stc_dispatch.h"
#include "stc_fields.h"
#include "stc_integrate.h"
#include "stc_interp.h"

_Static_assert(sizeof(StC_ContinuousStateType) == 6 * sizeof(double) &&
               STC_CONTINUOUSSTATETYPE_N_DOUBLES == 6, "the states of a mesh point are double[6]");

/* f(t, x) for every mesh point; returns the failing point (1-based) or 0. */
static int deriv_all(const StC_ParameterType *p, const StC_InputType *u, const double (*x)[6],
                     StC_MiscVarType *m, double (*f)[6])
{
    for (int i = 0; i < p->NumMeshPts; ++i)
        if (stc_dispatch_deriv(p, &u[i], x[i], &m[i], f[i]) != STC_OK) return i + 1;
    return 0;
}

/* The state of the general step and its work arrays (all on the stack: no allocation). */
typedef struct {
    const StC_ParameterType *p;
    const StC_InputType *const *lev;  /* lev[k]: the mesh points of input level k */
    const double *times;
    int n;
    StC_MiscVarType *m;
} step_ctx;

/* What the derivatives at one input time read. */
typedef struct {
    double tau;
    const StC_InputType *u;
    StC_InputType ui[STC_MAX_POINTS];  /* interpolated inputs, when tau is not a level */
} at_time;

static const StC_InputType *level_at(const StC_InputType *const lev[3], const double *times, int n,
                                     double tau)
{
    const int k = stc_interp_level_index(times, n, tau);
    return k < 0 ? NULL : lev[k];
}

/* Inputs at tau: the level itself when tau is one of the levels (every RK4 stage but the middle
 * one), else interpolated. */
static const at_time *prepare(const step_ctx *c, double tau, at_time *a)
{
    a->tau = tau;
    a->u = level_at(c->lev, c->times, c->n, tau);
    if (!a->u) {
        stc_interp_inputs(c->p, c->lev, c->times, c->n, tau, a->ui);
        a->u = a->ui;
    }
    return a;
}

/* f(tau, x) of every mesh point. */
static int eval(const step_ctx *c, const at_time *a, const double (*x)[6], double (*f)[6], char *msg)
{
    int bad = deriv_all(c->p, a->u, x, c->m, f);
    if (bad)
        return stc_fail(msg, STC_SEVERE, "StC_UpdateStates: t = %g s, mesh point %d: the derivative is "
                        "not finite (the states overflowed: is the step too large?)", a->tau, bad);
    return STC_OK;
}

/* Classical RK4 from t to t + dt, given k1 = f(t, x) (step() has it already). */
static int rk4(const step_ctx *c, double t, double dt, double (*x)[6], const double (*k1)[6], char *msg)
{
    const int np = c->p->NumMeshPts;
    double k2[STC_MAX_POINTS][6], k3[STC_MAX_POINTS][6], k4[STC_MAX_POINTS][6], xt[STC_MAX_POINTS][6];
    int s;
    at_time a;
    prepare(c, t + 0.5 * dt, &a);  /* one interpolation, both middle stages */
    for (int i = 0; i < np; ++i) for (int e = 0; e < 6; ++e) xt[i][e] = x[i][e] + 0.5 * dt * k1[i][e];
    if ((s = eval(c, &a, (const double(*)[6])xt, k2, msg))) return s;
    for (int i = 0; i < np; ++i) for (int e = 0; e < 6; ++e) xt[i][e] = x[i][e] + 0.5 * dt * k2[i][e];
    if ((s = eval(c, &a, (const double(*)[6])xt, k3, msg))) return s;
    prepare(c, t + dt, &a);
    for (int i = 0; i < np; ++i) for (int e = 0; e < 6; ++e) xt[i][e] = x[i][e] + dt * k3[i][e];
    if ((s = eval(c, &a, (const double(*)[6])xt, k4, msg))) return s;
    for (int i = 0; i < np; ++i)
        for (int e = 0; e < 6; ++e)
            x[i][e] += dt / 6.0 * (k1[i][e] + 2.0 * k2[i][e] + 2.0 * k3[i][e] + k4[i][e]);
    return STC_OK;
}

/* Whether f(t_n, x_n) is a new level of the history (a new step, or the first) rather than the
 * rewrite of its newest (a correction of the step the history ends with). */
static int pushes(const StC_OtherStateType *other, int n)
{
    return other[0].n_hist == 0 || n != other[0].n_step;
}

/* Records f(t_n, x_n) as the newest derivative of the history: pushed or rewritten (pushes()). */
static void record_step(StC_OtherStateType *other, int np, int n, const double (*f0)[6])
{
    const int push = pushes(other, n);
    for (int i = 0; i < np; ++i) {
        StC_OtherStateType *o = &other[i];
        if (push) {  /* the levels one older, the oldest first (constant sizes: no library call) */
            for (int k = 2; k >= 0; --k) memcpy(o->xdot_hist[k + 1], o->xdot_hist[k], sizeof o->xdot_hist[k]);
            if (o->n_hist < 4) o->n_hist += 1;
        }
        memcpy(o->xdot_hist[0], f0[i], sizeof o->xdot_hist[0]);
        o->n_step = n;
    }
}

/* Adams-Bashforth-Moulton, fourth order: AB4 predictor, AM4 corrector, from the four derivative
 * levels of the history as record_step will leave it, f0 the newest (OpenFAST's StC_ABM4; its
 * RK4 start-up is in step()); other itself is not changed here. */
static int abm4(const step_ctx *c, double t, double dt, double (*x)[6], const double (*f0)[6],
                const StC_OtherStateType *other, int push, char *msg)
{
    const int np = c->p->NumMeshPts;
    double xp[STC_MAX_POINTS][6], fp[STC_MAX_POINTS][6];
    int s;
    for (int i = 0; i < np; ++i) {
        const double *h[4] = {f0[i], other[i].xdot_hist[1 - push], other[i].xdot_hist[2 - push],
                              other[i].xdot_hist[3 - push]};
        for (int e = 0; e < 6; ++e)
            xp[i][e] = x[i][e] + dt / 24.0 * (55.0 * h[0][e] - 59.0 * h[1][e] + 37.0 * h[2][e] - 9.0 * h[3][e]);
    }
    at_time a;
    if ((s = eval(c, prepare(c, t + dt, &a), (const double(*)[6])xp, fp, msg))) return s;
    for (int i = 0; i < np; ++i) {
        const double *h[3] = {f0[i], other[i].xdot_hist[1 - push], other[i].xdot_hist[2 - push]};
        for (int e = 0; e < 6; ++e)
            x[i][e] += dt / 24.0 * (9.0 * fp[i][e] + 19.0 * h[0][e] - 5.0 * h[1][e] + h[2][e]);
    }
    return STC_OK;
}

/* n against the step the other states record (see StC_UpdateStates in stc_tmdi.h). */
static int check_step(const StC_OtherStateType *other, int n, char *msg)
{
    if (!other || other[0].n_hist == 0) return STC_OK;
    const long long last = other[0].n_step;  /* long long: last + 1 must not overflow */
    if (n == last || n == last + 1) return STC_OK;
    return stc_fail(msg, STC_SEVERE, "StC_UpdateStates: step n = %d after n = %lld; expected %lld (a "
                    "correction of that step) or %lld (the next step)", n, last, last, last + 1);
}

/* One step into x, a local copy, and f(t_n, x_n) into f0 (for the history): ABM4 once the history
 * holds four levels with f0, else RK4 (ABM4's start-up, OpenFAST's n <= 2). */
static int step(const step_ctx *c, double t, int n, double dt, int method, double (*x)[6],
                const StC_OtherStateType *other, double (*f0)[6], char *msg)
{
    int s;
    at_time a;
    if ((s = eval(c, prepare(c, t, &a), (const double(*)[6])x, f0, msg))) return s;
    if (method == STC_METHOD_ABM4) {
        const int push = pushes(other, n);
        if (other[0].n_hist + push >= 4) return abm4(c, t, dt, x, (const double(*)[6])f0, other, push, msg);
    }
    return rk4(c, t, dt, x, (const double(*)[6])f0, msg);
}

int StC_UpdateStates(double t, int n, double dt, const StC_InputType *u, const double *u_times,
                     int n_levels, int interp_order, int method, const StC_ParameterType *p,
                     StC_ContinuousStateType *x, StC_OtherStateType *other, StC_MiscVarType *m,
                     char *msg)
{
    stc_clear(msg);
    if (!p || !u || !u_times || !x || !m)
        return stc_fail(msg, STC_FATAL, "StC_UpdateStates: parameters, inputs, input times, states "
                        "and misc are required");
    static const char who[] = "StC_UpdateStates";
    int s = stc_check_ready(p, who, msg);
    if (s != STC_OK) return s;
    if (!(dt > 0.0) || !isfinite(dt) || !isfinite(t))
        return stc_fail(msg, STC_SEVERE, "StC_UpdateStates: dt = %g s at t = %g s; expected a finite "
                        "step > 0", dt, t);
    if (interp_order != 1 && interp_order != 2)
        return stc_fail(msg, STC_SEVERE, "StC_UpdateStates: interp_order %d; expected 1 (linear) or "
                        "2 (quadratic)", interp_order);
    if (n_levels < interp_order + 1)
        return stc_fail(msg, STC_SEVERE, "StC_UpdateStates: interp_order %d needs %d input levels, "
                        "got %d", interp_order, interp_order + 1, n_levels);
    for (int k = 0; k < interp_order + 1; ++k) {
        if (!isfinite(u_times[k]))
            return stc_fail(msg, STC_SEVERE, "StC_UpdateStates: input time %d is not finite", k + 1);
        for (int l = 0; l < k; ++l)
            if (u_times[k] == u_times[l])
                return stc_fail(msg, STC_SEVERE, "StC_UpdateStates: input levels %d and %d share the "
                                "time %g s", l + 1, k + 1, u_times[k]);
    }
    if (method != STC_METHOD_RK4 && method != STC_METHOD_ABM4)
        return stc_fail(msg, STC_SEVERE, "StC_UpdateStates: method %d; expected %d (RK4) or %d (ABM4)",
                        method, STC_METHOD_RK4, STC_METHOD_ABM4);
    if (method == STC_METHOD_ABM4 && !other)
        return stc_fail(msg, STC_FATAL, "StC_UpdateStates: ABM4 needs the other states");
    /* every number the step reads is finite (stc_check.h): the levels, the states, the history */
    s = stc_check_call(p, u, interp_order + 1, u_times, x, who, t, msg);
    if (s == STC_OK && method == STC_METHOD_ABM4) s = stc_check_history(p, other, who, msg);
    if (s != STC_OK) return s;

    const StC_InputType *lev[3];
    for (int k = 0; k < interp_order + 1; ++k) lev[k] = &u[k * p->NumMeshPts];
    return stc_integrate_step(t, n, dt, lev, u_times, interp_order, method, p, x, other, m, NULL, msg);
}

int stc_integrate_step(double t, int n, double dt, const StC_InputType *const lev[3], const double *u_times,
                       int interp_order, int method, const StC_ParameterType *p, StC_ContinuousStateType *x,
                       StC_OtherStateType *other, StC_MiscVarType *m, stc_fast_step_cache *cache, char *msg)
{
    const int np = p->NumMeshPts;
    int s = check_step(other, n, msg);
    if (s) return s;
    /* computed into a copy and committed on success: a failed step leaves x and other as they were */
    double xs[STC_MAX_POINTS][6], f0[STC_MAX_POINTS][6];  /* StC_ContinuousStateType is double[6] */
    for (int i = 0; i < np; ++i) memcpy(xs[i], x[i].StC_x, sizeof xs[i]);  /* constant size: inline */
    const int push = other ? pushes(other, n) : 1;
    const int abm4 = method == STC_METHOD_ABM4 && other[0].n_hist + push >= 4;
    const int fast = stc_tmd_passive(p);
    if (fast) {
        if (!stc_fast_step(p, lev, u_times, interp_order + 1, t, dt, abm4, push, other, cache, xs, f0)) {
            /* an overflow: the general path's step, which tests each stage and names it */
            for (int i = 0; i < np; ++i) memcpy(xs[i], x[i].StC_x, sizeof xs[i]);
            s = STC_WARNING;
        }
    }
    if (!fast || s == STC_WARNING) {
        step_ctx c = {p, lev, u_times, interp_order + 1, m};
        s = step(&c, t, n, dt, method, xs, other, f0, msg);
        if (s) return s;
    }
    for (int i = 0; i < np; ++i) memcpy(x[i].StC_x, xs[i], sizeof xs[i]);
    if (other) record_step(other, np, n, (const double(*)[6])f0);
    return STC_OK;
}
