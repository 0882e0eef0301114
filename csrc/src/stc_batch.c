/* StC_SimulateBatch: many devices (parameter sets) through one prescribed input history.
 *
 * Passive mode-1 devices of one mesh point under RK4 (stc_tmd_coef.h) run in blocks of BLOCK
 * devices, each state and constant an array over the block's devices (structure of arrays): the
 * motion's kinematics are computed once per stage time for the whole block, and the RK4 stages
 * are one loop over devices the compiler vectorises.  Every other device runs StC_Simulate.
 * Blocks (or devices) are shared out among threads. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>

#include "stc_check.h"
#include "stc_dispatch.h"
#include "stc_fast_step.h"
#include "stc_nonfinite.h"
#include "stc_ring.h"

enum { BLOCK = 64, MAX_THREADS = 32 };

/* The batch's arguments, shared read-only by the workers. */
typedef struct {
    int n_dev, method, interp_order, samples_per_step, every, n_keep, n_steps, soa;
    const StC_ParameterType *p;
    const StC_InputSeriesType *u;
    const StC_ContinuousStateType *x0;
    StC_ContinuousStateType *x_out, *x_last;
    StC_OutputType *y_out;
} batch;

/* One worker's share (items first, first + stride, ...) and its first error. */
typedef struct {
    const batch *b;
    int first, stride, status, device;
    char msg[STC_MSG_LEN];
} worker;

/* The block's constants and states, axis by axis over its devices: each field of stc_axis
 * (stc_tmd_coef.h: the deck's constants over Meff, MI = M / Meff, ...) as an array over devices, so
 * A = MI cent - KI, D = -CI, B = MI ga - bI d + Z (Eqs. 7, 12, 17); the states q, v. */
typedef struct {
    double MI[3][BLOCK], KI[3][BLOCK], CI[3][BLOCK], bI[3][BLOCK], Z[3][BLOCK];
    double PSP[3][BLOCK], NSP[3][BLOCK], KS[3][BLOCK], CS[3][BLOCK], on[3][BLOCK];
    double q[3][BLOCK], v[3][BLOCK];
    int any[3];  /* an axis some device of the block has enabled (the others' states stay) */
} soa;

/* Device d (0-based) through StC_Simulate: its records at their place in the outputs. */
static int run_device(const batch *b, int d, char *msg)
{
    const int np = b->p[d].NumMeshPts;
    StC_OtherStateType other[STC_MAX_POINTS];
    StC_MiscVarType m[STC_MAX_POINTS];
    memset(other, 0, sizeof other);  /* a fresh start */
    const size_t rec = (size_t)d * b->n_keep * np;
    return StC_Simulate(&b->p[d], b->u, b->x0 ? &b->x0[(size_t)d * np] : NULL, b->method,
                        b->interp_order, b->samples_per_step, b->every, NULL,
                        b->x_out ? &b->x_out[rec] : NULL, b->y_out ? &b->y_out[rec] : NULL,
                        b->x_last ? &b->x_last[(size_t)d * np] : NULL, other, m, msg);
}

/* One RK4 step of every device of the block, axis by axis (the axes are independent), with the one
 * kernel of the single-device step (stc_axis_rk4), inlined into a loop over devices. */
static void soa_rk4(soa *s, int n, double dt, const stc_kin *k0, const stc_kin *km, const stc_kin *k1)
{
    for (int j = 0; j < 3; ++j) {
        if (!s->any[j]) continue;
        for (int e = 0; e < n; ++e) {
            const stc_axis ax = {s->MI[j][e], s->KI[j][e], s->CI[j][e], s->bI[j][e], s->Z[j][e],
                                 s->PSP[j][e], s->NSP[j][e], s->KS[j][e], s->CS[j][e], s->on[j][e]};
            double b0[2], bm[2], b1[2], f0v;
            stc_axis_block(&ax, k0->cent[j], k0->ga[j], k0->d[j], b0);
            stc_axis_block(&ax, km->cent[j], km->ga[j], km->d[j], bm);
            stc_axis_block(&ax, k1->cent[j], k1->ga[j], k1->d[j], b1);
            stc_axis_rk4(&ax, b0, bm, b1, dt, &s->q[j][e], &s->v[j][e], &f0v, 1);
        }
    }
}

