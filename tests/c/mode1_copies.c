/* The mode-1 quantities that keep a second form for speed (docs/c-layout.md, "files that change
 * together"), each compared with its one definition on random decks and states:
 *   stc_axes_of (AVX2 lanes, stc_fast_avx2.h)        = stc_axis_of (stc_tmd_coef.h), bit for bit;
 *   stc_axes_acc (AVX2 lanes)                          = stc_axis_acc of each axis, bit for bit;
 *   stc_axis_stop (over Meff, no branch)               = stc_stop_force (stc_mode_shared.h) / Meff;
 *   the fast path's qdd (stc_axis_block, stc_axis_acc) = the general derivative's (stc_tmd_deriv),
 *   both to rounding.
 * Built with the core's sources by tests/core/test_core_mode1_copies.py; prints "mode1 copies: N passed,
 * M failed" and "avx2 0|1" (the lane comparisons run only where the processor has AVX2). */
#include <stdio.h>
#include <stdlib.h>

#include "stc_fast_avx2.h"
#include "stc_tmd.h"
#include "stc_tmd_coef.h"

static int passed, failed;

#define CHECK(cond, ...)                                 \
    do {                                                 \
        if (cond) ++passed;                              \
        else {                                           \
            ++failed;                                    \
            fprintf(stderr, "FAIL line %d: ", __LINE__); \
            fprintf(stderr, __VA_ARGS__);                \
            fputc('\n', stderr);                         \
        }                                                \
    } while (0)

static unsigned long long seed = 88172645463325252ULL;

static double uniform(double lo, double hi)  /* xorshift64 */
{
    seed ^= seed << 13;
    seed ^= seed >> 7;
    seed ^= seed << 17;
    return lo + (hi - lo) * (double)(seed >> 11) / 9007199254740992.0;
}

static int close_to(double a, double b, double rtol, double scale)
{
    return fabs(a - b) <= rtol * (fabs(a) + fabs(b) + scale);
}

/* A passive mode-1 deck through StC_Init, random on every axis (some locked, some with an inerter). */
static int random_deck(StC_ParameterType *p)
{
    StC_InputFile in;
    memset(&in, 0, sizeof in);
    in.StC_DOF_MODE = STC_DOF_MODE_INDEPT;
    int *dof[3] = {&in.StC_X_DOF, &in.StC_Y_DOF, &in.StC_Z_DOF};
    double *M[3] = {&in.StC_X_M, &in.StC_Y_M, &in.StC_Z_M}, *K[3] = {&in.StC_X_K, &in.StC_Y_K, &in.StC_Z_K};
    double *C[3] = {&in.StC_X_C, &in.StC_Y_C, &in.StC_Z_C}, *B[3] = {&in.StC_X_b, &in.StC_Y_b, &in.StC_Z_b};
    double *psp[3] = {&in.StC_X_PSP, &in.StC_Y_PSP, &in.StC_Z_PSP};
    double *nsp[3] = {&in.StC_X_NSP, &in.StC_Y_NSP, &in.StC_Z_NSP};
    double *ks[3] = {&in.StC_X_KS, &in.StC_Y_KS, &in.StC_Z_KS}, *cs[3] = {&in.StC_X_CS, &in.StC_Y_CS, &in.StC_Z_CS};
    for (int j = 0; j < 3; ++j) {
        *dof[j] = uniform(0, 1) < 0.8;
        *M[j] = uniform(100, 2e4);
        *K[j] = uniform(1e3, 4e5);
        *C[j] = uniform(1e2, 4e4);
        *B[j] = *dof[j] && uniform(0, 1) < 0.6 ? uniform(0, 3e5) : 0.0;
        *psp[j] = uniform(0.1, 2);
        *nsp[j] = -uniform(0.1, 2);
        *ks[j] = uniform(0, 1e6);
        *cs[j] = uniform(0, 1e4);
    }
    in.StC_T_Z = -28.9;
    strcpy(in.StC_Z_PreLdC, uniform(0, 1) < 0.5 ? "none" : "gravity");
    StC_InitInputType init;
    memset(&init, 0, sizeof init);
    init.NumMeshPts = 1;
    init.Gravity[2] = -9.80665;
    for (int i = 0; i < 3; ++i) init.InitRefOrient[0][i][i] = 1.0;
    StC_ContinuousStateType x;
    StC_OtherStateType other;
    StC_InitOutputType io;
    char msg[STC_MSG_LEN];
    return StC_Init(&in, &init, p, &x, &other, &io, msg) < STC_SEVERE && stc_tmd_passive(p);
}

/* A state on or beyond the stops, moving either way. */
static void random_state(const StC_ParameterType *p, double x[6])
{
    for (int j = 0; j < 3; ++j) {
        x[2 * j] = uniform(1.3 * p->N_SP[j], 1.3 * p->P_SP[j]);
        x[2 * j + 1] = uniform(-2, 2);
    }
}

