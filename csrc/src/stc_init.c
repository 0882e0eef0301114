/* StC_Init and StC_End: deck data to parameters, initial states and node positions
 * (OpenFAST's StC_Init, StC_SetParameters and the two-node mesh of the paper's Appendix A).
 * Every DOF mode and control mode of the current OpenFAST codes has its equations in the
 * mode files: mode 1 in stc_tmd.c, the others in stc_omni.c, stc_tlcd.c and stc_forced.c, and
 * semi-active control in stc_semi.c. */
#include "stc_fields.h"
#include "stc_vec3.h"
#include "stc_validate.h"

/* The init input's numbers: gravity and the reference positions and orientations finite, the
 * prescribed series of mode 6 (stc_validate_prescribed). */
static int check_init_input(const StC_InitInputType *init, int dof_mode, char *msg)
{
    const int n = init->NumMeshPts;
    for (int j = 0; j < 3; ++j)
        if (!isfinite(init->Gravity[j]))
            return stc_fail(msg, STC_SEVERE, "Gravity: component %d is not finite", j + 1);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 3; ++j) {
            if (!isfinite(init->InitRefPos[i][j]))
                return stc_fail(msg, STC_SEVERE, "InitRefPos: mesh point %d is not finite", i + 1);
            for (int k = 0; k < 3; ++k)
                if (!isfinite(init->InitRefOrient[i][j][k]))
                    return stc_fail(msg, STC_SEVERE, "InitRefOrient: mesh point %d is not finite", i + 1);
        }
    if (dof_mode == STC_DOF_MODE_PRESCRIBED)
        return stc_validate_prescribed(init->PrescribedForces, init->NumPrescribed, n, msg);
    return STC_OK;
}

/* StC_SetParameters per axis: the axes with a state equation, masses, inertances, spring, damper,
 * stops, semi-active gains, gravity and the initial states; the number of nodes (2 with an
 * inerter). */
static void set_axes(const StC_InputFile *inp, const StC_InitInputType *init, StC_ParameterType *p)
{
    const int dm = inp->StC_DOF_MODE;
    const int indept = dm == STC_DOF_MODE_INDEPT;
    const int omni = dm == STC_DOF_MODE_OMNI || dm == STC_DOF_MODE_OMNI_XYZ;
    /* Axes with a state equation (OpenFAST StC_CalcContStateDeriv): mode 1 the deck's; omni XY
     * and the TLCDs x and y; omni XYZ all three; modes 0, 6 and 7 none. */
    p->DOF[0] = indept ? inp->StC_X_DOF != 0 : (omni || dm == STC_DOF_MODE_TLCD);
    p->DOF[1] = indept ? inp->StC_Y_DOF != 0 : (omni || dm == STC_DOF_MODE_TLCD);
    p->DOF[2] = indept ? inp->StC_Z_DOF != 0 : dm == STC_DOF_MODE_OMNI_XYZ;
    /* The deck's masses act on every axis in the constraint reactions (Eqs. 8, 13, 18), as in
     * OpenFAST; inertance only on enabled axes (a disabled axis has no inerter, docs/stc-notes.md).
     * The omni modes have one mass, StC_Omni_M, on every axis (StC_SetParameters: M_Omni). */
    const double mass[3] = {omni ? inp->StC_Omni_M : inp->StC_X_M, omni ? inp->StC_Omni_M : inp->StC_Y_M,
                            omni ? inp->StC_Omni_M : inp->StC_Z_M};
    const double k[3] = STC_DECK_XYZ(inp, K), c[3] = STC_DECK_XYZ(inp, C), b[3] = STC_DECK_XYZ(inp, b);
    const double psp[3] = STC_DECK_XYZ(inp, PSP), nsp[3] = STC_DECK_XYZ(inp, NSP);
    const double ks[3] = STC_DECK_XYZ(inp, KS), cs[3] = STC_DECK_XYZ(inp, CS);
    const double chi[3] = STC_DECK_XYZ(inp, C_HIGH), clo[3] = STC_DECK_XYZ(inp, C_LOW);
    const double cbr[3] = STC_DECK_XYZ(inp, C_BRAKE), dsp[3] = STC_DECK_XYZ(inp, DSP);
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
    const double toffset[3] = STC_DECK_AT_XYZ(inp, T);
    memcpy(p->T_offset, toffset, sizeof p->T_offset);
    p->NumNodes = tmdi ? 2 : 1;
}

/* The Z pre-load (after set_axes: it reads the z mass and gravity), the spring table of modes 1, 2
 * and 3 and the prescribed forces of mode 6 (both the caller's arrays, kept by pointer). */
