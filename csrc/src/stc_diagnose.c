/* Which input or state of a mesh point is not finite, by registry field name (stc_fields.h), so
 * an error message can point at it.  Only on the error path. */
#include <stddef.h>

#include "stc_diagnose.h"
#include "stc_fields.h"

typedef struct {
    size_t offset;
    int rows, cols;
    const char *name;
} field_t;

#define NODE_FIELD(name, rows, cols) {offsetof(StC_NodeMotionType, name), rows, cols, #name},
static const field_t node_fields[] = {STC_NODEMOTIONTYPE_REALS(NODE_FIELD)};
#undef NODE_FIELD
#define N_NODE_FIELDS ((int)(sizeof node_fields / sizeof node_fields[0]))

#define COMMAND(name, rows, cols) {offsetof(StC_InputType, name), rows, cols, #name},
static const field_t commands[] = {STC_INPUTTYPE_REALS(COMMAND)};
#undef COMMAND

static int row_finite(const void *base, const field_t *f, int row)
{
    const double *v = (const double *)((const char *)base + f->offset) + (size_t)row * f->cols;
    for (int k = 0; k < f->cols; ++k) if (!isfinite(v[k])) return 0;
    return 1;
}

const char *stc_first_bad(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                          char *buf, size_t size)
{
    for (int k = 0; k < 6; ++k) if (!isfinite(x[k])) return "state StC_x";
#define NODE(name, type) &u->name,
    const StC_NodeMotionType *nodes[] = {STC_INPUTTYPE_STRUCTS(NODE)};
#undef NODE
#define NODE(name, type) #name,
    static const char *const node_names[] = {STC_INPUTTYPE_STRUCTS(NODE)};
#undef NODE
    /* nodes in registry order, P then T; node T is read only for a TMDI (NumNodes 2).  Row by
     * row, so the first bad component of any field names it. */
    for (int nd = 0; nd < p->NumNodes; ++nd)
        for (int j = 0; j < 3; ++j)
            for (int f = 0; f < N_NODE_FIELDS; ++f)
                if (j < node_fields[f].rows && !row_finite(nodes[nd], &node_fields[f], j)) {
                    snprintf(buf, size, "%s %s", node_names[nd], node_fields[f].name);
                    return buf;
                }
    for (size_t f = 0; f < sizeof commands / sizeof commands[0]; ++f)
        for (int j = 0; j < commands[f].rows; ++j)
            if (!row_finite(u, &commands[f], j)) return "controller commands";
    return "an intermediate result (overflow)";
}
