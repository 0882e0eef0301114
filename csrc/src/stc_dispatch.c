/* The public per-step entry points StC_CalcContStateDeriv and StC_CalcOutput: argument checks,
 * the loop over mesh points, and the choice of the DOF mode's equations (stc_modes.h). */
#include "stc_diagnose.h"
#include "stc_dispatch.h"
#include "stc_fields.h"
#include "stc_modes.h"

int stc_deriv_point(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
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
        return stc_force_deriv(p, u, m, dxdt);
    }
}

/* Loads of mesh point i (0-based) at time t. */
static int output_point(double t, int i, const StC_ParameterType *p, const StC_InputType *u,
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
        return stc_outputs_finite(y) ? STC_OK : STC_SEVERE;
    case STC_DOF_MODE_INDEPT:
        return stc_tmd_output(p, u, x, m, y);
    case STC_DOF_MODE_OMNI:
    case STC_DOF_MODE_OMNI_XYZ:
        return stc_omni_output(p, u, x, m, y);
    case STC_DOF_MODE_TLCD:
        return stc_tlcd_output(p, u, x, m, y);
    case STC_DOF_MODE_PRESCRIBED:
        return stc_prescribed_output(t, i, p, u, m, y);
    default:  /* STC_DOF_MODE_FORCE_DLL (validated) */
        return stc_external_output(p, u, m, y);
    }
}

static int check_args(double t, const StC_ParameterType *p, const void *u, const void *x,
                      const void *m, const void *out, const char *who, char *msg)
{
    if (!p || !u || !x || !m || !out)
        return stc_fail(msg, STC_FATAL, "%s: parameters, inputs, states, misc and result are required", who);
    if (p->NumMeshPts < 1 || p->NumMeshPts > STC_MAX_POINTS)
        return stc_fail(msg, STC_FATAL, "%s: parameters not initialised (NumMeshPts = %d)", who,
                        p->NumMeshPts);
    return stc_check_time(t, who, msg);
}

/* Everything the equations read is checked first (stc_diagnose.h), so a result that is still not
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
    if (status == STC_OK) status = stc_check_call(p, u, x, who, t, msg);
    if (status != STC_OK) return status;
    for (int i = 0; i < p->NumMeshPts; ++i)
        if (stc_deriv_point(p, &u[i], x[i].StC_x, &m[i], dxdt[i].StC_x) != STC_OK)
            return overflow(who, t, i, msg);
    stc_clear(msg);
    return STC_OK;
}

_Static_assert(sizeof(StC_OutputType) == STC_OUTPUTTYPE_N_DOUBLES * sizeof(double),
               "StC_OutputType is its registry's doubles, without padding");

/* (Built for AVX2 too: it runs at every output.  Static, with a plain wrapper: the resolver of an
 * external clone would be exported.) */
STC_SIMD_CLONES static int outputs_finite(const StC_OutputType *y)
{
    return stc_all_finite((const double *)y, STC_OUTPUTTYPE_N_DOUBLES);
}

int stc_outputs_finite(const StC_OutputType *y)
{
    return outputs_finite(y);
}

/* The loads of every mesh point, the arguments checked (StC_CalcOutput, StC_Simulate's records). */
int stc_outputs(double t, const StC_ParameterType *p, const StC_InputType *u,
                const StC_ContinuousStateType *x, StC_MiscVarType *m, StC_OutputType *y,
                const char *who, char *msg)
{
    for (int i = 0; i < p->NumMeshPts; ++i)
        if (output_point(t, i, p, &u[i], x[i].StC_x, &m[i], &y[i]) != STC_OK)  /* each tests every output */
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
    status = stc_check_call(p, u, x, who, t, msg);
    if (status != STC_OK) return status;
    return stc_outputs(t, p, u, x, m, y, who, msg);
}
