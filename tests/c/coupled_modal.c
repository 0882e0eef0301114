/* A host program: a modal structure (N modes, mode-shape values phiP at node P and phiT at node T,
 * both along global x) coupled to a TMDI (DOF mode 1, x axis) through the C ABI, integrated with
 * the host's own RK4 over the structure's and the damper's states together.
 *
 * The loop: the structure's accelerations depend on the StC loads, which depend directly on the
 * accelerations (Eq. 24: F_T = b (qdd + a_P - a_T), with qdd itself a function of a_P and a_T).
 * "jacobian" coupling solves it at every RK4 stage: the loads are affine in the accelerations, so
 * with F = F(0) + J a (J: the acceleration columns of StC_JacobianPInput) the modal equations
 *     M_i etadd_i + C_i etad_i + K_i eta_i = f_i + phiP_i F_P + phiT_i F_T,
 *     a_P = sum phiP_k etadd_k,  a_T = sum phiT_k etadd_k
 * are one small linear system for etadd.  "loose" coupling feeds the StC the accelerations of the
 * previous evaluation instead.  Its error obeys e_new = lambda e_old with
 *     lambda = (phiP (J_PP phiP + J_PT phiT) + phiT (J_TP phiP + J_TT phiT)) / M   (one mode),
 * the eigenvalue of M^-1 Phi^T J Phi in general.  For the x-axis TMDI, J_PP = J_PT = J_TP = 0 and
 * J_TT = -m b / (m + b) (Eqs. 22, 24), so  lambda = -phiT^2 (m b / (m + b)) / M1
 *                                                  = -phiT^2 mu beta / (mu + beta)
 * (mu = m / M1, beta = b / M1): the lagged coupling diverges when that passes -1, i.e. for
 * beta > beta* = mu / (phiT^2 mu - 1) (only when phiT^2 mu > 1).  The added mass is m b / (m + b),
 * the series connection of the mass and the inerter, not b: the small TMDI mass is the limit.
 *
 * Prints, one line each (key value pairs, parsed by tests/core/test_core_host_programs.py):
 *   stability: per beta the predicted and the measured lambda (a frozen-state fixed-point
 *     iteration of the lagged map) and the peak |eta| of a free decay from eta = 1 with both
 *     couplings (a passive system cannot exceed 1);
 *   frf: the steady-state complex amplitude of eta / u_st under f = F0 cos(w t), by Fourier
 *     projection over whole periods after the transient, at g = w / w1 around resonance. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "stc_tmdi.h"

#define PI 3.14159265358979323846
#define NMAX 4
#define NZ (2 * NMAX + 6)

typedef struct coupled {
    int n, loose;
    double M[NMAX], K[NMAX], C[NMAX], phiP[NMAX], phiT[NMAX];
    double F0, w;            /* force F0 cos(w t) on mode 1 */
    double a_lag[2];         /* loose: the accelerations of P and T of the previous evaluation */
    double etadd[NMAX];      /* the last evaluation's modal accelerations */
    StC_ParameterType p;
    StC_MiscVarType m;
} coupled;

static char msg[STC_MSG_LEN];

static int fail(const char *what)
{
    fprintf(stderr, "coupled_modal: %s: %s\n", what, msg);
    return 1;
}

/* The TMDI on the x axis, deck values m, b, k, c. */
static int init_tmdi(coupled *s, double m, double b, double k, double c)
{
    StC_InputFile in;
    StC_InitInputType init;
    StC_InitOutputType io;
    StC_ContinuousStateType x;
    StC_OtherStateType other;
    memset(&in, 0, sizeof in);
    memset(&init, 0, sizeof init);
    in.StC_DOF_MODE = STC_DOF_MODE_INDEPT;
    in.StC_X_DOF = 1;
    in.StC_X_M = m;
    in.StC_X_b = b;
    in.StC_X_K = k;
    in.StC_X_C = c;
    in.StC_T_Z = -10.0;
    in.StC_X_PSP = 1e3;
    in.StC_X_NSP = -1e3;
    in.PrescribedForcesCoordSys = 1;
    in.StC_SA_MODE = 1;
    strcpy(in.StC_Z_PreLdC, "none");
    init.NumMeshPts = 1;  /* gravity zero: the structure moves along x only */
    for (int j = 0; j < 3; ++j) init.InitRefOrient[0][j][j] = 1.0;
    return StC_Init(&in, &init, &s->p, &x, &other, &io, msg) == STC_OK ? 0 : fail("StC_Init");
}

