/* The FMI 2.0 interface (Model Exchange and Co-Simulation) shared by every generated model.
 *
 * In the style of the Modelica Association's Reference-FMUs: one instance struct, a state
 * machine that refuses calls the standard does not allow in the current state, and the model
 * reached only through model.h. Co-Simulation integrates with CVODE (cosim_cvode.c).
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmi2Functions.h"
#include "model.h"
#include "instance.h"

/* ---------------------------------------------------------------- helpers */

void instance_log(Instance *inst, fmi2Status status, const char *category, const char *format, ...)
{
    if (inst == NULL || inst->callbacks == NULL || inst->callbacks->logger == NULL) {
        return;
    }
    if (status == fmi2OK && !inst->logging_on) {
        return;
    }
    char message[1024];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    inst->callbacks->logger(inst->callbacks->componentEnvironment, inst->instance_name, status, category,
                            "%s", message);
}

/* Nonzero (and an error logged) unless the instance is in one of the states of mask. */
static int not_allowed(Instance *inst, const char *function, int mask)
{
    if (inst == NULL) {
        return 1;
    }
    if (inst->state & mask) {
        return 0;
    }
    instance_log(inst, fmi2Error, "logStatusError", "%s must not be called in the current state", function);
    inst->state = STATE_ERROR;
    return 1;
}

#define ALL_STATES (STATE_INSTANTIATED | STATE_INITIALIZATION | STATE_EVENT | STATE_CONTINUOUS | \
                    STATE_STEP_COMPLETE | STATE_TERMINATED | STATE_ERROR)
#define RUNNING (STATE_INITIALIZATION | STATE_EVENT | STATE_CONTINUOUS | STATE_STEP_COMPLETE | \
                 STATE_TERMINATED | STATE_ERROR)

static void *allocate(Instance *inst, size_t count, size_t size)
{
    return inst->callbacks->allocateMemory(count == 0 ? 1 : count, size);
}

static void reset_to_start(Instance *inst)
{
    memset(inst->model.r, 0, model_n_variables * sizeof(double));
    memset(inst->model.relation, 0, (model_n_relations + 1) * sizeof(int));
    memset(inst->model.pre, 0, (model_n_pre + 1) * sizeof(double));
    memset(inst->model.when_pre, 0, (model_n_when_branches + 1) * sizeof(int));
    inst->model.initial = 0;
    inst->model.terminal = 0;
    inst->model.terminate_message = NULL;
    inst->terminated = 0;
    model_set_start_values(&inst->model);
    inst->model.time = 0.0;
    inst->model.event_mode = 1;
    inst->start_time = 0.0;
    inst->tolerance_defined = 0;
    inst->tolerance = 1e-6;
    inst->dirty = 1;
    inst->inputs_changed = 1;
    inst->state = STATE_INSTANTIATED;
}

fmi2Status instance_update(Instance *inst)
{
    if (!inst->dirty) {
        return fmi2OK;
    }
    inst->model.failure = NULL;
    if (inst->state == STATE_INITIALIZATION) {
        model_compute_parameters(&inst->model, 1);
        if (model_initialize(&inst->model) != 0) {
            instance_log(inst, fmi2Error, "logStatusError", "at t = %g: %s", inst->model.time,
                         inst->model.failure ? inst->model.failure : "initialization failed");
            return fmi2Error;
        }
    }
    /* Co-Simulation inputs set between steps jump at the communication point: an event there, so
     * the relations follow them before the outputs are read. */
    int input_event = inst->state == STATE_STEP_COMPLETE && inst->inputs_changed;
    if (input_event) {
        inst->model.event_mode = 1;
    }
    int failed = model_evaluate(&inst->model);
    if (input_event) {
        inst->model.event_mode = 0;
    }
    if (failed) {
        instance_log(inst, fmi2Error, "logStatusError", "at t = %g: %s", inst->model.time,
                     inst->model.failure ? inst->model.failure : "evaluation failed");
        return fmi2Error;
    }
    inst->dirty = 0;
    return fmi2OK;
}

