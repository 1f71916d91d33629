/* The fixed-rate closed loop of orchestrator/loop/closed_loop.py, sample for sample.
 *
 * Controllers: SampledController.step of orchestrator/control/discrete.py (u = C x + D e + ff,
 * u_sat = clip(u), x <- A x + B (e + k_aw (u_sat - u))). The cascade: control/steps.py motor_step
 * (clearance approach, friction feed-forward, speed and current loops) or control/steps.py ehb_step
 * (valve range and dead band). Order per sample k, as closed_loop.run: read the measurements,
 * check them, run the controllers, apply the inputs, read the outputs again (power with the new
 * inputs), record, integrate to the next sample with the inputs held.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sdirk.h"

typedef struct {
    int n;
    double D, lower, upper, k_aw;
    const double *A, *B, *C;
    double x[BBW_MAX_ORDER];
} controller;

/* min(max(v, lower), upper) as Python evaluates it: a NaN stays NaN (C's fmin/fmax would drop it,
 * hiding a diverged controller from the finiteness check). */
static double clip(double v, double lower, double upper)
{
    v = lower > v ? lower : v;
    return upper < v ? upper : v;
}

static void controller_reset(controller *c)
{
    memset(c->x, 0, sizeof c->x);
}

/* (u, u_sat) for input e; ff is added before the limiter. */
static double controller_step(controller *c, double e, double ff, double *u_sat)
{
    int n = c->n;
    double u = 0.0, next[BBW_MAX_ORDER];
    for (int i = 0; i < n; i++) {
        u += c->C[i] * c->x[i];
    }
    u = u + c->D * e + ff;
    double s = clip(u, c->lower, c->upper);
    double v = e + c->k_aw * (s - u);
    for (int i = 0; i < n; i++) {
        double sum = 0.0;
        for (int j = 0; j < n; j++) {
            sum += c->A[i * n + j] * c->x[j];
        }
        next[i] = sum + c->B[i] * v;
    }
    memcpy(c->x, next, sizeof(double) * (size_t)n);
    *u_sat = s;
    return u;
}

/* One controller from a packed array (n, D, lower, upper, k_aw, A, B, C); the array after it, or
 * NULL when its order is beyond BBW_MAX_ORDER. */
static const double *unpack_one(const double *a, controller *c)
{
    int n = (int)a[0];
    if (n < 0 || n > BBW_MAX_ORDER) {
        return NULL;
    }
    c->n = n;
    c->D = a[1];
    c->lower = a[2];
    c->upper = a[3];
    c->k_aw = a[4];
    c->A = a + 5;
    c->B = c->A + n * n;
    c->C = c->B + n;
    controller_reset(c);
    return c->C + n;
}

/* Unpack the controllers array (see kernel.h); nonzero when an order is beyond BBW_MAX_ORDER. */
static int unpack(const bbw_problem *p, controller *c)
{
    const double *a = p->controllers;
    for (int k = 0; k < p->n_controllers; k++) {
        if (!(a = unpack_one(a, &c[k]))) {
            return 1;
        }
    }
    return 0;
}

/* FrictionFeedforward.current: Stribeck friction over K_t, in the direction of the force error. */
static double friction_current(const bbw_problem *p, double error, double force, double omega)
{
    const double *f = p->friction;   /* C, G, tau_s, omega_s, j, K_t */
    double load = f[1] * (0.0 > force ? 0.0 : force);
    double tau_c = f[0] + load, tau_s = f[2] + load;
    double g = tau_c + (tau_s - tau_c) * exp(-pow(fabs(omega / f[3]), f[4]));
    return g / f[5] * clip(error / p->friction_band, -1.0, 1.0);
}

enum { F_CL = 0, P_CYL = 3, I_M = 3, OMEGA_M = 4 };   /* output order of kernel.h (P_CYL: valves) */

typedef struct {
    controller c[BBW_MAX_CONTROLLERS];
    int touched;                    /* ClearanceApproach: first contact seen */
} cascade;

/* control/slip.py's SlipLoop: rests at the driver's force until the slip reaches its target, then
 * F_ref = clip(G_c (target - slip), 0, F_driver) until its output climbs back to the driver's; below
 * the cut-off speed it asks for the low-speed force (engaged) or passes the driver's. */
typedef struct {
    controller c;
    double force;                   /* the force reference it last asked for [N] */
    int engaged;
    long count;
} slip_loop;

/* Burckhardt's mu(s), odd in s (physics/roads.py mu). */
static double burckhardt(const double *c, double s)
{
    double a = fabs(s);
    return copysign(c[0] * (1.0 - exp(-c[1] * a)) - c[2] * a, s);
}

