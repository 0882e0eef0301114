/* The passive mode-1 RK4 has two kernels, the three axes as AVX2 vector lanes where the processor
 * has AVX2 and the scalar one elsewhere (stc_tmd_coef.h), and mode 1's loads are built for AVX2
 * and for any x86-64 (stc_tmd.c).  This program runs a few decks through StC_Simulate and prints
 * every kept state and load, and StC_CalcOutput's loads at some of them; tests/core/test_kernel_paths.py
 * builds it as is and with -DSTC_NO_SIMD_CLONES (the scalar builds only) and compares.  Built with
 * -DSTC_TRACE_KERNELS, it ends with "kernel ..." lines: whether the processor has AVX2 and how many
 * times each AVX2 kernel ran (stc_internal.h's counters, defined here). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "stc_fields.h"
#include "stc_internal.h"
#include "stc_tmdi.h"

#ifdef STC_TRACE_KERNELS
long stc_avx2_calls[STC_TRACE_N];

static void print_kernels(void)
{
#if defined(__x86_64__) && defined(__GNUC__)
    printf("kernel cpu_avx2 %d\n", __builtin_cpu_supports("avx2") ? 1 : 0);
#else
    printf("kernel cpu_avx2 0\n");
#endif
    printf("kernel avx2_rk4 %ld\nkernel avx2_output %ld\nkernel avx2_calc_output %ld\n",
           stc_avx2_calls[STC_TRACE_RK4], stc_avx2_calls[STC_TRACE_OUTPUT],
           stc_avx2_calls[STC_TRACE_CALC_OUTPUT]);
}
#endif

#define N 4001
#define EVERY 50

static void deck(int which, StC_InputFile *in)
{
    memset(in, 0, sizeof *in);
    in->StC_DOF_MODE = STC_DOF_MODE_INDEPT;
    in->StC_X_DOF = 1;
    in->StC_Y_DOF = which != 2;  /* deck 2: y locked */
    in->StC_Z_DOF = which != 1;  /* deck 1: the paper's tower-top TMDI, x and y */
    in->StC_X_M = in->StC_Y_M = in->StC_Z_M = which == 1 ? 322.2 : 2.0e4;
    in->StC_X_K = in->StC_Y_K = in->StC_Z_K = which == 1 ? 399.04e3 : 2.56e4;
    in->StC_X_C = in->StC_Y_C = in->StC_Z_C = which == 1 ? 42.225e3 : 2.5e3;
    if (which == 1) in->StC_X_b = in->StC_Y_b = 322.2e3, in->StC_T_Z = -28.9;
    /* the z mass sags under gravity past its stop (deck 0 and 2): the stop terms run */
    in->StC_X_PSP = in->StC_Y_PSP = in->StC_Z_PSP = 0.5;
    in->StC_X_NSP = in->StC_Y_NSP = in->StC_Z_NSP = -0.5;
    in->StC_X_KS = in->StC_Y_KS = in->StC_Z_KS = 1e6;
    in->StC_X_CS = in->StC_Y_CS = in->StC_Z_CS = 1e4;
    strcpy(in->StC_Z_PreLdC, "none");
}

