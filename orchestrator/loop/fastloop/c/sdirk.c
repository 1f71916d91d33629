/* Alexander's three-stage, third-order, stiffly accurate L-stable SDIRK with a cached Jacobian,
 * step for step the algorithm of orchestrator/physics/stiff.py (same tableau, simplified Newton with the
 * same convergence test, Jacobian refreshed only when Newton fails, a failing step halved at most
 * problem->max_splits times: stiff.MAX_SPLITS, as the Newton limits are stiff.TOLERANCE and
 * stiff.MAX_ITERATIONS). Where Newton starts is the problem's choice (bbw_predictor; stiff.py's start,
 * f at the step's start, is taken from the sample's own evaluation when the loop passed it with
 * sdirk_start), as are a Jacobian refresh after slow steps and one longer try before a halving
 * (refresh_iterations, retry_iterations; 0: stiff.py's). Newton's answer is the same to its
 * tolerance from any start.
 *
 * The FMU's relations are frozen in continuous-time mode, whereas the reference model evaluates
 * max() and |.| afresh at every stage; so when an event indicator changes sign over a step, the
 * step is redone in two parts split at the secant estimate of the crossing, with the relations
 * updated in between (one event per step: the next sample updates them anyway).
 */
#include <math.h>
#include <string.h>

#include "dense_lu.h"
#include "sdirk.h"

#define GAMMA 0.43586652150845899942
#define B1 (-3.0 * GAMMA * GAMMA / 2.0 + 4.0 * GAMMA - 0.25)
#define B2 (3.0 * GAMMA * GAMMA / 2.0 - 5.0 * GAMMA + 1.25)
#define A21 ((1.0 - GAMMA) / 2.0)
#define C2 ((1.0 + GAMMA) / 2.0)

enum { CONVERGED = 0, DIVERGED = -1 };

void sdirk_init(sdirk *s, bbw_plant *plant, const bbw_problem *problem)
{
    memset(s, 0, sizeof *s);
    s->plant = plant;
    s->n = problem->n_states;
    s->scale = problem->state_scale;
    s->tol = problem->newton_tol;
    s->max_iter = problem->newton_max_iter;
    s->max_splits = problem->max_splits;
    s->predictor = problem->stage_predictor;
    s->refresh_iterations = problem->refresh_iterations;
    s->retry_iterations = problem->retry_iterations;
}

static int jacobian(sdirk *s, double t, const double *x)
{
    int n = s->n;
    double f0[BBW_MAX_STATES], f1[BBW_MAX_STATES], xp[BBW_MAX_STATES];
    s->jacobian_evaluations++;
    if (fmu_derivatives(s->plant, t, x, f0)) {
        return BBW_FMU_ERROR;
    }
    memcpy(xp, x, sizeof(double) * (size_t)n);
    for (int j = 0; j < n; j++) {
        double dx = 1e-7 * fmax(fabs(x[j]), s->scale[j]);
        xp[j] = x[j] + dx;
        if (fmu_derivatives(s->plant, t, xp, f1)) {
            return BBW_FMU_ERROR;
        }
        for (int i = 0; i < n; i++) {
            s->J[i * n + j] = (f1[i] - f0[i]) / dx;
        }
        xp[j] = x[j];
    }
    s->have_jacobian = 1;
    s->have_lu = 0;
    return 0;
}

/* LU with partial pivoting of I - h gamma J (stiff.py inverts it; the solve is the same); 0 if regular. */
static int factor(sdirk *s, double h)
{
    int n = s->n;
    double *a = s->LU;
    for (int i = 0; i < n * n; i++) {
        a[i] = -h * GAMMA * s->J[i];
    }
    for (int i = 0; i < n; i++) {
        a[i * n + i] += 1.0;
    }
    s->have_lu = dense_lu_factor(a, (size_t)n, s->pivot) == 0;
    s->lu_h = h;
    return !s->have_lu;
}

/* Simplified Newton for k = f(t, base + h gamma k), starting from k. */
static int stage(sdirk *s, double t, const double *base, double h, double *k)
{
    int n = s->n;
    double hg = h * GAMMA, arg[BBW_MAX_STATES], fk[BBW_MAX_STATES];
    for (int it = 0; it < s->max_iter; it++) {
        for (int i = 0; i < n; i++) {
            arg[i] = base[i] + hg * k[i];
        }
        if (fmu_derivatives(s->plant, t, arg, fk)) {
            return BBW_FMU_ERROR;
        }
        double size = 0.0;
        for (int i = 0; i < n; i++) {
            fk[i] = k[i] - fk[i];
        }
        dense_lu_solve(s->LU, (size_t)n, s->pivot, fk);
        for (int i = 0; i < n; i++) {
            k[i] -= fk[i];
            double e = fabs(fk[i]) * h / s->scale[i];
            if (!(e <= size)) {         /* the largest, and NaN sticks (as numpy's max) */
                size = e;
            }
        }
        if (!(size < 1e30)) {           /* NaN or overflow */
            return DIVERGED;
        }
        if (size < s->tol) {
            s->slowest = it + 1 > s->slowest ? it + 1 : s->slowest;
            return CONVERGED;
        }
    }
    return DIVERGED;
}

