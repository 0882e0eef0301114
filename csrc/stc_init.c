/* StC_Init and StC_End: deck data to parameters, initial states and node positions
 * (OpenFAST's StC_Init, StC_SetParameters and the two-node mesh of the paper's Appendix A).
 * Every DOF mode and control mode of the current OpenFAST codes has its equations here:
 * mode 1 in stc_physics.c, the others and semi-active control in stc_modes.c. */
#include "stc_internal.h"
#include "stc_validate.h"

#define STC_VERSION "0.1.0"

const char *StC_Version(void) { return STC_VERSION; }

/* The prescribed force series of StC_DOF_MODE 6 (OpenFAST reads them in StC_Init from
 * PrescribedForcesFile, one per mesh point, or takes PassedPrescribeFrcData from the init input;
 * here the caller passes the rows, NumPrescribed per mesh point, one point after another). */
static int check_prescribed(const StC_InitInputType *init, int n, char *msg)
{
    if (!init->PrescribedForces)
        return stc_fail(msg, STC_ERROR, "PrescribedForcesFile: StC_DOF_MODE 6 (prescribed force) needs "
                        "the time series of every mesh point (init input PrescribedForces, NumPrescribed)");
    const double *row = init->PrescribedForces;
    for (int i = 0; i < n; ++i) {
        const int rows = init->NumPrescribed[i];
        if (rows < 1)
            return stc_fail(msg, STC_ERROR, "PrescribedForcesFile: mesh point %d: %d rows; expected at "
                            "least one row of time, FX, FY, FZ, MX, MY, MZ", i + 1, rows);
        for (int r = 0; r < rows; ++r, row += 7) {
            for (int c = 0; c < 7; ++c)
                if (!isfinite(row[c]))
                    return stc_fail(msg, STC_ERROR, "PrescribedForcesFile: mesh point %d, row %d, column "
                                    "%d is not finite", i + 1, r + 1, c + 1);
            if (r > 0 && row[0] < row[-7])  /* InterpStp needs times that do not decrease */
                return stc_fail(msg, STC_ERROR, "PrescribedForcesFile: mesh point %d, row %d: time %g s "
                                "after %g s; expected times that do not decrease", i + 1, r + 1,
                                row[0], row[-7]);
        }
    }
    return STC_OK;
}

