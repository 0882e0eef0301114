/* What the C test program's files share (test_core.c defines it): the counters, CHECK, and the
 * TMDI deck, init input and resting inputs every test starts from. */
#ifndef TEST_CORE_H
#define TEST_CORE_H

#include "stc_tmdi.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

extern int passed, failed;

#define CHECK(cond, what)                                                                   \
    do {                                                                                    \
        if (cond) ++passed;                                                                 \
        else { ++failed; fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, what); } \
    } while (0)

/* The tower-top TMDI of the paper on x and y, 0.5 m initial displacement on x. */
void tmdi_deck(StC_InputFile *in);
/* n mesh points at the origin, identity orientations, gravity -9.80665 m/s^2 on z. */
void init_input(StC_InitInputType *init, int n);
/* n inputs at rest, identity orientations. */
void identity_inputs(StC_InputType *u, int n);

void test_core_modes(void);
void test_core_nonfinite(void);

#endif
