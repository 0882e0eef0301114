/* The C test program's other DOF modes and non-finite numbers (tests/c/test_core.c runs them). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test_core.h"

/* The other DOF modes and semi-active control through every entry point. */
void test_core_modes(void)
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

    /* the other DOF modes and semi-active control (stc_omni.c, stc_tlcd.c, stc_forced.c,
     * stc_semi.c) through every entry point, three mesh points, moving and rotating inputs:
     * finite results, no out-of-bounds access (ASan) */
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

/* Non-finite numbers reach no computation. */
void test_core_nonfinite(void)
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
    StC_InputSeriesType s;
    static double t_out[11];
    static StC_ContinuousStateType x_out[11];
    static StC_OutputType y_out[11];
    /* non-finite numbers reach no computation (stc_check.c): a series sample, the prescribed
     * series changed after StC_Init, an Inf orientation in mode 7 (whose loads are the commands:
     * the orientation is still an input, checked like the others) */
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
