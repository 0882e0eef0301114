/* StC_UpdateStates: one step of classical RK4 or ABM4, with the inputs interpolated between the
 * glue code's input time levels (OpenFAST's StC_RK4 / StC_ABM4; the interpolation in
 * stc_interp.c), and the step counter n of OpenFAST's UpdateStates(t, n, ...). */
#include "stc_diagnose.h"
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
        if (stc_deriv_point(p, &u[i], x[i], &m[i], f[i]) != STC_OK) return i + 1;
    return 0;
}

/* The state of the step and its work arrays (all on the stack: no allocation). */
typedef struct {
    const StC_ParameterType *p;
    const StC_InputType *u;
    const double *times;
    int n;
    StC_MiscVarType *m;
    StC_InputType ui[STC_MAX_POINTS];
} step_ctx;

/* Inputs at tau: the level itself when tau is one of the levels (every RK4 stage but the middle
 * one; "is" allows for the rounding of t + dt against the level's own time), else interpolated
 * into the context's work array. */
static const StC_InputType *inputs_at(step_ctx *c, double tau)
{
    const int np = c->p->NumMeshPts;
    const double tol = 1e-9 * fabs(c->times[1] - c->times[0]);
    for (int k = 0; k < c->n; ++k)
        if (fabs(tau - c->times[k]) <= tol) return &c->u[k * np];
    stc_interp_inputs(c->p, c->u, c->times, c->n, tau, c->ui);
    return c->ui;
}

static int eval(const step_ctx *c, double tau, const StC_InputType *ui, const double (*x)[6],
                double (*f)[6], char *msg)
{
    int bad = deriv_all(c->p, ui, x, c->m, f);
    if (bad)
        return stc_fail(msg, STC_SEVERE, "StC_UpdateStates: t = %g s, mesh point %d: the derivative is "
                        "not finite (the states overflowed: is the step too large?)", tau, bad);
    return STC_OK;
}

/* Classical RK4 from t to t + dt, given k1 = f(t, x) (step() has it already). */
static int rk4(step_ctx *c, double t, double dt, double (*x)[6], const double (*k1)[6], char *msg)
{
    const int np = c->p->NumMeshPts;
    double k2[STC_MAX_POINTS][6], k3[STC_MAX_POINTS][6], k4[STC_MAX_POINTS][6], xt[STC_MAX_POINTS][6];
    int s;
    const StC_InputType *ui = inputs_at(c, t + 0.5 * dt);  /* one interpolation, both middle stages */
    for (int i = 0; i < np; ++i) for (int e = 0; e < 6; ++e) xt[i][e] = x[i][e] + 0.5 * dt * k1[i][e];
    if ((s = eval(c, t + 0.5 * dt, ui, (const double(*)[6])xt, k2, msg))) return s;
    for (int i = 0; i < np; ++i) for (int e = 0; e < 6; ++e) xt[i][e] = x[i][e] + 0.5 * dt * k2[i][e];
    if ((s = eval(c, t + 0.5 * dt, ui, (const double(*)[6])xt, k3, msg))) return s;
    ui = inputs_at(c, t + dt);
    for (int i = 0; i < np; ++i) for (int e = 0; e < 6; ++e) xt[i][e] = x[i][e] + dt * k3[i][e];
    if ((s = eval(c, t + dt, ui, (const double(*)[6])xt, k4, msg))) return s;
    for (int i = 0; i < np; ++i)
        for (int e = 0; e < 6; ++e)
            x[i][e] += dt / 6.0 * (k1[i][e] + 2.0 * k2[i][e] + 2.0 * k3[i][e] + k4[i][e]);
    return STC_OK;
}

/* Records f(t_n, x_n) as the newest derivative of the history: pushed for a new step (or the
 * first), rewritten for a correction of the step the history already ends with. */
static void record_step(StC_OtherStateType *other, int np, int n, const double (*f0)[6])
{
    const int push = other[0].n_hist == 0 || n != other[0].n_step;
    for (int i = 0; i < np; ++i) {
        StC_OtherStateType *o = &other[i];
        if (push) {
            memmove(o->xdot_hist[1], o->xdot_hist[0], 3 * sizeof o->xdot_hist[0]);
            if (o->n_hist < 4) o->n_hist += 1;
        }
        memcpy(o->xdot_hist[0], f0[i], sizeof o->xdot_hist[0]);
        o->n_step = n;
    }
}