/* ---------------------------------------------------------------- common functions */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    Instance *inst = (Instance *)c;
    (void)nCategories;
    (void)categories;
    if (not_allowed(inst, "fmi2SetDebugLogging", ALL_STATES)) {
        return fmi2Error;
    }
    inst->logging_on = loggingOn;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL || functions->allocateMemory == NULL || functions->freeMemory == NULL) {
        return NULL;
    }
    Instance probe = {0};
    probe.callbacks = functions;
    probe.instance_name = instanceName ? instanceName : "";
    if (fmuGUID == NULL || strcmp(fmuGUID, model_guid) != 0) {
        instance_log(&probe, fmi2Error, "logStatusError", "GUID %s does not match this FMU's %s",
                     fmuGUID ? fmuGUID : "(null)", model_guid);
        return NULL;
    }
    Instance *inst = functions->allocateMemory(1, sizeof(Instance));
    if (inst == NULL) {
        return NULL;
    }
    *inst = probe;
    char *name = allocate(inst, strlen(probe.instance_name) + 1, 1);
    if (name != NULL) {
        strcpy(name, probe.instance_name);
    }
    inst->instance_name = name;
    inst->type = fmuType;
    inst->logging_on = loggingOn;
    inst->model.r = allocate(inst, model_n_variables, sizeof(double));
    inst->model.relation = allocate(inst, model_n_relations + 1, sizeof(int));
    inst->model.work = allocate(inst, model_largest_loop * (model_largest_loop + 3), sizeof(double));
    inst->model.pivot = allocate(inst, model_largest_loop, sizeof(size_t));
    inst->indicators = allocate(inst, model_n_relations, sizeof(double));
    inst->states = allocate(inst, model_n_states, sizeof(double));
    inst->tangent = allocate(inst, model_n_variables, sizeof(double));
    inst->model.pre = allocate(inst, model_n_pre + 1, sizeof(double));
    inst->model.when_pre = allocate(inst, model_n_when_branches + 1, sizeof(int));
    inst->sample_start = allocate(inst, model_n_samples, sizeof(double));
    inst->sample_interval = allocate(inst, model_n_samples, sizeof(double));
    inst->sample_count = allocate(inst, model_n_samples, sizeof(double));
    inst->sample_active = allocate(inst, model_n_samples, sizeof(int));
    if (name == NULL || inst->model.r == NULL || inst->model.relation == NULL || inst->model.work == NULL ||
        inst->model.pivot == NULL || inst->indicators == NULL || inst->states == NULL || inst->tangent == NULL ||
        inst->model.pre == NULL || inst->model.when_pre == NULL ||
        inst->sample_start == NULL || inst->sample_interval == NULL || inst->sample_count == NULL ||
        inst->sample_active == NULL) {
        fmi2FreeInstance(inst);
        return NULL;
    }
    if (fmuType == fmi2CoSimulation && cosim_create(inst) != 0) {
        instance_log(inst, fmi2Error, "logStatusError", "could not create the CVODE integrator");
        fmi2FreeInstance(inst);
        return NULL;
    }
    reset_to_start(inst);
    return inst;
}