int main(void)
{
    static double acc_p[N * 3], acc_t[N * 3], omega[N * 3], orient[N * 9];
    for (int k = 0; k < N; ++k) {
        const double t = k * 1e-3, a = 0.02 * sin(0.7 * t), b = 0.01 * cos(1.1 * t);
        acc_p[3 * k] = 3.0 * sin(2.0 * t);
        acc_p[3 * k + 1] = 1.5 * cos(1.3 * t);
        acc_p[3 * k + 2] = 0.2 * sin(3.0 * t);
        for (int c = 0; c < 3; ++c) acc_t[3 * k + c] = 0.68 * acc_p[3 * k + c];
        omega[3 * k] = 0.014 * cos(0.7 * t);
        omega[3 * k + 1] = -0.011 * sin(1.1 * t);
        const double ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b);
        const double R[9] = {ca, 0, -sa, sa * sb, cb, ca * sb, sa * cb, -sb, ca * cb};
        memcpy(&orient[9 * k], R, sizeof R);
    }
    StC_InputSeriesType u;
    memset(&u, 0, sizeof u);
    u.n_times = N;
    u.dt = 1e-3;
    u.acc_p = acc_p;
    u.acc_t = acc_t;
    u.omega_p = omega;
    u.orient_p = orient;
    /* deck 3: the paper's blade TMDI along the span of a blade spinning at 0.79 rad/s, 0.04 rad a
     * step: past the small-angle series of the orientation's interpolation */
    static double spin[N * 9], omega_spin[N * 3];
    for (int k = 0; k < N; ++k) {
        const double a = 0.79 * k * 0.05, c = cos(a), s = sin(a);
        const double R[9] = {1, 0, 0, 0, c, s, 0, -s, c};
        memcpy(&spin[9 * k], R, sizeof R);
        omega_spin[3 * k] = 0.79;
    }
    StC_InputSeriesType us = u;
    us.dt = 0.05;
    us.orient_p = spin;
    us.omega_p = omega_spin;
    /* deck 4: deck 0 with quadratic interpolation; deck 5: deck 1 with semi-active damping (the
     * general path) */
    for (int which = 0; which < 6; ++which) {
        StC_InputFile in;
        deck(which == 3 || which == 5 ? 1 : which == 4 ? 0 : which, &in);
        if (which == 5) {
            in.StC_CMODE = STC_CMODE_SEMI;
            in.StC_SA_MODE = 1;
            in.StC_X_C_HIGH = in.StC_Y_C_HIGH = 80e3;
            in.StC_X_C_LOW = in.StC_Y_C_LOW = 10e3;
        }
        if (which == 3) {  /* the blade TMDI (Sec. 3): z only */
            in.StC_X_DOF = in.StC_Y_DOF = 0;
            in.StC_Z_DOF = 1;
            in.StC_Z_M = 6.84, in.StC_Z_K = 7.518e4, in.StC_Z_C = 5.65e3, in.StC_Z_b = 6.84e3;
            in.StC_Z_PSP = 10.0, in.StC_Z_NSP = -10.0;
        }
        StC_InitInputType init;
        memset(&init, 0, sizeof init);
        init.NumMeshPts = 1;
        init.Gravity[2] = -9.80665;
        for (int i = 0; i < 3; ++i) init.InitRefOrient[0][i][i] = 1.0;
        StC_ParameterType p;
        StC_ContinuousStateType x[1], x_out[N / EVERY + 1], x_last[1];
        static StC_OutputType y_out[N / EVERY + 1];
        StC_OtherStateType other[1];
        StC_InitOutputType io;
        StC_MiscVarType m[1];
        char msg[STC_MSG_LEN];
        if (StC_Init(&in, &init, &p, x, other, &io, msg) >= STC_SEVERE) return printf("init: %s\n", msg), 1;
        memset(other, 0, sizeof other);
        if (StC_Simulate(&p, which == 3 ? &us : &u, NULL, STC_METHOD_RK4, which == 4 ? 2 : 1, 1, EVERY, NULL, x_out, y_out, x_last, other, m, msg)
            >= STC_SEVERE)
            return printf("simulate: %s\n", msg), 1;
        for (int r = 0; r <= (N - 1) / EVERY; ++r) {
            for (int e = 0; e < 6; ++e) printf("deck %d record %d state %d %.17g\n", which, r, e, x_out[r].StC_x[e]);
            const double *y = (const double *)&y_out[r];
            for (int e = 0; e < STC_OUTPUTTYPE_N_DOUBLES; ++e)
                printf("deck %d record %d output %d %.17g\n", which, r, e, y[e]);
        }
        for (int e = 0; e < 6; ++e) printf("deck %d history %d %.17g\n", which, e, other[0].xdot_hist[0][e]);
        /* StC_CalcOutput's own path (the bulk test and the loads in one function) at every 10th record */
        const StC_InputSeriesType *run = which == 3 ? &us : &u;
        for (int r = 0; r <= (N - 1) / EVERY; r += 10) {
            StC_InputType level[1];
            StC_OutputType y[1];
            if (StC_SeriesSample(run, 1, r * EVERY, level, msg) != STC_OK ||
                StC_CalcOutput(r * EVERY * run->dt, level, &p, &x_out[r], m, y, msg) != STC_OK)
                return printf("output: %s\n", msg), 1;
            for (int e = 0; e < STC_OUTPUTTYPE_N_DOUBLES; ++e)
                printf("deck %d calc output %d %d %.17g\n", which, r, e, ((const double *)y)[e]);
        }
    }
#ifdef STC_TRACE_KERNELS
    print_kernels();
#endif
    return 0;
}