/* Adams-Bashforth-Moulton, fourth order: AB4 predictor, AM4 corrector, from the four derivative
 * levels of the history (OpenFAST's StC_ABM4; its RK4 start-up is in step()). */
static int abm4(step_ctx *c, double t, double dt, double (*x)[6], const StC_OtherStateType *other,
                char *msg)
{
    const int np = c->p->NumMeshPts;
    double xp[STC_MAX_POINTS][6], fp[STC_MAX_POINTS][6];
    int s;
    for (int i = 0; i < np; ++i) {
        const double (*h)[6] = (const double(*)[6])other[i].xdot_hist;
        for (int e = 0; e < 6; ++e)
            xp[i][e] = x[i][e] + dt / 24.0 * (55.0 * h[0][e] - 59.0 * h[1][e] + 37.0 * h[2][e] - 9.0 * h[3][e]);
    }
    if ((s = eval(c, t + dt, inputs_at(c, t + dt), (const double(*)[6])xp, fp, msg))) return s;
    for (int i = 0; i < np; ++i) {
        const double (*h)[6] = (const double(*)[6])other[i].xdot_hist;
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

/* One step into x and other, both local copies: f(t_n, x_n) into the history, then ABM4 once the
 * history holds four levels, else RK4 (ABM4's start-up, OpenFAST's n <= 2). */
static int step(step_ctx *c, double t, int n, double dt, int method, double (*x)[6],
                StC_OtherStateType *other, char *msg)
{
    double f0[STC_MAX_POINTS][6];
    int s;
    if ((s = eval(c, t, inputs_at(c, t), (const double(*)[6])x, f0, msg))) return s;
    if (other) record_step(other, c->p->NumMeshPts, n, (const double(*)[6])f0);
    if (method == STC_METHOD_ABM4 && other[0].n_hist == 4) return abm4(c, t, dt, x, other, msg);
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
    if (p->NumMeshPts < 1 || p->NumMeshPts > STC_MAX_POINTS)
        return stc_fail(msg, STC_FATAL, "StC_UpdateStates: parameters not initialised");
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
    /* every number the step reads is finite (stc_diagnose.h): the levels, the states, the history */
    static const char who[] = "StC_UpdateStates";
    int s = stc_check_params(p, who, msg);
    for (int k = 0; k < interp_order + 1 && s == STC_OK; ++k)
        s = stc_check_inputs(p, &u[k * p->NumMeshPts], who, "input level", k + 1, u_times[k], msg);
    if (s == STC_OK) s = stc_check_states(p, x, who, NULL, -1, t, msg);
    if (s == STC_OK && method == STC_METHOD_ABM4) s = stc_check_history(p, other, who, msg);
    if (s != STC_OK) return s;

    return stc_step(t, n, dt, u, u_times, interp_order, method, p, x, other, m, msg);
}

int stc_step(double t, int n, double dt, const StC_InputType *u, const double *u_times,
             int interp_order, int method, const StC_ParameterType *p, StC_ContinuousStateType *x,
             StC_OtherStateType *other, StC_MiscVarType *m, char *msg)
{
    const int np = p->NumMeshPts;
    int s = check_step(other, n, msg);
    if (s) return s;
    step_ctx c;
    c.p = p;
    c.u = u;
    c.times = u_times;
    c.n = interp_order + 1;
    c.m = m;
    /* computed into copies and committed on success: a failed step leaves x and other as they were */
    double xs[STC_MAX_POINTS][6];  /* StC_ContinuousStateType is exactly double[6] */
    StC_OtherStateType os[STC_MAX_POINTS];
    memcpy(xs, x, np * sizeof xs[0]);
    if (other) memcpy(os, other, np * sizeof os[0]);
    if ((s = step(&c, t, n, dt, method, xs, other ? os : NULL, msg))) return s;
    memcpy(x, xs, np * sizeof xs[0]);
    if (other) memcpy(other, os, np * sizeof os[0]);
    return STC_OK;
}