/* Each device's stc_axis_of into the block's arrays, and its initial states. */
static void soa_load(soa *s, const batch *b, int d0, int n)
{
    s->any[0] = s->any[1] = s->any[2] = 0;
    for (int e = 0; e < n; ++e) {
        const StC_ParameterType *p = &b->p[d0 + e];
        const double *x = b->x0 ? b->x0[d0 + e].StC_x : p->X0;
        for (int j = 0; j < 3; ++j) {
            stc_axis a;
            stc_axis_of(p, j, &a);
            s->MI[j][e] = a.mI;
            s->KI[j][e] = a.kI;
            s->CI[j][e] = a.cI;
            s->bI[j][e] = a.bI;
            s->Z[j][e] = a.zI;
            s->PSP[j][e] = a.psp;
            s->NSP[j][e] = a.nsp;
            s->KS[j][e] = a.ksI;
            s->CS[j][e] = a.csI;
            s->on[j][e] = a.on;
            s->any[j] |= p->DOF[j] != 0;
            s->q[j][e] = x[2 * j];
            s->v[j][e] = x[2 * j + 1];
        }
    }
}

static void soa_state(const soa *s, int e, StC_ContinuousStateType *x)
{
    for (int j = 0; j < 3; ++j) {
        x->StC_x[2 * j] = s->q[j][e];
        x->StC_x[2 * j + 1] = s->v[j][e];
    }
}

static int soa_finite(const soa *s, int n)
{
    uint64_t bits = 0;
    for (int j = 0; j < 3; ++j) bits |= stc_nonfinite_bits(s->q[j], n) | stc_nonfinite_bits(s->v[j], n);
    return !(bits >> 63);
}

/* Devices d0 .. d0 + n - 1 together; STC_SEVERE on a non-finite state or output, which the caller
 * answers by running the block device by device (StC_Simulate names the step and the field). */
static int run_block(const batch *b, int d0, int n, char *msg)
{
    static const char who[] = "StC_SimulateBatch";
    soa s;
    soa_load(&s, b, d0, n);
    const StC_ParameterType *p = &b->p[d0];
    const StC_InputSeriesType *u = b->u;
    stc_ring ring;
    stc_ring_init(&ring, p, u);
    const StC_InputType *lev[3], *now = NULL;  /* set before use whenever outputs are kept */
    double lev_t[3];
    const double dt = u->dt * b->samples_per_step;
    StC_MiscVarType m[1];
    int rec = 0, st;
    for (int step = 0; step <= b->n_steps; ++step) {
        const int k = step * b->samples_per_step;
        const double t = u->t0 + k * u->dt;
        if (step % b->every == 0 || step == b->n_steps) {
            if (!soa_finite(&s, n)) return STC_SEVERE;
        }
        if (step % b->every == 0) {
            if (b->y_out && (st = stc_ring_take(&ring, p, u, k, &now, who, msg))) return st;
            for (int e = 0; e < n; ++e) {
                const size_t at = (size_t)(d0 + e) * b->n_keep + rec;
                StC_ContinuousStateType x;
                soa_state(&s, e, &x);
                if (b->x_out) b->x_out[at] = x;
                if (b->y_out && (st = stc_dispatch_outputs(t, &b->p[d0 + e], now, &x, m, &b->y_out[at],
                                                           "StC_CalcOutput", msg)))
                    return st;
            }
            ++rec;
        }
        if (step == b->n_steps) break;
        if ((st = stc_ring_levels(&ring, p, u, k, b->samples_per_step, b->interp_order, lev, lev_t, who,
                                  msg)))
            return st;
        stc_kin k0, km, k1;
        const int nl = b->interp_order + 1;
        stc_fast_step_kin(p, lev, lev_t, nl, t, &k0);
        stc_fast_step_kin(p, lev, lev_t, nl, t + 0.5 * dt, &km);
        stc_fast_step_kin(p, lev, lev_t, nl, t + dt, &k1);
        soa_rk4(&s, n, dt, &k0, &km, &k1);
    }
    if (b->x_last)
        for (int e = 0; e < n; ++e) soa_state(&s, e, &b->x_last[d0 + e]);
    return STC_OK;
}

