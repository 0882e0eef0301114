/* Validation helpers shared by StC_Init (not part of the ABI). */
#ifndef STC_VALIDATE_H
#define STC_VALIDATE_H

/* Parses StC_Z_PreLd ("gravity", "none", or a number, any case, quotes allowed): sets *mode to
 * PreLd_None, PreLd_Gravity or PreLd_Value and *value; returns 0, or -1 when it is none of them. */
int stc_parse_preload(const char *text, int *mode, double *value);

#endif
