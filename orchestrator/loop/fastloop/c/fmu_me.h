/* A plant FMU through its FMI 2.0 Model Exchange interface: the few calls the closed loop needs. */
#ifndef BBW_FMU_ME_H
#define BBW_FMU_ME_H

#include "fmi2FunctionTypes.h"
#include "kernel.h"

struct bbw_plant {
    void *library;                          /* dlopen handle */
    fmi2Component component;
    fmi2CallbackFunctions callbacks;
    int n_states, n_indicators;
    int used;                               /* initialized at least once: fmi2Reset before the next run */
    long rhs_evaluations;
    char log[BBW_MESSAGE];                  /* last message the FMU logged */
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2ResetTYPE *reset;
    fmi2SetupExperimentTYPE *setup_experiment;
    fmi2EnterInitializationModeTYPE *enter_initialization;
    fmi2ExitInitializationModeTYPE *exit_initialization;
    fmi2SetRealTYPE *set_real;
    fmi2GetRealTYPE *get_real;
    fmi2SetTimeTYPE *set_time;
    fmi2SetContinuousStatesTYPE *set_states;
    fmi2GetContinuousStatesTYPE *get_states;
    fmi2GetDerivativesTYPE *get_derivatives;
    fmi2GetEventIndicatorsTYPE *get_indicators;
    fmi2EnterEventModeTYPE *enter_event_mode;
    fmi2NewDiscreteStatesTYPE *new_discrete_states;
    fmi2EnterContinuousTimeModeTYPE *enter_continuous;
    fmi2CompletedIntegratorStepTYPE *completed_step;
};

/* Each returns 0 on success, or BBW_FMU_ERROR with the plant's log naming the call. */
int fmu_start(bbw_plant *p, const bbw_problem *problem, double *x);
int fmu_derivatives(bbw_plant *p, double t, const double *x, double *dx);
/* The derivatives at the FMU's current point, without setting time or states: right after fmu_outputs
 * they are what that evaluation computed (the runtime evaluates only when something was set since),
 * so they cost no model evaluation and are not counted as one. */
int fmu_current_derivatives(bbw_plant *p, double *dx);
int fmu_indicators(bbw_plant *p, double t, const double *x, double *z);
/* Continuous-time mode at (t, x) to event mode with the relations updated there. */
int fmu_event(bbw_plant *p, double t, const double *x);
int fmu_continuous(bbw_plant *p);
int fmu_set_inputs(bbw_plant *p, const bbw_problem *problem, const double *u);
int fmu_outputs(bbw_plant *p, const bbw_problem *problem, double *y);

#endif
