/* The local layout the Jacobians' mode files (stc_jac_tmd.c, stc_jac_omni.c) fill and stc_jacobian.c
 * chains to the public tables.  Each mode file differentiates its equations with respect to P's motion in
 * the local frame (v_L = R v_G), node T's acceleration in P's frame, the commands and the states:
 * the "local" variables below.  stc_jacobian.c turns those into the public columns (rows of R,
 * the orientation's small rotation) and the global load rows (R^T). */
#ifndef STC_JAC_LOCAL_H
#define STC_JAC_LOCAL_H

#include "stc_vec3.h"

/* Local variables: a_G, rddot_P, rddot_T, omega_P, alpha_P (misc names), CmdStiff, CmdDamp,
 * CmdBrake, CmdForce, then the six states. */
enum {
    JL_AG = 0, JL_RDD = 3, JL_RT = 6, JL_W = 9, JL_AL = 12,
    JL_KS = 15, JL_CD = 18, JL_CB = 21, JL_CF = 24, JL_X = 27, JL_N = 33
};

/* Gradients over the local variables: dx of the derivative's six rows; y of the STC_JAC_NY output
 * rows in table order, the loads ForceP, MomentP, ForceT, MomentT in the local frame. */
typedef struct stc_jac_local {
    double dx[6][JL_N];
    double y[STC_JAC_NY][JL_N];
} stc_jac_local;

#endif
