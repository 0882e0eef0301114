/* The entry points' checks (stc_check.h).  Finiteness by registry field (the X-macro tables of
 * stc_fields.h), so that every message names the field: "P Orientation", "state StC_x 3",
 * "parameter K 2".  Each check first tests its numbers in bulk (stc_check_bulk.h: a few
 * nanoseconds, at every public entry point and every StC_Simulate sample) and looks for the field
 * only when that fails. */
#include <stddef.h>

#include "stc_check.h"
#include "stc_check_bulk.h"
#include "stc_fields.h"
#include "stc_nonfinite.h"

typedef struct {
    size_t offset;
    int rows, cols;
    const char *name;
} field_t;

#define NODE_FIELD(name, rows, cols) {offsetof(StC_NodeMotionType, name), rows, cols, #name},
static const field_t node_fields[] = {STC_NODEMOTIONTYPE_REALS(NODE_FIELD)};
#undef NODE_FIELD
#define COMMAND(name, rows, cols) {offsetof(StC_InputType, name), rows, cols, #name},
static const field_t commands[] = {STC_INPUTTYPE_REALS(COMMAND)};
#undef COMMAND
#define PARAM(name, rows, cols) {offsetof(StC_ParameterType, name), rows, cols, #name},
static const field_t params[] = {STC_PARAMETERTYPE_REALS(PARAM)};
#undef PARAM
#define STATE(name, rows, cols) {offsetof(StC_ContinuousStateType, name), rows, cols, #name},
static const field_t states[] = {STC_CONTINUOUSSTATETYPE_REALS(STATE)};
#undef STATE
#define HISTORY(name, rows, cols) {offsetof(StC_OtherStateType, name), rows, cols, #name},
static const field_t history[] = {STC_OTHERSTATETYPE_REALS(HISTORY)};
#undef HISTORY
#define COUNT(table) ((int)(sizeof table / sizeof table[0]))

/* Index of the first non-finite of the first `rows` rows of field f in base, or -1. */
static int first_bad(const void *base, const field_t *f, int rows)
{
    const double *v = (const double *)((const char *)base + f->offset);
    for (int k = 0; k < rows * f->cols; ++k)
        if (!isfinite(v[k])) return k;
    return -1;
}

/* "name", "name 3" (a vector's component) or "name 2 5" (a matrix's row and column), 1-based. */
static void component(const field_t *f, int k, char *buf, size_t size)
{
    if (f->rows * f->cols == 1) snprintf(buf, size, "%s", f->name);
    else if (f->cols == 1 || f->rows == 1) snprintf(buf, size, "%s %d", f->name, k + 1);
    else snprintf(buf, size, "%s %d %d", f->name, k / f->cols + 1, k % f->cols + 1);
}

static int bad_point(char *msg, const char *who, const char *label, int index, double t, int i,
                     const char *what, const char *name)
{
    char where[64];
    if (!label) snprintf(where, sizeof where, "t = %g s", t);
    else if (index < 0) snprintf(where, sizeof where, "%s (t = %g s)", label, t);
    else snprintf(where, sizeof where, "%s %d (t = %g s)", label, index, t);
    return stc_fail(msg, STC_SEVERE, "%s: %s, mesh point %d: %s%s is not finite", who, where, i + 1,
                    what, name);
}

int stc_check_params(const StC_ParameterType *p, const char *who, char *msg)
{
    stc_bits4 acc = {0, 0, 0, 0};
    stc_params_acc(&acc, p);
    if (!stc_bits_any(&acc)) return STC_OK;
    char name[64];
    for (int f = 0; f < COUNT(params); ++f) {
        const int k = first_bad(p, &params[f], params[f].rows);
        if (k >= 0) {
            component(&params[f], k, name, sizeof name);
            return stc_fail(msg, STC_SEVERE, "%s: parameter %s is not finite (changed after StC_Init?)",
                            who, name);
        }
    }
    /* the spring table is read through a pointer: the registry's tables do not list it */
    if (p->Use_F_TBL && p->F_TBL)
        for (int k = 0; k < 6 * p->NKInpSt; ++k)
            if (!isfinite(p->F_TBL[k]))
                return stc_fail(msg, STC_SEVERE, "%s: parameter F_TBL row %d column %d is not finite "
                                "(changed after StC_Init?)", who, k / 6 + 1, k % 6 + 1);
    return STC_OK;
}