/* A worker's items: blocks of devices (soa) or single devices; stops at its first error. */
static void *work(void *arg)
{
    worker *w = arg;
    const batch *b = w->b;
    const int per = b->soa ? BLOCK : 1, n_items = (b->n_dev + per - 1) / per;
    for (int item = w->first; item < n_items; item += w->stride) {
        const int d0 = item * per, n = b->n_dev - d0 < per ? b->n_dev - d0 : per;
        if (b->soa && run_block(b, d0, n, w->msg) == STC_OK) continue;
        for (int d = d0; d < d0 + n; ++d) {  /* one by one, or a block again to name its error */
            const int s = run_device(b, d, w->msg);
            if (s >= STC_SEVERE) {
                w->status = s;
                w->device = d;
                return NULL;
            }
        }
    }
    return NULL;
}

/* The batch's own checks: every device initialised, of the run's mesh points; the fast path when
 * every device is passive mode 1 of one mesh point with the first's gravity and nodes, under RK4. */
static int check_devices(batch *b, char *msg)
{
    const StC_ParameterType *p0 = &b->p[0];
    b->soa = b->method == STC_METHOD_RK4;
    for (int d = 0; d < b->n_dev; ++d) {
        const StC_ParameterType *p = &b->p[d];
        char why[STC_MSG_LEN];
        int s = stc_check_ready(p, "StC_Simulate", why);
        if (s == STC_OK) s = stc_check_params(p, "StC_Simulate", why);
        if (s != STC_OK) return stc_fail(msg, s, "StC_SimulateBatch: device %d: %s", d + 1, why);
        if (p->NumMeshPts != p0->NumMeshPts)
            return stc_fail(msg, STC_FATAL, "StC_SimulateBatch: device %d has %d mesh points, device 1 "
                            "%d: one input history serves devices of the same mesh", d + 1,
                            p->NumMeshPts, p0->NumMeshPts);
        b->soa = b->soa && stc_tmd_passive(p) && p->NumMeshPts == 1 && p->NumNodes == p0->NumNodes &&
                 memcmp(p->Gravity, p0->Gravity, sizeof p->Gravity) == 0;
    }
    return STC_OK;
}

int StC_SimulateBatch(int n_dev, const StC_ParameterType *p, const StC_InputSeriesType *u,
                      const StC_ContinuousStateType *x0, int method, int interp_order,
                      int samples_per_step, int every, int n_threads, double *t_out,
                      StC_ContinuousStateType *x_out, StC_OutputType *y_out,
                      StC_ContinuousStateType *x_last, char *msg)
{
    static const char who[] = "StC_SimulateBatch";
    stc_clear(msg);
    if (!p || !u) return stc_fail(msg, STC_FATAL, "%s: parameters and input series are required", who);
    if (n_dev < 1) return stc_fail(msg, STC_SEVERE, "%s: %d devices; expected at least 1", who, n_dev);
    batch b = {n_dev, method, interp_order, samples_per_step, every, 0, 0, 0, p, u, x0, x_out, x_last, y_out};
    int s = stc_check_run(who, u, method, &b.interp_order, samples_per_step, every, &b.n_keep, msg);
    if (s == STC_OK) s = check_devices(&b, msg);
    if (s != STC_OK) return s;
    b.n_steps = (u->n_times - 1) / samples_per_step;
    if (t_out)
        for (int r = 0; r < b.n_keep; ++r) t_out[r] = u->t0 + (double)r * every * samples_per_step * u->dt;

    const int per = b.soa ? BLOCK : 1, n_items = (n_dev + per - 1) / per;
    int nt = n_threads < 1 ? 1 : n_threads > MAX_THREADS ? MAX_THREADS : n_threads;
    if (nt > n_items) nt = n_items;
    worker w[MAX_THREADS];  /* on the stack: nothing allocates */
    pthread_t tid[MAX_THREADS];
    int started = 1;
    for (int i = 0; i < nt; ++i) w[i] = (worker){&b, i, nt, STC_OK, -1, ""};
    for (; started < nt; ++started)
        if (pthread_create(&tid[started], NULL, work, &w[started])) break;
    for (int i = started; i < nt; ++i) work(&w[i]);  /* a thread that did not start: done here */
    work(&w[0]);
    for (int i = 1; i < started; ++i) pthread_join(tid[i], NULL);
    int bad = -1;  /* the error of the first failing device */
    for (int i = 0; i < nt; ++i)
        if (w[i].status != STC_OK && (bad < 0 || w[i].device < w[bad].device)) bad = i;
    if (bad >= 0) {
        s = stc_fail(msg, w[bad].status, "%s: device %d: %s", who, w[bad].device + 1, w[bad].msg);
    }
    return s;
}
