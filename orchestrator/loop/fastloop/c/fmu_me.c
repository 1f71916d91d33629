/* Loading and driving a plant FMU through FMI 2.0 Model Exchange.
 *
 * The closed loop keeps the FMU in event mode at every sample (the inputs jump there, a time
 * event the importer knows of), so relations such as max(x - x_0, 0) and |omega| are updated
 * before the measurements are read and the new inputs applied; between samples the FMU is in
 * continuous-time mode with its relations frozen, and sdirk.c locates indicator crossings.
 */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_me.h"

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String format, ...)
{
    bbw_plant *p = (bbw_plant *)env;
    (void)instance;
    if (p == NULL || status == fmi2OK) {
        return;
    }
    char text[BBW_MESSAGE];
    va_list args;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    snprintf(p->log, sizeof p->log, "[%.32s] %.400s", category ? category : "", text);
}

static int failed(bbw_plant *p, fmi2Status status, const char *call)
{
    if (status == fmi2OK || status == fmi2Warning) {
        return 0;
    }
    char fmu_log[BBW_MESSAGE];
    memcpy(fmu_log, p->log, sizeof fmu_log);
    snprintf(p->log, sizeof p->log, "%.48s returned status %d: %.420s", call, (int)status,
             fmu_log[0] ? fmu_log : "(the FMU logged nothing)");
    return BBW_FMU_ERROR;
}

/* dlsym into a function pointer; memcpy because ISO C has no object-to-function pointer cast. */
static int bind(void *library, const char *name, void *function_pointer, char *message, size_t size)
{
    void *symbol = dlsym(library, name);
    if (symbol == NULL) {
        snprintf(message, size, "the FMU binary does not export %s", name);
        return 1;
    }
    memcpy(function_pointer, &symbol, sizeof symbol);
    return 0;
}

bbw_plant *bbw_open(const char *library, const char *guid, int n_states, int n_indicators, char *message,
                    size_t message_size)
{
    if (n_states < 1 || n_states > BBW_MAX_STATES || n_indicators < 0 || n_indicators > BBW_MAX_INDICATORS) {
        snprintf(message, message_size, "%d states and %d event indicators: the kernel handles up to %d and %d",
                 n_states, n_indicators, BBW_MAX_STATES, BBW_MAX_INDICATORS);
        return NULL;
    }
    bbw_plant *p = calloc(1, sizeof *p);
    if (p == NULL) {
        snprintf(message, message_size, "out of memory");
        return NULL;
    }
    p->library = dlopen(library, RTLD_NOW | RTLD_LOCAL);
    if (p->library == NULL) {
        snprintf(message, message_size, "cannot load %s: %s", library, dlerror());
        free(p);
        return NULL;
    }
    int missing = bind(p->library, "fmi2Instantiate", &p->instantiate, message, message_size) ||
                  bind(p->library, "fmi2FreeInstance", &p->free_instance, message, message_size) ||
                  bind(p->library, "fmi2Reset", &p->reset, message, message_size) ||
                  bind(p->library, "fmi2SetupExperiment", &p->setup_experiment, message, message_size) ||
                  bind(p->library, "fmi2EnterInitializationMode", &p->enter_initialization, message, message_size) ||
                  bind(p->library, "fmi2ExitInitializationMode", &p->exit_initialization, message, message_size) ||
                  bind(p->library, "fmi2SetReal", &p->set_real, message, message_size) ||
                  bind(p->library, "fmi2GetReal", &p->get_real, message, message_size) ||
                  bind(p->library, "fmi2SetTime", &p->set_time, message, message_size) ||
                  bind(p->library, "fmi2SetContinuousStates", &p->set_states, message, message_size) ||
                  bind(p->library, "fmi2GetContinuousStates", &p->get_states, message, message_size) ||
                  bind(p->library, "fmi2GetDerivatives", &p->get_derivatives, message, message_size) ||
                  bind(p->library, "fmi2GetEventIndicators", &p->get_indicators, message, message_size) ||
                  bind(p->library, "fmi2EnterEventMode", &p->enter_event_mode, message, message_size) ||
                  bind(p->library, "fmi2NewDiscreteStates", &p->new_discrete_states, message, message_size) ||
                  bind(p->library, "fmi2EnterContinuousTimeMode", &p->enter_continuous, message, message_size) ||
                  bind(p->library, "fmi2CompletedIntegratorStep", &p->completed_step, message, message_size);
    if (missing) {
        dlclose(p->library);
        free(p);
        return NULL;
    }
    p->n_states = n_states;
    p->n_indicators = n_indicators;
    p->callbacks.logger = logger;
    p->callbacks.allocateMemory = calloc;
    p->callbacks.freeMemory = free;
    p->callbacks.componentEnvironment = p;
    p->component = p->instantiate("fastloop", fmi2ModelExchange, guid, NULL, &p->callbacks, fmi2False,
                                  fmi2False);
    if (p->component == NULL) {
        snprintf(message, message_size, "fmi2Instantiate failed: %s", p->log[0] ? p->log : "(no message)");
        dlclose(p->library);
        free(p);
        return NULL;
    }
    return p;
}

