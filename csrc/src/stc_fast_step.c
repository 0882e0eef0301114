/* The passive mode-1 step (stc_fast_step.h). */
#include "stc_fast_avx2.h"
#include "stc_fast_step.h"
#include "stc_interp.h"
#include "stc_nonfinite.h"

/* The scalars at tau of the level l (l >= 0) or between the levels. */
static void kin_of(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                   int n, double tau, int l, stc_kin *kin)
{
    if (l < 0) {
        stc_interp_kin(p, lev, times, n, tau, kin);
        return;
    }
    for (int i = 0; i < p->NumMeshPts; ++i) stc_kin_level(p, &lev[l][i], &kin[i]);
}

void stc_fast_step_kin(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                       int n, double tau, stc_kin *kin)
{
    kin_of(p, lev, times, n, tau, stc_interp_level_index(times, n, tau), kin);
}

/* RK4 of every mesh point's enabled axes from the scalars at t, t + dt/2 and t + dt. */
static void fast_rk4_scalar(const StC_ParameterType *p, const stc_kin *k0, const stc_kin *km,
                            const stc_kin *k1, double dt, double (*x)[6], double (*f0)[6])
{
    for (int j = 0; j < 3; ++j) {
        stc_axis ax;
        stc_axis_of(p, j, &ax);
        for (int i = 0; i < p->NumMeshPts; ++i) {
            if (!p->DOF[j]) {
                f0[i][2 * j] = f0[i][2 * j + 1] = 0.0;
                continue;
            }
            double b0[2], bm[2], b1[2];
            stc_axis_block(&ax, k0[i].cent[j], k0[i].ga[j], k0[i].d[j], b0);
            stc_axis_block(&ax, km[i].cent[j], km[i].ga[j], km[i].d[j], bm);
            stc_axis_block(&ax, k1[i].cent[j], k1[i].ga[j], k1[i].d[j], b1);
            f0[i][2 * j] = x[i][2 * j + 1];
            stc_axis_rk4(&ax, b0, bm, b1, dt, &x[i][2 * j], &x[i][2 * j + 1], &f0[i][2 * j + 1], 0);
        }
    }
}

/* 1 when the new states are finite. */
static int fast_rk4(const StC_ParameterType *p, const stc_kin *k0, const stc_kin *km, const stc_kin *k1,
                    double dt, double (*x)[6], double (*f0)[6])
{
    fast_rk4_scalar(p, k0, km, k1, dt, x, f0);
    return stc_all_finite(&x[0][0], 6 * p->NumMeshPts);
}

/* ABM4 (abm4() of stc_integrate.c) of every mesh point's enabled axes from the scalars at t and
 * t + dt and the history as record_step will leave it. */
static void fast_abm4(const StC_ParameterType *p, const stc_kin *k0, const stc_kin *k1, double dt,
                      const StC_OtherStateType *other, int push, double (*x)[6], double (*f0)[6])
{
    for (int j = 0; j < 3; ++j) {
        stc_axis ax;
        stc_axis_of(p, j, &ax);
        const int r = 2 * j, s = 2 * j + 1;
        for (int i = 0; i < p->NumMeshPts; ++i) {
            if (!p->DOF[j]) {
                f0[i][r] = f0[i][s] = 0.0;
                continue;
            }
            double b0[2], b1[2];
            stc_axis_block(&ax, k0[i].cent[j], k0[i].ga[j], k0[i].d[j], b0);
            stc_axis_block(&ax, k1[i].cent[j], k1[i].ga[j], k1[i].d[j], b1);
            const double *h1 = other[i].xdot_hist[1 - push], *h2 = other[i].xdot_hist[2 - push],
                         *h3 = other[i].xdot_hist[3 - push];
            double *q = &x[i][r], *v = &x[i][s];
            const double fq = *v, fv = stc_axis_acc(&ax, b0, *q, *v, 0);
            const double qp = *q + dt / 24.0 * (55.0 * fq - 59.0 * h1[r] + 37.0 * h2[r] - 9.0 * h3[r]);
            const double vp = *v + dt / 24.0 * (55.0 * fv - 59.0 * h1[s] + 37.0 * h2[s] - 9.0 * h3[s]);
            const double pq = vp, pv = stc_axis_acc(&ax, b1, qp, vp, 0);
            *q += dt / 24.0 * (9.0 * pq + 19.0 * fq - 5.0 * h1[r] + h2[r]);
            *v += dt / 24.0 * (9.0 * pv + 19.0 * fv - 5.0 * h1[s] + h2[s]);
            f0[i][r] = fq;
            f0[i][s] = fv;
        }
    }
}

