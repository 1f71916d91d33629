/* Dense LU factorization with partial pivoting of row-major n x n matrices. */
#ifndef BBW_DENSE_LU_H
#define BBW_DENSE_LU_H

#include <stddef.h>

/* Factor a in place (unit lower and upper triangle), the row swaps in pivot; 0 if regular,
 * 1 at an exactly zero pivot (a is then only partly factored). */
int dense_lu_factor(double *a, size_t n, size_t *pivot);
/* Solve with the factors of dense_lu_factor; b is overwritten with the solution. */
void dense_lu_solve(const double *lu, size_t n, const size_t *pivot, double *b);

#endif
