/* Validation of a deck's data: OpenFAST's StC_ValidatePrimaryData (current codes), the paper's
 * inertance >= 0 (Appendix A), and finiteness of every number.  One rule, one message naming the
 * deck field, so the Python deck reader can point at the line. */
#include <ctype.h>
#include <stdlib.h>

#include "stc_fields.h"
#include "stc_internal.h"
#include "stc_validate.h"

/* Error: sets `field` and `msg`, returns STC_SEVERE. */
static int bad(char *field, char *msg, const char *name, const char *fmt, ...)
{
    if (field) snprintf(field, STC_FIELD_LEN, "%s", name);
    if (msg) {
        int n = snprintf(msg, STC_MSG_LEN, "%s: ", name);
        va_list ap;
        va_start(ap, fmt);
        if (n > 0 && n < STC_MSG_LEN) vsnprintf(msg + n, STC_MSG_LEN - n, fmt, ap);
        va_end(ap);
    }
    return STC_SEVERE;
}

/* Appends a warning line to msg (and the first warning's field to `field`). */
static void warn(int *status, char *field, char *msg, const char *name, const char *fmt, ...)
{
    if (msg) {
        size_t n = strlen(msg);
        if (n + 2 < STC_MSG_LEN) {
            if (n) msg[n++] = '\n';
            int k = snprintf(msg + n, STC_MSG_LEN - n, "%s: ", name);
            va_list ap;
            va_start(ap, fmt);
            if (k > 0 && n + k < STC_MSG_LEN) vsnprintf(msg + n + k, STC_MSG_LEN - n - k, fmt, ap);
            va_end(ap);
        }
    }
    if (field && *status == STC_OK) snprintf(field, STC_FIELD_LEN, "%s", name);
    *status = STC_WARNING;
}

int stc_validate_preload(const char *text, int *mode, double *value)
{
    char buf[64];  /* the field is CHARACTER(64): never read past it, NUL or not */
    size_t n = 0;
    const char *s = text, *stop = text + sizeof buf - 1;
    while (s < stop && *s && (isspace((unsigned char)*s) || *s == '"' || *s == '\'')) ++s;
    while (s < stop && *s && n + 1 < sizeof buf) buf[n++] = (char)tolower((unsigned char)*s++);
    while (n && (isspace((unsigned char)buf[n - 1]) || buf[n - 1] == '"' || buf[n - 1] == '\'')) --n;
    buf[n] = '\0';
    *value = 0.0;
    if (strcmp(buf, "gravity") == 0) { *mode = STC_PRELD_GRAVITY; return 0; }
    if (strcmp(buf, "none") == 0 || n == 0) { *mode = STC_PRELD_NONE; return n == 0 ? -1 : 0; }
    for (size_t i = 0; i < n; ++i) if (buf[i] == 'd') buf[i] = 'e';  /* Fortran 1.0d3 */
    char *end = NULL;
    double v = strtod(buf, &end);
    if (end == buf || *end != '\0' || !isfinite(v)) return -1;
    *mode = v == 0.0 ? STC_PRELD_NONE : STC_PRELD_VALUE;
    *value = v;
    return 0;
}

static int known_dof_mode(int m)
{
    return m == STC_DOF_MODE_NONE || m == STC_DOF_MODE_INDEPT || m == STC_DOF_MODE_OMNI || m == STC_DOF_MODE_OMNI_XYZ ||
           m == STC_DOF_MODE_TLCD || m == STC_DOF_MODE_PRESCRIBED || m == STC_DOF_MODE_FORCE_DLL;
}

