/* The FMU instance shared by the FMI functions (fmi2_runtime.c) and the CVODE driver (cosim_cvode.c). */
#ifndef BBW_INSTANCE_H
#define BBW_INSTANCE_H

#include "fmi2Functions.h"
#include "model.h"

/* States of the FMI 2.0 state machine, as bits so that a call can name the states it is allowed in. */
enum InstanceState {
    STATE_INSTANTIATED = 1 << 0,
    STATE_INITIALIZATION = 1 << 1,
    STATE_EVENT = 1 << 2,          /* Model Exchange */
    STATE_CONTINUOUS = 1 << 3,     /* Model Exchange */
    STATE_STEP_COMPLETE = 1 << 4,  /* Co-Simulation */
    STATE_TERMINATED = 1 << 5,
    STATE_ERROR = 1 << 6
};

typedef struct CosimSolver CosimSolver;

typedef struct {
    ModelData model;
    fmi2Type type;
    fmi2String instance_name;
    const fmi2CallbackFunctions *callbacks;
    int logging_on;
    int state;               /* enum InstanceState */
    int dirty;               /* unknowns must be recomputed before they are read */
    int inputs_changed;      /* Co-Simulation: restart the integrator at the next step */
    int tolerance_defined;
    double tolerance;        /* relative tolerance of the Co-Simulation integrator */
    double start_time;       /* [s] */
    double *indicators;      /* model_n_relations event indicators */
    double *states;          /* model_n_states scratch values */
    double *tangent;         /* model_n_variables: directional derivatives, one per variable */
    double *sample_start;    /* model_n_samples clocks: start time [s] */
    double *sample_interval; /* interval [s] */
    double *sample_count;    /* index k of each clock's next tick start + k*interval */
    int *sample_active;      /* scratch: the clocks ticking at the current event */
    CosimSolver *solver;     /* Co-Simulation only */
    int terminated;          /* Co-Simulation: terminate() ended the simulation (fmi2Terminated) */
} Instance;

/* mingw-w64's C99 stdio (on with -std=c99) formats as glibc does (%zu); GCC's plain "printf" check
 * there would be msvcrt's. */
#if defined(__MINGW32__)
#include <stdio.h>
#define INSTANCE_LOG_FORMAT __MINGW_PRINTF_FORMAT
#else
#define INSTANCE_LOG_FORMAT printf
#endif
void instance_log(Instance *inst, fmi2Status status, const char *category, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(INSTANCE_LOG_FORMAT, 4, 5)))
#endif
    ;
fmi2Status instance_update(Instance *inst);

/* Sample clocks (samples.c): schedule from the start time, next tick, and the ticks due now. */
int samples_schedule(Instance *inst);
double samples_next_time(const Instance *inst);
int samples_fire_due(Instance *inst, int *fired);

/* When-equations on events (events.c): left limits into pre() and relations at the event; one
 * step of firing branches; steps to a fixed point; the initial event (initial() true). */
int events_begin(Instance *inst);
int events_step(Instance *inst, int *fired, int *reinitialized);
int events_iterate(Instance *inst, int *reinitialized);
int events_initialize(Instance *inst);

/* Co-Simulation integrator: created once per instance, restarted at each initialization. */
int cosim_create(Instance *inst);
int cosim_start(Instance *inst);
int cosim_step(Instance *inst, double t, double h);
void cosim_free(Instance *inst);

#endif
