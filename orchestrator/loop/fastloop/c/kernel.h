/* The closed-loop kernel's interface to Python (orchestrator/loop/fastloop/kernel.py mirrors it).
 *
 * One plant FMU (Model Exchange, loaded with dlopen) is opened once and run many times; a run is
 * the whole fixed-rate closed loop of orchestrator/loop/closed_loop.py: sampled controllers, input hold,
 * SDIRK3 between samples, every sample recorded. Units are SI throughout.
 */
#ifndef BBW_KERNEL_H
#define BBW_KERNEL_H

#include <stddef.h>

#define BBW_MAX_STATES 16
#define BBW_MAX_INDICATORS 16
#define BBW_MAX_OUTPUTS 16             /* an actuator's 4 or 5 and a corner's 7 vehicle outputs */
#define BBW_MAX_CONTROLLERS 3
#define BBW_MAX_ORDER 32
#define BBW_MESSAGE 512

enum bbw_kind { BBW_VALVES = 0, BBW_MOTOR = 1 };

/* Newton's starting point for the stages of a full step (a split step always starts as stiff.py's):
 * BBW_START_RHS: stage 1 from f at the step's start, stage i from stage i - 1 (stiff.py's, one model
 * evaluation more per step); BBW_LAST_STEP: stage i from the last full step's stage i, moved by the
 * change the stage before it showed against the last step (stage 1: unmoved). */
enum bbw_predictor { BBW_START_RHS = 0, BBW_LAST_STEP = 1 };

/* Outcome of a run; status 0 is success, the others say where it stopped. */
enum bbw_status {
    BBW_OK = 0,
    BBW_NONFINITE_MEASUREMENT = 1,  /* a plant output is NaN or infinite */
    BBW_FORCE_LIMIT = 2,            /* |F_cl| beyond force_limit */
    BBW_NONFINITE_CONTROL = 3,      /* a controller signal is NaN or infinite */
    BBW_INTEGRATION_FAILED = 4,     /* Newton does not converge even on a step max_splits times halved */
    BBW_FMU_ERROR = 5,              /* an FMI call returned an error (message holds the FMU's log) */
    BBW_BAD_PROBLEM = 6             /* sizes beyond the kernel's limits */
};

