/* DOF modes 6 (prescribed force and moment time series) and 7 (force from an external
 * controller), per mesh point: no states, loads only.  OpenFAST's StC_CalcOutput and InterpStp of
 * the NWTC library (sources as in stc_omni.c). */
#include <stddef.h>

#include "stc_check.h"
#include "stc_forced.h"
#include "stc_mode_shared.h"
#include "stc_nonfinite.h"

/* InterpStp (NWTC_Num): column col of the (n, 7) series at time t; the first row's value at or
 * before its time, the last row's at or after its time, linear in between on the interval
 * t_k <= t < t_k+1 (so a repeated time steps the value). */
static double interp_stp(const double *tbl, int n, int col, double t)
{
    if (t <= tbl[0]) return tbl[col];
    if (t >= tbl[7 * (n - 1)]) return tbl[7 * (n - 1) + col];
    int lo = 0, hi = n - 1;  /* t_lo <= t < t_hi */
    while (hi - lo > 1) {
        const int mid = lo + (hi - lo) / 2;
        if (tbl[7 * mid] <= t) lo = mid;
        else hi = mid;
    }
    const double *a = tbl + 7 * lo, *b = tbl + 7 * hi;
    return (b[col] - a[col]) * (t - a[0]) / (b[0] - a[0]) + a[col];
}

int stc_forced_deriv(const StC_ParameterType *p, const StC_InputType *u, StC_MiscVarType *m,
                     double dxdt[6])
{
    stc_local_frame_fresh(p, u, m);
    memset(dxdt, 0, 6 * sizeof(double));  /* no states to advance */
    if (p->StC_DOF_MODE == STC_DOF_MODE_FORCE_DLL) memcpy(m->F_ext, u->CmdForce, sizeof m->F_ext);
    return STC_OK;
}

int stc_forced_prescribed_output(double t, int i, const StC_ParameterType *p, const StC_InputType *u,
                                 StC_MiscVarType *m, StC_OutputType *y)
{
    double dxdt[6];
    stc_forced_deriv(p, u, m, dxdt);  /* StC_CalcOutput calls StC_CalcContStateDeriv first */
    memset(y, 0, sizeof *y);
    const double (*R)[3] = u->P.Orientation;
    double F[3], Mo[3];
    /* StC_CalcOutput, STC_DOF_MODE_PRESCRIBED: InterpStp of each column at Time, the series of this
     * mesh point; global coordinates as given, local ones rotated with R^T */
    const double *tbl = p->PrescribedForces + 7 * (size_t)p->PrescribedStart[i];
    const int n = p->NumPrescribed[i];
    for (int j = 0; j < 3; ++j) {
        F[j] = interp_stp(tbl, n, 1 + j, t);
        Mo[j] = interp_stp(tbl, n, 4 + j, t);
    }
    if (p->PrescribedForcesCoordSys == 1) {  /* PRESCRIBED_FORCE_GLOBAL */
        memcpy(y->ForceP, F, sizeof F);
        memcpy(y->MomentP, Mo, sizeof Mo);
        stc_matvec(R, y->ForceP, y->ForcePLocal);
        stc_matvec(R, y->MomentP, y->MomentPLocal);
        return stc_finite_sum(&y->ForceP[0], 6) && stc_check_outputs_finite(y) ? STC_OK : STC_SEVERE;
    }
    stc_loads_to_global(R, F, Mo, y);
    const int loads = stc_finite_sum(y->ForceP, 3) && stc_finite_sum(y->MomentP, 3);
    return loads && stc_check_outputs_finite(y) ? STC_OK : STC_SEVERE;
}

int stc_forced_external_output(const StC_ParameterType *p, const StC_InputType *u, StC_MiscVarType *m,
                               StC_OutputType *y)
{
    double dxdt[6];
    stc_forced_deriv(p, u, m, dxdt);  /* StC_CalcOutput calls StC_CalcContStateDeriv first */
    memset(y, 0, sizeof *y);
    /* STC_DOF_MODE_FORCE_DLL: y = F_ext, M_ext, global coordinates only (validated) */
    const double (*R)[3] = u->P.Orientation;
    memcpy(y->ForceP, u->CmdForce, sizeof y->ForceP);
    memcpy(y->MomentP, u->CmdMoment, sizeof y->MomentP);
    stc_matvec(R, y->ForceP, y->ForcePLocal);
    stc_matvec(R, y->MomentP, y->MomentPLocal);
    const int loads = stc_finite_sum(y->ForceP, 3) && stc_finite_sum(y->MomentP, 3);
    return loads && stc_check_outputs_finite(y) ? STC_OK : STC_SEVERE;
}
