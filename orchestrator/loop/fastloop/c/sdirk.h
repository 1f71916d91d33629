/* The SDIRK3 of orchestrator/physics/stiff.py in C, on the FMU's Model Exchange right-hand side. */
#ifndef BBW_SDIRK_H
#define BBW_SDIRK_H

#include <stddef.h>

#include "fmu_me.h"

#define SMALLEST_STEP 1e-9      /* [s]: a step this short that still fails is an integration failure */

typedef struct {
    bbw_plant *plant;
    int n;
    const double *scale;        /* typical magnitude of each state */
    double tol;
    int max_iter;
    int have_jacobian, have_lu;
    double lu_h;                /* step the factorization is for [s] */
    double J[BBW_MAX_STATES * BBW_MAX_STATES];
    double LU[BBW_MAX_STATES * BBW_MAX_STATES];
    size_t pivot[BBW_MAX_STATES];
    long jacobian_evaluations;
    long state_events;
} sdirk;

void sdirk_init(sdirk *s, bbw_plant *plant, const bbw_problem *problem);
/* x(t + h) into x, with the FMU in continuous-time mode and its inputs held; located indicator
 * crossings update the relations on the way. Returns 0, BBW_INTEGRATION_FAILED or BBW_FMU_ERROR. */
int sdirk_advance(sdirk *s, double t, double h, double *x);

#endif
