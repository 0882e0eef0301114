/* Validation of a deck's data: OpenFAST's StC_ValidatePrimaryData (current codes), the paper's
 * inertance >= 0 (Appendix A), and finiteness of every number.  One rule, one message naming the
 * deck field, so the Python deck reader can point at the line. */
#include <ctype.h>
#include <stdlib.h>

#include "stc_internal.h"
#include "stc_validate.h"

/* Error: sets `field` and `msg`, returns STC_ERROR. */
static int bad(char *field, char *msg, const char *name, const char *fmt, ...)
{
    if (field) snprintf(field, STC_MSG_LEN, "%s", name);
    if (msg) {
        int n = snprintf(msg, STC_MSG_LEN, "%s: ", name);
        va_list ap;
        va_start(ap, fmt);
        if (n > 0 && n < STC_MSG_LEN) vsnprintf(msg + n, STC_MSG_LEN - n, fmt, ap);
        va_end(ap);
    }
    return STC_ERROR;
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
    if (field && *status == STC_OK) snprintf(field, STC_MSG_LEN, "%s", name);
    *status = STC_WARNING;
}

int stc_parse_preload(const char *text, int *mode, double *value)
{
    char buf[64];  /* the field is CHARACTER(64): never read past it, NUL or not */
    size_t n = 0;
    const char *s = text, *stop = text + sizeof buf - 1;
    while (s < stop && *s && (isspace((unsigned char)*s) || *s == '"' || *s == '\'')) ++s;
    while (s < stop && *s && n + 1 < sizeof buf) buf[n++] = (char)tolower((unsigned char)*s++);
    while (n && (isspace((unsigned char)buf[n - 1]) || buf[n - 1] == '"' || buf[n - 1] == '\'')) --n;
    buf[n] = '\0';
    *value = 0.0;
    if (strcmp(buf, "gravity") == 0) { *mode = PreLd_Gravity; return 0; }
    if (strcmp(buf, "none") == 0 || n == 0) { *mode = PreLd_None; return n == 0 ? -1 : 0; }
    for (size_t i = 0; i < n; ++i) if (buf[i] == 'd') buf[i] = 'e';  /* Fortran 1.0d3 */
    char *end = NULL;
    double v = strtod(buf, &end);
    if (end == buf || *end != '\0' || !isfinite(v)) return -1;
    *mode = v == 0.0 ? PreLd_None : PreLd_Value;
    *value = v;
    return 0;
}

static int known_dof_mode(int m)
{
    return m == DOFMode_None || m == DOFMode_Indept || m == DOFMode_Omni || m == DOFMode_OmniXYZ ||
           m == DOFMode_TLCD || m == DOFMode_Prescribed || m == DOFMode_ForceDLL;
}

/* Name and value of every real field, for the finiteness rule. */
#define REAL_FIELDS(X) \
    X(StC_P_X) X(StC_P_Y) X(StC_P_Z) X(StC_T_X) X(StC_T_Y) X(StC_T_Z) \
    X(StC_X_DSP) X(StC_Y_DSP) X(StC_Z_DSP) X(StC_X_PSP) X(StC_X_NSP) X(StC_Y_PSP) X(StC_Y_NSP) \
    X(StC_Z_PSP) X(StC_Z_NSP) X(StC_X_M) X(StC_Y_M) X(StC_Z_M) X(StC_Omni_M) \
    X(StC_X_K) X(StC_Y_K) X(StC_Z_K) X(StC_X_C) X(StC_Y_C) X(StC_Z_C) \
    X(StC_X_b) X(StC_Y_b) X(StC_Z_b) X(StC_X_KS) X(StC_Y_KS) X(StC_Z_KS) \
    X(StC_X_CS) X(StC_Y_CS) X(StC_Z_CS) X(StC_X_C_HIGH) X(StC_X_C_LOW) X(StC_Y_C_HIGH) \
    X(StC_Y_C_LOW) X(StC_Z_C_HIGH) X(StC_Z_C_LOW) X(StC_X_C_BRAKE) X(StC_Y_C_BRAKE) \
    X(StC_Z_C_BRAKE) X(L_X) X(B_X) X(area_X) X(area_ratio_X) X(headLossCoeff_X) X(rho_X) \
    X(L_Y) X(B_Y) X(area_Y) X(area_ratio_Y) X(headLossCoeff_Y) X(rho_Y)

