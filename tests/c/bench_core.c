#define _POSIX_C_SOURCE 200809L
/* Benchmark of the C core (make bench): ns per RK4 StC_UpdateStates step and per StC_CalcOutput
 * call of one mesh point, for a three-axis TMD (the case tests/c/bench_openfast_stc.f90 runs
 * through OpenFAST's own StC) and the tower-top TMDI of the paper (two axes); and a
 * 1,000,000-step RK4 StC_Simulate (every 10th step kept) of both.  The inputs move: tower-top
 * accelerations and a small rotation of P (and of T), periodic over a ring of 1024 steps, so the
 * input interpolation works as in a coupled run.
 *
 *   bench_core [JSON] [--quick] [--per-step]
 * JSON: where the figures go (default build/bench/core.json); --quick: a short run for the test
 * that checks it runs; --per-step: no simulate (tests/bench/bench_openfast.py runs it beside OpenFAST).
 * Besides the text it prints every figure as a "name value" line.
 * Times are the best of several rounds (the machine is shared: the minimum is the code's cost). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "stc_tmdi.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define RING 1024
#define DT 5e-4

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Table 2's TMD on three axes (OpenFAST has no inerter: the case both codes run). */
static void tmd3(StC_InputFile *in)
{
    memset(in, 0, sizeof *in);
    in->StC_DOF_MODE = STC_DOF_MODE_INDEPT;
    in->StC_X_DOF = in->StC_Y_DOF = in->StC_Z_DOF = 1;
    in->StC_X_M = in->StC_Y_M = in->StC_Z_M = 20000.0;
    in->StC_X_K = in->StC_Y_K = in->StC_Z_K = 25600.0;
    in->StC_X_C = in->StC_Y_C = in->StC_Z_C = 2500.0;
    in->StC_X_PSP = in->StC_Y_PSP = in->StC_Z_PSP = 10.0;
    in->StC_X_NSP = in->StC_Y_NSP = in->StC_Z_NSP = -10.0;
    strcpy(in->StC_Z_PreLdC, "none");
}

/* The tower-top TMDI of the paper (Sec. 3), x and y. */
static void tower_tmdi(StC_InputFile *in)
{
    memset(in, 0, sizeof *in);
    in->StC_DOF_MODE = STC_DOF_MODE_INDEPT;
    in->StC_X_DOF = in->StC_Y_DOF = 1;
    in->StC_X_M = in->StC_Y_M = 322.2;
    in->StC_X_K = in->StC_Y_K = 399.04e3;
    in->StC_X_C = in->StC_Y_C = 42.225e3;
    in->StC_X_b = in->StC_Y_b = 322.2e3;
    in->StC_X_PSP = in->StC_Y_PSP = 10.0;
    in->StC_X_NSP = in->StC_Y_NSP = -10.0;
    in->StC_T_Z = -28.9;
    strcpy(in->StC_Z_PreLdC, "none");
}

/* Rotation by angle a about y then b about x, v_local = R v_global (small tilts of a tower top). */
static void tilt(double a, double b, double R[3][3])
{
    const double ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b);
    const double Ry[3][3] = {{ca, 0, -sa}, {0, 1, 0}, {sa, 0, ca}};
    const double Rx[3][3] = {{1, 0, 0}, {0, cb, sb}, {0, -sb, cb}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            R[i][j] = Rx[i][0] * Ry[0][j] + Rx[i][1] * Ry[1][j] + Rx[i][2] * Ry[2][j];
}

/* The motion at step k (periodic over RING steps): P and T accelerations, P's rotation rate and
 * orientation, T's orientation, tilting with amplitude `tilt_amp` (0: never rotating). */