static void stc_inputs(const coupled *s, const double *z, double aP, double aT, StC_InputType *u)
{
    memset(u, 0, sizeof *u);
    for (int j = 0; j < 3; ++j) u->P.Orientation[j][j] = u->T.Orientation[j][j] = 1.0;
    for (int i = 0; i < s->n; ++i) {
        u->P.TranslationDisp[0] += s->phiP[i] * z[i];
        u->P.TranslationVel[0] += s->phiP[i] * z[s->n + i];
        u->T.TranslationDisp[0] += s->phiT[i] * z[i];
        u->T.TranslationVel[0] += s->phiT[i] * z[s->n + i];
    }
    u->P.TranslationAcc[0] = aP;
    u->T.TranslationAcc[0] = aT;
}

/* Solves A v = r in place (n <= NMAX, Gaussian elimination with partial pivoting). */
static void solve(int n, double A[NMAX][NMAX], double *r)
{
    for (int c = 0; c < n; ++c) {
        int piv = c;
        for (int i = c + 1; i < n; ++i) if (fabs(A[i][c]) > fabs(A[piv][c])) piv = i;
        for (int k = 0; k < n; ++k) { double t = A[c][k]; A[c][k] = A[piv][k]; A[piv][k] = t; }
        double t = r[c]; r[c] = r[piv]; r[piv] = t;
        for (int i = c + 1; i < n; ++i) {
            const double f = A[i][c] / A[c][c];
            for (int k = c; k < n; ++k) A[i][k] -= f * A[c][k];
            r[i] -= f * r[c];
        }
    }
    for (int c = n - 1; c >= 0; --c) {
        for (int k = c + 1; k < n; ++k) r[c] -= A[c][k] * r[k];
        r[c] /= A[c][c];
    }
}

