/* The public Jacobians StC_JacobianPInput and StC_JacobianPContState and their names: argument
 * checks, the loop over mesh points, and the chain from a mode's local gradients (stc_jac_local.h)
 * to the global input columns and load rows of stc_tmdi.h. */
#include "stc_check.h"
#include "stc_jac_local.h"
#include "stc_jac_omni.h"
#include "stc_jac_tmd.h"

#include "stc_jac_names.h"  /* after the constants it sizes its tables with */

_Static_assert(STC_JAC_TABLE_Y == STC_JAC_TABLE_U + 1 && STC_JAC_TABLE_X == STC_JAC_TABLE_U + 2,
               "StC_JacobianName indexes the tables from STC_JAC_TABLE_U");

/* Rows of the tables: the derivative's six, then the outputs'. */
enum { ROWS = 6 + STC_JAC_NY };

typedef struct tables {
    double du[ROWS][STC_JAC_NU];
    double dx[ROWS][STC_JAC_NX];
} tables;

/* Local vectors v_L = R v_G the equations read, with the input each comes from (-1: gravity, a
 * parameter, which moves with the orientation only). */
static const struct { int local, column; } LOCAL_INPUTS[] = {
    {JL_AG, -1},
    {JL_RDD, STC_JAC_U_P_TRANSLATIONACC},
    {JL_RT, STC_JAC_U_T_TRANSLATIONACC},  /* node T's acceleration in P's frame */
    {JL_W, STC_JAC_U_P_ROTATIONVEL},
    {JL_AL, STC_JAC_U_P_ROTATIONACC},
};

/* One row of the public tables from a local gradient g: d/dv_G = (d/dv_L) R for each local
 * vector; the orientation R -> (I - [dtheta]x) R moves v_L by -dtheta x v_L = [v_L]x dtheta; the
 * commands and states enter as they are. */
static void chain(const double R[3][3], const double vl[5][3], const double *g, double *du, double *dx)
{
    for (int s = 0; s < 5; ++s) {
        const double *gs = g + LOCAL_INPUTS[s].local;
        for (int k = 0; k < 3; ++k) {
            double dv = 0.0, dth = 0.0;
            for (int i = 0; i < 3; ++i) {
                dv += gs[i] * R[i][k];
                dth += gs[i] * stc_skew(vl[s], i, k);
            }
            if (LOCAL_INPUTS[s].column >= 0) du[LOCAL_INPUTS[s].column + k] = dv;
            du[STC_JAC_U_P_ORIENTATION + k] += dth;
        }
    }
    for (int k = 0; k < 3; ++k) {
        du[STC_JAC_U_CMDSTIFF + k] = g[JL_KS + k];
        du[STC_JAC_U_CMDDAMP + k] = g[JL_CD + k];
        du[STC_JAC_U_CMDBRAKE + k] = g[JL_CB + k];
        du[STC_JAC_U_CMDFORCE + k] = g[JL_CF + k];
    }
    for (int k = 0; k < STC_JAC_NX; ++k) dx[k] = g[JL_X + k];
}

/* A global load y_G = R^T y_L (three rows from `row`): its rows are R^T times the local ones, and
 * the orientation adds d(R^T)/dtheta y_L = R^T [dtheta]x y_L = -R^T [y_L]x dtheta. */
static void to_global(const double R[3][3], const double yl[3], int row, tables *T)
{
    double gu[3][STC_JAC_NU], gx[3][STC_JAC_NX];
    for (int k = 0; k < STC_JAC_NU; ++k) {
        double v[3] = {T->du[row][k], T->du[row + 1][k], T->du[row + 2][k]}, out[3];
        stc_matTvec(R, v, out);
        for (int i = 0; i < 3; ++i) gu[i][k] = out[i];
    }
    for (int k = 0; k < STC_JAC_NX; ++k) {
        double v[3] = {T->dx[row][k], T->dx[row + 1][k], T->dx[row + 2][k]}, out[3];
        stc_matTvec(R, v, out);
        for (int i = 0; i < 3; ++i) gx[i][k] = out[i];
    }
    for (int k = 0; k < 3; ++k) {
        double v[3] = {-stc_skew(yl, 0, k), -stc_skew(yl, 1, k), -stc_skew(yl, 2, k)}, out[3];
        stc_matTvec(R, v, out);
        for (int i = 0; i < 3; ++i) gu[i][STC_JAC_U_P_ORIENTATION + k] += out[i];
    }
    memcpy(T->du[row], gu, sizeof gu);
    memcpy(T->dx[row], gx, sizeof gx);
}

static const char *mode_name(int mode)
{
    switch (mode) {
    case STC_DOF_MODE_NONE: return "none";
    case STC_DOF_MODE_TLCD: return "TLCD";
    case STC_DOF_MODE_PRESCRIBED: return "prescribed force";
    case STC_DOF_MODE_FORCE_DLL: return "external force";
    default: return "unknown";
    }
}