void fmi2FreeInstance(fmi2Component c)
{
    Instance *inst = (Instance *)c;
    if (inst == NULL) {
        return;
    }
    void (*release)(void *) = inst->callbacks->freeMemory;
    cosim_free(inst);
    release(inst->model.r);
    release(inst->model.relation);
    release(inst->model.work);
    release(inst->model.pivot);
    release(inst->indicators);
    release(inst->states);
    release(inst->tangent);
    release(inst->model.pre);
    release(inst->model.when_pre);
    release(inst->sample_start);
    release(inst->sample_interval);
    release(inst->sample_count);
    release(inst->sample_active);
    release((void *)inst->instance_name);
    release(inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    Instance *inst = (Instance *)c;
    (void)stopTimeDefined;
    (void)stopTime;
    if (not_allowed(inst, "fmi2SetupExperiment", STATE_INSTANTIATED)) {
        return fmi2Error;
    }
    inst->tolerance_defined = toleranceDefined;
    inst->tolerance = tolerance;
    inst->start_time = startTime;
    inst->model.time = startTime;
    inst->dirty = 1;
    return fmi2OK;
}

/* A transition of the state machine from one of the allowed states; relations are re-evaluated
 * in the new state when event_mode is set. */
static fmi2Status change_mode(fmi2Component c, const char *function, int allowed, int new_state, int event_mode)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, function, allowed)) {
        return fmi2Error;
    }
    inst->state = new_state;
    inst->model.event_mode = event_mode;
    inst->dirty = 1;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    return change_mode(c, "fmi2EnterInitializationMode", STATE_INSTANTIATED, STATE_INITIALIZATION, 1);
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2ExitInitializationMode", STATE_INITIALIZATION)) {
        return fmi2Error;
    }
    inst->dirty = 1;
    if (instance_update(inst) != fmi2OK || samples_schedule(inst) != 0 ||
        (model_n_when_branches > 0 && events_initialize(inst) != 0)) {
        inst->state = STATE_ERROR;
        return fmi2Error;
    }
    if (inst->type == fmi2ModelExchange) {
        inst->state = STATE_EVENT;   /* ticks at the start time fire in fmi2NewDiscreteStates */
        return fmi2OK;
    }
    inst->model.event_mode = 0;
    int fired = 0;
    if (samples_fire_due(inst, &fired) != 0 || cosim_start(inst) != 0) {
        inst->state = STATE_ERROR;
        return fmi2Error;
    }
    inst->state = STATE_STEP_COMPLETE;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2Terminate", STATE_EVENT | STATE_CONTINUOUS | STATE_STEP_COMPLETE)) {
        return fmi2Error;
    }
    if (model_n_when_branches > 0) {   /* terminal() becomes true: the last event */
        int reinitialized = 0;
        inst->model.terminal = 1;
        if (instance_update(inst) != fmi2OK || events_begin(inst) != 0 || events_iterate(inst, &reinitialized) != 0) {
            inst->state = STATE_ERROR;
            return fmi2Error;
        }
    }
    inst->state = STATE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2Reset", ALL_STATES)) {
        return fmi2Error;
    }
    reset_to_start(inst);
    return fmi2OK;
}

/* ---------------------------------------------------------------- get and set */

static int settable(Instance *inst, size_t index)
{
    unsigned char kind = model_variable_kind[index];
    if (kind == KIND_INPUT) {
        return inst->state != STATE_TERMINATED;
    }
    if (kind == KIND_PARAMETER || kind == KIND_EXACT_START) {
        return inst->state == STATE_INSTANTIATED || inst->state == STATE_INITIALIZATION;
    }
    return 0;
}

/* The three FMI value types, all stored as doubles in r[]. */
typedef enum { TYPE_REAL, TYPE_INTEGER, TYPE_BOOLEAN } ValueType;

/* Index in r[] of value reference vr of the type, or model_n_variables when there is none. */
static size_t index_of(ValueType type, fmi2ValueReference vr)
{
    switch (type) {
    case TYPE_REAL:
        return vr < model_n_reals ? vr : model_n_variables;
    case TYPE_INTEGER:
        return vr < model_n_integers ? model_integer_index[vr] : model_n_variables;
    default:
        return vr < model_n_booleans ? model_boolean_index[vr] : model_n_variables;
    }
}

static double read_value(const void *values, size_t i, ValueType type)
{
    switch (type) {
    case TYPE_REAL:
        return ((const fmi2Real *)values)[i];
    case TYPE_INTEGER:
        return (double)((const fmi2Integer *)values)[i];
    default:
        return ((const fmi2Boolean *)values)[i] ? 1.0 : 0.0;
    }
}

static void write_value(void *values, size_t i, ValueType type, double value)
{
    switch (type) {
    case TYPE_REAL:
        ((fmi2Real *)values)[i] = value;
        break;
    case TYPE_INTEGER:
        ((fmi2Integer *)values)[i] = (fmi2Integer)value;
        break;
    default:
        ((fmi2Boolean *)values)[i] = value != 0.0 ? fmi2True : fmi2False;
        break;
    }
}

