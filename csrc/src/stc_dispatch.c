/* The public per-step entry points StC_CalcContStateDeriv and StC_CalcOutput: argument checks,
 * the loop over mesh points, and the choice of the DOF mode's equations (stc_tmd.h, stc_omni.h,
 * stc_tlcd.h, stc_forced.h). */
#include "stc_check.h"
#include "stc_dispatch.h"
#include "stc_fields.h"
#include "stc_forced.h"
#include "stc_omni.h"
#include "stc_tlcd.h"
#include "stc_tmd.h"

int stc_dispatch_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                       StC_MiscVarType *m, double dxdt[6])
{
    switch (p->StC_DOF_MODE) {
    case STC_DOF_MODE_NONE:
        memset(m, 0, sizeof *m);
        memset(dxdt, 0, 6 * sizeof(double));
        return STC_OK;
    case STC_DOF_MODE_INDEPT:
        return stc_tmd_deriv(p, u, x, m, dxdt);
    case STC_DOF_MODE_OMNI:
    case STC_DOF_MODE_OMNI_XYZ:
        return stc_omni_deriv(p, u, x, m, dxdt);
    case STC_DOF_MODE_TLCD:
        return stc_tlcd_deriv(p, u, x, m, dxdt);
    default:  /* STC_DOF_MODE_PRESCRIBED, STC_DOF_MODE_FORCE_DLL (validated) */
        return stc_forced_deriv(p, u, m, dxdt);
    }
}

/* Loads of mesh point i (0-based) at time t. */
static int mode_output(double t, int i, const StC_ParameterType *p, const StC_InputType *u,
                       const double x[6], StC_MiscVarType *m, StC_OutputType *y)
{
    switch (p->StC_DOF_MODE) {
    case STC_DOF_MODE_NONE:  /* every load and the inerter zero; the measured motion the states */
        memset(m, 0, sizeof *m);
        memset(y, 0, sizeof *y);
        for (int j = 0; j < 3; ++j) {
            y->MeasDisp[j] = x[2 * j];
            y->MeasVel[j] = x[2 * j + 1];
        }
        return stc_check_outputs_finite(y) ? STC_OK : STC_SEVERE;
    case STC_DOF_MODE_INDEPT:
        return stc_tmd_output(p, u, x, m, y);
    case STC_DOF_MODE_OMNI:
    case STC_DOF_MODE_OMNI_XYZ:
        return stc_omni_output(p, u, x, m, y);
    case STC_DOF_MODE_TLCD:
        return stc_tlcd_output(p, u, x, m, y);
    case STC_DOF_MODE_PRESCRIBED:
        return stc_forced_prescribed_output(t, i, p, u, m, y);
    default:  /* STC_DOF_MODE_FORCE_DLL (validated) */
        return stc_forced_external_output(p, u, m, y);
    }
}

static int check_args(double t, const StC_ParameterType *p, const void *u, const void *x,
                      const void *m, const void *out, const char *who, char *msg)
{
    if (!p || !u || !x || !m || !out)
        return stc_fail(msg, STC_FATAL, "%s: parameters, inputs, states, misc and result are required", who);
    const int status = stc_check_ready(p, who, msg);
    return status != STC_OK ? status : stc_check_time(t, who, msg);
}

/* Everything the equations read is checked first (stc_check.h), so a result that is still not
 * finite comes from an overflow inside them. */
static int overflow(const char *who, double t, int i, char *msg)
{
    return stc_fail(msg, STC_SEVERE, "%s: t = %g s, mesh point %d: the result is not finite (an "
                    "intermediate result overflowed)", who, t, i + 1);
}

int StC_CalcContStateDeriv(double t, const StC_InputType *u, const StC_ParameterType *p,
                           const StC_ContinuousStateType *x, StC_MiscVarType *m,
                           StC_ContinuousStateType *dxdt, char *msg)
{
    static const char who[] = "StC_CalcContStateDeriv";
    int status = check_args(t, p, u, x, m, dxdt, who, msg);
    if (status == STC_OK) status = stc_check_call(p, u, 1, NULL, x, who, t, msg);
    if (status != STC_OK) return status;
    for (int i = 0; i < p->NumMeshPts; ++i)
        if (stc_dispatch_deriv(p, &u[i], x[i].StC_x, &m[i], dxdt[i].StC_x) != STC_OK)
            return overflow(who, t, i, msg);
    stc_clear(msg);
    return STC_OK;
}

/* The loads of every mesh point, the arguments checked (StC_CalcOutput, StC_Simulate's records). */
int stc_dispatch_outputs(double t, const StC_ParameterType *p, const StC_InputType *u,
                         const StC_ContinuousStateType *x, StC_MiscVarType *m, StC_OutputType *y,
                         const char *who, char *msg)
{
    for (int i = 0; i < p->NumMeshPts; ++i)
        if (mode_output(t, i, p, &u[i], x[i].StC_x, &m[i], &y[i]) != STC_OK)  /* each tests every output */
            return overflow(who, t, i, msg);
    stc_clear(msg);
    return STC_OK;
}

int StC_CalcOutput(double t, const StC_InputType *u, const StC_ParameterType *p,
                   const StC_ContinuousStateType *x, StC_MiscVarType *m, StC_OutputType *y,
                   char *msg)
{
    static const char who[] = "StC_CalcOutput";
    int status = check_args(t, p, u, x, m, y, who, msg);
    if (status != STC_OK) return status;
    if (p->NumMeshPts == 1 && p->StC_DOF_MODE == STC_DOF_MODE_INDEPT) {  /* the common case: one call */
        status = stc_tmd_calc_output(p, u, x, m, y);
        if (status == STC_SEVERE) return overflow(who, t, 0, msg);
        if (status == STC_OK) {
            stc_clear(msg);
            return STC_OK;
        }
    }
    status = stc_check_call(p, u, 1, NULL, x, who, t, msg);
    if (status != STC_OK) return status;
    return stc_dispatch_outputs(t, p, u, x, m, y, who, msg);
}