/* dz/dt of the coupled system: z = (eta, etad, StC x). */
static int rhs(coupled *s, double t, const double *z, double *dz)
{
    const int n = s->n;
    double r[NMAX];
    for (int i = 0; i < n; ++i)
        r[i] = (i == 0 ? s->F0 * cos(s->w * t) : 0.0) - s->C[i] * z[n + i] - s->K[i] * z[i];
    StC_ContinuousStateType x, dx;
    memcpy(x.StC_x, z + 2 * n, sizeof x.StC_x);
    StC_InputType u;
    StC_OutputType y;
    if (s->loose) {
        stc_inputs(s, z, s->a_lag[0], s->a_lag[1], &u);
        if (StC_CalcOutput(t, &u, &s->p, &x, &s->m, &y, msg) != STC_OK) return fail("StC_CalcOutput");
        for (int i = 0; i < n; ++i)
            s->etadd[i] = (r[i] + s->phiP[i] * y.ForceP[0] + s->phiT[i] * y.ForceT[0]) / s->M[i];
    } else {
        static double dYdu[STC_JAC_NY * STC_JAC_NU];
        stc_inputs(s, z, 0.0, 0.0, &u);
        if (StC_CalcOutput(t, &u, &s->p, &x, &s->m, &y, msg) != STC_OK) return fail("StC_CalcOutput");
        if (StC_JacobianPInput(t, &u, &s->p, &x, &s->m, dYdu, NULL, msg) != STC_OK)
            return fail("StC_JacobianPInput");
        const double *FP = dYdu + STC_JAC_Y_FORCEP * STC_JAC_NU, *FT = dYdu + STC_JAC_Y_FORCET * STC_JAC_NU;
        const int cP = STC_JAC_U_P_TRANSLATIONACC, cT = STC_JAC_U_T_TRANSLATIONACC;
        double A[NMAX][NMAX];
        for (int i = 0; i < n; ++i) {
            for (int k = 0; k < n; ++k)
                A[i][k] = (i == k ? s->M[i] : 0.0)
                          - s->phiP[i] * (FP[cP] * s->phiP[k] + FP[cT] * s->phiT[k])
                          - s->phiT[i] * (FT[cP] * s->phiP[k] + FT[cT] * s->phiT[k]);
            s->etadd[i] = r[i] + s->phiP[i] * y.ForceP[0] + s->phiT[i] * y.ForceT[0];
        }
        solve(n, A, s->etadd);
    }
    double aP = 0.0, aT = 0.0;
    for (int i = 0; i < n; ++i) {
        aP += s->phiP[i] * s->etadd[i];
        aT += s->phiT[i] * s->etadd[i];
    }
    if (!s->loose) stc_inputs(s, z, aP, aT, &u);  /* loose: the StC keeps the lagged inputs */
    s->a_lag[0] = aP;
    s->a_lag[1] = aT;
    if (StC_CalcContStateDeriv(t, &u, &s->p, &x, &s->m, &dx, msg) != STC_OK) return fail("StC_CalcContStateDeriv");
    for (int i = 0; i < n; ++i) {
        dz[i] = z[n + i];
        dz[n + i] = s->etadd[i];
    }
    memcpy(dz + 2 * n, dx.StC_x, sizeof dx.StC_x);
    return 0;
}

static int rk4(coupled *s, double t, double dt, double *z)
{
    const int nz = 2 * s->n + 6;
    double k[4][NZ], zs[NZ];
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int st = 0; st < 4; ++st) {
        for (int i = 0; i < nz; ++i) zs[i] = z[i] + (st ? c[st] * dt * k[st - 1][i] : 0.0);
        if (rhs(s, t + c[st] * dt, zs, k[st])) return 1;
    }
    for (int i = 0; i < nz; ++i) z[i] += dt / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    return 0;
}

/* One mode with a TMDI: modal mass M1, frequency w1, damping ratio zeta1, T at phiT (P at 1). */
static int one_mode(coupled *s, double M1, double w1, double zeta1, double phiT, double m, double b,
                    double k, double c)
{
    memset(s, 0, sizeof *s);
    s->n = 1;
    s->M[0] = M1;
    s->K[0] = M1 * w1 * w1;
    s->C[0] = 2.0 * zeta1 * M1 * w1;
    s->phiP[0] = 1.0;
    s->phiT[0] = phiT;
    return init_tmdi(s, m, b, k, c);
}

/* lambda measured: three lagged evaluations at one frozen state, eta = 1. */
static double measured_lambda(coupled *s)
{
    double z[NZ] = {1.0}, dz[NZ], a[3];
    s->loose = 1;
    s->a_lag[0] = s->a_lag[1] = 0.0;
    for (int it = 0; it < 3; ++it) {
        rhs(s, 0.0, z, dz);
        a[it] = s->etadd[0];
    }
    return (a[2] - a[1]) / (a[1] - a[0]);
}

/* Peak |eta_1| of a free decay from eta_1 = 1 over `steps` steps; inf once it has blown up. */
static double free_decay_peak(coupled *s, int loose, double dt, int steps)
{
    double z[NZ] = {1.0}, peak = 0.0;
    s->loose = loose;
    s->a_lag[0] = s->a_lag[1] = 0.0;
    for (int i = 0; i < steps; ++i) {
        if (rk4(s, i * dt, dt, z) || !(fabs(z[0]) < 1e12)) return INFINITY;
        peak = fmax(peak, fabs(z[0]));
    }
    return peak;
}

