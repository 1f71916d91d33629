/* Dense LU factorization with partial pivoting of row-major n x n matrices, used by the generated
 * FMUs' algebraic-loop Newton (loop_solver.c) and offered to code outside the FMU through
 * modelica_compiler.RUNTIME_DIR (a project's own integrator, say). Static inline, so each user compiles it into its own
 * translation unit, as when each had its own copy; factor returns 0 if regular, 1 at an exactly
 * zero pivot (a is then only partly factored). */
#ifndef BBW_DENSE_LU_H
#define BBW_DENSE_LU_H

#include <math.h>
#include <stddef.h>

/* LU factorization with partial pivoting of the n x n row-major a, in place; 0 if regular. */
static inline int dense_lu_factor(double *a, size_t n, size_t *pivot)
{
    for (size_t k = 0; k < n; k++) {
        size_t p = k;
        for (size_t i = k + 1; i < n; i++) {
            if (fabs(a[i * n + k]) > fabs(a[p * n + k])) {
                p = i;
            }
        }
        pivot[k] = p;
        if (a[p * n + k] == 0.0) {
            return 1;
        }
        if (p != k) {
            for (size_t j = 0; j < n; j++) {
                double t = a[k * n + j];
                a[k * n + j] = a[p * n + j];
                a[p * n + j] = t;
            }
        }
        for (size_t i = k + 1; i < n; i++) {
            double f = a[i * n + k] / a[k * n + k];
            a[i * n + k] = f;
            for (size_t j = k + 1; j < n; j++) {
                a[i * n + j] -= f * a[k * n + j];
            }
        }
    }
    return 0;
}

/* Solve with the factors of dense_lu_factor; b is overwritten with the solution. */
static inline void dense_lu_solve(const double *lu, size_t n, const size_t *pivot, double *b)
{
    for (size_t k = 0; k < n; k++) {
        if (pivot[k] != k) {
            double t = b[k];
            b[k] = b[pivot[k]];
            b[pivot[k]] = t;
        }
        for (size_t i = k + 1; i < n; i++) {
            b[i] -= lu[i * n + k] * b[k];
        }
    }
    for (size_t k = n; k-- > 0;) {
        for (size_t j = k + 1; j < n; j++) {
            b[k] -= lu[k * n + j] * b[j];
        }
        b[k] /= lu[k * n + k];
    }
}

#endif
