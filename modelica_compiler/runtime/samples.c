/* Sample clocks of when sample(start, interval) equations: time events at start + k*interval.
 *
 * A tick is due when it lies within SAMPLE_TOLERANCE * (|t| + interval) of the current time t,
 * so a master whose communication points are k*h (rounded) meets the ticks of interval h. At a
 * due tick the model is evaluated with the values held just before it (relations frozen), pre()
 * is stored, the clocks' updates are applied and the model is evaluated again in event mode.
 */
#include <math.h>

#include "instance.h"

#define SAMPLE_TOLERANCE 1e-9

static double tick_time(const Instance *inst, size_t i)
{
    return inst->sample_start[i] + inst->sample_count[i] * inst->sample_interval[i];
}

static int tick_due(const Instance *inst, size_t i, double t)
{
    return tick_time(inst, i) <= t + SAMPLE_TOLERANCE * (fabs(t) + inst->sample_interval[i]);
}

int samples_schedule(Instance *inst)
{
    double t = inst->model.time;
    model_samples(&inst->model, inst->sample_start, inst->sample_interval);
    for (size_t i = 0; i < model_n_samples; i++) {
        if (!(inst->sample_interval[i] > 0.0) || !isfinite(inst->sample_start[i])) {
            instance_log(inst, fmi2Error, "logStatusError",
                         "sample clock %zu: interval %g s must be positive and start %g s finite", i,
                         inst->sample_interval[i], inst->sample_start[i]);
            return 1;
        }
        /* first tick at or after the start time */
        double k = ceil((t - inst->sample_start[i]) / inst->sample_interval[i] - SAMPLE_TOLERANCE);
        inst->sample_count[i] = k > 0.0 ? k : 0.0;
    }
    return 0;
}

double samples_next_time(const Instance *inst)
{
    double next = INFINITY;
    for (size_t i = 0; i < model_n_samples; i++) {
        double t = tick_time(inst, i);
        next = t < next ? t : next;
    }
    return next;
}

int samples_fire_due(Instance *inst, int *fired)
{
    ModelData *m = &inst->model;
    int any = 0;
    for (size_t i = 0; i < model_n_samples; i++) {
        inst->sample_active[i] = tick_due(inst, i, m->time);
        any |= inst->sample_active[i];
    }
    *fired = any;
    if (!any) {
        return 0;
    }
    int mode = m->event_mode;
    m->failure = NULL;
    m->event_mode = 0;
    int failed = model_evaluate(m);          /* left limits: the values held up to the tick */
    if (!failed) {
        model_store_pre(m);
        model_sample_update(m, inst->sample_active);
        for (size_t i = 0; i < model_n_samples; i++) {
            inst->sample_count[i] += inst->sample_active[i] ? 1.0 : 0.0;
        }
        m->event_mode = 1;
        failed = model_evaluate(m);
    }
    m->event_mode = mode;
    if (failed) {
        instance_log(inst, fmi2Error, "logStatusError", "sample at t = %g: %s", m->time,
                     m->failure ? m->failure : "evaluation failed");
        return 1;
    }
    instance_log(inst, fmi2OK, "logEvents", "sample at t = %.17g", m->time);
    inst->dirty = 0;
    return 0;
}
