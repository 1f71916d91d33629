/* Symbol export macros of SUNDIALS, written by hand for a static build (in place of the file
 * CMake's GenerateExportHeader writes): the CVODE subset is compiled into the FMU's own shared
 * library, which exports only the fmi2* functions. */
#ifndef SUNDIALS_EXPORT_H
#define SUNDIALS_EXPORT_H

#define SUNDIALS_EXPORT
#define SUNDIALS_NO_EXPORT

#if defined(__GNUC__) || defined(__clang__)
#define SUNDIALS_DEPRECATED __attribute__((__deprecated__))
#elif defined(_MSC_VER)
#define SUNDIALS_DEPRECATED __declspec(deprecated)
#else
#define SUNDIALS_DEPRECATED
#endif

#define SUNDIALS_DEPRECATED_EXPORT SUNDIALS_EXPORT SUNDIALS_DEPRECATED
#define SUNDIALS_DEPRECATED_NO_EXPORT SUNDIALS_NO_EXPORT SUNDIALS_DEPRECATED

#endif /* SUNDIALS_EXPORT_H */
