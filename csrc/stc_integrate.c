/* StC_UpdateStates: one step of classical RK4 or ABM4, with the inputs interpolated between the
 * glue code's input time levels (OpenFAST's StC_RK4 / StC_ABM4 and StC_Input_ExtrapInterp). */
#include <stddef.h>

#include "stc_internal.h"

/* The input struct is all doubles, so its numeric fields interpolate as one flat array. */
#define N_INPUT_DOUBLES ((int)(sizeof(StC_InputType) / sizeof(double)))
typedef char stc_input_is_all_doubles[sizeof(StC_InputType) == 63 * sizeof(double) ? 1 : -1];

/* Lagrange weights of the n time levels at tau (n = 1, 2 or 3). */
static void lagrange(const double *times, int n, double tau, double w[3])
{
    for (int k = 0; k < n; ++k) {
        w[k] = 1.0;
        for (int l = 0; l < n; ++l)
            if (l != k) w[k] *= (tau - times[l]) / (times[k] - times[l]);
    }
}

/* R(tau) = exp(sum_k w_k log(R_k R_0^T)) R_0: rotation-vector interpolation relative to level 0,
 * which stays exact at the levels and well away from the half-turn singularity. */
static void interp_orientation(const double (*const Rk[3])[3], int n, const double w[3],
                               double out[3][3])
{
    int same = 1;
    for (int k = 1; k < n; ++k) same = same && memcmp(Rk[k], Rk[0], 9 * sizeof(double)) == 0;
    if (same) {
        memcpy(out, Rk[0], 9 * sizeof(double));
        return;
    }
    double lam[3] = {0.0, 0.0, 0.0};
    for (int k = 1; k < n; ++k) {
        double rel[3][3], l[3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                rel[i][j] = Rk[k][i][0] * Rk[0][j][0] + Rk[k][i][1] * Rk[0][j][1] +
                            Rk[k][i][2] * Rk[0][j][2];
        stc_dcm_logmap((const double(*)[3])rel, l);
        for (int i = 0; i < 3; ++i) lam[i] += w[k] * l[i];
    }
    double E[3][3];
    stc_dcm_expmap(lam, E);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out[i][j] = E[i][0] * Rk[0][0][j] + E[i][1] * Rk[0][1][j] + E[i][2] * Rk[0][2][j];
}

/* dst[a..b) = sum_k w_k src_k[a..b) over n = 2 or 3 levels, written out so it vectorises. */
static void blend(double *dst, const double *s0, const double *s1, const double *s2, const double w[3],
                  int n, int a, int b)
{
    if (n == 2)
        for (int e = a; e < b; ++e) dst[e] = w[0] * s0[e] + w[1] * s1[e];
    else
        for (int e = a; e < b; ++e) dst[e] = w[0] * s0[e] + w[1] * s1[e] + w[2] * s2[e];
}

/* Inputs of every mesh point at tau from the first `n` levels (2 or 3); the numeric fields as flat
 * arrays.  Without node T its fields are neither read nor interpolated (they are zeroed). */
static void interp_inputs(const StC_ParameterType *p, const StC_InputType *u, const double *times,
                          int n, double tau, StC_InputType *out)
{
    const int np = p->NumMeshPts;
    const int t0 = (int)(offsetof(StC_InputType, T) / sizeof(double));
    const int t1 = t0 + (int)(sizeof(StC_NodeMotionType) / sizeof(double));
    double w[3];
    lagrange(times, n, tau, w);
    for (int i = 0; i < np; ++i) {
        const double *s0 = (const double *)&u[i], *s1 = (const double *)&u[np + i];
        const double *s2 = n == 3 ? (const double *)&u[2 * np + i] : s1;
        double *dst = (double *)&out[i];
        blend(dst, s0, s1, s2, w, n, 0, t0);
        if (p->NumNodes == 2) blend(dst, s0, s1, s2, w, n, t0, t1);
        else memset(&out[i].T, 0, sizeof out[i].T);
        blend(dst, s0, s1, s2, w, n, t1, N_INPUT_DOUBLES);
        const double (*RP[3])[3], (*RT[3])[3];
        for (int k = 0; k < n; ++k) {
            RP[k] = (const double(*)[3])u[k * np + i].P.Orientation;
            RT[k] = (const double(*)[3])u[k * np + i].T.Orientation;
        }
        interp_orientation(RP, n, w, out[i].P.Orientation);
        if (p->NumNodes == 2) interp_orientation(RT, n, w, out[i].T.Orientation);
    }
}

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
    interp_inputs(c->p, c->u, c->times, c->n, tau, c->ui);
    return c->ui;
}