/* The DOF, control and semi-active modes, and the coordinate system of modes 6 and 7. */
static int check_modes(const StC_InputFile *in, char *field, char *msg)
{
    if (!known_dof_mode(in->StC_DOF_MODE))
        return bad(field, msg, "StC_DOF_MODE",
                   "unknown DOF mode %d; expected 0 (none), 1 (independent X, Y, Z), 2 (omni XY), "
                   "3 (omni XYZ), 5 (TLCD), 6 (prescribed force) or 7 (external force)",
                   in->StC_DOF_MODE);
    const int cm = in->StC_CMODE;
    if (cm == 4)
        return bad(field, msg, "StC_CMODE", "control mode 4 (Simulink) is not available");
    if (cm != STC_CMODE_NONE && cm != STC_CMODE_SEMI && cm != STC_CMODE_ACTIVE_EXTERN && cm != STC_CMODE_ACTIVE_DLL)
        return bad(field, msg, "StC_CMODE",
                   "unknown control mode %d; expected 0 (none), 1 (semi-active), 3 (active, user "
                   "subroutine) or 5 (active, DLL)", cm);
    if (cm == STC_CMODE_SEMI && (in->StC_SA_MODE < 1 || in->StC_SA_MODE > 5))
        return bad(field, msg, "StC_SA_MODE", "semi-active mode %d; expected 1 to 5", in->StC_SA_MODE);

    const int dm = in->StC_DOF_MODE;
    const int active = cm == STC_CMODE_ACTIVE_EXTERN || cm == STC_CMODE_ACTIVE_DLL;
    if (active && !(dm == STC_DOF_MODE_INDEPT || dm == STC_DOF_MODE_OMNI || dm == STC_DOF_MODE_OMNI_XYZ ||
                    dm == STC_DOF_MODE_FORCE_DLL))
        return bad(field, msg, "StC_CMODE",
                   "active control (%d) needs StC_DOF_MODE 1, 2, 3 or 7, not %d", cm, dm);
    if (dm == STC_DOF_MODE_FORCE_DLL && !active)
        return bad(field, msg, "StC_CMODE",
                   "StC_DOF_MODE 7 (external force) needs StC_CMODE 3 or 5, not %d", cm);
    if ((dm == STC_DOF_MODE_PRESCRIBED || dm == STC_DOF_MODE_FORCE_DLL) &&
        in->PrescribedForcesCoordSys != 1 && in->PrescribedForcesCoordSys != 2)
        return bad(field, msg, "PrescribedForcesCoordSys", "%d; expected 1 (global) or 2 (local)",
                   in->PrescribedForcesCoordSys);
    if (dm == STC_DOF_MODE_FORCE_DLL && in->PrescribedForcesCoordSys != 1)
        return bad(field, msg, "PrescribedForcesCoordSys",
                   "StC_DOF_MODE 7 (external force) needs global coordinates (1)");

    return STC_OK;
}

/* The control channels of StC_CMODE 5, per mesh point (a warning for channel 0 or a shared one). */
static int check_channels(const StC_InputFile *in, int num_mesh_pts, char *field, char *msg, int *status)
{
    const int cm = in->StC_CMODE;
    if (cm == STC_CMODE_ACTIVE_DLL) {
        for (int i = 0; i < num_mesh_pts; ++i) {
            int ch = in->StC_CChan[i];
            if (ch < 0 || ch > 10)
                return bad(field, msg, "StC_CChan", "channel %d of mesh point %d; expected 0 to 10",
                           ch, i + 1);
            if (ch == 0)
                warn(status, field, msg, "StC_CChan",
                     "channel 0 for mesh point %d: no control force is applied", i + 1);
            for (int j = 0; j < i; ++j)
                if (ch > 0 && in->StC_CChan[j] == ch)
                    warn(status, field, msg, "StC_CChan",
                         "mesh points %d and %d share control channel %d", j + 1, i + 1, ch);
        }
    }

    return STC_OK;
}

/* Mass, stiffness, inertance and stops per axis: mode 1's enabled axes, inertance elsewhere
 * (ignored, with a warning), the omni modes' one mass and their stiffnesses. */
