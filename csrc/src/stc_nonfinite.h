/* The NaN/Inf tests on the bits of doubles: one accumulator ORed over several arrays and reduced
 * once (stc_nonfinite_acc, stc_bits_any), and the plain "all finite" of n numbers.  The entry
 * points' bulk tests over the registry's runs of fields are stc_check_bulk.h's. */
#ifndef STC_NONFINITE_H
#define STC_NONFINITE_H

#include "stc_internal.h"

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
 * (stc_bits_any; the checks of stc_check.c run at every public entry point and every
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
