/* The bulk NaN/Inf tests of the entry points (stc_check.c names the field when one fails),
 * inline, so that a function built for AVX2 (STC_SIMD_CLONES) runs them in its own build: the
 * registry's runs of doubles ORed into one accumulator (stc_nonfinite_acc). */
#ifndef STC_CHECK_BULK_H
#define STC_CHECK_BULK_H

#include <stddef.h>

#include "stc_fields.h"
#include "stc_nonfinite.h"

/* The parameter struct's reals are two runs of doubles, M .. Gravity and X0 .. rho_Y (the registry's
 * order), so the bulk test is two loops of constant length; the field search (stc_check.c) is
 * the registry's table, so a field outside the runs would still be named (and the assertion says the
 * runs hold every real). */
#define STC_RUN_DOUBLES(first, last) \
    ((offsetof(StC_ParameterType, last) + sizeof(((StC_ParameterType *)0)->last) - \
      offsetof(StC_ParameterType, first)) / sizeof(double))
enum { STC_PARAM_RUN1 = STC_RUN_DOUBLES(M, Gravity), STC_PARAM_RUN2 = STC_RUN_DOUBLES(X0, rho_Y) };
#define STC_SIZE(name, rows, cols) + (rows) * (cols)
_Static_assert(STC_PARAM_RUN1 + STC_PARAM_RUN2 == 0 STC_PARAMETERTYPE_REALS(STC_SIZE),
               "the parameters' reals are the two runs");
#undef STC_SIZE

/* table: p->Use_F_TBL, or 0 where the caller knows it is off (a constant then). */
STC_BULK void stc_params_acc_of(stc_bits4 *acc, const StC_ParameterType *p, int table)
{
    stc_nonfinite_acc(acc, p->M, STC_PARAM_RUN1);
    stc_nonfinite_acc(acc, p->X0, STC_PARAM_RUN2);
    if (table && p->F_TBL) stc_nonfinite_acc(acc, p->F_TBL, 6 * p->NKInpSt);
}

STC_BULK void stc_params_acc(stc_bits4 *acc, const StC_ParameterType *p)
{
    stc_params_acc_of(acc, p, p->Use_F_TBL);
}

/* The commands enter only under active control (stc_gains) and in DOF mode 7 (stc_forced.c). */
STC_BULK int stc_reads_commands(const StC_ParameterType *p)
{
    return p->StC_CMODE == STC_CMODE_ACTIVE_EXTERN || p->StC_CMODE == STC_CMODE_ACTIVE_DLL ||
           p->StC_DOF_MODE == STC_DOF_MODE_FORCE_DLL;
}

/* The input struct is node P, node T, then the commands, all doubles (stc_interp.c asserts the
 * size), so each part is one run of doubles for the bulk test.  Of node T the equations read only
 * the terminal's acceleration (the inerter's a_T, taken into the local frame with P's DCM:
 * docs/stc-notes.md errata), so that is all of T that is tested. */
_Static_assert(offsetof(StC_InputType, T) == sizeof(StC_NodeMotionType) &&
               offsetof(StC_InputType, CmdStiff) == 2 * sizeof(StC_NodeMotionType),
               "StC_InputType is P, T, then the commands");
enum { STC_T_ACC = offsetof(StC_InputType, T.TranslationAcc) / sizeof(double),
       STC_NODE_DOUBLES = STC_NODEMOTIONTYPE_N_DOUBLES,
       STC_COMMAND_DOUBLES = STC_INPUTTYPE_N_DOUBLES - 2 * STC_NODEMOTIONTYPE_N_DOUBLES };

/* Node P alone, P and T, and the commands, each a run of constant length (a loop the compiler
 * unrolls and vectorises: this runs at every entry point and every StC_Simulate sample). */
STC_BULK void stc_inputs_acc_of(stc_bits4 *acc, const StC_ParameterType *p, const StC_InputType *u,
                                int n, int commands)
{
    for (int i = 0; i < n; ++i) {
        const double *v = (const double *)&u[i];
        stc_nonfinite_acc(acc, v, STC_NODE_DOUBLES);
        if (p->NumNodes == 2) stc_nonfinite_acc_last3(acc, v + STC_T_ACC - 1);  /* after T RotationVel */
        if (commands) stc_nonfinite_acc(acc, v + 2 * STC_NODE_DOUBLES, STC_COMMAND_DOUBLES);
    }
}

STC_BULK void stc_inputs_acc(stc_bits4 *acc, const StC_ParameterType *p, const StC_InputType *u,
                             int n)
{
    stc_inputs_acc_of(acc, p, u, n, stc_reads_commands(p));
}

/* The bulk test of one input level and one mesh point, whether the spring table and the
 * commands are read given (constants at a call that knows them). */
STC_BULK int stc_point_finite_of(const StC_ParameterType *p, const StC_InputType *u,
                                 const StC_ContinuousStateType *x, int table, int commands)
{
    stc_bits4 acc = {0, 0, 0, 0};
    stc_params_acc_of(&acc, p, table);
    stc_inputs_acc_of(&acc, p, u, 1, commands);
    stc_nonfinite_acc(&acc, (const double *)x, STC_CONTINUOUSSTATETYPE_N_DOUBLES);
    return !stc_bits_any(&acc);
}

/* That of a passive deck (no commands, no table: stc_tmd_passive). */
STC_BULK int stc_passive_point_finite(const StC_ParameterType *p, const StC_InputType *u,
                                      const StC_ContinuousStateType *x)
{
    return stc_point_finite_of(p, u, x, 0, 0);
}

/* 1 when the parameters, n_levels levels of inputs (of the mesh points each) and the states are
 * all finite (stc_check_all_finite). */
STC_BULK int stc_all_finite_inline(const StC_ParameterType *p, const StC_InputType *u, int n_levels,
                                   const StC_ContinuousStateType *x)
{
    const int np = p->NumMeshPts;
    if (np == 1 && n_levels == 1)  /* StC_CalcOutput's common case: constant lengths throughout */
        return stc_point_finite_of(p, u, x, p->Use_F_TBL, stc_reads_commands(p));
    stc_bits4 acc = {0, 0, 0, 0};
    stc_params_acc(&acc, p);
    stc_inputs_acc(&acc, p, u, n_levels * np);
    if (np == 1) stc_nonfinite_acc(&acc, (const double *)x, STC_CONTINUOUSSTATETYPE_N_DOUBLES);
    else stc_nonfinite_acc(&acc, (const double *)x, np * STC_CONTINUOUSSTATETYPE_N_DOUBLES);
    return !stc_bits_any(&acc);
}

#endif
