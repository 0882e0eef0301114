/* C test program of the core's ABI: status codes, messages, no crash on bad input (this file:
 * arguments, validation, runs, the step counter; test_core_modes.c: the other DOF modes and
 * non-finite numbers).  Built plain, under -fsanitize=address,undefined and under valgrind by
 * tests/core/test_core_c.py (make test-c, test-asan, test-valgrind). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_core.h"

int passed, failed;

void tmdi_deck(StC_InputFile *in)
{
    memset(in, 0, sizeof *in);
    in->StC_DOF_MODE = STC_DOF_MODE_INDEPT;
    in->StC_X_DOF = in->StC_Y_DOF = 1;
    in->StC_X_M = in->StC_Y_M = 322.2;
    in->StC_X_K = in->StC_Y_K = 399.04e3;
    in->StC_X_C = in->StC_Y_C = 42.225e3;
    in->StC_X_b = in->StC_Y_b = 322.2e3;
    in->StC_T_Z = -28.9;
    in->StC_X_DSP = 0.5;
    strcpy(in->StC_Z_PreLdC, "none");
}

void init_input(StC_InitInputType *init, int n)
{
    memset(init, 0, sizeof *init);
    init->NumMeshPts = n;
    init->Gravity[2] = -9.80665;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 3; ++j) init->InitRefOrient[i][j][j] = 1.0;
}

void identity_inputs(StC_InputType *u, int n)
{
    memset(u, 0, n * sizeof *u);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 3; ++j) u[i].P.Orientation[j][j] = u[i].T.Orientation[j][j] = 1.0;
}

/* StC_CheckABI, and the step counter of StC_UpdateStates: errors name both values and change nothing. */
static void test_abi_and_step_counter(void)
{
    char msg[STC_MSG_LEN];
    size_t sizes[STC_N_TYPES] = STC_ABI_SIZES;
    CHECK(StC_CheckABI(STC_VERSION_MAJOR, STC_VERSION_MINOR, STC_N_TYPES, sizes, msg) == STC_OK && !msg[0],
          "ABI of this header");
    sizes[7] += 8;  /* StC_OtherStateType, the eighth type of the registry */
    CHECK(StC_CheckABI(STC_VERSION_MAJOR, STC_VERSION_MINOR, STC_N_TYPES, sizes, msg) == STC_FATAL &&
          strstr(msg, "StC_OtherStateType") && strstr(msg, "bytes in the caller"), "a struct size differs");
    sizes[7] -= 8;
    CHECK(StC_CheckABI(STC_VERSION_MAJOR + 1, 0, STC_N_TYPES, sizes, msg) == STC_FATAL &&
          strstr(msg, STC_VERSION_STRING), "another major version");
    CHECK(StC_CheckABI(STC_VERSION_MAJOR, STC_VERSION_MINOR, STC_N_TYPES - 1, sizes, msg) == STC_FATAL,
          "another number of structs");
    CHECK(StC_SeriesSample(NULL, 1, 0, NULL, msg) == STC_FATAL && msg[0], "SeriesSample(NULL)");

    StC_InputFile in;
    StC_InitInputType init;
    StC_ParameterType p;
    StC_ContinuousStateType x[1];
    StC_OtherStateType other[1];
    StC_InitOutputType io;
    StC_MiscVarType m[1];
    StC_InputType u[2];
    double times[2] = {0.0, 0.01};
    tmdi_deck(&in);
    init_input(&init, 1);
    StC_Init(&in, &init, &p, x, other, &io, msg);
    identity_inputs(u, 2);
    CHECK(StC_UpdateStates(0.0, 7, 0.01, u, times, 2, 1, STC_METHOD_ABM4, &p, x, other, m, msg) == STC_OK,
          "the first step may take any n");
    StC_ContinuousStateType x_before = x[0];
    StC_OtherStateType other_before = other[0];
    CHECK(StC_UpdateStates(0.0, 9, 0.01, u, times, 2, 1, STC_METHOD_ABM4, &p, x, other, m, msg) == STC_SEVERE &&
          strstr(msg, "n = 9 after n = 7"), "n jumps by 2");
    CHECK(StC_UpdateStates(0.0, 6, 0.01, u, times, 2, 1, STC_METHOD_RK4, &p, x, other, m, msg) == STC_SEVERE &&
          strstr(msg, "n = 6 after n = 7"), "n goes back");
    u[1].P.TranslationAcc[0] = NAN;  /* the derivative at t is fine, the step's later stages are not */
    CHECK(StC_UpdateStates(0.0, 8, 0.01, u, times, 2, 1, STC_METHOD_ABM4, &p, x, other, m, msg) == STC_SEVERE,
          "a failing step");
    CHECK(memcmp(&x_before, &x[0], sizeof x_before) == 0 && memcmp(&other_before, &other[0], sizeof other_before) == 0,
          "a failed or refused step leaves x and other as they were");
}