/* control/slip.py SlipError: target - s at and above the target, the friction still to gain over the
 * slope at the target below it. */
static double slip_error(const bbw_problem *p, double slip)
{
    const double *c = p->slip_road;
    double target = p->slip_target;
    if (slip >= target) {
        return target - slip;
    }
    double slope = c[0] * c[1] * exp(-c[1] * target) - c[2];
    return (burckhardt(c, target) - burckhardt(c, slip)) / slope;
}

static double slip_step(const bbw_problem *p, slip_loop *s, double slip, double driver, double speed)
{
    if (s->count % p->slip_every == 0) {
        int modulating = speed >= p->slip_cutoff;   /* below: the low-speed force, or the driver's */
        s->engaged = s->engaged || (modulating && slip >= p->slip_target);
        if (s->engaged && modulating) {
            s->c.upper = 0.0 > driver ? 0.0 : driver;
            double u = controller_step(&s->c, slip_error(p, slip), 0.0, &s->force);
            s->engaged = u < s->c.upper;
        } else if (s->engaged) {
            s->force = p->slip_low_force;
        }
        if (!s->engaged) {
            s->force = driver;
            for (int i = 0; i < s->c.n; i++) {
                s->c.x[i] = p->slip_rest[i] * driver;
            }
        }
    }
    s->count++;
    return driver < s->force ? driver : s->force;
}

/* The stop's driver (physics/stop.py Stop.demand_at and brake_force_per_deceleration) and slip loop:
 * a_demand and F_driver at t into d[0], d[1]; returns F_ref. */
static double stop_reference(const bbw_problem *p, slip_loop *s, double t, const double *y, double *d)
{
    double a = p->demand;
    if (p->rise_time > 0.0) {
        double r = (0.0 > t ? 0.0 : t) / p->rise_time;
        a = p->demand * (r < 1.0 ? r : 1.0);
    }
    d[0] = a;
    d[1] = p->driver_gain * a;
    return p->slip_on ? slip_step(p, s, y[p->slip_output], d[1], y[p->v_output]) : d[1];
}

/* The stop's sizes and slip controller; nonzero when they do not fit. */
static int stop_setup(const bbw_problem *p, slip_loop *s)
{
    memset(s, 0, sizeof *s);
    if (!p->stop_on) {
        return 0;
    }
    if (p->v_output < 0 || p->v_output >= p->n_outputs || p->slip_output < 0 || p->slip_output >= p->n_outputs) {
        return 1;
    }
    if (p->slip_on && (p->slip_every < 1 || !unpack_one(p->slip_controller, &s->c))) {
        return 1;
    }
    if (p->hold_on && (p->kind != BBW_VALVES || !p->hold_rest || p->n_outputs <= P_CYL)) {
        return 1;
    }
    return 0;
}

/* control/slip.py ValveHold.openings: the fully open valves' build and dump flows over C_d sqrt(2 / rho)
 * at the cylinder pressure P (taken within [0, P_in]). */
static void valve_openings(const bbw_problem *p, double P, double *build, double *dump)
{
    const double *v = p->hold_valves;   /* S_b, S_d, P_in, dp_smooth */
    P = clip(P, 0.0, v[2]);
    *build = v[0] * (v[2] - P) / pow(pow(v[2] - P, 2) + pow(v[3], 2), 0.25);
    *dump = v[1] * P / pow(pow(P, 2) + pow(v[3], 2), 0.25);
}

/* ValveHold.state: the valve controller at rest at the duty whose build and dump flows cancel at P. */
static void valve_hold(const bbw_problem *p, controller *c, double P)
{
    double build, dump;
    valve_openings(p, P, &build, &dump);
    double duty = dump / (build + dump);
    for (int i = 0; i < c->n; i++) {
        c->x[i] = p->hold_rest[i] * duty;
    }
}

/* ValveHold.valves: Fig. 5's net flow for duty u at P with one valve open, into u[0], u[1]. */
static void valve_split(const bbw_problem *p, double duty, double P, double *u)
{
    double build, dump;
    valve_openings(p, P, &build, &dump);
    double excess = (duty - dump / (build + dump)) * (build + dump);
    u[0] = 0.0;
    u[1] = 0.0;
    if (excess > 0.0) {
        u[0] = fmin(excess / build, 1.0);
    } else if (excess < 0.0) {
        u[1] = fmin(-excess / dump, 1.0);
    }
}

