/* Newton's method with a dense LU factorization for the algebraic loops of generated models.
 *
 * The start guess is the value the unknowns had at the last evaluation, so along a trajectory
 * Newton usually converges in one or two iterations; a linear loop is solved in one. A step that
 * increases the residual norm is halved up to MAX_HALVINGS times.
 */
#include <math.h>
#include "dense_lu.h"
#include "model.h"

#define MAX_ITERATIONS 50
#define MAX_HALVINGS 10
#define RELATIVE_TOLERANCE 1e-12

static double norm(const double *v, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++) {
        s += v[i] * v[i];
    }
    return sqrt(s);
}

int model_solve_loop(ModelData *m, size_t n, const size_t *index, const double *nominal,
                     LoopFunction residual, LoopFunction jacobian, int linear)
{
    double *jac = m->work;
    double *f = jac + n * n;
    double *step = f + n;
    double *x = step + n;
    residual(m, f);
    double f_norm = norm(f, n);
    for (int iteration = 0; iteration < MAX_ITERATIONS; iteration++) {
        if (!isfinite(f_norm)) {
            return 1;
        }
        jacobian(m, jac);
        if (dense_lu_factor(jac, n, m->pivot) != 0) {
            return 1;
        }
        for (size_t i = 0; i < n; i++) {
            step[i] = -f[i];
            x[i] = m->r[index[i]];
        }
        dense_lu_solve(jac, n, m->pivot, step);
        int converged = 1;
        for (size_t i = 0; i < n; i++) {
            if (fabs(step[i]) > RELATIVE_TOLERANCE * (fabs(x[i]) + nominal[i])) {
                converged = 0;
            }
        }
        double scale = 1.0;
        for (int halving = 0; halving <= MAX_HALVINGS; halving++) {
            for (size_t i = 0; i < n; i++) {
                m->r[index[i]] = x[i] + scale * step[i];
            }
            residual(m, f);
            double trial = norm(f, n);
            if (linear || (isfinite(trial) && trial <= f_norm) || halving == MAX_HALVINGS) {
                f_norm = trial;
                break;
            }
            scale *= 0.5;
        }
        if (converged || linear || f_norm == 0.0) {
            return 0;
        }
    }
    return 1;
}