/* The bulk tests run at every call, so they are built twice, for any x86-64 and for AVX2 (four
 * numbers per operation, and no alignment needed for a memory operand), the loader choosing by
 * the processor (STC_SIMD_CLONES, stc_internal.h).  The results are the same bits either way. */
STC_SIMD_CLONES static int inputs_finite(const StC_ParameterType *p, const StC_InputType *u)
{
    stc_bits4 acc = {0, 0, 0, 0};
    stc_inputs_acc(&acc, p, u, p->NumMeshPts);
    return !stc_bits_any(&acc);
}

STC_SIMD_CLONES static int all_finite_call(const StC_ParameterType *p, const StC_InputType *u, int n_levels,
                                           const StC_ContinuousStateType *x)
{
    return stc_all_finite_inline(p, u, n_levels, x);
}

/* (A clone of static linkage: the resolver of an external one would be exported.) */
int stc_check_all_finite(const StC_ParameterType *p, const StC_InputType *u, int n_levels,
                         const StC_ContinuousStateType *x)
{
    return all_finite_call(p, u, n_levels, x);
}

int stc_check_time(double t, const char *who, char *msg)
{
    return isfinite(t) ? STC_OK : stc_fail(msg, STC_SEVERE, "%s: time t = %g s is not finite", who, t);
}

int stc_check_ready(const StC_ParameterType *p, const char *who, char *msg)
{
    if (p->NumMeshPts < 1 || p->NumMeshPts > STC_MAX_POINTS)
        return stc_fail(msg, STC_FATAL, "%s: parameters not initialised (NumMeshPts = %d)", who,
                        p->NumMeshPts);
    return STC_OK;
}

int stc_check_fields(const StC_ParameterType *p, const StC_InputType *u, int n_levels, const double *u_times,
                     const StC_ContinuousStateType *x, const char *who, double t, char *msg)
{
    int status = stc_check_time(t, who, msg);
    if (status == STC_OK) status = stc_check_params(p, who, msg);
    for (int k = 0; k < n_levels && status == STC_OK; ++k) {
        const StC_InputType *level = &u[k * p->NumMeshPts];
        status = u_times ? stc_check_inputs(p, level, who, "input level", k + 1, u_times[k], msg)
                         : stc_check_inputs(p, level, who, NULL, -1, t, msg);
    }
    if (status == STC_OK) status = stc_check_states(p, x, who, NULL, -1, t, msg);
    return status;
}

_Static_assert(sizeof(StC_OutputType) == STC_OUTPUTTYPE_N_DOUBLES * sizeof(double),
               "StC_OutputType is its registry's doubles, without padding");

/* (Built for AVX2 too: it runs at every output.  Static, with a plain wrapper: the resolver of an
 * external clone would be exported.) */
STC_SIMD_CLONES static int outputs_finite(const StC_OutputType *y)
{
    return stc_all_finite((const double *)y, STC_OUTPUTTYPE_N_DOUBLES);
}

int stc_check_outputs_finite(const StC_OutputType *y)
{
    return outputs_finite(y);
}

int stc_check_sampling(const char *who, int n_times, int samples_per_step, int every, int *n_keep,
                       char *msg)
{
    if (every < 1) return stc_fail(msg, STC_SEVERE, "%s: every = %d; expected >= 1", who, every);
    if (samples_per_step != 1 && samples_per_step != 2)
        return stc_fail(msg, STC_SEVERE, "%s: samples_per_step %d; expected 1 or 2", who, samples_per_step);
    if (samples_per_step == 2 && n_times % 2 == 0)
        return stc_fail(msg, STC_SEVERE, "%s: with two samples per step the number of samples must be "
                        "odd (2 n_steps + 1), got %d", who, n_times);
    if (n_keep) *n_keep = (n_times - 1) / samples_per_step / every + 1;
    return STC_OK;
}