int StC_ValidateInputFile(const StC_InputFile *in, int num_mesh_pts, char *field, char *msg)
{
    stc_clear(msg);
    if (field) field[0] = '\0';
    if (!in) return stc_fail(msg, STC_FATAL, "StC_ValidateInputFile: no input file data (NULL)");
    if (num_mesh_pts < 1 || num_mesh_pts > STC_MAX_POINTS)
        return bad(field, msg, "NumMeshPts", "%d mesh points; expected 1 to %d", num_mesh_pts,
                   STC_MAX_POINTS);

#define CHECK_FINITE(name) \
    if (!isfinite(in->name)) return bad(field, msg, #name, "value is not a finite number");
    REAL_FIELDS(CHECK_FINITE)
#undef CHECK_FINITE

    if (!known_dof_mode(in->StC_DOF_MODE))
        return bad(field, msg, "StC_DOF_MODE",
                   "unknown DOF mode %d; expected 0 (none), 1 (independent X, Y, Z), 2 (omni XY), "
                   "3 (omni XYZ), 5 (TLCD), 6 (prescribed force) or 7 (external force)",
                   in->StC_DOF_MODE);
    const int cm = in->StC_CMODE;
    if (cm == 4)
        return bad(field, msg, "StC_CMODE", "control mode 4 (Simulink) is not available");
    if (cm != CMODE_None && cm != CMODE_Semi && cm != CMODE_ActiveEXTERN && cm != CMODE_ActiveDLL)
        return bad(field, msg, "StC_CMODE",
                   "unknown control mode %d; expected 0 (none), 1 (semi-active), 3 (active, user "
                   "subroutine) or 5 (active, DLL)", cm);
    if (cm == CMODE_Semi && (in->StC_SA_MODE < 1 || in->StC_SA_MODE > 5))
        return bad(field, msg, "StC_SA_MODE", "semi-active mode %d; expected 1 to 5", in->StC_SA_MODE);

    const int dm = in->StC_DOF_MODE;
    const int active = cm == CMODE_ActiveEXTERN || cm == CMODE_ActiveDLL;
    if (active && !(dm == DOFMode_Indept || dm == DOFMode_Omni || dm == DOFMode_OmniXYZ ||
                    dm == DOFMode_ForceDLL))
        return bad(field, msg, "StC_CMODE",
                   "active control (%d) needs StC_DOF_MODE 1, 2, 3 or 7, not %d", cm, dm);
    if (dm == DOFMode_ForceDLL && !active)
        return bad(field, msg, "StC_CMODE",
                   "StC_DOF_MODE 7 (external force) needs StC_CMODE 3 or 5, not %d", cm);
    if ((dm == DOFMode_Prescribed || dm == DOFMode_ForceDLL) &&
        in->PrescribedForcesCoordSys != 1 && in->PrescribedForcesCoordSys != 2)
        return bad(field, msg, "PrescribedForcesCoordSys", "%d; expected 1 (global) or 2 (local)",
                   in->PrescribedForcesCoordSys);
    if (dm == DOFMode_ForceDLL && in->PrescribedForcesCoordSys != 1)
        return bad(field, msg, "PrescribedForcesCoordSys",
                   "StC_DOF_MODE 7 (external force) needs global coordinates (1)");

    int status = STC_OK;
    if (cm == CMODE_ActiveDLL) {
        for (int i = 0; i < num_mesh_pts; ++i) {
            int ch = in->StC_CChan[i];
            if (ch < 0 || ch > 10)
                return bad(field, msg, "StC_CChan", "channel %d of mesh point %d; expected 0 to 10",
                           ch, i + 1);
            if (ch == 0)
                warn(&status, field, msg, "StC_CChan",
                     "channel 0 for mesh point %d: no control force is applied", i + 1);
            for (int j = 0; j < i; ++j)
                if (ch > 0 && in->StC_CChan[j] == ch)
                    warn(&status, field, msg, "StC_CChan",
                         "mesh points %d and %d share control channel %d", j + 1, i + 1, ch);
        }
    }

    int mode = 0;
    double preload = 0.0;
    if (stc_parse_preload(in->StC_Z_PreLdC, &mode, &preload) != 0)
        return bad(field, msg, "StC_Z_PreLd", "\"%.63s\"; expected \"gravity\", \"none\" or a number",
                   in->StC_Z_PreLdC);

    if (dm == DOFMode_Indept) {
        const int dof[3] = {in->StC_X_DOF, in->StC_Y_DOF, in->StC_Z_DOF};
        const double mass[3] = {in->StC_X_M, in->StC_Y_M, in->StC_Z_M};
        const double k[3] = {in->StC_X_K, in->StC_Y_K, in->StC_Z_K};
        const double b[3] = {in->StC_X_b, in->StC_Y_b, in->StC_Z_b};
        const double psp[3] = {in->StC_X_PSP, in->StC_Y_PSP, in->StC_Z_PSP};
        const double nsp[3] = {in->StC_X_NSP, in->StC_Y_NSP, in->StC_Z_NSP};
        static const char *const mname[3] = {"StC_X_M", "StC_Y_M", "StC_Z_M"};
        static const char *const kname[3] = {"StC_X_K", "StC_Y_K", "StC_Z_K"};
        static const char *const bname[3] = {"StC_X_b", "StC_Y_b", "StC_Z_b"};
        static const char *const pname[3] = {"StC_X_PSP", "StC_Y_PSP", "StC_Z_PSP"};
        for (int j = 0; j < 3; ++j) {
            if (!dof[j]) {
                if (b[j] != 0.0)
                    warn(&status, field, msg, bname[j],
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
        const double b[3] = {in->StC_X_b, in->StC_Y_b, in->StC_Z_b};
        static const char *const bname[3] = {"StC_X_b", "StC_Y_b", "StC_Z_b"};
        for (int j = 0; j < 3; ++j) {
            if (b[j] < 0.0) return bad(field, msg, bname[j], "inertance %g kg; expected >= 0", b[j]);
            if (b[j] != 0.0)
                warn(&status, field, msg, bname[j],
                     "inertance is used only with StC_DOF_MODE=1; ignored in mode %d", dm);
        }
    }
    if (dm == DOFMode_Omni || dm == DOFMode_OmniXYZ) {
        if (!(in->StC_Omni_M > 0.0))
            return bad(field, msg, "StC_Omni_M", "omni mass %g kg; expected > 0", in->StC_Omni_M);
        if (!(in->StC_X_K > 0.0))
            return bad(field, msg, "StC_X_K", "stiffness %g N/m; expected > 0", in->StC_X_K);
        if (!(in->StC_Y_K > 0.0))
            return bad(field, msg, "StC_Y_K", "stiffness %g N/m; expected > 0", in->StC_Y_K);
        if (dm == DOFMode_OmniXYZ && !(in->StC_Z_K > 0.0))
            return bad(field, msg, "StC_Z_K", "stiffness %g N/m; expected > 0", in->StC_Z_K);
    }
    if (dm == DOFMode_TLCD) {
        /* OpenFAST's StC_ValidatePrimaryData has no TLCD rule yet ("FIXME: add some sanity checks");
         * its equations divide by rho A, by the area ratio and by rho A (L - B + r B), and use
         * (L - B) / 2 as the liquid length of each vertical column, so both TLCDs need these. */
        const double L[2] = {in->L_X, in->L_Y}, B[2] = {in->B_X, in->B_Y};
        const double area[2] = {in->area_X, in->area_Y}, ratio[2] = {in->area_ratio_X, in->area_ratio_Y};
        const double loss[2] = {in->headLossCoeff_X, in->headLossCoeff_Y}, rho[2] = {in->rho_X, in->rho_Y};
        static const char *const names[2][6] = {
            {"L_X", "B_X", "area_X", "area_ratio_X", "headLossCoeff_X", "rho_X"},
            {"L_Y", "B_Y", "area_Y", "area_ratio_Y", "headLossCoeff_Y", "rho_Y"}};
        for (int k = 0; k < 2; ++k) {
            if (!(B[k] >= 0.0))
                return bad(field, msg, names[k][1], "horizontal length %g m; expected >= 0", B[k]);
            if (!(L[k] > B[k]))
                return bad(field, msg, names[k][0], "total length %g m; expected more than the "
                           "horizontal length %g m (vertical columns of (L - B) / 2)", L[k], B[k]);
            if (!(area[k] > 0.0))
                return bad(field, msg, names[k][2], "column area %g m^2; expected > 0", area[k]);
            if (!(ratio[k] > 0.0))
                return bad(field, msg, names[k][3], "area ratio %g; expected > 0", ratio[k]);
            if (!(loss[k] >= 0.0))
                return bad(field, msg, names[k][4], "head loss coefficient %g; expected >= 0", loss[k]);
            if (!(rho[k] > 0.0))
                return bad(field, msg, names[k][5], "liquid density %g kg/m^3; expected > 0", rho[k]);
        }
    }
    if (in->Use_F_TBL && (dm == DOFMode_Indept || dm == DOFMode_Omni || dm == DOFMode_OmniXYZ)) {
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
    return status;
}
