/* The deck checks of stc_validate.c that StC_Init and StC_Simulate share, and the deck field macros
 * (not part of the ABI). */
#ifndef STC_VALIDATE_H
#define STC_VALIDATE_H

/* The deck's per-axis fields StC_X_<stem>, StC_Y_<stem>, StC_Z_<stem> (and StC_<stem>_X, ...) as
 * array initialisers, and their names, so the three names are written once. */
#define STC_DECK_XYZ(in, stem) {(in)->StC_X_##stem, (in)->StC_Y_##stem, (in)->StC_Z_##stem}
#define STC_DECK_XYZ_NAMES(stem) {"StC_X_" #stem, "StC_Y_" #stem, "StC_Z_" #stem}
#define STC_DECK_AT_XYZ(in, stem) {(in)->StC_##stem##_X, (in)->StC_##stem##_Y, (in)->StC_##stem##_Z}
/* The two TLCDs' fields <stem>_X and <stem>_Y, and their names. */
#define STC_DECK_XY(in, stem) {(in)->stem##_X, (in)->stem##_Y}
#define STC_DECK_XY_NAMES(stem) {#stem "_X", #stem "_Y"}

/* Parses StC_Z_PreLd ("gravity", "none", or a number, any case, quotes allowed): sets *mode to
 * STC_PRELD_NONE, STC_PRELD_GRAVITY or STC_PRELD_VALUE and *value; returns 0, or -1 when it is none of them. */
int stc_validate_preload(const char *text, int *mode, double *value);

/* The prescribed force series of StC_DOF_MODE 6 (stc_validate.c): counts[i] rows of time, FX, FY, FZ,
 * MX, MY, MZ for each of n mesh points, one point after another; every number finite, times that
 * do not decrease.  STC_OK, or STC_SEVERE with the mesh point, row and column in msg.  StC_Init
 * checks the init input's series, StC_Simulate the parameters' (the caller's, kept by pointer). */
int stc_validate_prescribed(const double *series, const int *counts, int n, char *msg);

#endif
