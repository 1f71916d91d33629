/* Co-Simulation integration with SUNDIALS CVODE (BDF, Newton, dense direct linear solver).
 *
 * Each fmi2DoStep integrates to the communication point with CVODE's stop time set there, so the
 * integrator never steps past it. Relations stay frozen while CVODE integrates; their event
 * indicators are CVODE's root functions. At a root (and at the start of a step whose inputs
 * changed) the relations are re-evaluated in event mode and CVODE restarts from that point, so
 * the integrator never sees a discontinuous right-hand side.
 *
 * Tolerances: relative = the tolerance of fmi2SetupExperiment (1e-6 when none is given),
 * absolute = 1e-3 * relative * nominal value of each state.
 */
#include <math.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "instance.h"

#define DEFAULT_RELATIVE_TOLERANCE 1e-6
#define MAX_EVENTS_PER_STEP 10000
#define MAX_INTERNAL_STEPS 500000L

struct CosimSolver {
    SUNContext context;
    N_Vector y;
    N_Vector absolute_tolerance;
    SUNMatrix jacobian;
    SUNLinearSolver linear_solver;
    void *cvode;
};

static void load_states(Instance *inst, double t, const double *y)
{
    inst->model.time = t;
    for (size_t i = 0; i < model_n_states; i++) {
        inst->model.r[model_state_index[i]] = y[i];
    }
}

static int right_hand_side(sunrealtype t, N_Vector y, N_Vector ydot, void *user_data)
{
    Instance *inst = (Instance *)user_data;
    load_states(inst, t, N_VGetArrayPointer(y));
    inst->model.failure = NULL;
    if (model_evaluate(&inst->model) != 0) {
        return 1; /* recoverable: CVODE retries with a smaller step */
    }
    double *out = N_VGetArrayPointer(ydot);
    for (size_t i = 0; i < model_n_states; i++) {
        out[i] = inst->model.r[model_derivative_index[i]];
    }
    return 0;
}

static int event_indicators(sunrealtype t, N_Vector y, sunrealtype *gout, void *user_data)
{
    Instance *inst = (Instance *)user_data;
    load_states(inst, t, N_VGetArrayPointer(y));
    if (model_evaluate(&inst->model) != 0) {
        return 1;
    }
    model_event_indicators(&inst->model, gout);
    return 0;
}

static void report_cvode_error(int line, const char *function, const char *file, const char *msg,
                               SUNErrCode error_code, void *user_data, SUNContext context)
{
    (void)line;
    (void)file;
    (void)context;
    instance_log((Instance *)user_data, fmi2Warning, "logStatusWarning", "CVODE %s (%d): %s", function,
                 (int)error_code, msg);
}

int cosim_create(Instance *inst)
{
    size_t n = model_n_states;
    if (n == 0) {
        inst->solver = NULL;
        return 0;
    }
    CosimSolver *s = inst->callbacks->allocateMemory(1, sizeof(CosimSolver));
    if (s == NULL) {
        return 1;
    }
    inst->solver = s;
    /* SUNDIALS' own error handler prints to stderr: ours sends the messages to the FMI logger. */
    if (SUNContext_Create(SUN_COMM_NULL, &s->context) != 0 || SUNContext_ClearErrHandlers(s->context) != 0 ||
        SUNContext_PushErrHandler(s->context, report_cvode_error, inst) != 0) {
        return 1;
    }
    s->y = N_VNew_Serial((sunindextype)n, s->context);
    s->absolute_tolerance = N_VNew_Serial((sunindextype)n, s->context);
    s->jacobian = SUNDenseMatrix((sunindextype)n, (sunindextype)n, s->context);
    if (s->y == NULL || s->absolute_tolerance == NULL || s->jacobian == NULL) {
        return 1;
    }
    s->linear_solver = SUNLinSol_Dense(s->y, s->jacobian, s->context);
    s->cvode = CVodeCreate(CV_BDF, s->context);
    if (s->linear_solver == NULL || s->cvode == NULL) {
        return 1;
    }
    N_VConst(0.0, s->y);
    N_VConst(1.0, s->absolute_tolerance);
    if (CVodeInit(s->cvode, right_hand_side, 0.0, s->y) != CV_SUCCESS ||
        CVodeSetUserData(s->cvode, inst) != CV_SUCCESS ||
        CVodeSVtolerances(s->cvode, DEFAULT_RELATIVE_TOLERANCE, s->absolute_tolerance) != CV_SUCCESS ||
        CVodeSetLinearSolver(s->cvode, s->linear_solver, s->jacobian) != CV_SUCCESS ||
        CVodeSetMaxNumSteps(s->cvode, MAX_INTERNAL_STEPS) != CV_SUCCESS) {
        return 1;
    }
    if (model_n_relations > 0 && CVodeRootInit(s->cvode, (int)model_n_relations, event_indicators) != CV_SUCCESS) {
        return 1;
    }
    CVodeSetNoInactiveRootWarn(s->cvode);
    return 0;
}

void cosim_free(Instance *inst)
{
    CosimSolver *s = inst->solver;
    if (s == NULL) {
        return;
    }
    if (s->cvode != NULL) {
        CVodeFree(&s->cvode);
    }
    if (s->linear_solver != NULL) {
        SUNLinSolFree(s->linear_solver);
    }
    if (s->jacobian != NULL) {
        SUNMatDestroy(s->jacobian);
    }
    if (s->y != NULL) {
        N_VDestroy(s->y);
    }
    if (s->absolute_tolerance != NULL) {
        N_VDestroy(s->absolute_tolerance);
    }
    if (s->context != NULL) {
        SUNContext_Free(&s->context);
    }
    inst->callbacks->freeMemory(s);
    inst->solver = NULL;
}