static fmi2Status get_values(fmi2Component c, const char *function, const fmi2ValueReference vr[], size_t nvr,
                             void *values, ValueType type)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, function, ALL_STATES)) {
        return fmi2Error;
    }
    if (nvr > 0 && (vr == NULL || values == NULL)) {
        instance_log(inst, fmi2Error, "logStatusError", "%s: null array", function);
        return fmi2Error;
    }
    if (inst->state != STATE_INSTANTIATED && instance_update(inst) != fmi2OK) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        size_t index = index_of(type, vr[i]);
        if (index == model_n_variables) {
            instance_log(inst, fmi2Error, "logStatusError", "%s: unknown value reference %u", function, vr[i]);
            return fmi2Error;
        }
        write_value(values, i, type, inst->model.r[index]);
    }
    return fmi2OK;
}

static fmi2Status set_values(fmi2Component c, const char *function, const fmi2ValueReference vr[], size_t nvr,
                             const void *values, ValueType type)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, function, ALL_STATES & ~STATE_ERROR)) {
        return fmi2Error;
    }
    if (nvr > 0 && (vr == NULL || values == NULL)) {
        instance_log(inst, fmi2Error, "logStatusError", "%s: null array", function);
        return fmi2Error;
    }
    for (size_t i = 0; i < nvr; i++) {
        size_t index = index_of(type, vr[i]);
        if (index == model_n_variables) {
            instance_log(inst, fmi2Error, "logStatusError", "%s: unknown value reference %u", function, vr[i]);
            return fmi2Error;
        }
        if (!settable(inst, index)) {
            instance_log(inst, fmi2Error, "logStatusError", "%s: %s cannot be set in the current state", function,
                         model_variable_name[index]);
            return fmi2Error;
        }
        double value = read_value(values, i, type);
        if (inst->model.r[index] != value) {
            inst->model.r[index] = value;
            inst->dirty = 1;
            if (model_variable_kind[index] == KIND_INPUT) {
                inst->inputs_changed = 1;
            }
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    return get_values(c, "fmi2GetReal", vr, nvr, value, TYPE_REAL);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    return get_values(c, "fmi2GetInteger", vr, nvr, value, TYPE_INTEGER);
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    return get_values(c, "fmi2GetBoolean", vr, nvr, value, TYPE_BOOLEAN);
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    return set_values(c, "fmi2SetReal", vr, nvr, value, TYPE_REAL);
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    return set_values(c, "fmi2SetInteger", vr, nvr, value, TYPE_INTEGER);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    return set_values(c, "fmi2SetBoolean", vr, nvr, value, TYPE_BOOLEAN);
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    Instance *inst = (Instance *)c;
    (void)vr;
    (void)value;
    if (nvr == 0) {
        return fmi2OK;
    }
    instance_log(inst, fmi2Error, "logStatusError", "fmi2GetString: this FMU has no String variables");
    return fmi2Error;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    Instance *inst = (Instance *)c;
    (void)vr;
    (void)value;
    if (nvr == 0) {
        return fmi2OK;
    }
    instance_log(inst, fmi2Error, "logStatusError", "fmi2SetString: this FMU has no String variables");
    return fmi2Error;
}

/* ---------------------------------------------------------------- unsupported optional features */

static fmi2Status unsupported(fmi2Component c, const char *function)
{
    instance_log((Instance *)c, fmi2Error, "logStatusError", "%s is not supported by this FMU", function);
    return fmi2Error;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown[], size_t nUnknown,
                                        const fmi2ValueReference vKnown[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2GetDirectionalDerivative", RUNNING & ~STATE_ERROR)) {
        return fmi2Error;
    }
    if ((nKnown > 0 && (vKnown == NULL || dvKnown == NULL)) ||
        (nUnknown > 0 && (vUnknown == NULL || dvUnknown == NULL))) {
        instance_log(inst, fmi2Error, "logStatusError", "fmi2GetDirectionalDerivative: null array");
        return fmi2Error;
    }
    if (instance_update(inst) != fmi2OK) {
        return fmi2Error;
    }
    double *d = inst->tangent;
    memset(d, 0, model_n_variables * sizeof(double));
    for (size_t i = 0; i < nKnown; i++) {
        size_t index = index_of(TYPE_REAL, vKnown[i]);
        int known = index < model_n_variables && model_variable_kind[index] == KIND_INPUT;
        for (size_t k = 0; k < model_n_states && !known; k++) {
            known = model_state_index[k] == index;
        }
        if (!known) {
            instance_log(inst, fmi2Error, "logStatusError",
                         "fmi2GetDirectionalDerivative: value reference %u is not a state or an input", vKnown[i]);
            return fmi2Error;
        }
        d[index] = dvKnown[i];
    }
    if (model_directional(&inst->model, d) != 0) {
        instance_log(inst, fmi2Error, "logStatusError", "fmi2GetDirectionalDerivative: singular algebraic loop");
        return fmi2Error;
    }
    for (size_t j = 0; j < nUnknown; j++) {
        size_t index = index_of(TYPE_REAL, vUnknown[j]);
        if (index == model_n_variables) {
            instance_log(inst, fmi2Error, "logStatusError", "fmi2GetDirectionalDerivative: unknown value reference %u",
                         vUnknown[j]);
            return fmi2Error;
        }
        dvUnknown[j] = d[index];
    }
    return fmi2OK;
}

/* ---------------------------------------------------------------- Model Exchange */

fmi2Status fmi2EnterEventMode(fmi2Component c)
{
    Instance *inst = (Instance *)c;
    if (model_n_when_branches > 0 && inst != NULL && inst->state == STATE_CONTINUOUS && events_begin(inst) != 0) {
        inst->state = STATE_ERROR;
        return fmi2Error;
    }
    return change_mode(c, "fmi2EnterEventMode", STATE_EVENT | STATE_CONTINUOUS, STATE_EVENT, 1);
}

/* Whether terminate() was called in the evaluation at the current (accepted) point. Only after an
 * evaluation asked for it (models without terminate() never do) the model is evaluated again here, so
 * that a request made at an integrator's trial point does not count; logs the message. */
static int terminate_requested(Instance *inst)
{
    if (inst->model.terminate_message == NULL) {
        return 0;
    }
    inst->model.terminate_message = NULL;
    inst->dirty = 1;
    if (instance_update(inst) != fmi2OK || inst->model.terminate_message == NULL) {
        return 0;
    }
    instance_log(inst, fmi2OK, "logEvents", "%s (t = %.17g s)", inst->model.terminate_message, inst->model.time);
    return 1;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2NewDiscreteStates", STATE_EVENT)) {
        return fmi2Error;
    }
    int fired = 0;
    if (samples_fire_due(inst, &fired) != 0) {
        return fmi2Error;
    }
    inst->dirty = 1;
    if (instance_update(inst) != fmi2OK) {
        return fmi2Error;
    }
    /* One evaluation in event mode gives relations and unknowns that agree, and the sampled
     * updates read only pre() values; when-equations on events iterate, one step per call. */
    int when_fired = 0, reinitialized = 0;
    if (model_n_when_branches > 0 && events_step(inst, &when_fired, &reinitialized) != 0) {
        return fmi2Error;
    }
    info->newDiscreteStatesNeeded = when_fired ? fmi2True : fmi2False;
    info->terminateSimulation = terminate_requested(inst) ? fmi2True : fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = reinitialized ? fmi2True : fmi2False;
    info->nextEventTimeDefined = model_n_samples > 0 ? fmi2True : fmi2False;
    info->nextEventTime = model_n_samples > 0 ? samples_next_time(inst) : 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c)
{
    return change_mode(c, "fmi2EnterContinuousTimeMode", STATE_EVENT, STATE_CONTINUOUS, 0);
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    Instance *inst = (Instance *)c;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (not_allowed(inst, "fmi2CompletedIntegratorStep", STATE_CONTINUOUS)) {
        return fmi2Error;
    }
    *enterEventMode = fmi2False;
    *terminateSimulation = terminate_requested(inst) ? fmi2True : fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2SetTime", STATE_EVENT | STATE_CONTINUOUS)) {
        return fmi2Error;
    }
    inst->model.time = time;
    inst->dirty = 1;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2SetContinuousStates", STATE_CONTINUOUS | STATE_EVENT)) {
        return fmi2Error;
    }
    if (nx != model_n_states) {
        instance_log(inst, fmi2Error, "logStatusError", "fmi2SetContinuousStates: nx = %zu, expected %zu", nx,
                     model_n_states);
        return fmi2Error;
    }
    for (size_t i = 0; i < nx; i++) {
        inst->model.r[model_state_index[i]] = x[i];
    }
    inst->dirty = 1;
    return fmi2OK;
}

