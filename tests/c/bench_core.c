#define _POSIX_C_SOURCE 200809L
/* Benchmark of the C core: ns per derivative + output call per mesh point, and a 500 s RK4
 * simulate at dt = 5e-4 (1,000,001 samples, two TMDI axes), both in plain C. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "stc_tmdi.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void tower_tmdi(StC_InputFile *in)
{
    memset(in, 0, sizeof *in);
    in->StC_DOF_MODE = STC_DOF_MODE_INDEPT;
    in->StC_X_DOF = in->StC_Y_DOF = 1;
    in->StC_X_M = in->StC_Y_M = 322.2;
    in->StC_X_K = in->StC_Y_K = 399.04e3;
    in->StC_X_C = in->StC_Y_C = 42.225e3;
    in->StC_X_b = in->StC_Y_b = 322.2e3;
    in->StC_T_Z = -28.9;
    strcpy(in->StC_Z_PreLdC, "none");
}

int main(void)
{
    StC_InputFile in;
    StC_InitInputType init;
    StC_ParameterType p;
    StC_ContinuousStateType x[1], dxdt[1];
    StC_OtherStateType other[1];
    StC_InitOutputType io;
    StC_MiscVarType m[1];
    StC_InputType u[1];
    StC_OutputType y[1];
    char msg[STC_MSG_LEN];
    tower_tmdi(&in);
    memset(&init, 0, sizeof init);
    init.NumMeshPts = 1;
    init.Gravity[2] = -9.80665;
    for (int i = 0; i < 3; ++i) init.InitRefOrient[0][i][i] = 1.0;
    if (StC_Init(&in, &init, &p, x, other, &io, msg) >= STC_SEVERE) { fprintf(stderr, "%s\n", msg); return 1; }
    memset(u, 0, sizeof u);
    for (int i = 0; i < 3; ++i) u[0].P.Orientation[i][i] = u[0].T.Orientation[i][i] = 1.0;

    /* best of five rounds: the machine is shared, the minimum is the cost of the code */
    const int n_calls = 2000000;
    double sink = 0.0, per_call = 1e30, per_deriv = 1e30, t0;
    for (int round = 0; round < 5; ++round) {
        t0 = now();
        for (int k = 0; k < n_calls; ++k) {
            u[0].P.TranslationAcc[0] = 1e-3 * (k & 1023);
            u[0].T.TranslationAcc[0] = 5e-4 * (k & 511);
            x[0].StC_x[0] = 1e-4 * (k & 255);
            StC_CalcContStateDeriv(0.0, u, &p, x, m, dxdt, msg);
            StC_CalcOutput(0.0, u, &p, x, m, y, msg);
            sink += dxdt[0].StC_x[1] + y[0].ForceP[0];
        }
        const double pair = (now() - t0) / n_calls * 1e9;
        if (pair < per_call) per_call = pair;
        t0 = now();
        for (int k = 0; k < n_calls; ++k) {
            x[0].StC_x[0] = 1e-4 * (k & 255);
            StC_CalcContStateDeriv(0.0, u, &p, x, m, dxdt, msg);
            sink += dxdt[0].StC_x[1];
        }
        const double one = (now() - t0) / n_calls * 1e9;
        if (one < per_deriv) per_deriv = one;
    }

    const int n = 1000001, every = 10;
    double *acc_p = calloc((size_t)n * 3, sizeof(double)), *acc_t = calloc((size_t)n * 3, sizeof(double));
    const double w = 2 * M_PI * 0.18;
    for (int k = 0; k < n; ++k) {
        acc_p[3 * k] = -w * w * sin(w * k * 5e-4);
        acc_p[3 * k + 1] = 0.5 * acc_p[3 * k];
        acc_t[3 * k] = 0.5 * acc_p[3 * k];
        acc_t[3 * k + 1] = 0.5 * acc_p[3 * k + 1];
    }
    StC_InputSeriesType s;
    memset(&s, 0, sizeof s);
    s.n_times = n;
    s.dt = 5e-4;
    s.acc_p = acc_p;
    s.acc_t = acc_t;
    int nk = 0;
    if (StC_NumKept(n, 1, every, &nk, msg) != STC_OK) {
        fprintf(stderr, "%s\n", msg);
        return 1;
    }
    double *t_out = malloc(nk * sizeof(double));
    StC_ContinuousStateType *x_out = malloc(nk * sizeof *x_out);
    StC_OutputType *y_out = malloc(nk * sizeof *y_out);
    double best[2] = {1e30, 1e30};
    for (int method = 1; method <= 2; ++method)
        for (int rep = 0; rep < 3; ++rep) {
            memset(other, 0, sizeof other);  /* a fresh ABM4 history */
            t0 = now();
            if (StC_Simulate(&p, &s, NULL, method, 1, 1, every, t_out, x_out, y_out, NULL, other, m, msg) >= STC_SEVERE) {
                fprintf(stderr, "%s\n", msg);
                return 1;
            }
            double el = now() - t0;
            if (el < best[method - 1]) best[method - 1] = el;
        }
    printf("C core: %.1f ns per derivative + output call per mesh point (TMDI, two axes; target <= 100), "
           "of which the derivative alone %.1f ns\n", per_call, per_deriv);
    printf("C core: StC_Simulate 500 s at dt = 5e-4 (1,000,001 samples, every 10th kept): RK4 %.3f s, ABM4 %.3f s\n",
           best[0], best[1]);
    printf("(checksum %g, peak inerter force %.6g N)\n", sink, y_out[nk / 2].InerterForce[0]);
    free(acc_p); free(acc_t); free(t_out); free(x_out); free(y_out);
    return 0;
}
