/* Internal helpers shared by every file of the C core (messages, 3x3 products); not part of the
 * ABI.  The bottom of the include graph: it includes only the public header. */
#ifndef STC_INTERNAL_H
#define STC_INTERNAL_H

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "stc_tmdi.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Functions built for any x86-64 and again for AVX2, the dynamic loader picking one by the
 * processor (GCC and Clang on ELF systems; elsewhere, or with -DSTC_NO_SIMD_CLONES, one build).
 * For code that gives the same bits either way: integer or exact operations, or floating point
 * without contraction (C11 mode fuses no multiply-add, and the AVX2 build has no FMA); the mode-1
 * loads are such (tests/test_kernel_paths.py compares both builds). */
#if defined(__x86_64__) && defined(__ELF__) && defined(__GNUC__) && !defined(STC_NO_SIMD_CLONES)
#define STC_SIMD_CLONES __attribute__((target_clones("default", "avx2")))
#define STC_X86_DISPATCH 1  /* kernels built for AVX2 beside the plain ones, chosen at run time */
#else
#define STC_SIMD_CLONES
#define STC_X86_DISPATCH 0
#endif

/* A build with -DSTC_TRACE_KERNELS (tests/c/kernel_paths.c, which defines the counters) counts
 * the calls of the AVX2 kernels chosen at run time, so a test can tell that the vector path ran;
 * every other build compiles the counting away. */
enum { STC_TRACE_RK4, STC_TRACE_OUTPUT, STC_TRACE_CALC_OUTPUT, STC_TRACE_N };
#ifdef STC_TRACE_KERNELS
extern long stc_avx2_calls[STC_TRACE_N];
#define STC_TRACE_AVX2(kernel) __atomic_fetch_add(&stc_avx2_calls[kernel], 1, __ATOMIC_RELAXED)
#else
#define STC_TRACE_AVX2(kernel) ((void)0)
#endif

/* Writes a formatted message into msg (STC_MSG_LEN bytes) unless msg is NULL; returns status. */
static inline int stc_fail(char *msg, int status, const char *fmt, ...)
{
    if (msg) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(msg, STC_MSG_LEN, fmt, ap);
        va_end(ap);
    }
    return status;
}

static inline void stc_clear(char *msg)
{
    if (msg) msg[0] = '\0';
}

/* out = R v  (R row-major). */
static inline void stc_matvec(const double R[3][3], const double v[3], double out[3])
{
    for (int i = 0; i < 3; ++i) out[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
}

/* out = R^T v. */
static inline void stc_matTvec(const double R[3][3], const double v[3], double out[3])
{
    for (int i = 0; i < 3; ++i) out[i] = R[0][i] * v[0] + R[1][i] * v[1] + R[2][i] * v[2];
}

/* One test for n numbers: their sum is finite only when every one is (or an overflow says so). */
static inline int stc_finite_sum(const double *v, int n)
{
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += v[k];
    return isfinite(s);
}

/* The bulk tests are inlined at every call: each caller's constant lengths unroll their loops (a
 * compiler's own choice left some as calls with loops). */
#define STC_BULK static inline __attribute__((always_inline))

/* Four lanes of bits (two SSE2 or one AVX2 register). */
typedef uint64_t stc_bits4 __attribute__((vector_size(32)));

/* Sets bit 63 of some lane of *acc when one of n numbers is NaN or Inf.  On the bits: a double is
 * not finite exactly when its magnitude bits are at least those of Inf (0x7ff0...), and adding
 * 0x0010... to them then carries into the sign bit.  An OR of those sums has no chain of
 * comparisons or additions to wait for, and one accumulator serves several arrays, reduced once
 * (stc_bits_any; the checks of stc_diagnose.c run at every public entry point and every
 * StC_Simulate sample).  Four numbers at a time, the last four overlapping the ones before when n
 * is not a multiple of 4; with n a constant at the call, the loop unrolls completely. */
STC_BULK void stc_nonfinite_acc(stc_bits4 *restrict acc_, const double *restrict v, int n)
{
    stc_bits4 acc = *acc_;
    const stc_bits4 mag = {UINT64_C(0x7fffffffffffffff), UINT64_C(0x7fffffffffffffff),
                           UINT64_C(0x7fffffffffffffff), UINT64_C(0x7fffffffffffffff)};
    const stc_bits4 inf = {UINT64_C(0x0010000000000000), UINT64_C(0x0010000000000000),
                           UINT64_C(0x0010000000000000), UINT64_C(0x0010000000000000)};
    stc_bits4 b;
    if (n < 4) {  /* no whole vector: one by one into the first lane */
        for (int k = 0; k < n; ++k) {
            uint64_t w;
            memcpy(&w, &v[k], sizeof w);
            acc[0] |= (w & UINT64_C(0x7fffffffffffffff)) + UINT64_C(0x0010000000000000);
        }
        *acc_ = acc;
        return;
    }
    int k = 0;
    for (; k + 4 <= n; k += 4) {
        memcpy(&b, &v[k], sizeof b);
        acc |= (b & mag) + inf;
    }
    if (k < n) {
        memcpy(&b, &v[n - 4], sizeof b);
        acc |= (b & mag) + inf;
    }
    *acc_ = acc;
}

/* stc_nonfinite_acc of the last three of four numbers v[0..4) (v[0] is read, not tested): one
 * vector operation instead of three scalar ones, where the number before the three is in the
 * same object. */
STC_BULK void stc_nonfinite_acc_last3(stc_bits4 *restrict acc, const double *restrict v)
{
    const stc_bits4 mag = {0, UINT64_C(0x7fffffffffffffff), UINT64_C(0x7fffffffffffffff),
                           UINT64_C(0x7fffffffffffffff)};
    const stc_bits4 inf = {UINT64_C(0x0010000000000000), UINT64_C(0x0010000000000000),
                           UINT64_C(0x0010000000000000), UINT64_C(0x0010000000000000)};
    stc_bits4 b;
    memcpy(&b, v, sizeof b);
    *acc |= (b & mag) + inf;  /* lane 0: 0 + 0x0010..., which sets no sign bit */
}

/* 1 when some number tested into acc was not finite (bit 63 of the OR of the lanes). */
STC_BULK int stc_bits_any(const stc_bits4 *acc)
{
    return (int)(((*acc)[0] | (*acc)[1] | (*acc)[2] | (*acc)[3]) >> 63);
}

/* Bit 63 set when one of n numbers is NaN or Inf (stc_nonfinite_acc). */
STC_BULK uint64_t stc_nonfinite_bits(const double *v, int n)
{
    stc_bits4 acc = {0, 0, 0, 0};
    stc_nonfinite_acc(&acc, v, n);
    return acc[0] | acc[1] | acc[2] | acc[3];
}

/* 1 when every one of n numbers is finite. */
STC_BULK int stc_all_finite(const double *v, int n)
{
    return !(stc_nonfinite_bits(v, n) >> 63);
}

#endif