static void motion(int k, double tilt_amp, StC_InputType *u)
{
    const double w = 2 * M_PI * 3.0 / (RING * DT), s = sin(w * k * DT), c = cos(w * k * DT);
    memset(u, 0, sizeof *u);
    u->P.TranslationAcc[0] = 0.3 * s;
    u->P.TranslationAcc[1] = 0.15 * c;
    u->P.TranslationAcc[2] = 0.02 * s * c;
    u->P.RotationVel[0] = 1e-3 * c;
    u->P.RotationVel[1] = 2e-3 * s;
    u->P.RotationAcc[0] = -w * 1e-3 * s;
    u->P.RotationAcc[1] = w * 2e-3 * c;
    tilt(tilt_amp * 2e-3 * s, tilt_amp * 1e-3 * c, u->P.Orientation);
    for (int e = 0; e < 3; ++e) u->T.TranslationAcc[e] = 0.68 * u->P.TranslationAcc[e];
    tilt(tilt_amp * 1.5e-3 * s, tilt_amp * 0.7e-3 * c, u->T.Orientation);
}

typedef struct {
    double step_ns, output_ns, simulate_s, simulate_acc_s;  /* all fields; accelerations only */
} figures;

static int fail(const char *msg)
{
    fprintf(stderr, "bench_core: %s\n", msg);
    return 1;
}

/* Per-step and per-output cost, and the 1e6-step simulate, of one deck. */
static int bench_deck(const StC_InputFile *in, const StC_InputType *ring, int n_steps, int rounds,
                      int n_sim, figures *fig, double *sink)  /* n_sim 0: no simulate */
{
    StC_InitInputType init;
    StC_ParameterType p;
    StC_ContinuousStateType x[1];
    StC_OtherStateType other[1];
    StC_InitOutputType io;
    StC_MiscVarType m[1];
    StC_OutputType y[1];
    char msg[STC_MSG_LEN];
    memset(&init, 0, sizeof init);
    init.NumMeshPts = 1;
    init.Gravity[2] = -9.80665;
    for (int i = 0; i < 3; ++i) init.InitRefOrient[0][i][i] = 1.0;
    if (StC_Init(in, &init, &p, x, other, &io, msg) >= STC_SEVERE) return fail(msg);

    fig->step_ns = fig->output_ns = fig->simulate_s = fig->simulate_acc_s = 1e30;
    for (int round = 0; round < rounds; ++round) {
        memset(x, 0, sizeof x);
        memset(other, 0, sizeof other);
        double t0 = now();
        for (int n = 0; n < n_steps; ++n) {
            const double times[2] = {n * DT, (n + 1) * DT};
            if (StC_UpdateStates(times[0], n, DT, &ring[n % RING], times, 2, 1, STC_METHOD_RK4, &p, x,
                                 other, m, msg) != STC_OK)
                return fail(msg);
        }
        double el = (now() - t0) / n_steps * 1e9;
        if (el < fig->step_ns) fig->step_ns = el;
        *sink += x[0].StC_x[0];
        t0 = now();
        for (int n = 0; n < n_steps; ++n) {
            x[0].StC_x[0] = 1e-4 * (n & 255);
            if (StC_CalcOutput(n * DT, &ring[n % RING], &p, x, m, y, msg) != STC_OK) return fail(msg);
            *sink += y[0].ForceP[0];
        }
        el = (now() - t0) / n_steps * 1e9;
        if (el < fig->output_ns) fig->output_ns = el;
    }

    if (n_sim == 0) return 0;
    /* the simulate: n_sim steps, every 10th kept; the series of the ring's motion */
    const int n = n_sim + 1, every = 10;
    double *acc_p = malloc((size_t)n * 3 * sizeof(double)), *acc_t = malloc((size_t)n * 3 * sizeof(double));
    double *omega_p = malloc((size_t)n * 3 * sizeof(double)), *alpha_p = malloc((size_t)n * 3 * sizeof(double));
    double *orient_p = malloc((size_t)n * 9 * sizeof(double)), *orient_t = malloc((size_t)n * 9 * sizeof(double));
    int nk = 0;
    if (StC_NumKept(n, 1, every, &nk, msg) != STC_OK) return fail(msg);
    double *t_out = malloc(nk * sizeof(double));
    StC_ContinuousStateType *x_out = malloc(nk * sizeof *x_out);
    StC_OutputType *y_out = malloc(nk * sizeof *y_out);
    if (!acc_p || !acc_t || !omega_p || !alpha_p || !orient_p || !orient_t || !t_out || !x_out || !y_out)
        return fail("out of memory");
    for (int k = 0; k < n; ++k) {
        const StC_InputType *r = &ring[k % RING];
        memcpy(acc_p + 3 * (size_t)k, r->P.TranslationAcc, 3 * sizeof(double));
        memcpy(acc_t + 3 * (size_t)k, r->T.TranslationAcc, 3 * sizeof(double));
        memcpy(omega_p + 3 * (size_t)k, r->P.RotationVel, 3 * sizeof(double));
        memcpy(alpha_p + 3 * (size_t)k, r->P.RotationAcc, 3 * sizeof(double));
        memcpy(orient_p + 9 * (size_t)k, r->P.Orientation, 9 * sizeof(double));
        memcpy(orient_t + 9 * (size_t)k, r->T.Orientation, 9 * sizeof(double));
    }
    StC_InputSeriesType s;
    memset(&s, 0, sizeof s);
    s.n_times = n;
    s.dt = DT;
    s.acc_p = acc_p;
    s.acc_t = acc_t;
    s.omega_p = omega_p;
    s.alpha_p = alpha_p;
    s.orient_p = orient_p;
    s.orient_t = orient_t;
    /* the moving orientations and rotation rates, and (the README's simulate figure) the accelerations
     * only: orientations the identity, so no orientation is interpolated */
    StC_InputSeriesType s_acc;
    memset(&s_acc, 0, sizeof s_acc);
    s_acc.n_times = n;
    s_acc.dt = DT;
    s_acc.acc_p = acc_p;
    s_acc.acc_t = acc_t;
    for (int rep = 0; rep < 2 * (rounds > 5 ? 5 : rounds); ++rep) {
        memset(other, 0, sizeof other);
        const double t0 = now();
        if (StC_Simulate(&p, rep % 2 ? &s_acc : &s, NULL, STC_METHOD_RK4, 1, 1, every, t_out, x_out, y_out,
                         NULL, other, m, msg) >= STC_SEVERE)
            return fail(msg);
        const double el = now() - t0;
        double *best = rep % 2 ? &fig->simulate_acc_s : &fig->simulate_s;
        if (el < *best) *best = el;
    }
    *sink += y_out[nk / 2].ForceP[0];
    free(acc_p); free(acc_t); free(omega_p); free(alpha_p); free(orient_p); free(orient_t);
    free(t_out); free(x_out); free(y_out);
    return 0;
}