static void set_loads(const StC_InputFile *inp, const StC_InitInputType *init, StC_ParameterType *p)
{
    const int dm = inp->StC_DOF_MODE;
    int preload_mode = 0;
    double preload = 0.0;
    stc_validate_preload(inp->StC_Z_PreLdC, &preload_mode, &preload);  /* validated by StC_Init */
    if (preload_mode == STC_PRELD_GRAVITY)
        p->Z_PreLd = p->DOF[2] ? -p->Gravity[2] * p->M[2] : 0.0;  /* docs/stc-notes.md: -g_z m */
    else
        p->Z_PreLd = preload_mode == STC_PRELD_VALUE && p->DOF[2] ? preload : 0.0;

    const int table_mode = dm == STC_DOF_MODE_INDEPT || dm == STC_DOF_MODE_OMNI || dm == STC_DOF_MODE_OMNI_XYZ;
    p->Use_F_TBL = inp->Use_F_TBL && table_mode;
    p->NKInpSt = p->Use_F_TBL ? inp->NKInpSt : 0;
    p->F_TBL = p->Use_F_TBL ? inp->F_TBL : NULL;

    if (dm == STC_DOF_MODE_PRESCRIBED) {  /* StC_SetParameters: the series, one point after another */
        p->PrescribedForces = init->PrescribedForces;
        for (int i = 0, start = 0; i < p->NumMeshPts; start += init->NumPrescribed[i], ++i) {
            p->NumPrescribed[i] = init->NumPrescribed[i];
            p->PrescribedStart[i] = start;
        }
    }
}

/* The initial states, zeroed other states and the node positions: node P the reference origin
 * plus R0^T times the deck's local position; node T P plus R0^T times the local offset, its
 * orientation that of P (docs/DESIGN.md).  Any of x, other, initout may be NULL. */
static void initial_states(const StC_InputFile *inp, const StC_InitInputType *init, const StC_ParameterType *p,
                           StC_ContinuousStateType *x, StC_OtherStateType *other, StC_InitOutputType *initout)
{
    const double pos[3] = STC_DECK_AT_XYZ(inp, P);
    if (initout) {
        memset(initout, 0, sizeof *initout);
        initout->NumNodes = p->NumNodes;
    }
    for (int i = 0; i < p->NumMeshPts; ++i) {
        if (x) memcpy(x[i].StC_x, p->X0, sizeof p->X0);
        if (other) memset(&other[i], 0, sizeof other[i]);
        if (!initout) continue;
        double off[3], toff[3];
        stc_matTvec(init->InitRefOrient[i], pos, off);
        stc_matTvec(init->InitRefOrient[i], p->T_offset, toff);
        for (int j = 0; j < 3; ++j) {
            initout->RefPosP[i][j] = init->InitRefPos[i][j] + off[j];
            initout->RefPosT[i][j] = p->NumNodes == 2 ? initout->RefPosP[i][j] + toff[j] : 0.0;
        }
    }
}

int StC_Init(const StC_InputFile *inp, const StC_InitInputType *init, StC_ParameterType *p,
             StC_ContinuousStateType *x, StC_OtherStateType *other, StC_InitOutputType *initout,
             char *msg)
{
    stc_clear(msg);
    if (!inp || !init || !p)
        return stc_fail(msg, STC_FATAL, "StC_Init: input file, init input and parameters are required");
    char field[STC_MSG_LEN];
    const int status = StC_ValidateInputFile(inp, init->NumMeshPts, field, msg);  /* warnings kept */
    if (status >= STC_SEVERE) return status;
    const int s = check_init_input(init, inp->StC_DOF_MODE, msg);
    if (s != STC_OK) return s;

    memset(p, 0, sizeof *p);
    p->NumMeshPts = init->NumMeshPts;
    /* StC_SetParameters: the fields the deck gives as they are (modes, TLCD parameters, channels,
     * the prescribed forces' coordinate system, the spring table, checked by the validation) */
#define SAME(name) \
    _Static_assert(sizeof p->name == sizeof inp->name, #name " differs in size"); \
    memcpy(&p->name, &inp->name, sizeof p->name);
    STC_PARAMETERTYPE_FROM_INPUTFILE(SAME)
#undef SAME
    set_axes(inp, init, p);
    set_loads(inp, init, p);
    initial_states(inp, init, p, x, other, initout);
    return status;
}

int StC_End(StC_ParameterType *p, char *msg)
{
    stc_clear(msg);
    if (!p) return stc_fail(msg, STC_FATAL, "StC_End: no parameters (NULL)");
    memset(p, 0, sizeof *p);  /* NumMeshPts = 0: any later call on p fails cleanly */
    return STC_OK;
}