/* One sample of the controllers: inputs u and internal signals w (omega_ref, I_ref or u_ctrl);
 * modulating: the slip loop is engaged (the EHB's valve loop then tracks the hold duty in the dead
 * band and opens one valve at a time). */
static void control(const bbw_problem *p, cascade *k, double F_ref, const double *y, double *u, double *w,
                    int modulating)
{
    double error = F_ref - y[F_CL], sat;
    if (p->kind == BBW_VALVES) {
        w[0] = controller_step(&k->c[0], error, 0.0, &sat);
        if (fabs(error) < p->deadband) {    /* Fig. 5: hold the pressure with both valves closed */
            if (p->hold_on && modulating) {
                valve_hold(p, &k->c[0], y[P_CYL]);
            }
            u[0] = 0.0;
            u[1] = 0.0;
        } else if (p->hold_on && modulating) {
            valve_split(p, sat, y[P_CYL], u);
        } else {
            u[0] = sat;
            u[1] = 1.0 - sat;
        }
        return;
    }
    double omega_ref, I_ref;
    k->touched = k->touched || y[F_CL] > p->contact_force;
    if (p->approach_on && !k->touched && F_ref > 0.0) {
        controller_reset(&k->c[2]);
        omega_ref = p->omega_approach;
    } else {
        controller_step(&k->c[2], error, 0.0, &omega_ref);
    }
    double I_ff = p->friction_on ? friction_current(p, error, y[F_CL], y[OMEGA_M]) : 0.0;
    controller_step(&k->c[1], omega_ref - y[OMEGA_M], I_ff, &I_ref);
    controller_step(&k->c[0], I_ref - y[I_M], 0.0, &u[0]);
    w[0] = omega_ref;
    w[1] = I_ref;
}

static int all_finite(const double *v, int n)
{
    for (int i = 0; i < n; i++) {
        if (!isfinite(v[i])) {
            return 0;
        }
    }
    return 1;
}

/* Scenario.reference: min(rate t, target) for a ramp, the target for a step (infinite rate). */
static double force_reference(const bbw_problem *p, double t)
{
    double ramp = p->ramp_rate * t;
    return isinf(p->ramp_rate) || p->target < ramp ? p->target : ramp;
}

/* The checks of the measurements before the controllers run (the frame module's check_measurements):
 * a non-finite output, or a clamp force beyond the force limit; 0 when none fails. */
static int measurement_failure(const bbw_problem *p, const double *y)
{
    if (!all_finite(y, p->n_outputs)) {
        return BBW_NONFINITE_MEASUREMENT;
    }
    if (fabs(y[F_CL]) > p->force_limit) {
        return BBW_FORCE_LIMIT;
    }
    return 0;
}

static int stop(bbw_outcome *o, int status, int step, const double *values, int n)
{
    o->status = status;
    o->step = step;
    memcpy(o->values, values, sizeof(double) * (size_t)n);
    return status;
}

static int fmu_failure(bbw_outcome *o, const bbw_plant *plant, int status)
{
    o->status = status;
    snprintf(o->message, sizeof o->message, "%s", plant->log);
    return status;
}

