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

    /* the other DOF modes and semi-active control (stc_omni.c, stc_tlcd.c, stc_forced.c,
     * stc_semi.c) through every entry point, three mesh points, moving and rotating inputs:
     * finite results, no out-of-bounds access (ASan) */
    {
        static const int cases[][3] = {  /* DOF mode, CMODE, SA mode */
            {2, 0, 0}, {3, 0, 0}, {5, 0, 0}, {6, 0, 0}, {7, 5, 0}, {7, 3, 0}, {2, 5, 0},
            {1, 1, 1}, {1, 1, 4}, {2, 1, 2}, {3, 1, 3}, {3, 1, 5}};
        /* mesh point i's series: rows (t, FX, ..., MZ) at t = 0 and 1, 1 + i rows per point */
        static double series[6 * 7];
        for (int r = 0; r < 6; ++r) {
            series[7 * r] = r < 1 ? 0.0 : (r < 3 ? r - 1.0 : r - 3.0);
            for (int c = 1; c < 7; ++c) series[7 * r + c] = 100.0 * r + c;
        }
        init_input(&init, 3);
        for (int i = 0; i < 3; ++i) init.NumPrescribed[i] = i + 1;
        init.PrescribedForces = series;
        for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
            memset(&in, 0, sizeof in);
            strcpy(in.StC_Z_PreLdC, "gravity");
            in.StC_DOF_MODE = cases[k][0];
            in.StC_CMODE = cases[k][1];
            in.StC_SA_MODE = cases[k][2];
            in.StC_X_DOF = in.StC_Y_DOF = in.StC_Z_DOF = 1;
            in.StC_X_M = in.StC_Y_M = in.StC_Z_M = in.StC_Omni_M = 2.0e3;
            in.StC_X_K = in.StC_Y_K = in.StC_Z_K = 2.0e4;
            in.StC_X_C = in.StC_Y_C = in.StC_Z_C = 1.0e3;
            in.StC_X_C_HIGH = in.StC_Y_C_HIGH = in.StC_Z_C_HIGH = 3.0e3;
            in.StC_X_C_LOW = in.StC_Y_C_LOW = in.StC_Z_C_LOW = 1.0e2;
            in.StC_X_C_BRAKE = in.StC_Y_C_BRAKE = in.StC_Z_C_BRAKE = 1.0e4;
            in.StC_X_PSP = in.StC_Y_PSP = in.StC_Z_PSP = 0.3;
            in.StC_X_NSP = in.StC_Y_NSP = in.StC_Z_NSP = -0.3;
            in.StC_X_KS = in.StC_Y_KS = in.StC_Z_KS = 1.0e5;
            in.StC_X_DSP = 0.2;
            in.L_X = in.L_Y = 3.0;
            in.B_X = in.B_Y = 2.0;
            in.area_X = in.area_Y = 0.5;
            in.area_ratio_X = in.area_ratio_Y = 0.8;
            in.headLossCoeff_X = in.headLossCoeff_Y = 1.0;
            in.rho_X = in.rho_Y = 1000.0;
            in.PrescribedForcesCoordSys = 1;
            for (int i = 0; i < 3; ++i) in.StC_CChan[i] = i + 1;
            int st = StC_Init(&in, &init, &p, x, other, &io, msg);
            CHECK(st == STC_OK, msg);
            identity_inputs(u, 6);
            for (int i = 0; i < 6; ++i) {
                const double a = 0.3 + 0.1 * i;
                u[i].P.Orientation[0][0] = u[i].P.Orientation[1][1] = cos(a);
                u[i].P.Orientation[0][1] = sin(a);
                u[i].P.Orientation[1][0] = -sin(a);
                for (int j = 0; j < 3; ++j) {
                    u[i].P.TranslationAcc[j] = 0.5 + j;
                    u[i].P.TranslationVel[j] = 0.2 - j;
                    u[i].P.TranslationDisp[j] = 0.1 * j - 0.1;
                    u[i].P.RotationVel[j] = 0.05 * (j + 1);
                    u[i].P.RotationAcc[j] = -0.02 * j;
                    u[i].CmdStiff[j] = 1.0e4;
                    u[i].CmdDamp[j] = 5.0e2;
                    u[i].CmdForce[j] = 10.0 * (j + 1);
                    u[i].CmdMoment[j] = -20.0 * (j + 1);
                }
            }
            double times2[2] = {0.0, 0.01};
            for (int step = 0; step < 100 && st == STC_OK; ++step) {
                times2[0] = step * 0.01;
                times2[1] = times2[0] + 0.01;
                st = StC_UpdateStates(times2[0], step, 0.01, u, times2, 2, 1,
                                      step % 2 ? STC_METHOD_RK4 : STC_METHOD_ABM4, &p, x, other, m, msg);
            }
            CHECK(st == STC_OK, msg);
            StC_OutputType y[3];
            CHECK(StC_CalcContStateDeriv(0.5, u, &p, x, m, dx, msg) == STC_OK, msg);
            CHECK(StC_CalcOutput(0.5, u, &p, x, m, y, msg) == STC_OK, msg);
            int finite = 1;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    finite = finite && isfinite(y[i].ForceP[j]) && isfinite(y[i].MomentP[j]) &&
                             isfinite(x[i].StC_x[2 * j]) && isfinite(dx[i].StC_x[2 * j + 1]);
            CHECK(finite, "finite states and loads in every mode");
            if (cases[k][0] == STC_DOF_MODE_PRESCRIBED) {
                /* point 1: one row (held); point 2: 0 to 1 s, F_X 101 to 201 at t = 0.5: 151;
                 * point 3: 0, 1, 2 s: 351 at 0.5 (its first two rows) */
                CHECK(y[0].ForceP[0] == 1.0 && fabs(y[1].ForceP[0] - 151.0) < 1e-12 &&
                      fabs(y[2].ForceP[0] - 351.0) < 1e-12 && fabs(y[2].MomentP[2] - 356.0) < 1e-12,
                      "prescribed series of each mesh point, interpolated");
                CHECK(x[0].StC_x[0] == 0.0 && dx[1].StC_x[1] == 0.0, "prescribed mode has no states");
            }
            if (cases[k][0] == STC_DOF_MODE_FORCE_DLL)
                CHECK(y[2].ForceP[1] == 20.0 && y[1].MomentP[2] == -60.0, "external force at P, global");
            u[1].CmdMoment[0] = NAN;
            if (cases[k][0] == STC_DOF_MODE_FORCE_DLL)
                CHECK(StC_CalcOutput(0.5, u, &p, x, m, y, msg) == STC_SEVERE && strstr(msg, "mesh point 2"),
                      "NaN command moment in mode 7");
        }
        /* mode 6 without its series, or with a decreasing time: errors with a reason */
        in.StC_DOF_MODE = STC_DOF_MODE_PRESCRIBED;
        in.StC_CMODE = 0;
        init.PrescribedForces = NULL;
        CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_SEVERE &&
              strstr(msg, "PrescribedForcesFile"), "prescribed mode without series");
        init.PrescribedForces = series;
        series[7 * 4] = -1.0;  /* point 3's second time before its first */
        CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_SEVERE && strstr(msg, "mesh point 3"),
              "prescribed times that decrease");
        series[7 * 4] = 1.0;
        init.NumPrescribed[1] = 0;
        CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_SEVERE && strstr(msg, "0 rows"),
              "prescribed series without rows");
        /* TLCD rule: a zero area ratio names its field */
        memset(&in, 0, sizeof in);
        strcpy(in.StC_Z_PreLdC, "none");
        in.StC_DOF_MODE = STC_DOF_MODE_TLCD;
        CHECK(StC_ValidateInputFile(&in, 1, field, msg) == STC_SEVERE && strcmp(field, "L_X") == 0,
              "TLCD without lengths");
    }

    /* non-finite numbers reach no computation (stc_check.c): a series sample, the prescribed
     * series changed after StC_Init, an Inf orientation in mode 7 (once returned as loads) */
    {
        tmdi_deck(&in);
        init_input(&init, 1);
        CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_OK, msg);
        static double acc[11 * 3];
        acc[3 * 6 + 1] = NAN;
        memset(&s, 0, sizeof s);
        s.n_times = 11;
        s.dt = 0.01;
        s.acc_p = acc;
        memset(other, 0, sizeof other);
        CHECK(StC_Simulate(&p, &s, NULL, STC_METHOD_RK4, 1, 1, 1, t_out, x_out, y_out, NULL, other, m,
                           msg) == STC_SEVERE && strstr(msg, "sample 6 (t = 0.06 s), mesh point 1: P "
                                                        "TranslationAcc is not finite"), msg);
        static double rows[2 * 7] = {0.0, 1, 2, 3, 4, 5, 6, 1.0, 1, 2, 3, 4, 5, 6};
        memset(&in, 0, sizeof in);
        strcpy(in.StC_Z_PreLdC, "none");
        in.StC_DOF_MODE = STC_DOF_MODE_PRESCRIBED;
        in.PrescribedForcesCoordSys = 1;
        init.NumPrescribed[0] = 2;
        init.PrescribedForces = rows;
        CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_OK, msg);
        rows[7 + 3] = INFINITY;  /* the caller's series, kept by pointer */
        s.acc_p = NULL;
        CHECK(StC_Simulate(&p, &s, NULL, STC_METHOD_RK4, 1, 1, 1, t_out, x_out, y_out, NULL, other, m,
                           msg) == STC_SEVERE && strstr(msg, "row 2, column 4 is not finite"), msg);
        in.StC_DOF_MODE = STC_DOF_MODE_FORCE_DLL;
        in.StC_CMODE = STC_CMODE_ACTIVE_EXTERN;
        CHECK(StC_Init(&in, &init, &p, x, other, &io, msg) == STC_OK, msg);
        identity_inputs(u, 1);
        u[0].CmdForce[0] = 1.0;
        u[0].P.Orientation[0][1] = INFINITY;
        StC_OutputType y1;
        CHECK(StC_CalcOutput(0.0, u, &p, x, m, &y1, msg) == STC_SEVERE &&
              strstr(msg, "P Orientation is not finite"), "Inf orientation in mode 7");
    }

    test_abi_and_step_counter();
    printf("C core tests: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