/* StC_Init's nodes and initial states; NULLs and ended parameters are fatal, never a crash; the
 * validation names the field; a NaN input or state is an error naming it, in the Jacobians too. */
static void test_core_arguments(void)
{
    StC_InputFile in;
    StC_InitInputType init;
    StC_ParameterType p;
    StC_ContinuousStateType x[3], dx[3];
    StC_OtherStateType other[3];
    StC_MiscVarType m[3];
    StC_InitOutputType io;
    StC_InputType u[9];
    char msg[STC_MSG_LEN], field[STC_MSG_LEN];

    tmdi_deck(&in);
    init_input(&init, 1);
    CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_OK, msg);
    CHECK(io.NumNodes == 2 && fabs(io.RefPosT[0][2] + 28.9) < 1e-12, "node T placed 28.9 m below P");
    CHECK(x[0].StC_x[0] == 0.5, "initial displacement from StC_X_DSP");

    /* NULLs and uninitialised parameters are fatal, never a crash */
    CHECK(StC_Init(NULL, &init, &p, x, other, &io, msg) == STC_FATAL && msg[0], "NULL deck");
    CHECK(StC_CalcContStateDeriv(0, NULL, &p, x, m, dx, msg) == STC_FATAL, "NULL inputs");
    CHECK(StC_CalcOutput(0, u, &p, x, m, NULL, msg) == STC_FATAL, "NULL outputs");
    CHECK(StC_UpdateStates(0, 0, 0.01, u, NULL, 2, 1, STC_METHOD_RK4, &p, x, other, m, msg) == STC_FATAL,
          "NULL input times");
    CHECK(StC_Simulate(&p, NULL, NULL, 1, 1, 1, 1, NULL, NULL, NULL, NULL, other, m, msg) == STC_FATAL,
          "NULL series");
    CHECK(StC_ValidateInputFile(NULL, 1, field, msg) == STC_FATAL, "NULL deck to validate");
    StC_ParameterType dead = p;
    CHECK(StC_End(&dead, msg) == STC_OK, "end");
    identity_inputs(u, 1);
    CHECK(StC_CalcContStateDeriv(0, u, &dead, x, m, dx, msg) == STC_FATAL, "parameters after End");
    CHECK(StC_End(NULL, msg) == STC_FATAL, "End(NULL)");

    /* validation names the field */
    in.StC_X_b = -1.0;
    CHECK(StC_ValidateInputFile(&in, 1, field, msg) == STC_SEVERE && strcmp(field, "StC_X_b") == 0,
          "negative inertance");
    tmdi_deck(&in);
    in.StC_X_M = 0.0;
    CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_SEVERE && strstr(msg, "StC_X_M"),
          "zero mass on an enabled axis");
    tmdi_deck(&in);
    CHECK(StC_ValidateInputFile(&in, 0, field, msg) == STC_SEVERE, "zero mesh points");
    CHECK(StC_ValidateInputFile(&in, STC_MAX_POINTS + 1, field, msg) == STC_SEVERE, "too many points");
    in.StC_X_K = NAN;
    CHECK(StC_ValidateInputFile(&in, 1, field, msg) == STC_SEVERE && strcmp(field, "StC_X_K") == 0,
          "NaN stiffness");
    tmdi_deck(&in);
    in.Use_F_TBL = 1;
    in.NKInpSt = 3;
    CHECK(StC_ValidateInputFile(&in, 1, field, msg) == STC_SEVERE && strcmp(field, "F_TBL") == 0,
          "table flag without a table");
    memset(in.StC_Z_PreLdC, 'x', sizeof in.StC_Z_PreLdC);  /* not NUL-terminated by the caller */
    in.StC_Z_PreLdC[sizeof in.StC_Z_PreLdC - 1] = '\0';
    in.Use_F_TBL = 0;
    CHECK(StC_ValidateInputFile(&in, 1, field, msg) == STC_SEVERE, "garbage pre-load");

    /* NaN input: an error with the field, not a crash */
    tmdi_deck(&in);
    StC_Init(&in, &init, &p, x, other, &io, msg);
    identity_inputs(u, 1);
    u[0].T.TranslationAcc[1] = NAN;
    CHECK(StC_CalcContStateDeriv(1.5, u, &p, x, m, dx, msg) == STC_SEVERE &&
          strstr(msg, "T TranslationAcc"), "NaN acceleration of T");
    /* the Jacobians check the same numbers first: the field, not "the Jacobian is not finite" */
    static double jac_u[STC_JAC_NY * STC_JAC_NU], jac_x[STC_JAC_NY * 6];
    CHECK(StC_JacobianPInput(1.5, u, &p, x, m, jac_u, NULL, msg) == STC_SEVERE &&
          strstr(msg, "StC_JacobianPInput: t = 1.5 s, mesh point 1: T TranslationAcc is not finite"), msg);
    identity_inputs(u, 1);
    x[0].StC_x[2] = INFINITY;
    CHECK(StC_JacobianPContState(1.5, u, &p, x, m, jac_x, NULL, msg) == STC_SEVERE &&
          strstr(msg, "StC_JacobianPContState: t = 1.5 s, mesh point 1: state StC_x 3 is not finite"), msg);
    x[0].StC_x[2] = 0.0;
    CHECK(StC_JacobianPContState(NAN, u, &p, x, m, jac_x, NULL, msg) == STC_SEVERE &&
          strstr(msg, "StC_JacobianPContState: time t = nan s is not finite"), msg);
    CHECK(StC_JacobianPContState(1.5, u, &p, x, m, jac_x, NULL, msg) == STC_OK, msg);
}