int stc_check_run(const char *who, const StC_InputSeriesType *u, int method, int *interp_order,
                  int samples_per_step, int every, int *n_keep, char *msg)
{
    if (u->n_times < 2)
        return stc_fail(msg, STC_SEVERE, "%s: %d input samples; expected at least 2", who, u->n_times);
    if (!(u->dt > 0.0) || !isfinite(u->dt) || !isfinite(u->t0))
        return stc_fail(msg, STC_SEVERE, "%s: sample step dt = %g s, t0 = %g s; expected finite values "
                        "and dt > 0", who, u->dt, u->t0);
    const int s = stc_check_sampling(who, u->n_times, samples_per_step, every, n_keep, msg);
    if (s != STC_OK) return s;
    if (samples_per_step == 2) *interp_order = 2;
    if (*interp_order != 1 && *interp_order != 2)
        return stc_fail(msg, STC_SEVERE, "%s: interp_order %d; expected 1 or 2", who, *interp_order);
    if (*interp_order == 2 && u->n_times < 3) *interp_order = 1;
    if (method != STC_METHOD_RK4 && method != STC_METHOD_ABM4)
        return stc_fail(msg, STC_SEVERE, "%s: method %d; expected %d (RK4) or %d (ABM4)", who, method,
                        STC_METHOD_RK4, STC_METHOD_ABM4);
    return STC_OK;
}

int stc_check_reads_input(const StC_ParameterType *p, size_t offset)
{
    if (offset < offsetof(StC_InputType, T)) return 1;
    if (offset < offsetof(StC_InputType, CmdStiff))
        return p->NumNodes == 2 && offset >= offsetof(StC_InputType, T.TranslationAcc) &&
               offset < offsetof(StC_InputType, T.TranslationAcc) + sizeof(double[3]);
    return stc_reads_commands(p);
}

int stc_check_inputs(const StC_ParameterType *p, const StC_InputType *u, const char *who,
                     const char *label, int index, double t, char *msg)
{
    if (inputs_finite(p, u)) return STC_OK;
#define NODE(name, type) &u[i].name,
#define NODE_NAME(name, type) #name " ",
    static const char *const node_names[] = {STC_INPUTTYPE_STRUCTS(NODE_NAME)};
    for (int i = 0; i < p->NumMeshPts; ++i) {
        const StC_NodeMotionType *nodes[] = {STC_INPUTTYPE_STRUCTS(NODE)};
        /* nodes in registry order, P then T; the fields the mode reads (stc_check_reads_input) */
        for (int nd = 0; nd < p->NumNodes; ++nd)
            for (int f = 0; f < COUNT(node_fields); ++f)
                if (stc_check_reads_input(p, (size_t)((const char *)nodes[nd] - (const char *)&u[i]) +
                                          node_fields[f].offset) &&
                    first_bad(nodes[nd], &node_fields[f], node_fields[f].rows) >= 0)
                    return bad_point(msg, who, label, index, t, i, node_names[nd], node_fields[f].name);
        if (stc_reads_commands(p))
            for (int f = 0; f < COUNT(commands); ++f)
                if (first_bad(&u[i], &commands[f], commands[f].rows) >= 0)
                    return bad_point(msg, who, label, index, t, i, "", commands[f].name);
    }
#undef NODE
#undef NODE_NAME
    return STC_OK;
}

int stc_check_states(const StC_ParameterType *p, const StC_ContinuousStateType *x, const char *who,
                     const char *label, int index, double t, char *msg)
{
    if (stc_all_finite((const double *)x, p->NumMeshPts * STC_CONTINUOUSSTATETYPE_N_DOUBLES))
        return STC_OK;
    char name[64];
    for (int i = 0; i < p->NumMeshPts; ++i)
        for (int f = 0; f < COUNT(states); ++f) {
            const int k = first_bad(&x[i], &states[f], states[f].rows);
            if (k >= 0) {
                component(&states[f], k, name, sizeof name);
                return bad_point(msg, who, label, index, t, i, "state ", name);
            }
        }
    return STC_OK;
}

int stc_check_history(const StC_ParameterType *p, const StC_OtherStateType *other, const char *who,
                      char *msg)
{
    char name[64];
    for (int i = 0; i < p->NumMeshPts; ++i) {
        /* the step pushes a new level and drops the oldest: it reads n_hist levels, at most 3 */
        const int n = other[i].n_hist < 0 ? 0 : other[i].n_hist > 3 ? 3 : other[i].n_hist;
        for (int f = 0; f < COUNT(history); ++f) {
            const int k = first_bad(&other[i], &history[f], n);
            if (k >= 0) {
                component(&history[f], k, name, sizeof name);
                return stc_fail(msg, STC_SEVERE, "%s: mesh point %d: other state %s is not finite",
                                who, i + 1, name);
            }
        }
    }
    return STC_OK;
}