static int check_axes(const StC_InputFile *in, char *field, char *msg, int *status)
{
    const int dm = in->StC_DOF_MODE;
    if (dm == STC_DOF_MODE_INDEPT) {
        const int dof[3] = STC_DECK_XYZ(in, DOF);
        const double mass[3] = STC_DECK_XYZ(in, M), k[3] = STC_DECK_XYZ(in, K), b[3] = STC_DECK_XYZ(in, b);
        const double psp[3] = STC_DECK_XYZ(in, PSP), nsp[3] = STC_DECK_XYZ(in, NSP);
        static const char *const mname[3] = STC_DECK_XYZ_NAMES(M), *const kname[3] = STC_DECK_XYZ_NAMES(K);
        static const char *const bname[3] = STC_DECK_XYZ_NAMES(b), *const pname[3] = STC_DECK_XYZ_NAMES(PSP);
        for (int j = 0; j < 3; ++j) {
            if (!dof[j]) {
                if (b[j] != 0.0)
                    warn(status, field, msg, bname[j],
                         "inertance %g kg on a disabled axis has no effect", b[j]);
                continue;
            }
            if (!(mass[j] > 0.0))
                return bad(field, msg, mname[j], "mass %g kg on an enabled axis; expected > 0", mass[j]);
            if (!(k[j] > 0.0))
                return bad(field, msg, kname[j], "stiffness %g N/m on an enabled axis; expected > 0",
                           k[j]);
            if (!(b[j] >= 0.0))
                return bad(field, msg, bname[j], "inertance %g kg; expected >= 0", b[j]);
            if (!(psp[j] >= nsp[j]))
                return bad(field, msg, pname[j], "positive stop %g m is below the negative stop %g m",
                           psp[j], nsp[j]);
        }
    } else {
        const double b[3] = STC_DECK_XYZ(in, b);
        static const char *const bname[3] = STC_DECK_XYZ_NAMES(b);
        for (int j = 0; j < 3; ++j) {
            if (b[j] < 0.0) return bad(field, msg, bname[j], "inertance %g kg; expected >= 0", b[j]);
            if (b[j] != 0.0)
                warn(status, field, msg, bname[j],
                     "inertance is used only with StC_DOF_MODE=1; ignored in mode %d", dm);
        }
    }
    if (dm == STC_DOF_MODE_OMNI || dm == STC_DOF_MODE_OMNI_XYZ) {
        if (!(in->StC_Omni_M > 0.0))
            return bad(field, msg, "StC_Omni_M", "omni mass %g kg; expected > 0", in->StC_Omni_M);
        if (!(in->StC_X_K > 0.0))
            return bad(field, msg, "StC_X_K", "stiffness %g N/m; expected > 0", in->StC_X_K);
        if (!(in->StC_Y_K > 0.0))
            return bad(field, msg, "StC_Y_K", "stiffness %g N/m; expected > 0", in->StC_Y_K);
        if (dm == STC_DOF_MODE_OMNI_XYZ && !(in->StC_Z_K > 0.0))
            return bad(field, msg, "StC_Z_K", "stiffness %g N/m; expected > 0", in->StC_Z_K);
    }
    return STC_OK;
}

/* Both TLCDs' geometry, loss and density (mode 5). */
static int check_tlcd(const StC_InputFile *in, char *field, char *msg)
{
    const int dm = in->StC_DOF_MODE;
    if (dm == STC_DOF_MODE_TLCD) {
        /* OpenFAST's StC_ValidatePrimaryData has no TLCD rule yet ("FIXME: add some sanity checks");
         * its equations divide by rho A, by the area ratio and by rho A (L - B + r B), and use
         * (L - B) / 2 as the liquid length of each vertical column, so both TLCDs need these. */
        const double L[2] = STC_DECK_XY(in, L), B[2] = STC_DECK_XY(in, B);
        const double area[2] = STC_DECK_XY(in, area), ratio[2] = STC_DECK_XY(in, area_ratio);
        const double loss[2] = STC_DECK_XY(in, headLossCoeff), rho[2] = STC_DECK_XY(in, rho);
        static const char *const nL[2] = STC_DECK_XY_NAMES(L), *const nB[2] = STC_DECK_XY_NAMES(B);
        static const char *const narea[2] = STC_DECK_XY_NAMES(area);
        static const char *const nratio[2] = STC_DECK_XY_NAMES(area_ratio);
        static const char *const nloss[2] = STC_DECK_XY_NAMES(headLossCoeff);
        static const char *const nrho[2] = STC_DECK_XY_NAMES(rho);
        for (int k = 0; k < 2; ++k) {
            if (!(B[k] >= 0.0))
                return bad(field, msg, nB[k], "horizontal length %g m; expected >= 0", B[k]);
            if (!(L[k] > B[k]))
                return bad(field, msg, nL[k], "total length %g m; expected more than the "
                           "horizontal length %g m (vertical columns of (L - B) / 2)", L[k], B[k]);
            if (!(area[k] > 0.0))
                return bad(field, msg, narea[k], "column area %g m^2; expected > 0", area[k]);
            if (!(ratio[k] > 0.0))
                return bad(field, msg, nratio[k], "area ratio %g; expected > 0", ratio[k]);
            if (!(loss[k] >= 0.0))
                return bad(field, msg, nloss[k], "head loss coefficient %g; expected >= 0", loss[k]);
            if (!(rho[k] > 0.0))
                return bad(field, msg, nrho[k], "liquid density %g kg/m^3; expected > 0", rho[k]);
        }
    }
    return STC_OK;
}

