/* Jacobian of the omni modes 2 and 3 (stc_omni.c: OpenFAST's StC_CalcContStateDeriv and
 * StC_CalcOutput for DOFMode_Omni and DOFMode_Omni3) over the local variables of stc_jac_local.h.
 * Mode 2 is mode 3's equations with z, zd = 0 and no z row (stc_omni.c writes both out), so one
 * gradient serves both.  Gains, stops, table segment and semi-active switches are the branch
 * the mode's routines chose (read back from m). */
#include "stc_mode_shared.h"
#include "stc_jac_local.h"
#include "stc_jac_omni.h"
#include "stc_omni.h"

/* d(F_table_j F_k_j)/dq_i of the radial table force T_j(r) q_j / r, r = |q|.  At the origin,
 * where stc_omni.c sets F_k = 0, the term is differentiable only for a table through zero, with
 * gradient T_j'(0) on the diagonal: that limit is returned. */
static void table_terms(const StC_ParameterType *p, const StC_MiscVarType *m, const double q[3], int n,
                        double dtab[3][3])
{
    memset(dtab, 0, 9 * sizeof(double));
    if (!p->Use_F_TBL) return;
    double r2 = 0.0;
    for (int j = 0; j < n; ++j) r2 += q[j] * q[j];
    const double r = sqrt(r2);
    const int at_origin = m->F_k[0] == 0.0 && m->F_k[1] == 0.0 && m->F_k[2] == 0.0;
    for (int j = 0; j < n; ++j) {
        const double T = m->F_table[j], dT = stc_table_slope(p, j, r);
        for (int i = 0; i < n; ++i)
            dtab[j][i] = at_origin ? (i == j ? dT : 0.0)
                                   : dT * q[i] * q[j] / r2 + T * ((i == j) / r - q[i] * q[j] / (r2 * r));
    }
}

/* Mass accelerations, DOFMode_Omni3: qdd = (-K q - (C_ctrl + C_Brake) qd + F_fr) / M + Acc
 * - w x (w x q) - al x q - 2 w x qd, Acc = -rdd + a_G + (F_ext + F_stop - F_table F_k) / M. */
static void accel_rows(const StC_ParameterType *p, const StC_MiscVarType *m, const double q[3],
                       const double qd[3], int n, int active, double dtab[3][3], stc_jac_local *J)
{
    const double iM = p->InvMeff[0], *w = m->omega_P, *al = m->alpha_P;
    const double wq = w[0] * q[0] + w[1] * q[1] + w[2] * q[2];
    const double w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    for (int j = 0; j < n; ++j) {
        double dsq = 0.0, dsv = 0.0, *g = J->dx[2 * j + 1];
        if (!p->Use_F_TBL) stc_stop_slope(p, j, q[j], qd[j], &dsq, &dsv);
        J->dx[2 * j][JL_X + 2 * j + 1] = 1.0;
        g[JL_RDD + j] = -1.0;
        g[JL_AG + j] = 1.0;
        g[JL_X + 2 * j] += iM * (-m->K[j] + dsq);
        g[JL_X + 2 * j + 1] += iM * (-(m->C_ctrl[j] + m->C_Brake[j]) + dsv);
        if (active) {
            if (!p->Use_F_TBL) g[JL_KS + j] = -iM * q[j];
            g[JL_CD + j] = g[JL_CB + j] = -iM * qd[j];
            g[JL_CF + j] = iM;
        }
        for (int i = 0; i < n; ++i) {
            g[JL_X + 2 * i] += -iM * dtab[j][i]
                               - w[j] * w[i] + (i == j) * w2    /* -w x (w x q) = -w (w.q) + q |w|^2 */
                               - stc_skew(al, j, i);            /* -al x q */
            g[JL_X + 2 * i + 1] += -2.0 * stc_skew(w, j, i);    /* -2 w x qd */
        }
        for (int l = 0; l < 3; ++l) {
            g[JL_W + l] += -((l == j) * wq + w[j] * q[l]) + 2.0 * q[j] * w[l]
                           + 2.0 * stc_skew(qd, j, l);          /* -2 w x qd = 2 qd x w */
            g[JL_AL + l] += stc_skew(q, j, l);                  /* -al x q = q x al */
        }
    }
}

