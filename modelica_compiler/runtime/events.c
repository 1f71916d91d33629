/* Event iteration of the when-equations on state and time events (model_when_update, model.h).
 *
 * At an event the model is first evaluated with the relations frozen (the left limits, the values
 * held just before the event), and those values become pre(); then the relations take their
 * values at the event. Each step fires the when-branches whose condition became true; after a
 * step that fired, the model is evaluated again, so the next step sees what the fired branches
 * assigned (change(n) after n = pre(n) + 1, say). pre() keeps the left limits throughout: the
 * steps propagate the one simultaneous solution of the event's equations that Modelica defines,
 * a branch firing once per edge of its condition. The iteration ends at the first step in which
 * no branch fires.
 * Model Exchange does one step per fmi2NewDiscreteStates (newDiscreteStatesNeeded while one
 * fired); Co-Simulation iterates to the fixed point at each event and restarts CVODE.
 */
#include "instance.h"

#define MAX_EVENT_ITERATIONS 100

static int evaluate(Instance *inst, const char *what)
{
    inst->model.failure = NULL;
    if (model_evaluate(&inst->model) != 0) {
        instance_log(inst, fmi2Error, "logStatusError", "%s at t = %g: %s", what, inst->model.time,
                     inst->model.failure ? inst->model.failure : "evaluation failed");
        return 1;
    }
    return 0;
}

int events_begin(Instance *inst)
{
    ModelData *m = &inst->model;
    m->event_mode = 0;
    if (evaluate(inst, "event") != 0) {
        return 1;
    }
    model_store_pre(m);
    m->event_mode = 1;
    return evaluate(inst, "event");
}

int events_step(Instance *inst, int *fired, int *reinitialized)
{
    ModelData *m = &inst->model;
    int result = model_when_update(m);
    *fired = result & 1;
    *reinitialized |= (result & 2) != 0;
    if (!*fired) {
        return 0;
    }
    instance_log(inst, fmi2OK, "logEvents", "when-equations fired at t = %.17g", m->time);
    return evaluate(inst, "event");
}

int events_iterate(Instance *inst, int *reinitialized)
{
    for (int iteration = 0; iteration < MAX_EVENT_ITERATIONS; iteration++) {
        int fired = 0;
        if (events_step(inst, &fired, reinitialized) != 0) {
            return 1;
        }
        if (!fired) {
            return 0;
        }
    }
    instance_log(inst, fmi2Error, "logStatusError",
                 "event iteration at t = %g did not reach a fixed point in %d steps (when-equations that keep "
                 "firing each other)", inst->model.time, MAX_EVENT_ITERATIONS);
    return 1;
}

int events_initialize(Instance *inst)
{
    ModelData *m = &inst->model;
    int reinitialized = 0;
    /* At initialization only initial() can make a condition true: the others are their own left limit. */
    m->initial = 0;
    m->event_mode = 1;
    model_when_conditions(m);
    m->initial = 1;
    model_store_pre(m);
    int failed = events_iterate(inst, &reinitialized);
    m->initial = 0;
    if (!failed) {
        model_when_conditions(m);
    }
    return failed;
}