void bbw_close(bbw_plant *p)
{
    if (p == NULL) {
        return;
    }
    p->free_instance(p->component);
    dlclose(p->library);
    free(p);
}

/* fmi2NewDiscreteStates until the FMU needs no further iteration. */
static int settle_event(bbw_plant *p)
{
    fmi2EventInfo info;
    info.newDiscreteStatesNeeded = fmi2True;
    for (int i = 0; i < 100 && info.newDiscreteStatesNeeded; i++) {
        if (failed(p, p->new_discrete_states(p->component, &info), "fmi2NewDiscreteStates")) {
            return BBW_FMU_ERROR;
        }
    }
    return 0;
}

int fmu_start(bbw_plant *p, const bbw_problem *problem, double *x)
{
    fmi2Component c = p->component;
    double zero[BBW_MAX_OUTPUTS] = {0};
    p->log[0] = '\0';
    if (p->used && failed(p, p->reset(c), "fmi2Reset")) {
        return BBW_FMU_ERROR;
    }
    p->used = 1;
    if (failed(p, p->setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment") ||
        failed(p, p->set_real(c, problem->param_refs, (size_t)problem->n_params, problem->param_values),
               "fmi2SetReal (parameters)") ||
        failed(p, p->set_real(c, problem->input_refs, (size_t)problem->n_inputs, zero), "fmi2SetReal (inputs)") ||
        failed(p, p->enter_initialization(c), "fmi2EnterInitializationMode") ||
        failed(p, p->exit_initialization(c), "fmi2ExitInitializationMode") || settle_event(p) ||
        failed(p, p->get_states(c, x, (size_t)p->n_states), "fmi2GetContinuousStates")) {
        return BBW_FMU_ERROR;
    }
    return 0;
}

int fmu_derivatives(bbw_plant *p, double t, const double *x, double *dx)
{
    p->rhs_evaluations++;
    if (failed(p, p->set_time(p->component, t), "fmi2SetTime") ||
        failed(p, p->set_states(p->component, x, (size_t)p->n_states), "fmi2SetContinuousStates") ||
        failed(p, p->get_derivatives(p->component, dx, (size_t)p->n_states), "fmi2GetDerivatives")) {
        return BBW_FMU_ERROR;
    }
    return 0;
}

int fmu_current_derivatives(bbw_plant *p, double *dx)
{
    return failed(p, p->get_derivatives(p->component, dx, (size_t)p->n_states), "fmi2GetDerivatives");
}

int fmu_indicators(bbw_plant *p, double t, const double *x, double *z)
{
    if (p->n_indicators == 0) {
        return 0;
    }
    if (failed(p, p->set_time(p->component, t), "fmi2SetTime") ||
        failed(p, p->set_states(p->component, x, (size_t)p->n_states), "fmi2SetContinuousStates") ||
        failed(p, p->get_indicators(p->component, z, (size_t)p->n_indicators), "fmi2GetEventIndicators")) {
        return BBW_FMU_ERROR;
    }
    return 0;
}

int fmu_event(bbw_plant *p, double t, const double *x)
{
    fmi2Boolean enter_event_mode = fmi2False, terminate = fmi2False;
    if (failed(p, p->set_time(p->component, t), "fmi2SetTime") ||
        failed(p, p->set_states(p->component, x, (size_t)p->n_states), "fmi2SetContinuousStates") ||
        failed(p, p->completed_step(p->component, fmi2True, &enter_event_mode, &terminate),
               "fmi2CompletedIntegratorStep") ||
        failed(p, p->enter_event_mode(p->component), "fmi2EnterEventMode")) {
        return BBW_FMU_ERROR;
    }
    return settle_event(p);
}

int fmu_continuous(bbw_plant *p)
{
    return failed(p, p->enter_continuous(p->component), "fmi2EnterContinuousTimeMode");
}

int fmu_set_inputs(bbw_plant *p, const bbw_problem *problem, const double *u)
{
    return failed(p, p->set_real(p->component, problem->input_refs, (size_t)problem->n_inputs, u),
                  "fmi2SetReal (inputs)");
}

int fmu_outputs(bbw_plant *p, const bbw_problem *problem, double *y)
{
    return failed(p, p->get_real(p->component, problem->output_refs, (size_t)problem->n_outputs, y),
                  "fmi2GetReal (outputs)");
}