/* One SDIRK step with the current factorization; CONVERGED with x1 set, DIVERGED or an FMU error. */
static int attempt(sdirk *s, double t, const double *x, double h, double *x1)
{
    int n = s->n, r;
    int last_step = s->predictor == BBW_LAST_STEP && s->stages_h == h;
    double k[3][BBW_MAX_STATES], base[BBW_MAX_STATES];
    if (last_step) {
        memcpy(k[0], s->stages[0], sizeof k[0]);
    } else if (s->have_start && t == s->start_t) {      /* x is the sample's start: a step from it, or its first half */
        memcpy(k[0], s->start_rhs, sizeof k[0]);
    } else if (fmu_derivatives(s->plant, t, x, k[0])) {
        return BBW_FMU_ERROR;
    }
    memcpy(base, x, sizeof(double) * (size_t)n);
    static const double c[3] = {GAMMA, C2, 1.0};
    for (int j = 0; j < 3; j++) {
        for (int i = 0; i < n && j > 0; i++) {
            base[i] = j == 1 ? x[i] + h * A21 * k[0][i] : x[i] + h * B1 * k[0][i] + h * B2 * k[1][i];
            k[j][i] = last_step ? s->stages[j][i] + k[j - 1][i] - s->stages[j - 1][i] : k[j - 1][i];
        }
        if ((r = stage(s, t + c[j] * h, base, h, k[j])) != CONVERGED) {
            return r;
        }
    }
    for (int i = 0; i < n; i++) {
        x1[i] = base[i] + h * GAMMA * k[2][i];
    }
    memcpy(s->stages, k, sizeof k);
    s->stages_h = h;
    return CONVERGED;
}

/* stiff.Sdirk3.step: cached Jacobian, then a fresh one (then, with retry_iterations, the fresh one
 * with more iterations), then two half steps, ``splits`` halvings
 * deep so far; a step that still fails max_splits halvings deep is an integration failure. */
static int step(sdirk *s, double t, const double *x, double h, int splits, double *x1)
{
    if (s->refresh_iterations > 0 && s->slowest >= s->refresh_iterations) {
        s->have_jacobian = 0;
    }
    s->slowest = 0;
    for (int fresh = 0; fresh < 2; fresh++) {
        if (!s->have_jacobian || fresh) {
            if (jacobian(s, t, x)) {
                return BBW_FMU_ERROR;
            }
        }
        /* A singular iteration matrix fails the step as a diverged Newton would. */
        int singular = (!s->have_lu || h != s->lu_h) && factor(s, h);
        int r = singular ? DIVERGED : attempt(s, t, x, h, x1);
        if (r == CONVERGED) {
            return 0;
        }
        if (r == BBW_FMU_ERROR) {
            return r;
        }
    }
    if (s->retry_iterations > s->max_iter) {     /* Newton slow, not diverging: let it run longer */
        int limit = s->max_iter;
        s->max_iter = s->retry_iterations;
        int r = attempt(s, t, x, h, x1);
        s->max_iter = limit;
        if (r != DIVERGED) {
            return r == CONVERGED ? 0 : r;
        }
    }
    if (splits >= s->max_splits) {
        s->failed_step = h;
        return BBW_INTEGRATION_FAILED;
    }
    double mid[BBW_MAX_STATES];
    int r = step(s, t, x, h / 2, splits + 1, mid);
    return r ? r : step(s, t + h / 2, mid, h / 2, splits + 1, x1);
}

static int advance(sdirk *s, double t, double h, double *x)
{
    int n = s->n, m = s->plant->n_indicators, r;
    double z0[BBW_MAX_INDICATORS], z1[BBW_MAX_INDICATORS], x1[BBW_MAX_STATES];
    if ((r = fmu_indicators(s->plant, t, x, z0)) || (r = step(s, t, x, h, 0, x1)) ||
        (r = fmu_indicators(s->plant, t + h, x1, z1))) {
        return r;
    }
    double theta = 1.0;
    for (int i = 0; i < m; i++) {
        if ((z0[i] > 0.0) != (z1[i] > 0.0)) {
            theta = fmin(theta, z0[i] / (z0[i] - z1[i]));
        }
    }
    if (!(theta > 0.0 && theta < 1.0)) {
        memcpy(x, x1, sizeof(double) * (size_t)n);
        return 0;
    }
    s->state_events++;
    double t_event = t + theta * h;
    /* The two parts of a step split at an event are steps of their own: each may be halved
     * max_splits times. */
    if ((r = step(s, t, x, theta * h, 0, x1)) || (r = fmu_event(s->plant, t_event, x1)) ||
        (r = fmu_continuous(s->plant))) {
        return r;
    }
    r = step(s, t_event, x1, (1.0 - theta) * h, 0, x);
    return r;
}

int sdirk_start(sdirk *s, double t)
{
    s->start_t = t;
    s->have_start = fmu_current_derivatives(s->plant, s->start_rhs) == 0;
    return s->have_start ? 0 : BBW_FMU_ERROR;
}

int sdirk_advance(sdirk *s, double t, double h, double *x)
{
    int r = advance(s, t, h, x);
    s->have_start = 0;
    return r;
}