int main(int argc, char **argv)
{
    const char *json = "build/bench/core.json";
    int quick = 0, per_step = 0;
    for (int a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "--quick") == 0) quick = 1;
        else if (strcmp(argv[a], "--per-step") == 0) per_step = 1;
        else json = argv[a];
    }
    static StC_InputType ring[RING + 1], fixed[RING + 1];  /* + 1: the level after the ring's last step */
    for (int k = 0; k <= RING; ++k) {
        motion(k, 1.0, &ring[k]);
        motion(k, 0.0, &fixed[k]);
    }
    /* many short rounds: the least of them is the code's cost, whatever else the machine does */
    const int n_steps = quick ? 20000 : 500000, rounds = quick ? 1 : 20;
    const int n_sim = per_step ? 0 : quick ? 20000 : 1000000;

    StC_InputFile in;
    figures tmd, tmdi;
    double sink = 0.0;
    tmd3(&in);
    figures tmd_fixed, tmdi_fixed;  /* the common case of a tower top: P never rotates */
    if (bench_deck(&in, fixed, n_steps, rounds, 0, &tmd_fixed, &sink)) return 1;
    if (bench_deck(&in, ring, n_steps, rounds, n_sim, &tmd, &sink)) return 1;
    tower_tmdi(&in);
    if (bench_deck(&in, fixed, n_steps, rounds, 0, &tmdi_fixed, &sink)) return 1;
    if (bench_deck(&in, ring, n_steps, rounds, n_sim, &tmdi, &sink)) return 1;

    printf("C core, one mesh point, best of %d rounds (%s):\n", rounds, quick ? "quick run" : "full run");
    printf("  RK4 StC_UpdateStates: TMD (3 axes) %.1f ns per step (target <= 100), TMDI (2 axes) "
           "%.1f ns (target <= 120)\n", tmd.step_ns, tmdi.step_ns);
    printf("  StC_CalcOutput: TMD %.1f ns, TMDI %.1f ns (target < 40)\n", tmd.output_ns, tmdi.output_ns);
    printf("  P never rotating: UpdateStates TMD %.1f ns, TMDI %.1f ns; CalcOutput TMD %.1f ns, TMDI %.1f ns\n",
           tmd_fixed.step_ns, tmdi_fixed.step_ns, tmd_fixed.output_ns, tmdi_fixed.output_ns);
    if (n_sim)
        printf("  StC_Simulate, %d RK4 steps, every 10th kept (target <= 0.10 s): TMD %.3f s, TMDI %.3f s;\n"
               "    accelerations only (fixed orientation): TMD %.3f s, TMDI %.3f s\n",
               n_sim, tmd.simulate_s, tmdi.simulate_s, tmd.simulate_acc_s, tmdi.simulate_acc_s);
    printf("  (checksum %g)\n", sink);
    printf("tmd_step_ns %.3f\ntmd_output_ns %.3f\ntmdi_step_ns %.3f\ntmdi_output_ns %.3f\n", tmd.step_ns,
           tmd.output_ns, tmdi.step_ns, tmdi.output_ns);
    printf("tmd_fixed_step_ns %.3f\ntmdi_fixed_step_ns %.3f\n", tmd_fixed.step_ns, tmdi_fixed.step_ns);
    if (n_sim)
        printf("tmd_simulate_s %.6f\ntmdi_simulate_s %.6f\ntmd_simulate_acc_s %.6f\ntmdi_simulate_acc_s %.6f\n",
               tmd.simulate_s, tmdi.simulate_s, tmd.simulate_acc_s, tmdi.simulate_acc_s);
    FILE *f = fopen(json, "w");
    if (!f) return fail("cannot write the JSON file (does its folder exist?)");
    const double none = 0.0;  /* JSON has no infinity: a simulate not run is 0 */
    fprintf(f, "{\"benchmark\": \"core\", \"quick\": %s, \"n_steps\": %d, \"n_sim\": %d,\n"
            " \"fixed_orientation\": {\"tmd_step_ns\": %.3f, \"tmdi_step_ns\": %.3f, \"tmd_output_ns\": %.3f, "
            "\"tmdi_output_ns\": %.3f},\n"
            " \"tmd\": {\"step_ns\": %.3f, \"output_ns\": %.3f, \"simulate_s\": %.6f, \"simulate_acc_s\": %.6f},\n"
            " \"tmdi\": {\"step_ns\": %.3f, \"output_ns\": %.3f, \"simulate_s\": %.6f, \"simulate_acc_s\": %.6f}}\n",
            quick ? "true" : "false", n_steps, n_sim, tmd_fixed.step_ns, tmdi_fixed.step_ns,
            tmd_fixed.output_ns, tmdi_fixed.output_ns, tmd.step_ns, tmd.output_ns,
            n_sim ? tmd.simulate_s : none, n_sim ? tmd.simulate_acc_s : none, tmdi.step_ns, tmdi.output_ns,
            n_sim ? tmdi.simulate_s : none, n_sim ? tmdi.simulate_acc_s : none);
    fclose(f);
    return 0;
}
