/* Names the first non-finite input or state of a mesh point, for error messages (slow path). */
#ifndef STC_DIAGNOSE_H
#define STC_DIAGNOSE_H

#include "stc_internal.h"

/* Returns a name like "P TranslationAcc" (written into buf of `size` bytes) or a fixed text. */
const char *stc_first_bad(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                          char *buf, size_t size);

#endif