int bbw_run(bbw_plant *plant, const bbw_problem *p, double *rows, int n_columns, bbw_outcome *o)
{
    int valves = p->kind == BBW_VALVES;
    int n_internal = valves ? 1 : 2;
    int needed_outputs = valves ? F_CL + 1 : OMEGA_M + 1;
    memset(o, 0, sizeof *o);
    int n_driver = p->stop_on ? 2 : 0;     /* a stop's a_demand and F_driver columns */
    cascade k;
    slip_loop sl;
    memset(&k, 0, sizeof k);
    if (p->n_states != plant->n_states || p->n_outputs > BBW_MAX_OUTPUTS || p->n_outputs < needed_outputs ||
        p->n_inputs != (valves ? 2 : 1) || p->n_controllers != (valves ? 1 : 3) ||
        n_columns != 2 + n_driver + n_internal + p->n_inputs + p->n_outputs || unpack(p, k.c) ||
        stop_setup(p, &sl)) {
        snprintf(o->message, sizeof o->message, "problem sizes do not fit the kernel (states %d of %d, outputs %d, "
                 "inputs %d, controllers %d, columns %d)", p->n_states, plant->n_states, p->n_outputs, p->n_inputs,
                 p->n_controllers, n_columns);
        o->status = BBW_BAD_PROBLEM;
        return o->status;
    }
    long rhs_before = plant->rhs_evaluations;
    double x[BBW_MAX_STATES], y[BBW_MAX_OUTPUTS], u[2] = {0.0, 0.0}, w[2], signals[4], driver[2];
    sdirk s;
    sdirk_init(&s, plant, p);
    int r = fmu_start(plant, p, x);        /* ends in event mode at t = 0 */
    for (int step = 0; r == 0 && step <= p->n_steps; step++) {
        double t = step * p->h;
        o->step = step;
        if ((r = fmu_outputs(plant, p, y))) {
            break;
        }
        int bad = measurement_failure(p, y);
        if (bad) {
            r = stop(o, bad, step, y, p->n_outputs);
            break;
        }
        double F_ref = p->stop_on ? stop_reference(p, &sl, t, y, driver) : force_reference(p, t);
        control(p, &k, F_ref, y, u, w, sl.engaged);
        memcpy(signals, w, sizeof(double) * (size_t)n_internal);
        memcpy(signals + n_internal, u, sizeof(double) * (size_t)p->n_inputs);
        if (!all_finite(signals, n_internal + p->n_inputs)) {
            r = stop(o, BBW_NONFINITE_CONTROL, step, signals, n_internal + p->n_inputs);
            break;
        }
        if ((r = fmu_set_inputs(plant, p, u)) || (r = fmu_outputs(plant, p, y))) {
            break;
        }
        double *row = rows + (size_t)step * (size_t)n_columns;
        row[0] = t;
        memcpy(row + 1, driver, sizeof(double) * (size_t)n_driver);
        row[1 + n_driver] = F_ref;
        memcpy(row + 2 + n_driver, signals, sizeof(double) * (size_t)(n_internal + p->n_inputs));
        memcpy(row + 2 + n_driver + n_internal + p->n_inputs, y, sizeof(double) * (size_t)p->n_outputs);
        if (step == p->n_steps || (p->stop_on && y[p->v_output] < p->v_stop)) {
            break;
        }
        if ((r = sdirk_start(&s, t)) || (r = fmu_continuous(plant)) || (r = sdirk_advance(&s, t, p->h, x)) ||
            (r = fmu_event(plant, (step + 1) * p->h, x))) {
            break;
        }
    }
    o->rhs_evaluations = plant->rhs_evaluations - rhs_before;
    o->jacobian_evaluations = s.jacobian_evaluations;
    o->state_events = s.state_events;
    if (r == BBW_OK || o->status != BBW_OK) {     /* success, or a divergence stop() recorded */
        return r;
    }
    if (r == BBW_INTEGRATION_FAILED) {
        o->status = r;
        /* stiff.Sdirk3.step's IntegrationError, word for word */
        snprintf(o->message, sizeof o->message, "implicit stages do not converge (step %.3g s, split %d times)",
                 s.failed_step, s.max_splits);
        return r;
    }
    return fmu_failure(o, plant, r);
}

int bbw_control_sequence(const bbw_problem *p, const double *measured, int n_samples, double *signals,
                         int *failure)
{
    int valves = p->kind == BBW_VALVES;
    int n_driver = p->stop_on ? 2 : 0;
    int n_internal = valves ? 1 : 2, n_signals = n_driver + 1 + p->n_inputs + n_internal;
    cascade k;
    slip_loop sl;
    memset(&k, 0, sizeof k);
    *failure = -1;
    if (p->n_outputs < (valves ? F_CL + 1 : OMEGA_M + 1) || p->n_outputs > BBW_MAX_OUTPUTS ||
        p->n_inputs != (valves ? 2 : 1) || p->n_controllers != (valves ? 1 : 3) || unpack(p, k.c) ||
        stop_setup(p, &sl)) {
        return BBW_BAD_PROBLEM;
    }
    for (int step = 0; step < n_samples; step++) {
        const double *y = measured + (size_t)step * (size_t)p->n_outputs;
        double *row = signals + (size_t)step * (size_t)n_signals;
        double u[2] = {0.0, 0.0}, w[2] = {0.0, 0.0};
        int bad = measurement_failure(p, y);
        if (bad) {
            *failure = step;
            return bad;
        }
        double F_ref = p->stop_on ? stop_reference(p, &sl, step * p->h, y, row) : force_reference(p, step * p->h);
        control(p, &k, F_ref, y, u, w, sl.engaged);
        row += n_driver;
        row[0] = F_ref;
        memcpy(row + 1, u, sizeof(double) * (size_t)p->n_inputs);
        memcpy(row + 1 + p->n_inputs, w, sizeof(double) * (size_t)n_internal);
        if (!all_finite(row + 1, n_signals - n_driver - 1)) {
            *failure = step;
            return BBW_NONFINITE_CONTROL;
        }
    }
    return BBW_OK;
}
