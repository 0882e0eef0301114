/* Semi-active ground-hook control, per mesh point: OpenFAST's StC_GroundHookDamp of StrucCtrl.f90
 * (ServoDyn; the paper does not cover it), for DOF modes 1, 2 and 3.  Notation as in stc_omni.c.
 * Where this core departs from OpenFAST, on purpose: the Z brake of semi-active mode 3 tests the Z
 * displacement (OpenFAST tests Y's, an index slip). */
#include "stc_semi.h"
#include "stc_vec3.h"

/* StC_GroundHookDamp, phase difference algorithm: the four cases (a)-(d) in which P and the mass
 * move out of phase; returns the sign of OpenFAST's friction force (modes 4 and 5 share the
 * cases), 0 outside them. */
static int phase_case(double dP, double vP, double q, double qd)
{
    if (dP > 0 && vP < 0 && q > 0 && qd < 0) return 1;   /* (a) */
    if (dP < 0 && vP > 0 && q < 0 && qd > 0) return -1;  /* (b) */
    if (dP < 0 && vP < 0 && q > 0 && qd > 0) return -1;  /* (c) */
    if (dP > 0 && vP > 0 && q < 0 && qd < 0) return 1;   /* (d), unlabelled in OpenFAST */
    return 0;
}

void stc_semi_ground_hook(const StC_ParameterType *restrict p, const StC_InputType *restrict u,
                          const double *restrict x, const double *restrict qd, StC_MiscVarType *restrict m)
{
    double dP[3], vP[3];  /* StC_CalcContStateDeriv: rdisp_P, rdot_P (for StC_GroundHookDamp) */
    stc_matvec(u->P.Orientation, u->P.TranslationDisp, dP);
    stc_matvec(u->P.Orientation, u->P.TranslationVel, vP);
    for (int j = 0; j < 3; ++j) {
        const double q = x[2 * j], v = x[2 * j + 1], hi = p->C_High[j], lo = p->C_Low[j];
        /* OpenFAST never sets C_ctrl in SA mode 4 nor F_fr in the others: both stay at the zero
         * of Init_Misc. */
        double c = 0.0, f = 0.0;
        switch (p->StC_SA_MODE) {
        case 1:  /* SA_CMODE_GH_vel: velocity-based ground hook */
            c = qd[j] * vP[j] <= 0 ? hi : lo;
            break;
        case 2:  /* SA_CMODE_GH_invVel: inverse velocity-based ground hook */
            c = qd[j] * vP[j] >= 0 ? hi : lo;
            break;
        case 3:  /* SA_CMODE_GH_disp: displacement-based ground hook */
            c = qd[j] * dP[j] <= 0 ? hi : lo;
            break;
        case 4: {  /* SA_CMODE_Ph_FF: phase difference with friction force (+-C_HIGH, else C_LOW) */
            const int s = phase_case(dP[j], vP[j], q, qd[j]);
            f = s ? s * hi : lo;
            break;
        }
        case 5:  /* SA_CMODE_Ph_DF: phase difference with damping force */
            c = phase_case(dP[j], vP[j], q, qd[j]) ? hi : lo;
            break;
        default:
            break;
        }
        m->C_ctrl[j] = c;
        m->F_fr[j] = f;
        /* Every SA mode: the brake within 0.2 m of a stop while moving towards it (docs/stc-notes.md).
         * OpenFAST's mode 3 tests y for the Z negative stop; z is meant and used here. */
        m->C_Brake[j] = ((q > p->P_SP[j] - 0.2 && v > 0) || (q < p->N_SP[j] + 0.2 && v < 0))
                            ? p->C_Brake[j] : 0.0;
    }
}
