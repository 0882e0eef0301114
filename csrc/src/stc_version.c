/* The library's version, from the registry's STC_VERSION_* (stc_types.h, via stc_tmdi.h). */
#include "stc_tmdi.h"

const char *StC_Version(void) { return STC_VERSION_STRING; }