static int stability(void)
{
    /* a heavy device (mu = 0.5) with T where the mode moves twice as much as at P: beta* = 0.5 */
    const double M1 = 1e6, w1 = 2.0 * PI * 0.2, mu = 0.5, phiT = 2.0;
    const double betas[] = {0.0, 0.1, 0.25, 0.4, 0.45, 0.55, 0.6, 0.75, 1.0};
    printf("stability_params M1 %.17g mu %.17g phiT %.17g\n", M1, mu, phiT);
    for (size_t i = 0; i < sizeof betas / sizeof betas[0]; ++i) {
        coupled s;
        const double m = mu * M1, b = betas[i] * M1, k = (m + b) * w1 * w1, c = 0.2 * sqrt(k * (m + b));
        if (one_mode(&s, M1, w1, 0.01, phiT, m, b, k, c)) return 1;
        const double pred = -phiT * phiT * (m * b / (m + b)) / M1;
        const double meas = b > 0.0 ? measured_lambda(&s) : 0.0;
        const double jac = free_decay_peak(&s, 0, 0.02, 2500), loose = free_decay_peak(&s, 1, 0.02, 2500);
        printf("stability beta %.17g lambda_pred %.17g lambda_meas %.17g jac_peak %.17g loose_peak %.17g\n",
               betas[i], pred, meas, jac, loose);
    }
    /* the paper's tower TMDI (Table 2: m = 322.2 kg, b = 40 % of 3222 t, phi = 0.625, M1 ~ 1230 t) */
    coupled s;
    const double M1p = 1230e3, m = 322.2, b = 0.4 * 3222e3, phi = 0.625;
    if (one_mode(&s, M1p, 2.0 * PI * 0.18, 0.01, phi, m, b, (m + b) * 1.0, 1e3)) return 1;
    printf("paper M1 %.17g m %.17g b %.17g phiT %.17g lambda_pred %.17g lambda_meas %.17g\n", M1p, m, b,
           phi, -phi * phi * (m * b / (m + b)) / M1p, measured_lambda(&s));
    return 0;
}

static int frf(void)
{
    const double M1 = 1e6, w1 = 2.0 * PI, zeta1 = 0.02, mu = 0.01, beta = 0.1, phi = 0.625;
    const double nu = 0.9, xi = 0.12, m = mu * M1, b = beta * M1;
    const double k = nu * nu * w1 * w1 * (m + b), c = 2.0 * xi * sqrt((m + b) * k);  /* Eq. 28 */
    const double ust = 1e-3, F0 = ust * M1 * w1 * w1;
    printf("frf_params mu %.17g beta %.17g phi %.17g nu %.17g xi_d %.17g zeta1 %.17g\n", mu, beta, phi, nu,
           xi, zeta1);
    for (int ig = 0; ig <= 12; ++ig) {
        const double g = 0.7 + 0.05 * ig, w = g * w1, period = 2.0 * PI / w;
        const int per_period = 100, settle = (int)ceil(100.0 / period), keep = 4;
        const double dt = period / per_period;
        coupled s;
        if (one_mode(&s, M1, w1, zeta1, phi, m, b, k, c)) return 1;
        s.F0 = F0;
        s.w = w;
        double z[NZ] = {0.0}, re = 0.0, im = 0.0;
        for (int i = 0; i < (settle + keep) * per_period; ++i) {
            if (i >= settle * per_period) {  /* eta ~ Re(H u_st e^{j w t}): project on e^{-j w t} */
                const double tt = i * dt;
                re += z[0] * cos(w * tt);
                im -= z[0] * sin(w * tt);
            }
            if (rk4(&s, i * dt, dt, z)) return 1;
        }
        const double scale = 2.0 / (keep * per_period) / ust;
        printf("frf g %.17g re %.17g im %.17g\n", g, re * scale, im * scale);
    }
    return 0;
}

int main(void)
{
    return stability() || frf();
}
