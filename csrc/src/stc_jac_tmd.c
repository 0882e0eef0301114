/* Jacobian of DOF mode 1, the TMD(I) (stc_tmd.c), over the local variables of stc_jac_local.h:
 * the derivative of Eqs. 7, 12, 17 (rows 2, 4, 6 of Eqs. 20-22) and the loads of Eqs. 23-24.
 * Gains, stop and table branches and semi-active switches are those the mode's own routines
 * chose (read back from m): the Jacobian of the branch in use. */
#include "stc_mode_shared.h"
#include "stc_jac_local.h"
#include "stc_jac_tmd.h"
#include "stc_tmd.h"

/* The constraint reaction on the mass of axis a along local component c != a (Eqs. 8, 13, 18,
 * Eq. 13 with its erratum): M_a (-a_G,c + rdd_c + q (eps al_k + w_a w_c) + 2 eps w_k qd), with k the
 * third index and eps = stc_levi(c, k, a) (stc_vec3.h).  Returns the value and adds its gradient to g. */
static double reaction(const StC_ParameterType *p, const StC_MiscVarType *m, const double x[6],
                       int a, int c, double *g)
{
    const int k = 3 - a - c;
    const double eps = stc_levi(c, k, a), Ma = p->M[a], q = x[2 * a], qd = x[2 * a + 1];
    const double *w = m->omega_P, *al = m->alpha_P;
    g[JL_AG + c] -= Ma;
    g[JL_RDD + c] += Ma;
    g[JL_AL + k] += Ma * eps * q;
    g[JL_W + a] += Ma * q * w[c];
    g[JL_W + c] += Ma * q * w[a];
    g[JL_W + k] += 2.0 * Ma * eps * qd;
    g[JL_X + 2 * a] += Ma * (eps * al[k] + w[a] * w[c]);
    g[JL_X + 2 * a + 1] += 2.0 * Ma * eps * w[k];
    return Ma * (-m->a_G[c] + m->rddot_P[c] + q * (eps * al[k] + w[a] * w[c]) + 2.0 * eps * w[k] * qd);
}

/* Slopes of the stop (dsq, dsv) and table (dtq) forces on axis j: zero where the mode sets them
 * to zero (a locked axis; the stop force with the table, the table without it). */
static void slopes(const StC_ParameterType *p, int j, const double x[6], double *dsq, double *dsv,
                   double *dtq)
{
    *dsq = *dsv = *dtq = 0.0;
    if (!p->DOF[j]) return;
    if (p->Use_F_TBL) *dtq = stc_table_slope(p, j, x[2 * j]);
    else stc_stop_slope(p, j, x[2 * j], x[2 * j + 1], dsq, dsv);
}

/* d qdd_j (Eqs. 7, 12, 17) on enabled axes; zero rows on locked ones. */
static void accel_rows(const StC_ParameterType *p, const StC_MiscVarType *m, const double x[6],
                       int active, double gq[3][JL_N])
{
    const double *w = m->omega_P;
    for (int j = 0; j < 3; ++j) {
        if (!p->DOF[j]) continue;
        const double q = x[2 * j], v = x[2 * j + 1], iM = p->InvMeff[j], mj = p->M[j], bj = p->B[j];
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        double dsq, dsv, dtq;
        slopes(p, j, x, &dsq, &dsv, &dtq);
        double *g = gq[j];
        g[JL_AG + j] = mj * iM;             /* m a_G / (m + b) */
        g[JL_RDD + j] = -(mj + bj) * iM;    /* -(m rdd_P + b rdd_P) / (m + b) */
        g[JL_RT + j] = bj * iM;             /* + b rdd_T / (m + b) */
        g[JL_W + j1] = 2.0 * mj * w[j1] * q * iM;  /* m (w_j1^2 + w_j2^2) q / (m + b) */
        g[JL_W + j2] = 2.0 * mj * w[j2] * q * iM;
        if (active) {
            if (!p->Use_F_TBL) g[JL_KS + j] = -q * iM;
            g[JL_CD + j] = g[JL_CB + j] = -v * iM;
            g[JL_CF + j] = iM;
        }
        g[JL_X + 2 * j] = (mj * (w[j1] * w[j1] + w[j2] * w[j2]) - m->K[j] + dsq - dtq) * iM;
        g[JL_X + 2 * j + 1] = (-(m->C_ctrl[j] + m->C_Brake[j]) + dsv) * iM;
    }
}

int stc_jac_tmd(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                StC_MiscVarType *m, StC_OutputType *y, stc_jac_local *J)
{
    if (stc_tmd_output(p, u, x, m, y) != STC_OK) return STC_SEVERE;  /* m: the terms in use */
    const int active = stc_is_active(p);
    double gq[3][JL_N] = {{0.0}};
    accel_rows(p, m, x, active, gq);
    double (*Y)[JL_N] = J->y;
    for (int j = 0; j < 3; ++j) {
        memcpy(J->dx[2 * j + 1], gq[j], sizeof gq[j]);
        J->dx[2 * j][JL_X + 2 * j + 1] = p->DOF[j] ? 1.0 : 0.0;  /* Eq. 20, rows 1, 3, 5 */
        Y[STC_JAC_Y_MEASDISP + j][JL_X + 2 * j] = 1.0;
        Y[STC_JAC_Y_MEASVEL + j][JL_X + 2 * j + 1] = 1.0;

        /* Eq. 23, force: spring, damper, stop, actuator and table (the reactions below) */
        const double q = x[2 * j], v = x[2 * j + 1];
        double dsq, dsv, dtq, *g = Y[STC_JAC_Y_FORCEP + j];
        slopes(p, j, x, &dsq, &dsv, &dtq);
        g[JL_X + 2 * j] = m->K[j] - dsq + dtq;
        g[JL_X + 2 * j + 1] = m->C_ctrl[j] + m->C_Brake[j] - dsv;
        if (active) {  /* the gains are the commands on every axis, the force on enabled ones */
            if (!p->Use_F_TBL) g[JL_KS + j] = q;
            g[JL_CD + j] = g[JL_CB + j] = v;
            if (p->DOF[j]) g[JL_CF + j] = -1.0;
        }

        /* Eq. 24: b (qdd + rdd_P - rdd_T), rotated to global with P's DCM afterwards */
        if (p->DOF[j] && p->B[j] > 0.0) {
            gq[j][JL_RDD + j] += 1.0;
            gq[j][JL_RT + j] -= 1.0;
            for (int k = 0; k < JL_N; ++k) {
                Y[STC_JAC_Y_INERTERRELACC + j][k] = gq[j][k];
                Y[STC_JAC_Y_INERTERFORCE + j][k] = Y[STC_JAC_Y_FORCET + j][k] = p->B[j] * gq[j][k];
            }
        }
    }
    /* Eq. 23: minus the reactions of each axis' mass on the force, and the moment
     * M_i = -sum_a (q_a e_a x F_a)_i = -sum eps_iac q_a F_ac */
    for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) {
            if (c == a) continue;
            double gr[JL_N] = {0.0};
            const double F = reaction(p, m, x, a, c, gr);
            const int i = 3 - a - c;
            const double e = stc_levi(i, a, c), qa = x[2 * a];
            for (int k = 0; k < JL_N; ++k) {
                Y[STC_JAC_Y_FORCEP + c][k] -= gr[k];
                Y[STC_JAC_Y_MOMENTP + i][k] -= e * qa * gr[k];
            }
            Y[STC_JAC_Y_MOMENTP + i][JL_X + 2 * a] -= e * F;
        }
    return STC_OK;
}
