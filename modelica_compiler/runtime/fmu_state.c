/* FMU state: fmi2GetFMUstate, SetFMUstate, FreeFMUstate, SerializedFMUstateSize, SerializeFMUstate,
 * DeSerializeFMUstate.
 *
 * A state is one byte buffer: a header (a magic number, the buffer's size and the model's sizes,
 * so that a buffer of another model or of a corrupted file is refused), then every value that
 * makes the instance what it is: the variables r[], the frozen relations, pre(), the when
 * conditions, the sample clocks, time, the state machine's state and flags. The serialized form is
 * the same buffer. In Co-Simulation CVODE is restarted from the restored states (its step-size
 * history is not part of the state; the restored run continues with the tolerance it had).
 */
#include <string.h>

#include "instance.h"

#define STATE_MAGIC 0x42425746u /* "BBWF" */

typedef struct {
    unsigned int magic;
    size_t size;
    size_t n_variables, n_relations, n_pre, n_when_branches, n_samples;
} StateHeader;

typedef struct {
    double time;
    double start_time;
    double tolerance;
    int state, dirty, inputs_changed, tolerance_defined, event_mode, initial, terminal;
} StateScalars;

static size_t state_size(void)
{
    return sizeof(StateHeader) + sizeof(StateScalars) +
           (model_n_variables + model_n_pre + model_n_samples) * sizeof(double) +
           (model_n_relations + model_n_when_branches) * sizeof(int);
}

/* Copy n bytes between the buffer (at *offset) and the instance, in the direction given. */
static void transfer(unsigned char *buffer, size_t *offset, void *data, size_t n, int to_buffer)
{
    if (n == 0) {
        return;
    }
    if (to_buffer) {
        memcpy(buffer + *offset, data, n);
    } else {
        memcpy(data, buffer + *offset, n);
    }
    *offset += n;
}

static void transfer_all(Instance *inst, unsigned char *buffer, int to_buffer)
{
    ModelData *m = &inst->model;
    StateScalars scalars = {m->time, inst->start_time, inst->tolerance, inst->state, inst->dirty,
                            inst->inputs_changed, inst->tolerance_defined, m->event_mode, m->initial, m->terminal};
    size_t offset = sizeof(StateHeader);
    transfer(buffer, &offset, &scalars, sizeof scalars, to_buffer);
    transfer(buffer, &offset, m->r, model_n_variables * sizeof(double), to_buffer);
    transfer(buffer, &offset, m->pre, model_n_pre * sizeof(double), to_buffer);
    transfer(buffer, &offset, inst->sample_count, model_n_samples * sizeof(double), to_buffer);
    transfer(buffer, &offset, m->relation, model_n_relations * sizeof(int), to_buffer);
    transfer(buffer, &offset, m->when_pre, model_n_when_branches * sizeof(int), to_buffer);
    if (!to_buffer) {
        m->time = scalars.time;
        inst->start_time = scalars.start_time;
        inst->tolerance = scalars.tolerance;
        inst->state = scalars.state;
        inst->dirty = scalars.dirty;
        inst->inputs_changed = scalars.inputs_changed;
        inst->tolerance_defined = scalars.tolerance_defined;
        m->event_mode = scalars.event_mode;
        m->initial = scalars.initial;
        m->terminal = scalars.terminal;
    }
}

static StateHeader header(void)
{
    StateHeader h = {STATE_MAGIC, state_size(), model_n_variables, model_n_relations, model_n_pre,
                     model_n_when_branches, model_n_samples};
    return h;
}

static int header_matches(const unsigned char *buffer, size_t size)
{
    StateHeader expected = header(), found;
    if (size != expected.size) {
        return 0;
    }
    memcpy(&found, buffer, sizeof found);
    return found.magic == expected.magic && found.size == expected.size && found.n_variables == expected.n_variables &&
           found.n_relations == expected.n_relations && found.n_pre == expected.n_pre &&
           found.n_when_branches == expected.n_when_branches && found.n_samples == expected.n_samples;
}

static int usable(Instance *inst, const char *function)
{
    if (inst == NULL) {
        return 0;
    }
    if (inst->state & (STATE_ERROR)) {
        instance_log(inst, fmi2Error, "logStatusError", "%s must not be called after an error", function);
        return 0;
    }
    return 1;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s)
{
    Instance *inst = (Instance *)c;
    if (!usable(inst, "fmi2GetFMUstate") || s == NULL) {
        return fmi2Error;
    }
    unsigned char *buffer = *s != NULL ? (unsigned char *)*s : inst->callbacks->allocateMemory(state_size(), 1);
    if (buffer == NULL) {
        instance_log(inst, fmi2Error, "logStatusError", "fmi2GetFMUstate: out of memory");
        return fmi2Error;
    }
    StateHeader h = header();
    memcpy(buffer, &h, sizeof h);
    transfer_all(inst, buffer, 1);
    *s = buffer;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s)
{
    Instance *inst = (Instance *)c;
    if (!usable(inst, "fmi2SetFMUstate")) {
        return fmi2Error;
    }
    if (s == NULL || !header_matches((const unsigned char *)s, state_size())) {
        instance_log(inst, fmi2Error, "logStatusError", "fmi2SetFMUstate: not a state of this FMU");
        return fmi2Error;
    }
    transfer_all(inst, (unsigned char *)s, 0);
    inst->dirty = 1;
    if (inst->type == fmi2CoSimulation && inst->state == STATE_STEP_COMPLETE) {
        int inputs_changed = inst->inputs_changed;
        if (cosim_start(inst) != 0) {
            inst->state = STATE_ERROR;
            return fmi2Error;
        }
        inst->inputs_changed = inputs_changed;
    }
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s)
{
    Instance *inst = (Instance *)c;
    if (inst == NULL || s == NULL) {
        return fmi2Error;
    }
    if (*s != NULL) {
        inst->callbacks->freeMemory(*s);
        *s = NULL;
    }
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *size)
{
    Instance *inst = (Instance *)c;
    if (inst == NULL || s == NULL || size == NULL) {
        return fmi2Error;
    }
    *size = state_size();
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size)
{
    Instance *inst = (Instance *)c;
    if (inst == NULL || s == NULL || bytes == NULL) {
        return fmi2Error;
    }
    if (size < state_size()) {
        instance_log(inst, fmi2Error, "logStatusError", "fmi2SerializeFMUstate: %zu bytes given, %zu needed", size,
                     state_size());
        return fmi2Error;
    }
    memcpy(bytes, s, state_size());
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *s)
{
    Instance *inst = (Instance *)c;
    if (inst == NULL || bytes == NULL || s == NULL) {
        return fmi2Error;
    }
    if (!header_matches((const unsigned char *)bytes, size)) {
        instance_log(inst, fmi2Error, "logStatusError",
                     "fmi2DeSerializeFMUstate: the %zu bytes are not a serialized state of this FMU", size);
        return fmi2Error;
    }
    unsigned char *buffer = *s != NULL ? (unsigned char *)*s : inst->callbacks->allocateMemory(state_size(), 1);
    if (buffer == NULL) {
        return fmi2Error;
    }
    memcpy(buffer, bytes, state_size());
    *s = buffer;
    return fmi2OK;
}