/* A moving, slightly turned tower top. */
static void random_input(StC_InputType *u)
{
    memset(u, 0, sizeof *u);
    const double a = uniform(-0.05, 0.05), b = uniform(-0.05, 0.05);
    const double ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b);
    const double R[3][3] = {{ca, 0, -sa}, {sa * sb, cb, ca * sb}, {sa * cb, -sb, ca * cb}};
    memcpy(u->P.Orientation, R, sizeof R);
    for (int c = 0; c < 3; ++c) {
        u->P.TranslationAcc[c] = uniform(-1, 1);
        u->P.RotationVel[c] = uniform(-0.1, 0.1);
        u->P.RotationAcc[c] = uniform(-0.1, 0.1);
        u->T.TranslationAcc[c] = uniform(-1, 1);
    }
}

static void scalar_forms(const StC_ParameterType *p, const StC_InputType *u, const double x[6])
{
    stc_kin k;
    stc_kin_level(p, u, &k);
    StC_MiscVarType m;
    double dxdt[6];
    memset(&m, 0, sizeof m);
    CHECK(stc_tmd_deriv(p, u, x, &m, dxdt) == STC_OK, "stc_tmd_deriv");
    for (int j = 0; j < 3; ++j) {
        stc_axis a;
        stc_axis_of(p, j, &a);
        const double q = x[2 * j], v = x[2 * j + 1], Meff = p->M[j] + p->B[j];
        if (!p->DOF[j]) {
            CHECK(a.mI == 0.0 && a.kI == 0.0 && a.on == 0.0 && dxdt[2 * j + 1] == 0.0, "locked axis %d", j);
            continue;
        }
        const double stop = stc_stop_force(p, j, q, v);
        CHECK(close_to(stc_axis_stop(&a, q, v) * Meff, stop, 1e-13, 1e-300),
              "axis %d stop %.17g vs %.17g", j, stc_axis_stop(&a, q, v) * Meff, stop);
        double blk[2];
        stc_axis_block(&a, k.cent[j], k.ga[j], k.d[j], blk);
        const double fast = stc_axis_acc(&a, blk, q, v, 0), vec = stc_axis_acc(&a, blk, q, v, 1);
        CHECK(fast == vec, "axis %d: stc_axis_acc's two forms %.17g %.17g", j, fast, vec);
        /* the general derivative sums its terms before dividing by Meff: equal to rounding */
        const double scale = (fabs(a.kI * q) + fabs(a.cI * v) + fabs(a.mI * k.ga[j]) + fabs(a.bI * k.d[j]) +
                              fabs(a.zI) + fabs(stop / Meff));
        CHECK(fabs(fast - dxdt[2 * j + 1]) <= 1e-13 * scale, "axis %d qdd fast %.17g general %.17g", j, fast,
              dxdt[2 * j + 1]);
        CHECK(dxdt[2 * j] == v, "axis %d velocity row", j);
    }
}

#if STC_X86_DISPATCH
__attribute__((target("avx2"))) static void lane_forms(const StC_ParameterType *p, const StC_InputType *u,
                                                       const double x[6])
{
    stc_axes L;
    stc_axes_of(p, &L);
    stc_kin k;
    stc_kin_level(p, u, &k);
    stc_v4 b[2];
    b[0] = L.mI * stc_v4_load3(k.cent) - L.kI;
    b[1] = L.mI * stc_v4_load3(k.ga) - L.bI * stc_v4_load3(k.d) + L.zI;
    const stc_v4 acc = stc_axes_acc(&L, b, stc_v4_lanes3(&x[0], &x[2], &x[4]), stc_v4_lanes3(&x[1], &x[3], &x[5]));
    for (int j = 0; j < 3; ++j) {
        stc_axis a;
        stc_axis_of(p, j, &a);
#define SAME(f) CHECK(memcmp(&a.f, &((const double *)&L.f)[j], sizeof a.f) == 0, "axis %d " #f " lanes %.17g scalar %.17g", \
                      j, ((const double *)&L.f)[j], a.f);
        SAME(mI) SAME(kI) SAME(cI) SAME(bI) SAME(zI) SAME(psp) SAME(nsp) SAME(ksI) SAME(csI) SAME(on)
#undef SAME
        double blk[2];
        stc_axis_block(&a, k.cent[j], k.ga[j], k.d[j], blk);
        const double one = stc_axis_acc(&a, blk, x[2 * j], x[2 * j + 1], 0);
        CHECK(one == ((const double *)&acc)[j], "axis %d acc lanes %.17g scalar %.17g", j, ((const double *)&acc)[j], one);
    }
}
#endif

int main(void)
{
    int avx2 = 0;
#if STC_X86_DISPATCH
    avx2 = __builtin_cpu_supports("avx2") != 0;
#endif
    int decks = 0;
    for (int n = 0; n < 400; ++n) {
        StC_ParameterType p;
        if (!random_deck(&p)) continue;
        ++decks;
        for (int r = 0; r < 20; ++r) {
            double x[6];
            StC_InputType u;
            random_state(&p, x);
            random_input(&u);
            scalar_forms(&p, &u, x);
#if STC_X86_DISPATCH
            if (avx2) lane_forms(&p, &u, x);
#endif
        }
    }
    CHECK(decks > 300, "only %d random decks initialised", decks);
    printf("avx2 %d\nmode1 copies: %d passed, %d failed\n", avx2, passed, failed);
    return failed != 0;
}
