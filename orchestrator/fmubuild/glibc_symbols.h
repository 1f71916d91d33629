/* Old glibc symbol versions for the linux64 binaries (force-included by the linux64 build only).
 *
 * glibc 2.29 gave exp, exp2, log, log2 and pow new symbol versions (the same computation without
 * the SVID error-handling wrapper); a binary linked against the new versions does not load on older
 * distributions. Binding the x86_64 base versions (GLIBC_2.2.5) instead keeps the FMU loadable
 * down to the oldest glibc its other symbols need (tests/test_fmu_portable.py reads the versions).
 * The old entry points compute the same values: they call the same code and only add errno
 * handling at overflow and domain errors.
 */
#ifndef BBW_GLIBC_SYMBOLS_H
#define BBW_GLIBC_SYMBOLS_H

#if defined(__x86_64__) && defined(__linux__)
__asm__(".symver exp,exp@GLIBC_2.2.5");
__asm__(".symver exp2,exp2@GLIBC_2.2.5");
__asm__(".symver log,log@GLIBC_2.2.5");
__asm__(".symver log2,log2@GLIBC_2.2.5");
__asm__(".symver pow,pow@GLIBC_2.2.5");
#endif

#endif