/* Both tables of one mesh point. */
static int point_tables(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                        StC_MiscVarType *m, tables *T)
{
    stc_jac_local L;
    StC_OutputType y;
    memset(&L, 0, sizeof L);
    memset(T, 0, sizeof *T);
    const int status = p->StC_DOF_MODE == STC_DOF_MODE_INDEPT ? stc_jac_tmd(p, u, x, m, &y, &L)
                                                              : stc_jac_omni(p, u, x, m, &y, &L);
    if (status != STC_OK) return status;
    const double (*R)[3] = u->P.Orientation;
    double vl[5][3];
    memcpy(vl[0], m->a_G, sizeof vl[0]);
    memcpy(vl[1], m->rddot_P, sizeof vl[1]);
    memcpy(vl[2], m->rddot_T, sizeof vl[2]);
    memcpy(vl[3], m->omega_P, sizeof vl[3]);
    memcpy(vl[4], m->alpha_P, sizeof vl[4]);
    for (int r = 0; r < 6; ++r) chain(R, (const double(*)[3])vl, L.dx[r], T->du[r], T->dx[r]);
    for (int r = 0; r < STC_JAC_NY; ++r) chain(R, (const double(*)[3])vl, L.y[r], T->du[6 + r], T->dx[6 + r]);
    const double zero[3] = {0.0, 0.0, 0.0};
    to_global(R, y.ForcePLocal, 6 + STC_JAC_Y_FORCEP, T);
    to_global(R, y.MomentPLocal, 6 + STC_JAC_Y_MOMENTP, T);
    to_global(R, y.ForceTLocal, 6 + STC_JAC_Y_FORCET, T);
    to_global(R, zero, 6 + STC_JAC_Y_MOMENTT, T);  /* M_T = 0 (Eq. 24) */
    double sum = 0.0;
    for (int r = 0; r < ROWS; ++r) sum += T->du[r][STC_JAC_U_P_ORIENTATION] + T->dx[r][0];
    return isfinite(sum) ? STC_OK : STC_SEVERE;
}

/* Checks (the arguments, then every number the equations read, as StC_CalcContStateDeriv and
 * StC_CalcOutput check them), then the tables of every mesh point into the caller's arrays
 * (either pair may be NULL): input = 1 for the input columns, 0 for the state columns. */
static int jacobian(const char *who, int input, double t, const StC_InputType *u,
                    const StC_ParameterType *p, const StC_ContinuousStateType *x, StC_MiscVarType *m,
                    double *dY, double *dX, char *msg)
{
    if (!p || !u || !x || !m)
        return stc_fail(msg, STC_FATAL, "%s: parameters, inputs, states and misc are required", who);
    int status = stc_check_ready(p, who, msg);
    if (status != STC_OK) return status;
    const int mode = p->StC_DOF_MODE;
    if (mode != STC_DOF_MODE_INDEPT && mode != STC_DOF_MODE_OMNI && mode != STC_DOF_MODE_OMNI_XYZ)
        return stc_fail(msg, STC_SEVERE,
                        "%s: no analytic Jacobian for StC_DOF_MODE %d (%s); DOF modes 1, 2 and 3 have one",
                        who, mode, mode_name(mode));
    status = stc_check_call(p, u, 1, NULL, x, who, t, msg);
    if (status != STC_OK) return status;
    const int nc = input ? STC_JAC_NU : STC_JAC_NX;
    for (int i = 0; i < p->NumMeshPts; ++i) {
        tables T;
        if (point_tables(p, &u[i], x[i].StC_x, &m[i], &T) != STC_OK)
            return stc_fail(msg, STC_SEVERE, "%s: mesh point %d: the Jacobian is not finite (an "
                            "intermediate result overflowed)", who, i + 1);
        for (int r = 0; r < ROWS; ++r) {
            const double *src = input ? T.du[r] : T.dx[r];
            double *dst = r < 6 ? (dX ? dX + ((size_t)i * 6 + r) * nc : NULL)
                                : (dY ? dY + ((size_t)i * STC_JAC_NY + r - 6) * nc : NULL);
            if (dst) memcpy(dst, src, nc * sizeof(double));
        }
    }
    stc_clear(msg);
    return STC_OK;
}

int StC_JacobianPInput(double t, const StC_InputType *u, const StC_ParameterType *p,
                       const StC_ContinuousStateType *x, StC_MiscVarType *m, double *dYdu,
                       double *dXdu, char *msg)
{
    return jacobian("StC_JacobianPInput", 1, t, u, p, x, m, dYdu, dXdu, msg);  /* t: checked only */
}

int StC_JacobianPContState(double t, const StC_InputType *u, const StC_ParameterType *p,
                           const StC_ContinuousStateType *x, StC_MiscVarType *m, double *dYdx,
                           double *dXdx, char *msg)
{
    return jacobian("StC_JacobianPContState", 0, t, u, p, x, m, dYdx, dXdx, msg);
}

int StC_JacobianName(int table, int k, const char **name, char *msg)
{
    static const struct { const char *const *names; int n; const char *what; } TABLES[] = {
        {stc_jac_u_names, STC_JAC_NU, "STC_JAC_TABLE_U"},
        {stc_jac_y_names, STC_JAC_NY, "STC_JAC_TABLE_Y"},
        {stc_jac_x_names, STC_JAC_NX, "STC_JAC_TABLE_X"},
    };
    if (!name) return stc_fail(msg, STC_FATAL, "StC_JacobianName: name is required");
    *name = NULL;
    const int s = table - STC_JAC_TABLE_U;
    if (table < STC_JAC_TABLE_U || table > STC_JAC_TABLE_X)
        return stc_fail(msg, STC_SEVERE, "StC_JacobianName: table %d; expected STC_JAC_TABLE_U (%d), _Y (%d) or _X (%d)",
                        table, STC_JAC_TABLE_U, STC_JAC_TABLE_Y, STC_JAC_TABLE_X);
    if (k < 0 || k >= TABLES[s].n)
        return stc_fail(msg, STC_SEVERE, "StC_JacobianName: %s has entries 0 to %d, not %d", TABLES[s].what,
                        TABLES[s].n - 1, k);
    *name = TABLES[s].names[k];
    stc_clear(msg);
    return STC_OK;
}