/* Three mesh points stepping through StC_UpdateStates; StC_Simulate's records and a decay at
 * sqrt(k / (m + b)); the batch equal to StC_Simulate device by device. */
static void test_core_runs(void)
{
    StC_InputFile in;
    StC_InitInputType init;
    StC_ParameterType p;
    StC_ContinuousStateType x[3];
    StC_OtherStateType other[3];
    StC_MiscVarType m[3];
    StC_InitOutputType io;
    StC_InputType u[9];
    char msg[STC_MSG_LEN];

    tmdi_deck(&in);
    init_input(&init, 1);
    StC_Init(&in, &init, &p, x, other, &io, msg);
    /* three mesh points: RK4 steps through UpdateStates */
    init_input(&init, 3);
    CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_OK, msg);
    identity_inputs(u, 6);
    double times[2] = {0.0, 0.01};
    for (int k = 0; k < 100; ++k)
        CHECK(StC_UpdateStates(k * 0.01, k, 0.01, u, times, 2, 1, STC_METHOD_ABM4, &p, x, other, m, msg) ==
              STC_OK, msg);
    CHECK(fabs(x[0].StC_x[0] - x[2].StC_x[0]) == 0.0 && fabs(x[0].StC_x[0]) < 0.5, "points agree, decay");
    CHECK(StC_UpdateStates(0, 100, 0.01, u, times, 1, 1, STC_METHOD_RK4, &p, x, other, m, msg) == STC_SEVERE,
          "too few levels");
    times[1] = 0.0;
    CHECK(StC_UpdateStates(0, 100, 0.01, u, times, 2, 1, STC_METHOD_RK4, &p, x, other, m, msg) == STC_SEVERE,
          "levels at the same time");

    /* simulate: records and a decay that matches sqrt(k/(m+b)) */
    init_input(&init, 1);
    StC_Init(&in, &init, &p, x, other, &io, msg);
    enum { N = 2001 };
    static double t_out[N];
    static StC_ContinuousStateType x_out[N];
    static StC_OutputType y_out[N];
    StC_InputSeriesType s;
    memset(&s, 0, sizeof s);
    s.n_times = N;
    s.dt = 0.01;
    int n_keep[3];
    CHECK(StC_NumKept(N, 1, 1, &n_keep[0], msg) == STC_OK && StC_NumKept(N, 2, 10, &n_keep[1], msg) == STC_OK &&
          n_keep[0] == N && n_keep[1] == 101, "record counts");
    CHECK(StC_NumKept(N - 1, 2, 1, &n_keep[2], msg) == STC_SEVERE && n_keep[2] == 0 && strstr(msg, "odd"),
          "record count of an even number of samples at two per step");
    memset(other, 0, sizeof other);
    CHECK(StC_Simulate(&p, &s, NULL, STC_METHOD_RK4, 2, 1, 1, t_out, x_out, y_out, NULL, other, m, msg) ==
          STC_OK, msg);
    int crossings = 0;
    for (int k = 1; k < N; ++k)
        if ((x_out[k - 1].StC_x[0] > 0) != (x_out[k].StC_x[0] > 0)) ++crossings;
    const double fn = sqrt(399.04e3 / (322.2 + 322.2e3)) / (2 * M_PI);
    CHECK(abs(crossings - (int)(2 * fn * 20.0 + 0.5)) <= 1, "zero crossings of the decay");
    CHECK(t_out[N - 1] == 20.0 && y_out[0].InerterForce[0] != 0.0, "records");
    /* the batch: three devices of the decay, from other initial states, in two threads, equal to
     * StC_Simulate of each (the structure-of-arrays path against the scalar one) */
    {
        enum { ND = 3, NB = 201 };
        static StC_ParameterType pb[ND];
        static StC_ContinuousStateType xb0[ND], xb[ND * NB], xs[NB];
        static StC_OutputType yb[ND * NB], ys[NB];
        s.n_times = NB;
        for (int d = 0; d < ND; ++d) {
            pb[d] = p;
            pb[d].K[0] *= 1.0 + 0.1 * d;
            pb[d].InvMeff[0] = 1.0 / pb[d].Meff[0];
            memcpy(xb0[d].StC_x, p.X0, sizeof p.X0);
            xb0[d].StC_x[0] = 0.01 * (d + 1);
        }
        CHECK(StC_SimulateBatch(ND, pb, &s, xb0, STC_METHOD_RK4, 1, 1, 1, 2, t_out, xb, yb, NULL, msg) ==
              STC_OK, msg);
        double worst = 0.0;
        for (int d = 0; d < ND; ++d) {
            memset(other, 0, sizeof other);
            CHECK(StC_Simulate(&pb[d], &s, &xb0[d], STC_METHOD_RK4, 1, 1, 1, NULL, xs, ys, NULL, other, m,
                               msg) == STC_OK, msg);
            for (int k = 0; k < NB; ++k)
                worst = fmax(worst, fabs(xs[k].StC_x[0] - xb[d * NB + k].StC_x[0]) +
                                        fabs(ys[k].ForceP[0] - yb[d * NB + k].ForceP[0]) * 1e-6);
        }
        CHECK(worst < 1e-14 && xb[NB].StC_x[0] == 0.02, "batch equals StC_Simulate device by device");
        CHECK(StC_SimulateBatch(0, pb, &s, NULL, STC_METHOD_RK4, 1, 1, 1, 1, NULL, NULL, NULL, NULL, msg) ==
              STC_SEVERE && strstr(msg, "devices"), msg);
        s.n_times = N;
    }
    s.dt = -1.0;
    CHECK(StC_Simulate(&p, &s, NULL, 1, 1, 1, 1, t_out, x_out, y_out, NULL, other, m, msg) == STC_SEVERE,
          "negative dt");
}

int main(void)
{
    test_core_arguments();
    test_core_runs();
    test_core_modes();
    test_core_nonfinite();
    test_abi_and_step_counter();
    printf("C core tests: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