#if STC_X86_DISPATCH
/* The scalars of every mesh point at tau on the lanes (stc_fast_avx2.h): of a level, or between
 * two; three levels through the scalar code (the same numbers). */
STC_AVX2 void kin_avx2(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                       int n, double tau, int l, stc_kin *kin)
{
    if (l >= 0) {
        for (int i = 0; i < p->NumMeshPts; ++i) stc_v4_kin_level(p, &lev[l][i], &kin[i]);
    } else if (n == 2) {
        double w[3];
        stc_lagrange(times, 2, tau, w);
        for (int i = 0; i < p->NumMeshPts; ++i) stc_v4_kin_interp2(p, &lev[0][i], &lev[1][i], w, &kin[i]);
    } else {
        stc_interp_kin(p, lev, times, n, tau, kin);
    }
}

/* RK4 with the three axes as the lanes of one AVX2 vector (stc_fast_avx2.h), the scalars at t
 * (k0, computed here unless given: l0 >= -1) and t + dt (k1, level l1) on the lanes too. */
__attribute__((target("avx2"))) static int fast_rk4_avx2(const StC_ParameterType *p,
                                                        const StC_InputType *const lev[3],
                                                        const double *times, int nl, double t, double dt,
                                                        int need_k0, int l0, int l1, stc_kin *k0,
                                                        stc_kin *k1, double (*x)[6], double (*f0)[6])
{
    stc_kin km[STC_MAX_POINTS];
    STC_TRACE_AVX2(STC_TRACE_RK4);
    if (need_k0) kin_avx2(p, lev, times, nl, t, l0, k0);
    kin_avx2(p, lev, times, nl, t + dt, l1, k1);
    kin_avx2(p, lev, times, nl, t + 0.5 * dt, stc_interp_level_index(times, nl, t + 0.5 * dt), km);
    stc_axes ax;
    stc_axes_of(p, &ax);
    int ok = 1;
    for (int i = 0; i < p->NumMeshPts; ++i) ok &= stc_axes_rk4(&ax, &k0[i], &km[i], &k1[i], dt, x[i], f0[i]);
    return ok;
}
#endif

/* The passive mode-1 step (stc_tmd_coef.h): the motion's scalars of every mesh point at the stage
 * times (at t the cache's, when it holds that level), then RK4 or ABM4 axis by axis (the axes are
 * independent; a locked axis keeps its states and has f0 = 0).  1 when the new states are
 * finite (stc_integrate_step then runs the general path's step, which names the overflow). */
int stc_fast_step(const StC_ParameterType *p, const StC_InputType *const lev[3], const double *times,
                  int nl, double t, double dt, int abm4, int push, const StC_OtherStateType *other,
                  stc_fast_step_cache *cache, double (*x)[6], double (*f0)[6])
{
    stc_kin own[2][STC_MAX_POINTS];
    stc_kin (*kin)[STC_MAX_POINTS] = cache ? cache->kin : own;  /* [cur]: at t, [!cur]: at t + dt */
    const int cur = cache ? cache->cur : 0;
    const int l0 = stc_interp_level_index(times, nl, t), l1 = stc_interp_level_index(times, nl, t + dt);
    const int need_k0 = !(cache && cache->valid && l0 >= 0 && cache->tau == times[l0]);
    int ok;
#if STC_X86_DISPATCH
    if (!abm4 && __builtin_cpu_supports("avx2"))
        ok = fast_rk4_avx2(p, lev, times, nl, t, dt, need_k0, l0, l1, kin[cur], kin[!cur], x, f0);
    else
#endif
    {
        if (need_k0) kin_of(p, lev, times, nl, t, l0, kin[cur]);
        kin_of(p, lev, times, nl, t + dt, l1, kin[!cur]);
        if (abm4) {
            fast_abm4(p, kin[cur], kin[!cur], dt, other, push, x, f0);
            ok = stc_all_finite(&x[0][0], 6 * p->NumMeshPts);
        } else {
            stc_kin km[STC_MAX_POINTS];
            stc_fast_step_kin(p, lev, times, nl, t + 0.5 * dt, km);
            ok = fast_rk4(p, kin[cur], km, kin[!cur], dt, x, f0);
        }
    }
    if (cache) {  /* the level at t + dt starts the next step */
        cache->valid = l1 >= 0;
        cache->tau = l1 >= 0 ? times[l1] : 0.0;
        cache->cur = !cur;
    }
    return ok;
}
