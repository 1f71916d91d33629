/* Old glibc symbol versions for the linux64 binaries (force-included by the linux64 build only).
 *
 * glibc 2.29 gave exp, exp2, log, log2 and pow new symbol versions; a binary linked against the
 * new versions does not load on older distributions. pow, exp and log are compiled into the FMU
 * (libm/, musl's); exp2 and log2, should a model use them, are bound to the x86_64 base version
 * GLIBC_2.2.5 instead, which computes the same values (it only adds errno handling at overflow
 * and domain errors). tests/test_fmu_portable.py reads the versions the binaries need.
 */
#ifndef BBW_GLIBC_SYMBOLS_H
#define BBW_GLIBC_SYMBOLS_H

#if defined(__x86_64__) && defined(__linux__)
__asm__(".symver exp2,exp2@GLIBC_2.2.5");
__asm__(".symver log2,log2@GLIBC_2.2.5");
#endif

#endif
