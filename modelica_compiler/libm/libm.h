/* Internal header of the math functions of musl 1.2.3 compiled into the FMUs (see README.md).
 *
 * Adapted from musl's src/internal/libm.h (MIT, COPYRIGHT): only what pow, exp, log, sin, cos and
 * tan use; the long double shapes, musl's feature headers and its architecture hooks are left
 * out (the generic C paths serve every platform). The kernels __sin, __cos and __tan are named
 * __musl_sin, __musl_cos and __musl_tan here because glibc's math.h declares __sin, __cos and __tan
 * itself. The public functions are hidden on ELF and Mach-O, so that a shared library built from
 * these sources calls its own copies even when an importer has loaded the system's libm first.
 */
#ifndef BBW_LIBM_H
#define BBW_LIBM_H

#include <float.h>
#include <math.h>
#include <stdint.h>

#if defined(__GNUC__) && !defined(_WIN32)
#define hidden __attribute__((__visibility__("hidden")))
#else
#define hidden
#endif

hidden double pow(double, double);
hidden double exp(double);
hidden double log(double);
hidden double sin(double);
hidden double cos(double);
hidden double tan(double);

#define WANT_ROUNDING 1
#define issignaling_inline(x) 0
#define TOINT_INTRINSICS 0

#ifdef __GNUC__
#define predict_true(x) __builtin_expect(!!(x), 1)
#define predict_false(x) __builtin_expect(x, 0)
#else
#define predict_true(x) (x)
#define predict_false(x) (x)
#endif

static inline double eval_as_double(double x)
{
	double y = x;
	return y;
}

static inline double fp_barrier(double x)
{
	volatile double y = x;
	return y;
}

static inline void fp_force_eval(double x)
{
	volatile double y;
	y = x;
	(void)y;
}

static inline void fp_force_evalf(float x)
{
	volatile float y;
	y = x;
	(void)y;
}

#define FORCE_EVAL(x) do {                        \
	if (sizeof(x) == sizeof(float)) {         \
		fp_force_evalf((float)(x));       \
	} else {                                  \
		fp_force_eval((double)(x));       \
	}                                         \
} while(0)

#define asuint64(f) ((union{double _f; uint64_t _i;}){f})._i
#define asdouble(i) ((union{uint64_t _i; double _f;}){i})._f

#define EXTRACT_WORDS(hi,lo,d)                    \
do {                                              \
  uint64_t __u = asuint64(d);                     \
  (hi) = __u >> 32;                               \
  (lo) = (uint32_t)__u;                           \
} while (0)

#define GET_HIGH_WORD(hi,d)                       \
do {                                              \
  (hi) = asuint64(d) >> 32;                       \
} while (0)

#define GET_LOW_WORD(lo,d)                        \
do {                                              \
  (lo) = (uint32_t)asuint64(d);                   \
} while (0)

#define INSERT_WORDS(d,hi,lo)                     \
do {                                              \
  (d) = asdouble(((uint64_t)(hi)<<32) | (uint32_t)(lo)); \
} while (0)

#define SET_HIGH_WORD(d,hi)                       \
  INSERT_WORDS(d, hi, (uint32_t)asuint64(d))

#define SET_LOW_WORD(d,lo)                        \
  INSERT_WORDS(d, asuint64(d)>>32, lo)

hidden int    __rem_pio2_large(double*,double*,int,int,int);
hidden int    __rem_pio2(double,double*);
hidden double __musl_sin(double,double,int);
hidden double __musl_cos(double,double);
hidden double __musl_tan(double,double,int);

hidden double __math_xflow(uint32_t, double);
hidden double __math_uflow(uint32_t);
hidden double __math_oflow(uint32_t);
hidden double __math_divzero(uint32_t);
hidden double __math_invalid(double);

#endif