int stc_jac_omni(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                 StC_MiscVarType *m, StC_OutputType *y, stc_jac_local *J)
{
    if (stc_omni_output(p, u, x, m, y) != STC_OK) return STC_SEVERE;  /* m: the terms in use */
    const int n = p->StC_DOF_MODE == STC_DOF_MODE_OMNI ? 2 : 3, active = stc_is_active(p);
    const double q[3] = {x[0], x[2], n == 3 ? x[4] : 0.0}, qd[3] = {x[1], x[3], n == 3 ? x[5] : 0.0};
    double dtab[3][3];
    table_terms(p, m, q, n, dtab);
    accel_rows(p, m, q, qd, n, active, dtab, J);

    double (*Y)[JL_N] = J->y;
    for (int j = 0; j < 3; ++j) {
        Y[STC_JAC_Y_MEASDISP + j][JL_X + 2 * j] = 1.0;
        Y[STC_JAC_Y_MEASVEL + j][JL_X + 2 * j + 1] = 1.0;
    }
    /* StC_CalcOutput: spring, damper, brake, stop, actuator, friction and table on the n axes */
    for (int j = 0; j < n; ++j) {
        double dsq = 0.0, dsv = 0.0, *g = Y[STC_JAC_Y_FORCEP + j];
        if (!p->Use_F_TBL) stc_stop_slope(p, j, q[j], qd[j], &dsq, &dsv);
        g[JL_X + 2 * j] += m->K[j] - dsq;
        g[JL_X + 2 * j + 1] += m->C_ctrl[j] + m->C_Brake[j] - dsv;
        for (int i = 0; i < n; ++i) g[JL_X + 2 * i] += dtab[j][i];
        if (active) {
            if (!p->Use_F_TBL) g[JL_KS + j] = q[j];
            g[JL_CD + j] = g[JL_CB + j] = qd[j];
            g[JL_CF + j] = -1.0;
        }
    }
    if (n == 2) {
        /* DOFMode_Omni: F_P(3) = M (a_Gz - rdd_z - (al_x + w_y w_z) y + (al_y - w_x w_z) x
         * - 2 w_x yd + 2 w_y xd), the z reaction of the mass held in the xy plane */
        const double M = p->M[0], *w = m->omega_P, *al = m->alpha_P;
        double *g = Y[STC_JAC_Y_FORCEP + 2];
        g[JL_AG + 2] = M;
        g[JL_RDD + 2] = -M;
        g[JL_AL + 0] = -M * x[2];
        g[JL_AL + 1] = M * x[0];
        g[JL_W + 0] = M * (-w[2] * x[0] - 2.0 * x[3]);
        g[JL_W + 1] = M * (-w[2] * x[2] + 2.0 * x[1]);
        g[JL_W + 2] = M * (-w[1] * x[2] - w[0] * x[0]);
        g[JL_X + 0] = M * (al[1] - w[0] * w[2]);
        g[JL_X + 1] = 2.0 * M * w[1];
        g[JL_X + 2] = -M * (al[0] + w[1] * w[2]);
        g[JL_X + 3] = -2.0 * M * w[0];
    }
    /* M_P = r x F_P with r = (x, y, z) in both modes: d = [r]x dF - [F]x dr */
    const double r[3] = {x[0], x[2], x[4]}, *F = y->ForcePLocal;
    for (int i = 0; i < 3; ++i) {
        double *g = Y[STC_JAC_Y_MOMENTP + i];
        for (int b = 0; b < 3; ++b) {
            const double s = stc_skew(r, i, b);
            for (int k = 0; k < JL_N; ++k) g[k] += s * Y[STC_JAC_Y_FORCEP + b][k];
            g[JL_X + 2 * b] -= stc_skew(F, i, b);
        }
    }
    return STC_OK;
}
