/* The SDIRK3 of orchestrator/physics/stiff.py in C, on the FMU's Model Exchange right-hand side. */
#ifndef BBW_SDIRK_H
#define BBW_SDIRK_H

#include <stddef.h>

#include "fmu_me.h"

typedef struct {
    bbw_plant *plant;
    int n;
    const double *scale;        /* typical magnitude of each state */
    double tol;
    int max_iter;
    int max_splits;             /* halvings of a failing step before the integration fails */
    int predictor;              /* enum bbw_predictor */
    int refresh_iterations;     /* bbw_problem.refresh_iterations */
    int retry_iterations;       /* bbw_problem.retry_iterations */
    int slowest;                /* Newton iterations of the slowest stage of the last step */
    double failed_step;         /* [s]: the step that failed after max_splits halvings */
    int have_jacobian, have_lu;
    double lu_h;                /* step the factorization is for [s] */
    double J[BBW_MAX_STATES * BBW_MAX_STATES];
    double LU[BBW_MAX_STATES * BBW_MAX_STATES];
    size_t pivot[BBW_MAX_STATES];
    double stages[3][BBW_MAX_STATES];   /* the last converged full step's stages */
    double stages_h;                    /* that step [s]; 0: none yet this run */
    double start_rhs[BBW_MAX_STATES];   /* f at the sample's start (t_start, its state), when have_start */
    double start_t;
    int have_start;
    long jacobian_evaluations;
    long state_events;
} sdirk;

void sdirk_init(sdirk *s, bbw_plant *plant, const bbw_problem *problem);
/* x(t + h) into x, with the FMU in continuous-time mode and its inputs held; located indicator
 * crossings update the relations on the way. Returns 0, BBW_FMU_ERROR or BBW_INTEGRATION_FAILED
 * (with failed_step set) when a step still fails after max_splits halvings. */
int sdirk_advance(sdirk *s, double t, double h, double *x);
/* Before sdirk_advance from t: f(t, x) at its x, which the FMU computed already (fmu_current_derivatives
 * after the sample's outputs); the step then need not evaluate it again. */
int sdirk_start(sdirk *s, double t);

#endif