/* The spring force table of modes 1, 2 and 3: at least two rows, finite, displacements increasing. */
static int check_table(const StC_InputFile *in, char *field, char *msg)
{
    const int dm = in->StC_DOF_MODE;
    if (in->Use_F_TBL && (dm == STC_DOF_MODE_INDEPT || dm == STC_DOF_MODE_OMNI || dm == STC_DOF_MODE_OMNI_XYZ)) {
        if (in->NKInpSt < 2)
            return bad(field, msg, "NKInpSt", "%d spring force stations; expected at least 2 with "
                       "Use_F_TBL", in->NKInpSt);
        if (!in->F_TBL)
            return bad(field, msg, "F_TBL", "Use_F_TBL is true but no spring force table was given");
        for (int r = 0; r < in->NKInpSt; ++r)
            for (int c = 0; c < 6; ++c) {
                double v = in->F_TBL[6 * r + c];
                if (!isfinite(v)) return bad(field, msg, "F_TBL", "row %d column %d is not finite", r + 1, c + 1);
                if (r > 0 && c % 2 == 0 && !(v > in->F_TBL[6 * (r - 1) + c]))
                    return bad(field, msg, "F_TBL",
                               "displacements of column %d must increase: row %d (%g) after %g",
                               c + 1, r + 1, v, in->F_TBL[6 * (r - 1) + c]);
            }
    }
    return STC_OK;
}

int StC_ValidateInputFile(const StC_InputFile *in, int num_mesh_pts, char *field, char *msg)
{
    stc_clear(msg);
    if (field) field[0] = '\0';
    if (!in) return stc_fail(msg, STC_FATAL, "StC_ValidateInputFile: no input file data (NULL)");
    if (num_mesh_pts < 1 || num_mesh_pts > STC_MAX_POINTS)
        return bad(field, msg, "NumMeshPts", "%d mesh points; expected 1 to %d", num_mesh_pts,
                   STC_MAX_POINTS);

    /* every real field of the deck, from the registry (stc_fields.h) */
#define CHECK_FINITE(name, rows, cols) \
    for (int k = 0; k < (rows) * (cols); ++k) \
        if (!isfinite(((const double *)&in->name)[k])) \
            return bad(field, msg, #name, "value is not a finite number");
    STC_INPUTFILE_REALS(CHECK_FINITE)
#undef CHECK_FINITE

    int s = check_modes(in, field, msg);
    int status = STC_OK;
    if (s == STC_OK) s = check_channels(in, num_mesh_pts, field, msg, &status);
    if (s != STC_OK) return s;
    int mode = 0;
    double preload = 0.0;
    if (stc_validate_preload(in->StC_Z_PreLdC, &mode, &preload) != 0)
        return bad(field, msg, "StC_Z_PreLd", "\"%.63s\"; expected \"gravity\", \"none\" or a number",
                   in->StC_Z_PreLdC);

    s = check_axes(in, field, msg, &status);
    if (s == STC_OK) s = check_tlcd(in, field, msg);
    if (s == STC_OK) s = check_table(in, field, msg);
    return s != STC_OK ? s : status;
}

/* The prescribed force series of StC_DOF_MODE 6 (OpenFAST reads them in StC_Init from
 * PrescribedForcesFile, one per mesh point, or takes PassedPrescribeFrcData from the init input;
 * here the caller passes the rows, NumPrescribed per mesh point, one point after another). */
int stc_validate_prescribed(const double *series, const int *counts, int n, char *msg)
{
    if (!series)
        return stc_fail(msg, STC_SEVERE, "PrescribedForcesFile: StC_DOF_MODE 6 (prescribed force) needs "
                        "the time series of every mesh point (init input PrescribedForces, NumPrescribed)");
    const double *row = series;
    for (int i = 0; i < n; ++i) {
        const int rows = counts[i];
        if (rows < 1)
            return stc_fail(msg, STC_SEVERE, "PrescribedForcesFile: mesh point %d: %d rows; expected at "
                            "least one row of time, FX, FY, FZ, MX, MY, MZ", i + 1, rows);
        for (int r = 0; r < rows; ++r, row += 7) {
            for (int c = 0; c < 7; ++c)
                if (!isfinite(row[c]))
                    return stc_fail(msg, STC_SEVERE, "PrescribedForcesFile: mesh point %d, row %d, column "
                                    "%d is not finite", i + 1, r + 1, c + 1);
            if (r > 0 && row[0] < row[-7])  /* InterpStp needs times that do not decrease */
                return stc_fail(msg, STC_SEVERE, "PrescribedForcesFile: mesh point %d, row %d: time %g s "
                                "after %g s; expected times that do not decrease", i + 1, r + 1,
                                row[0], row[-7]);
        }
    }
    return STC_OK;
}