typedef struct {
    int kind;                       /* enum bbw_kind */
    int n_steps;                    /* samples after t = 0: the run records n_steps + 1 rows */
    double h;                       /* sample time [s] */
    double target;                  /* final force reference [N] */
    double ramp_rate;               /* [N/s]; infinite for a step */
    int n_params;
    const unsigned int *param_refs; /* value references and values set before initialization */
    const double *param_values;
    int n_inputs;                   /* V_in, or u_b and u_d */
    const unsigned int *input_refs;
    int n_outputs;                  /* F_cl, P_usage, E_usage, then I_m, omega_m (motor) or P_cyl; then any
                                       recorded only (a corner's vehicle outputs) */
    const unsigned int *output_refs;
    int n_states;
    const double *state_scale;      /* typical magnitude of each FMU state (Newton tolerance) */
    int n_controllers;              /* innermost first: current, speed, force; or force */
    const double *controllers;      /* per controller: n, D, lower, upper, k_aw, A (n x n, row-major), B, C */
    int friction_on;
    double friction[6];             /* C, G, tau_s, omega_s, j, K_t of the LuGre feed-forward */
    double friction_band;           /* [N] */
    double omega_approach;          /* clearance approach speed [rad/s] */
    double contact_force;           /* clamp force that counts as first contact [N] */
    int approach_on;                /* 0 for an actuator without clearance (x_0 = 0) */
    double deadband;                /* EHB valves closed below this force error [N] */
    double force_limit;             /* [N] */
    double newton_tol;              /* Newton stops when every correction < tol * scale */
    int newton_max_iter;            /* Newton iterations per stage before a step counts as failing */
    int max_splits;                 /* halvings of a failing step before the integration fails */
    int stage_predictor;            /* enum bbw_predictor: where each stage's Newton iteration starts */
    int refresh_iterations;         /* a step whose slowest stage took this many Newton iterations
                                       refreshes the Jacobian for the next (0: only when Newton fails) */
    int retry_iterations;           /* a step Newton fails even with a fresh Jacobian is tried once more
                                       with this many iterations before it is halved (0: halved at once) */
    /* The stop's outer loop (orchestrator/loop/stop.py), used when stop_on is 1: the driver's
     * force replaces the force reference above, the slip loop may lower it, and the run ends at
     * the first sample whose vehicle speed is below v_stop (outcome step: the last row written). */
    int stop_on;
    double driver_gain;             /* clamp force per demanded deceleration [N s^2/m] */
    double demand;                  /* demanded deceleration [m/s^2] */
    double rise_time;               /* [s] to reach it; 0: a step */
    double v_stop;                  /* [m/s] */
    int v_output, slip_output;      /* indices of the vehicle speed and the slip among the outputs */
    int slip_on;                    /* 1: the slip loop (ABS) acts */
    int slip_every;                 /* control samples per slip-controller sample */
    double slip_target;             /* [1] */
    double slip_road[3];            /* Burckhardt's c1, c2, c3 of the road: the error below the target */
    const double *slip_controller;  /* n, D, lower, upper, k_aw, A (n x n, row-major), B, C */
    const double *slip_rest;        /* n: the controller's state per newton of output at rest */
    double slip_cutoff;             /* [m/s]: below this vehicle speed the slip loop no longer acts on the slip */
    double slip_low_force;          /* [N]: what it asks for below slip_cutoff once engaged */
    /* Under slip control, the EHB valve loop's state while the dead band holds the valves closed
     * (control/slip.py ValveHold): the controller's rest at the hold duty of the measured P_cyl. */
    int hold_on;
    double hold_valves[4];          /* S_b [m^2], S_d [m^2], P_in [Pa], dp_smooth [Pa] */
    const double *hold_rest;        /* n: the valve controller's state per unit duty at rest */
} bbw_problem;

typedef struct {
    int status;                     /* enum bbw_status */
    int step;                       /* sample index where the run stopped */
    double values[BBW_MAX_OUTPUTS]; /* the offending signals (outputs, or internal and inputs) */
    long rhs_evaluations;
    long jacobian_evaluations;
    long state_events;              /* steps split at a located event indicator crossing */
    char message[BBW_MESSAGE];
} bbw_outcome;

typedef struct bbw_plant bbw_plant;

/* Load the FMU's shared library and instantiate it for Model Exchange (an FMU without resources:
 * the resource location is NULL); NULL with message set on failure. */
bbw_plant *bbw_open(const char *library, const char *guid, int n_states, int n_indicators, char *message,
                    size_t message_size);
/* Run the closed loop; rows is (n_steps + 1) x n_columns, row-major: t, F_ref, internal, inputs, outputs
 * (a stop: t, a_demand, F_driver, F_ref, internal, inputs, outputs). */
int bbw_run(bbw_plant *plant, const bbw_problem *problem, double *rows, int n_columns, bbw_outcome *outcome);
void bbw_close(bbw_plant *plant);
/* The controllers of bbw_run alone, without a plant, over n_samples given measurements (row k: the
 * plant outputs at t_k = k h, in the order of output_refs; only the problem's controller, reference
 * and limit fields are read). Row k of signals: F_ref(t_k), the inputs, the internal signals. Stops at
 * the first sample whose measurements fail bbw_run's checks: returns that status and sets *failure
 * to the sample (-1 when none fails). Lets a test hold the C controllers to the Python and Modelica ones. */
int bbw_control_sequence(const bbw_problem *problem, const double *measured, int n_samples, double *signals,
                         int *failure);

#endif