static int eval(const step_ctx *c, double tau, const StC_InputType *ui, const double (*x)[6],
                double (*f)[6], char *msg)
{
    int bad = deriv_all(c->p, ui, x, c->m, f);
    if (bad)
        return stc_fail(msg, STC_ERROR, "StC_UpdateStates: t = %g s, mesh point %d: the derivative is "
                        "not finite (NaN or Inf in the inputs or states)", tau, bad);
    return STC_OK;
}

/* Classical RK4 from t to t + dt; k1 may be given (ABM4 start-up has it already). */
static int rk4(step_ctx *c, double t, double dt, double (*x)[6], const double (*k1_given)[6],
               char *msg)
{
    const int np = c->p->NumMeshPts;
    double k1[STC_MAX_POINTS][6], k2[STC_MAX_POINTS][6], k3[STC_MAX_POINTS][6],
        k4[STC_MAX_POINTS][6], xt[STC_MAX_POINTS][6];
    int s;
    const StC_InputType *ui;
    if (k1_given) memcpy(k1, k1_given, np * sizeof k1[0]);
    else if ((s = eval(c, t, inputs_at(c, t), (const double(*)[6])x, k1, msg))) return s;
    ui = inputs_at(c, t + 0.5 * dt);  /* one interpolation serves both middle stages */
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

/* Adams-Bashforth-Moulton, fourth order: AB4 predictor, AM4 corrector; RK4 until four
 * derivative levels are known (OpenFAST's StC_ABM4). */
static int abm4(step_ctx *c, double t, double dt, double (*x)[6], StC_OtherStateType *other,
                char *msg)
{
    const int np = c->p->NumMeshPts;
    double f0[STC_MAX_POINTS][6];
    int s;
    if ((s = eval(c, t, inputs_at(c, t), (const double(*)[6])x, f0, msg))) return s;
    for (int i = 0; i < np; ++i) {
        StC_OtherStateType *o = &other[i];
        memmove(o->xdot_hist[1], o->xdot_hist[0], 3 * sizeof o->xdot_hist[0]);
        memcpy(o->xdot_hist[0], f0[i], sizeof o->xdot_hist[0]);
        if (o->n_hist < 4) o->n_hist += 1;
    }
    if (other[0].n_hist < 4) return rk4(c, t, dt, x, (const double(*)[6])f0, msg);

    double xp[STC_MAX_POINTS][6], fp[STC_MAX_POINTS][6];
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

int StC_UpdateStates(double t, double dt, const StC_InputType *u, const double *u_times, int n_levels,
                     int interp_order, int method, const StC_ParameterType *p,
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
        return stc_fail(msg, STC_ERROR, "StC_UpdateStates: dt = %g s at t = %g s; expected a finite "
                        "step > 0", dt, t);
    if (interp_order != 1 && interp_order != 2)
        return stc_fail(msg, STC_ERROR, "StC_UpdateStates: interp_order %d; expected 1 (linear) or "
                        "2 (quadratic)", interp_order);
    if (n_levels < interp_order + 1)
        return stc_fail(msg, STC_ERROR, "StC_UpdateStates: interp_order %d needs %d input levels, "
                        "got %d", interp_order, interp_order + 1, n_levels);
    for (int k = 0; k < interp_order + 1; ++k) {
        if (!isfinite(u_times[k]))
            return stc_fail(msg, STC_ERROR, "StC_UpdateStates: input time %d is not finite", k + 1);
        for (int l = 0; l < k; ++l)
            if (u_times[k] == u_times[l])
                return stc_fail(msg, STC_ERROR, "StC_UpdateStates: input levels %d and %d share the "
                                "time %g s", l + 1, k + 1, u_times[k]);
    }
    if (method != STC_METHOD_RK4 && method != STC_METHOD_ABM4)
        return stc_fail(msg, STC_ERROR, "StC_UpdateStates: method %d; expected %d (RK4) or %d (ABM4)",
                        method, STC_METHOD_RK4, STC_METHOD_ABM4);
    if (method == STC_METHOD_ABM4 && !other)
        return stc_fail(msg, STC_FATAL, "StC_UpdateStates: ABM4 needs the other states");

    return stc_step(t, dt, u, u_times, interp_order, method, p, x, other, m, msg);
}

int stc_step(double t, double dt, const StC_InputType *u, const double *u_times, int interp_order,
             int method, const StC_ParameterType *p, StC_ContinuousStateType *x,
             StC_OtherStateType *other, StC_MiscVarType *m, char *msg)
{
    step_ctx c;
    c.p = p;
    c.u = u;
    c.times = u_times;
    c.n = interp_order + 1;
    c.m = m;
    double (*xs)[6] = (double(*)[6])x;  /* StC_ContinuousStateType is exactly double[6] */
    return method == STC_METHOD_RK4 ? rk4(&c, t, dt, xs, NULL, msg) : abm4(&c, t, dt, xs, other, msg);
}