/* out[i] = r[index[i]] for the n states (or their derivatives); an error unless n is the state count. */
static fmi2Status copy_states(Instance *inst, const char *function, const size_t *index, double *out, size_t n)
{
    if (n != model_n_states) {
        instance_log(inst, fmi2Error, "logStatusError", "%s: nx = %zu, expected %zu", function, n, model_n_states);
        return fmi2Error;
    }
    for (size_t i = 0; i < n; i++) {
        out[i] = inst->model.r[index[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2GetDerivatives", RUNNING)) {
        return fmi2Error;
    }
    if (instance_update(inst) != fmi2OK) {
        return fmi2Error;
    }
    return copy_states(inst, "fmi2GetDerivatives", model_derivative_index, derivatives, nx);
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2GetEventIndicators", RUNNING)) {
        return fmi2Error;
    }
    if (ni != model_n_relations || instance_update(inst) != fmi2OK) {
        return fmi2Error;
    }
    model_event_indicators(&inst->model, eventIndicators);
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2GetContinuousStates", RUNNING)) {
        return fmi2Error;
    }
    return copy_states(inst, "fmi2GetContinuousStates", model_state_index, x, nx);
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx)
{
    Instance *inst = (Instance *)c;
    if (not_allowed(inst, "fmi2GetNominalsOfContinuousStates", ALL_STATES)) {
        return fmi2Error;
    }
    if (nx != model_n_states) {
        return fmi2Error;
    }
    for (size_t i = 0; i < nx; i++) {
        x_nominal[i] = model_state_nominal[i];
    }
    return fmi2OK;
}