/* Restart CVODE at the current time from the states in r[]. */
static int restart(Instance *inst)
{
    CosimSolver *s = inst->solver;
    double *y = N_VGetArrayPointer(s->y);
    for (size_t i = 0; i < model_n_states; i++) {
        y[i] = inst->model.r[model_state_index[i]];
    }
    if (CVodeReInit(s->cvode, inst->model.time, s->y) != CV_SUCCESS) {
        instance_log(inst, fmi2Error, "logStatusError", "CVodeReInit failed at t = %g", inst->model.time);
        return 1;
    }
    return 0;
}

/* Re-evaluate the relations at the current point (an event), iterate the when-equations, then
 * freeze the relations again. */
static int handle_event(Instance *inst)
{
    if (model_n_when_branches > 0) {
        int reinitialized = 0;
        int failed = events_begin(inst) != 0 || events_iterate(inst, &reinitialized) != 0;
        inst->model.event_mode = 0;
        return failed;
    }
    inst->model.event_mode = 1;
    inst->model.failure = NULL;
    int failed = model_evaluate(&inst->model);
    inst->model.event_mode = 0;
    if (failed) {
        instance_log(inst, fmi2Error, "logStatusError", "event at t = %g: %s", inst->model.time,
                     inst->model.failure ? inst->model.failure : "evaluation failed");
    }
    return failed;
}

int cosim_start(Instance *inst)
{
    CosimSolver *s = inst->solver;
    inst->inputs_changed = 0;
    if (s == NULL) {
        return 0;
    }
    double rtol = inst->tolerance_defined && inst->tolerance > 0.0 ? inst->tolerance : DEFAULT_RELATIVE_TOLERANCE;
    double *atol = N_VGetArrayPointer(s->absolute_tolerance);
    for (size_t i = 0; i < model_n_states; i++) {
        atol[i] = 1e-3 * rtol * model_state_nominal[i];
    }
    if (restart(inst) != 0 || CVodeSVtolerances(s->cvode, rtol, s->absolute_tolerance) != CV_SUCCESS) {
        return 1;
    }
    return 0;
}

/* Integrate from the current time to target (a communication point or a sample tick), handling
 * the state events on the way. */
static int integrate_to(Instance *inst, double target)
{
    CosimSolver *s = inst->solver;
    if (s == NULL) {
        inst->model.time = target;
        return 0;
    }
    if (CVodeSetStopTime(s->cvode, target) != CV_SUCCESS) {
        return 1;
    }
    double t_reached = inst->model.time;
    int events = 0;
    while (t_reached < target) {
        int flag = CVode(s->cvode, target, s->y, &t_reached, CV_NORMAL);
        load_states(inst, t_reached, N_VGetArrayPointer(s->y));
        if (flag == CV_ROOT_RETURN) {
            instance_log(inst, fmi2OK, "logEvents", "state event at t = %.17g", t_reached);
            if (++events > MAX_EVENTS_PER_STEP || handle_event(inst) != 0 || restart(inst) != 0 ||
                CVodeSetStopTime(s->cvode, target) != CV_SUCCESS) {
                if (events > MAX_EVENTS_PER_STEP) {
                    instance_log(inst, fmi2Error, "logStatusError", "more than %d events in one step at t = %g",
                                 MAX_EVENTS_PER_STEP, t_reached);
                }
                return 1;
            }
        } else if (flag < 0) {
            instance_log(inst, fmi2Error, "logStatusError", "CVODE failed at t = %g (flag %d)%s%s", t_reached, flag,
                         inst->model.failure ? ": " : "", inst->model.failure ? inst->model.failure : "");
            return 1;
        } else if (flag == CV_TSTOP_RETURN) {
            break;
        }
    }
    load_states(inst, target, N_VGetArrayPointer(s->y));
    return 0;
}

int cosim_step(Instance *inst, double t, double h)
{
    double t_end = t + h;
    if (fabs(t - inst->model.time) > 1e-9 * fmax(1.0, fabs(t))) {
        instance_log(inst, fmi2Error, "logStatusError",
                     "fmi2DoStep: currentCommunicationPoint %.17g differs from the FMU's time %.17g", t,
                     inst->model.time);
        return 1;
    }
    if (inst->inputs_changed) {
        inst->inputs_changed = 0;
        if (handle_event(inst) != 0 || (inst->solver != NULL && restart(inst) != 0)) {
            return 1;
        }
    }
    /* Segments up to each sample tick inside the step, then to the communication point; a tick
     * within the sample tolerance of t_end fires at t_end. */
    for (;;) {
        double tick = samples_next_time(inst);
        double target = tick < t_end - 1e-9 * (fabs(t_end) + h) ? tick : t_end;
        int fired = 0;
        if (integrate_to(inst, target) != 0 || samples_fire_due(inst, &fired) != 0) {
            return 1;
        }
        if (fired && model_n_when_branches > 0) {
            int reinitialized = 0;
            inst->model.event_mode = 1;
            int failed = events_iterate(inst, &reinitialized);
            inst->model.event_mode = 0;
            if (failed) {
                return 1;
            }
        }
        if (fired && inst->solver != NULL && restart(inst) != 0) {
            return 1;
        }
        if (target == t_end) {
            if (!fired && inst->solver == NULL && handle_event(inst) != 0) {
                return 1;
            }
            break;
        }
    }
    inst->model.time = t_end;
    inst->dirty = 1;
    return instance_update(inst) == fmi2OK ? 0 : 1;
}
