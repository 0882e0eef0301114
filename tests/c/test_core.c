#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
/* C test program of the core's ABI: status codes, messages, no crash on bad input.  Built plain
 * and under -fsanitize=address,undefined by tests/test_core_c.py (make test-c, make test-asan). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stc_tmdi.h"

static int passed, failed;

#define CHECK(cond, what)                                                    \
    do {                                                                     \
        if (cond) ++passed;                                                  \
        else { ++failed; fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, what); } \
    } while (0)

static void tmdi_deck(StC_InputFile *in)
{
    memset(in, 0, sizeof *in);
    in->StC_DOF_MODE = DOFMode_Indept;
    in->StC_X_DOF = in->StC_Y_DOF = 1;
    in->StC_X_M = in->StC_Y_M = 322.2;
    in->StC_X_K = in->StC_Y_K = 399.04e3;
    in->StC_X_C = in->StC_Y_C = 42.225e3;
    in->StC_X_b = in->StC_Y_b = 322.2e3;
    in->StC_T_Z = -28.9;
    in->StC_X_DSP = 0.5;
    strcpy(in->StC_Z_PreLdC, "none");
}

static void init_input(StC_InitInputType *init, int n)
{
    memset(init, 0, sizeof *init);
    init->NumMeshPts = n;
    init->Gravity[2] = -9.80665;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 3; ++j) init->InitRefOrient[i][j][j] = 1.0;
}

static void identity_inputs(StC_InputType *u, int n)
{
    memset(u, 0, n * sizeof *u);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 3; ++j) u[i].P.Orientation[j][j] = u[i].T.Orientation[j][j] = 1.0;
}

int main(void)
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
    CHECK(StC_UpdateStates(0, 0.01, u, NULL, 2, 1, STC_METHOD_RK4, &p, x, other, m, msg) == STC_FATAL,
          "NULL input times");
    CHECK(StC_Simulate(&p, NULL, NULL, 1, 1, 1, 1, NULL, NULL, NULL, other, m, msg) == STC_FATAL,
          "NULL series");
    CHECK(StC_ValidateInputFile(NULL, 1, field, msg) == STC_FATAL, "NULL deck to validate");
    StC_ParameterType dead = p;
    CHECK(StC_End(&dead, msg) == STC_OK, "end");
    identity_inputs(u, 1);
    CHECK(StC_CalcContStateDeriv(0, u, &dead, x, m, dx, msg) == STC_FATAL, "parameters after End");
    CHECK(StC_End(NULL, msg) == STC_FATAL, "End(NULL)");

    /* validation names the field */
    in.StC_X_b = -1.0;
    CHECK(StC_ValidateInputFile(&in, 1, field, msg) == STC_ERROR && strcmp(field, "StC_X_b") == 0,
          "negative inertance");
    tmdi_deck(&in);
    in.StC_X_M = 0.0;
    CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_ERROR && strstr(msg, "StC_X_M"),
          "zero mass on an enabled axis");
    tmdi_deck(&in);
    CHECK(StC_ValidateInputFile(&in, 0, field, msg) == STC_ERROR, "zero mesh points");
    CHECK(StC_ValidateInputFile(&in, STC_MAX_POINTS + 1, field, msg) == STC_ERROR, "too many points");
    in.StC_X_K = NAN;
    CHECK(StC_ValidateInputFile(&in, 1, field, msg) == STC_ERROR && strcmp(field, "StC_X_K") == 0,
          "NaN stiffness");
    tmdi_deck(&in);
    in.Use_F_TBL = 1;
    in.NKInpSt = 3;
    CHECK(StC_ValidateInputFile(&in, 1, field, msg) == STC_ERROR && strcmp(field, "F_TBL") == 0,
          "table flag without a table");
    memset(in.StC_Z_PreLdC, 'x', sizeof in.StC_Z_PreLdC);  /* not NUL-terminated by the caller */
    in.StC_Z_PreLdC[sizeof in.StC_Z_PreLdC - 1] = '\0';
    in.Use_F_TBL = 0;
    CHECK(StC_ValidateInputFile(&in, 1, field, msg) == STC_ERROR, "garbage pre-load");

    /* NaN input: an error with the field, not a crash */
    tmdi_deck(&in);
    StC_Init(&in, &init, &p, x, other, &io, msg);
    identity_inputs(u, 1);
    u[0].T.TranslationAcc[1] = NAN;
    CHECK(StC_CalcContStateDeriv(1.5, u, &p, x, m, dx, msg) == STC_ERROR &&
          strstr(msg, "T TranslationAcc"), "NaN acceleration of T");

    /* three mesh points: RK4 steps through UpdateStates */
    init_input(&init, 3);
    CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_OK, msg);
    identity_inputs(u, 6);
    double times[2] = {0.0, 0.01};
    for (int k = 0; k < 100; ++k)
        CHECK(StC_UpdateStates(k * 0.01, 0.01, u, times, 2, 1, STC_METHOD_ABM4, &p, x, other, m, msg) ==
              STC_OK, msg);
    CHECK(fabs(x[0].StC_x[0] - x[2].StC_x[0]) == 0.0 && fabs(x[0].StC_x[0]) < 0.5, "points agree, decay");
    CHECK(StC_UpdateStates(0, 0.01, u, times, 1, 1, STC_METHOD_RK4, &p, x, other, m, msg) == STC_ERROR,
          "too few levels");
    times[1] = 0.0;
    CHECK(StC_UpdateStates(0, 0.01, u, times, 2, 1, STC_METHOD_RK4, &p, x, other, m, msg) == STC_ERROR,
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
    CHECK(StC_NumKept(N, 1, 1) == N && StC_NumKept(N, 2, 10) == 101 && StC_NumKept(N - 1, 2, 1) == 0,
          "record counts");
    memset(other, 0, sizeof other);
    CHECK(StC_Simulate(&p, &s, NULL, STC_METHOD_RK4, 2, 1, 1, t_out, x_out, y_out, other, m, msg) ==
          STC_OK, msg);
    int crossings = 0;
    for (int k = 1; k < N; ++k)
        if ((x_out[k - 1].StC_x[0] > 0) != (x_out[k].StC_x[0] > 0)) ++crossings;
    const double fn = sqrt(399.04e3 / (322.2 + 322.2e3)) / (2 * M_PI);
    CHECK(abs(crossings - (int)(2 * fn * 20.0 + 0.5)) <= 1, "zero crossings of the decay");
    CHECK(t_out[N - 1] == 20.0 && y_out[0].InerterForce[0] != 0.0, "records");
    s.dt = -1.0;
    CHECK(StC_Simulate(&p, &s, NULL, 1, 1, 1, 1, t_out, x_out, y_out, other, m, msg) == STC_ERROR,
          "negative dt");

    printf("C core tests: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