int StC_Init(const StC_InputFile *inp, const StC_InitInputType *init, StC_ParameterType *p,
             StC_ContinuousStateType *x, StC_OtherStateType *other, StC_InitOutputType *initout,
             char *msg)
{
    stc_clear(msg);
    if (!inp || !init || !p)
        return stc_fail(msg, STC_FATAL, "StC_Init: input file, init input and parameters are required");
    const int n = init->NumMeshPts;
    char field[STC_MSG_LEN];
    int status = StC_ValidateInputFile(inp, n, field, msg);
    if (status >= STC_ERROR) return status;
    for (int j = 0; j < 3; ++j)
        if (!isfinite(init->Gravity[j]))
            return stc_fail(msg, STC_ERROR, "Gravity: component %d is not finite", j + 1);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 3; ++j) {
            if (!isfinite(init->InitRefPos[i][j]))
                return stc_fail(msg, STC_ERROR, "InitRefPos: mesh point %d is not finite", i + 1);
            for (int k = 0; k < 3; ++k)
                if (!isfinite(init->InitRefOrient[i][j][k]))
                    return stc_fail(msg, STC_ERROR, "InitRefOrient: mesh point %d is not finite", i + 1);
        }
    const int dm = inp->StC_DOF_MODE;
    if (dm == DOFMode_Prescribed) {
        int s = check_prescribed(init, n, msg);
        if (s != STC_OK) return s;
    }

    memset(p, 0, sizeof *p);
    p->NumMeshPts = n;
    p->StC_DOF_MODE = inp->StC_DOF_MODE;
    p->StC_CMODE = inp->StC_CMODE;
    p->StC_SA_MODE = inp->StC_SA_MODE;
    const int indept = dm == DOFMode_Indept;
    const int omni = dm == DOFMode_Omni || dm == DOFMode_OmniXYZ;
    /* Axes with a state equation (OpenFAST StC_CalcContStateDeriv): mode 1 the deck's; omni XY
     * and the TLCDs x and y; omni XYZ all three; modes 0, 6 and 7 none. */
    p->DOF[0] = indept ? inp->StC_X_DOF != 0 : (omni || dm == DOFMode_TLCD);
    p->DOF[1] = indept ? inp->StC_Y_DOF != 0 : (omni || dm == DOFMode_TLCD);
    p->DOF[2] = indept ? inp->StC_Z_DOF != 0 : dm == DOFMode_OmniXYZ;
    /* The deck's masses act on every axis in the constraint reactions (Eqs. 8, 13, 18), as in
     * OpenFAST; inertance only on enabled axes (a disabled axis has no inerter, stc-notes.md).
     * The omni modes have one mass, StC_Omni_M, on every axis (StC_SetParameters: M_Omni). */
    const double mass[3] = {omni ? inp->StC_Omni_M : inp->StC_X_M, omni ? inp->StC_Omni_M : inp->StC_Y_M,
                            omni ? inp->StC_Omni_M : inp->StC_Z_M};
    const double k[3] = {inp->StC_X_K, inp->StC_Y_K, inp->StC_Z_K};
    const double c[3] = {inp->StC_X_C, inp->StC_Y_C, inp->StC_Z_C};
    const double b[3] = {inp->StC_X_b, inp->StC_Y_b, inp->StC_Z_b};
    const double psp[3] = {inp->StC_X_PSP, inp->StC_Y_PSP, inp->StC_Z_PSP};
    const double nsp[3] = {inp->StC_X_NSP, inp->StC_Y_NSP, inp->StC_Z_NSP};
    const double ks[3] = {inp->StC_X_KS, inp->StC_Y_KS, inp->StC_Z_KS};
    const double cs[3] = {inp->StC_X_CS, inp->StC_Y_CS, inp->StC_Z_CS};
    const double chi[3] = {inp->StC_X_C_HIGH, inp->StC_Y_C_HIGH, inp->StC_Z_C_HIGH};
    const double clo[3] = {inp->StC_X_C_LOW, inp->StC_Y_C_LOW, inp->StC_Z_C_LOW};
    const double cbr[3] = {inp->StC_X_C_BRAKE, inp->StC_Y_C_BRAKE, inp->StC_Z_C_BRAKE};
    const double dsp[3] = {inp->StC_X_DSP, inp->StC_Y_DSP, inp->StC_Z_DSP};
    int tmdi = 0;
    for (int j = 0; j < 3; ++j) {
        p->M[j] = mass[j];
        p->K[j] = k[j];
        p->C[j] = c[j];
        p->B[j] = indept && p->DOF[j] ? b[j] : 0.0;  /* the inerter is mode 1's only */
        p->Meff[j] = p->M[j] + p->B[j];
        p->InvMeff[j] = p->DOF[j] && p->Meff[j] > 0.0 ? 1.0 / p->Meff[j] : 0.0;  /* TLCD: no mass */
        p->P_SP[j] = psp[j];
        p->N_SP[j] = nsp[j];
        p->K_S[j] = ks[j];
        p->C_S[j] = cs[j];
        p->C_High[j] = chi[j];
        p->C_Low[j] = clo[j];
        p->C_Brake[j] = cbr[j];
        p->Gravity[j] = init->Gravity[j];
        p->X0[2 * j] = p->DOF[j] ? dsp[j] : 0.0;  /* OpenFAST StC_Init; 6 and 7 have no states */
        p->X0[2 * j + 1] = 0.0;
        if (p->B[j] > 0.0) tmdi = 1;
    }
    p->T_offset[0] = inp->StC_T_X;
    p->T_offset[1] = inp->StC_T_Y;
    p->T_offset[2] = inp->StC_T_Z;
    p->NumNodes = tmdi ? 2 : 1;

    int preload_mode = 0;
    double preload = 0.0;
    stc_parse_preload(inp->StC_Z_PreLdC, &preload_mode, &preload);  /* validated above */
    if (preload_mode == PreLd_Gravity)
        p->Z_PreLd = p->DOF[2] ? -p->Gravity[2] * p->M[2] : 0.0;  /* stc-notes.md: -g_z m */
    else
        p->Z_PreLd = preload_mode == PreLd_Value && p->DOF[2] ? preload : 0.0;

    p->Use_F_TBL = inp->Use_F_TBL && (indept || omni);
    p->NKInpSt = p->Use_F_TBL ? inp->NKInpSt : 0;
    p->F_TBL = p->Use_F_TBL ? inp->F_TBL : NULL;
    for (int i = 0; i < STC_MAX_POINTS; ++i) p->StC_CChan[i] = inp->StC_CChan[i];

    /* StC_SetParameters: TLCD parameters (fore-aft X, side-side Y) */
    p->L_X = inp->L_X;
    p->B_X = inp->B_X;
    p->area_X = inp->area_X;
    p->area_ratio_X = inp->area_ratio_X;
    p->headLossCoeff_X = inp->headLossCoeff_X;
    p->rho_X = inp->rho_X;
    p->L_Y = inp->L_Y;
    p->B_Y = inp->B_Y;
    p->area_Y = inp->area_Y;
    p->area_ratio_Y = inp->area_ratio_Y;
    p->headLossCoeff_Y = inp->headLossCoeff_Y;
    p->rho_Y = inp->rho_Y;
    /* StC_SetParameters: prescribed forces (the caller's rows, kept by pointer like F_TBL) */
    p->PrescribedForcesCoordSys = inp->PrescribedForcesCoordSys;
    if (dm == DOFMode_Prescribed) {
        p->PrescribedForces = init->PrescribedForces;
        for (int i = 0, start = 0; i < n; start += init->NumPrescribed[i], ++i) {
            p->NumPrescribed[i] = init->NumPrescribed[i];
            p->PrescribedStart[i] = start;
        }
    }

    const double pos[3] = {inp->StC_P_X, inp->StC_P_Y, inp->StC_P_Z};
    if (initout) {
        memset(initout, 0, sizeof *initout);
        initout->NumNodes = p->NumNodes;
    }
    for (int i = 0; i < n; ++i) {
        if (x) memcpy(x[i].StC_x, p->X0, sizeof p->X0);
        if (other) memset(&other[i], 0, sizeof other[i]);
        if (initout) {
            /* Node P: the reference origin plus R0^T times the deck's local position; node T:
             * P plus R0^T times the local offset, orientation that of P (DESIGN.md). */
            double off[3], toff[3];
            stc_matTvec(init->InitRefOrient[i], pos, off);
            stc_matTvec(init->InitRefOrient[i], p->T_offset, toff);
            for (int j = 0; j < 3; ++j) {
                initout->RefPosP[i][j] = init->InitRefPos[i][j] + off[j];
                initout->RefPosT[i][j] = p->NumNodes == 2 ? initout->RefPosP[i][j] + toff[j] : 0.0;
            }
        }
    }
    return status;
}

int StC_End(StC_ParameterType *p, char *msg)
{
    stc_clear(msg);
    if (!p) return stc_fail(msg, STC_FATAL, "StC_End: no parameters (NULL)");
    memset(p, 0, sizeof *p);  /* NumMeshPts = 0: any later call on p fails cleanly */
    return STC_OK;
}