/* ---------------------------------------------------------------- Co-Simulation */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives (canInterpolateInputs is false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder is 0)");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    Instance *inst = (Instance *)c;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (not_allowed(inst, "fmi2DoStep", STATE_STEP_COMPLETE)) {
        return fmi2Error;
    }
    if (communicationStepSize <= 0.0) {
        instance_log(inst, fmi2Error, "logStatusError", "fmi2DoStep: step size %g must be positive",
                     communicationStepSize);
        return fmi2Error;
    }
    if (cosim_step(inst, currentCommunicationPoint, communicationStepSize) != 0) {
        inst->state = STATE_ERROR;
        return fmi2Error;
    }
    if (terminate_requested(inst)) {
        inst->terminated = 1;
        return fmi2Discard;
    }
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return unsupported(c, "fmi2CancelStep (fmi2DoStep never returns fmi2Pending)");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetStatus");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    Instance *inst = (Instance *)c;
    if (s == fmi2LastSuccessfulTime && inst != NULL) {
        *value = inst->model.time;
        return fmi2OK;
    }
    return unsupported(c, "fmi2GetRealStatus for this status kind");
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetIntegerStatus");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    Instance *inst = (Instance *)c;
    if (s == fmi2Terminated) {
        *value = inst != NULL && inst->terminated ? fmi2True : fmi2False;
        return fmi2OK;
    }
    return unsupported(c, "fmi2GetBooleanStatus for this status kind");
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetStringStatus");
}
