/* DOF mode 5: tuned liquid column dampers along x (fore-aft) and y (side-side), per mesh point.
 * OpenFAST's equations (StrucCtrl.f90; sources and notation as in stc_omni.c), as written,
 * although some terms look doubtful (see tlcd_accel and tlcd_loads). */
#include "stc_check.h"
#include "stc_mode_shared.h"
#include "stc_nonfinite.h"
#include "stc_tlcd.h"

typedef struct {
    double L, B, A, r, xi, rho;
} tlcd_t;

/* The TLCD along axis A (X or Y): its six parameters, named once. */
#define TLCD_OF(p, A) \
    ((tlcd_t){(p)->L_##A, (p)->B_##A, (p)->area_##A, (p)->area_ratio_##A, (p)->headLossCoeff_##A, (p)->rho_##A})

static tlcd_t tlcd(const StC_ParameterType *p, int axis)
{
    return axis == 0 ? TLCD_OF(p, X) : TLCD_OF(p, Y);
}

/* StC_CalcContStateDeriv, STC_DOF_MODE_TLCD: liquid acceleration of the TLCD along x (axis 0: rotation
 * terms about y) or y (axis 1: about x), with s the rise of the liquid in one vertical column.
 * Denominator rho A L_eff, L_eff = L - B + r B.  As written in OpenFAST; doubtful: the vertical
 * acceleration of P enters as +2 rho A s rdd_z, the opposite sign of its gravity term 2 rho A s
 * a_G,z (a rising P should stiffen the column), and the centrifugal terms carry 2 (L - B) where
 * the column potential gives (L - B). */
static double tlcd_accel(const tlcd_t *c, int axis, double s, double sd, const StC_MiscVarType *m)
{
    const double *aG = m->a_G, *rdd = m->rddot_P, *w = m->omega_P, *al = m->alpha_P;
    const double rA = c->rho * c->A, h = (c->L - c->B) / 2;
    const int a = axis, o = 1 - axis;  /* a: the TLCD's axis; o: the other horizontal axis */
    /* X: rho A B al_y h - rho A B w_x w_z h;  Y: rho A B al_x h - rho A B w_y w_z h */
    const double rot = rA * c->B * al[o] * h - rA * c->B * w[a] * w[2] * h;
    const double num = 2 * rA * s * rdd[2] + rot + 2 * rA * w[0] * w[0] * s * (c->L - c->B)
                       + 2 * rA * w[1] * w[1] * s * (c->L - c->B) + 2 * rA * s * aG[2]
                       - rA * c->B * rdd[a] + rA * c->B * aG[a]
                       - 0.5 * rA * c->xi * c->r * c->r * sd * fabs(sd);
    return num / (rA * (c->L - c->B + c->r * c->B));
}

/* StC_CalcOutput, STC_DOF_MODE_TLCD: the column reactions of both TLCDs and the local loads at P.
 * xdd, ydd: the liquid accelerations of this state (dxdt(2), dxdt(4)). */
static void tlcd_loads(const StC_ParameterType *restrict p, const double *restrict x, double xdd,
                       double ydd, const StC_MiscVarType *restrict m, double *restrict F,
                       double *restrict Mo)
{
    const double *aG = m->a_G, *rdd = m->rddot_P, *w = m->omega_P, *al = m->alpha_P;
    const tlcd_t X = tlcd(p, 0), Y = tlcd(p, 1);
    const double s = x[0], sd = x[1], t = x[2], td = x[3];
    const double hX = (X.L - X.B) / 2, hY = (Y.L - Y.B) / 2;
    const double lR = hX + s, lL = hX - s;  /* liquid lengths of the X TLCD's two columns */
    const double lB = hY + t, lF = hY - t;  /* and of the Y TLCD's */
    const double mX = X.rho * X.A, mY = Y.rho * Y.A;

    /* fore-aft TLCD external forces of dependent degrees (WR, WL: columns; WH: horizontal) */
    const double FxWR = mX * lR * (rdd[0] + 2 * w[1] * sd + al[1] * lR - w[1] * w[1] * X.B * .5
                                   - w[2] * w[2] * X.B * .5 + w[2] * w[0] * lR - aG[0]);
    const double FyWR = mX * lR * (rdd[1] - 2 * w[0] * sd + al[2] * X.B * .5 - al[0] * lR
                                   + w[2] * w[1] * lR + w[0] * w[1] * X.B * .5 - aG[1]);
    const double FxWL = mX * lL * (rdd[0] - 2 * w[1] * sd + al[1] * lL + w[1] * w[1] * X.B * .5
                                   + w[2] * w[2] * X.B * .5 + w[2] * w[0] * lL - aG[0]);
    const double FyWL = mX * lL * (rdd[1] + 2 * w[0] * sd - al[2] * X.B * .5 - al[0] * lL
                                   + w[2] * w[1] * lL - w[0] * w[1] * X.B * .5 - aG[1]);
    const double FyWH = mX / X.r * X.B * (rdd[1] + 2 * w[2] * X.r * sd - aG[1]);
    const double FzWH = mX / X.r * X.B * (rdd[2] - 2 * w[1] * X.r * sd - aG[2]);

    /* side-to-side TLCD external forces of dependent degrees (WB, WF: columns; WH: horizontal).
     * As in OpenFAST: WF carries -al_y B/2 where WB has +al_z B/2 (doubtful, kept). */
    const double FxWB = mY * lB * (rdd[0] + 2 * w[1] * td + al[1] * lB + al[2] * Y.B / 2
                                   - w[1] * w[0] * Y.B / 2 + w[2] * w[0] * lB - aG[0]);
    const double FyWB = mY * lB * (rdd[1] - 2 * w[0] * td - al[0] * lB + w[2] * w[1] * lB
                                   + w[2] * w[2] * Y.B / 2 + w[0] * w[0] * Y.B / 2 - aG[1]);
    const double FxWF = mY * lF * (rdd[0] - 2 * w[1] * td + al[1] * lF - al[1] * Y.B / 2
                                   + w[1] * w[0] * Y.B / 2 + w[2] * w[0] * lF - aG[0]);
    const double FyWF = mY * lF * (rdd[1] + 2 * w[0] * td - al[0] * lF + w[2] * w[1] * lF
                                   - w[2] * w[2] * Y.B / 2 - w[0] * w[0] * Y.B / 2 - aG[1]);
    const double FxWHo = mY / Y.r * Y.B * (rdd[0] - 2 * w[2] * Y.r * td - aG[0]);
    const double FzWHo = mY / Y.r * Y.B * (rdd[2] + 2 * w[0] * Y.r * td - aG[2]);

    /* forces and moments in local coordinates (from fore-aft and side-to-side TLCDs) */
    F[0] = -FxWR - FxWL - X.rho * (X.A / X.r) * X.B * xdd * X.r + FxWB + FxWF + FxWHo;
    F[1] = FyWR + FyWL - Y.rho * (Y.A / Y.r) * Y.B * ydd * Y.r + FyWH - FyWB - FyWF;
    F[2] = -FzWH - FzWHo;
    Mo[0] = FyWR * lR + FyWL * lL - FyWB * lB - FyWF * lF;
    Mo[1] = -FxWR * lR - FxWL * lL + FxWB * lB + FxWF * lF;
    Mo[2] = FyWR * X.B * .5 - FyWL * X.B * .5 + FxWB * Y.B * .5 - FxWF * Y.B * .5;
}

int stc_tlcd_deriv(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                   StC_MiscVarType *m, double dxdt[6])
{
    stc_local_frame_fresh(p, u, m);
    const tlcd_t X = tlcd(p, 0), Y = tlcd(p, 1);
    dxdt[0] = x[1];
    dxdt[1] = tlcd_accel(&X, 0, x[0], x[1], m);
    dxdt[2] = x[3];
    dxdt[3] = tlcd_accel(&Y, 1, x[2], x[3], m);
    dxdt[4] = dxdt[5] = 0.0;  /* Z is off */
    return stc_finite_sum(dxdt, 6) ? STC_OK : STC_SEVERE;
}

int stc_tlcd_output(const StC_ParameterType *p, const StC_InputType *u, const double x[6],
                    StC_MiscVarType *m, StC_OutputType *y)
{
    double dxdt[6];
    /* StC_CalcOutput calls StC_CalcContStateDeriv first: it sets the terms in m */
    if (stc_tlcd_deriv(p, u, x, m, dxdt) != STC_OK) return STC_SEVERE;
    memset(y, 0, sizeof *y);
    double F[3] = {0.0, 0.0, 0.0}, Mo[3] = {0.0, 0.0, 0.0};
    tlcd_loads(p, x, dxdt[1], dxdt[3], m, F, Mo);
    stc_loads_to_global(u->P.Orientation, F, Mo, y);  /* measured motion: zero (StC_CalcOutput) */
    const int loads = stc_finite_sum(y->ForceP, 3) && stc_finite_sum(y->MomentP, 3);
    return loads && stc_check_outputs_finite(y) ? STC_OK : STC_SEVERE;
}
