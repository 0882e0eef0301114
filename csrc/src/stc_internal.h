/* What every file of the C core needs: the status messages (stc_fail, stc_clear) and the build
 * switches (SIMD clones, kernel tracing); not part of the ABI.  The bottom of the include graph: it
 * includes only the public header. */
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
 * loads are such (tests/core/test_kernel_paths.py compares both builds). */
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

/* An internal status below STC_OK: the bulk test of a fused check-and-compute (stc_tmd_calc_output)
 * found a number that is not finite and computed nothing; the caller names the field
 * (stc_check_call). */
enum { STC_NOT_FINITE = -1 };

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

#endif
