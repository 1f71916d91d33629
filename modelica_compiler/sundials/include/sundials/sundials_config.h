/* SUNDIALS 7.1.1 configuration for the CVODE subset compiled into BrakeByWire's FMUs.
 *
 * Written by hand in place of the file SUNDIALS' CMake generates from sundials_config.in, so that
 * the FMU's sources/ compile with any C99 compiler and no configure step (gcc, clang, mingw-w64,
 * MSVC). The settings are those of a default SUNDIALS Release build: double precision, 64-bit
 * indices, no MPI, no GPU, no third-party libraries, logging and profiling off, no extra error
 * checks.
 */
#ifndef _SUNDIALS_CONFIG_H
#define _SUNDIALS_CONFIG_H

#include "sundials/sundials_export.h"

#if defined(__cplusplus)
#define SUNDIALS_NOEXCEPT noexcept
#else
#define SUNDIALS_NOEXCEPT
#endif

#ifndef SUNDIALS_DEPRECATED_MSG
#if defined(__GNUC__) || defined(__clang__)
#define SUNDIALS_DEPRECATED_MSG(msg) __attribute__((__deprecated__(msg)))
#elif defined(_MSC_VER)
#define SUNDIALS_DEPRECATED_MSG(msg) __declspec(deprecated(msg))
#else
#define SUNDIALS_DEPRECATED_MSG(msg)
#endif
#endif

#ifndef SUNDIALS_DEPRECATED_EXPORT_MSG
#define SUNDIALS_DEPRECATED_EXPORT_MSG(msg) SUNDIALS_EXPORT SUNDIALS_DEPRECATED_MSG(msg)
#endif

#ifndef SUNDIALS_DEPRECATED_NO_EXPORT_MSG
#define SUNDIALS_DEPRECATED_NO_EXPORT_MSG(msg) SUNDIALS_NO_EXPORT SUNDIALS_DEPRECATED_MSG(msg)
#endif

#define SUNDIALS_VERSION "7.1.1"
#define SUNDIALS_VERSION_MAJOR 7
#define SUNDIALS_VERSION_MINOR 1
#define SUNDIALS_VERSION_PATCH 1
#define SUNDIALS_VERSION_LABEL ""
#define SUNDIALS_GIT_VERSION ""

/* Compiler features the generated header would detect (only hints to the optimizer). */
#if defined(__GNUC__) || defined(__clang__)
#define SUNDIALS_C_COMPILER_HAS_BUILTIN_EXPECT
#define SUNDIALS_C_COMPILER_HAS_ATTRIBUTE_UNUSED
#endif

#define SUNDIALS_DOUBLE_PRECISION 1
#define SUNDIALS_INT64_T 1
#define SUNDIALS_INDEX_TYPE int64_t

#define SUNDIALS_LOGGING_LEVEL 0

#define SUN_C_COMPILER "unknown"
#define SUN_C_COMPILER_VERSION "unknown"
#define SUN_C_COMPILER_FLAGS ""
#define SUN_CXX_COMPILER ""
#define SUN_CXX_COMPILER_VERSION ""
#define SUN_CXX_COMPILER_FLAGS ""
#define SUN_FORTRAN_COMPILER ""
#define SUN_FORTRAN_COMPILER_VERSION ""
#define SUN_FORTRAN_COMPILER_FLAGS ""
#define SUN_BUILD_TYPE "Release"
#define SUN_JOB_ID ""
#define SUN_JOB_START_TIME ""
#define SUN_TPL_LIST ""
#define SUN_TPL_LIST_SIZE ""
#define SUNDIALS_SPACK_VERSION ""

#define SUN_MPI_C_COMPILER ""
#define SUN_MPI_C_VERSION ""
#define SUN_MPI_CXX_COMPILER ""
#define SUN_MPI_CXX_VERSION ""
#define SUN_MPI_FORTRAN_COMPILER ""
#define SUN_MPI_FORTRAN_VERSION ""
#define SUNDIALS_MPI_ENABLED 0

#define SUNDIALS_CVODE 1
#define SUNDIALS_NVECTOR_SERIAL 1
#define SUNDIALS_SUNMATRIX_DENSE 1
#define SUNDIALS_SUNLINSOL_DENSE 1
#define SUNDIALS_SUNNONLINSOL_NEWTON 1

#endif /* _SUNDIALS_CONFIG_H */
