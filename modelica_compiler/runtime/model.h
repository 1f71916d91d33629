/* What a generated model file provides to the shared FMI 2.0 runtime (fmi2_runtime.c).
 *
 * Every variable (Real, Integer and Boolean alike) lives in one array of doubles, r[], at the
 * index the code generator gave it; Real value references are these indices. Relations outside
 * noEvent keep their value in relation[] between events: they are re-evaluated only while
 * event_mode is set, and their event indicator is reported to the importer (ME) or to CVODE's
 * root finder (CS).
 *
 * Discrete states (variables assigned in when sample(...) equations) change only at the sample
 * instants start + k*interval: there the runtime evaluates the model with the values held just
 * before (relations frozen), copies the variables read through pre() into pre[], applies the
 * updates of the active samples and evaluates again in event mode.
 */
#ifndef BBW_MODEL_H
#define BBW_MODEL_H

#include <stddef.h>

typedef struct {
    double time;        /* [s] */
    double *r;          /* all variables, by index */
    double *pre;        /* left limits pre(v) of the variables the discrete updates read */
    int *relation;      /* frozen relation values */
    int event_mode;     /* nonzero: relations take their current value */
    double *work;       /* scratch for algebraic loops: model_largest_loop * (model_largest_loop + 3) */
    size_t *pivot;      /* scratch for algebraic loops: model_largest_loop */
    const char *failure; /* set by model_evaluate when an algebraic loop did not converge */
    int *when_pre;      /* value of each when-branch condition before the current event step */
    int initial;        /* initial(): 1 during initialization and its event iteration */
    int terminal;       /* terminal(): 1 from fmi2Terminate on */
    const char *terminate_message; /* set by terminate() in a function: the simulation should end */
} ModelData;

/* Access rules of a variable (what fmi2Set* may do with it). */
enum VariableKind {
    KIND_PARAMETER = 0,       /* causality parameter: settable before initialization ends */
    KIND_CALCULATED = 1,      /* calculated parameter: never settable */
    KIND_INPUT = 2,           /* input: settable at any time */
    KIND_EXACT_START = 3,     /* state with initial="exact": settable before initialization ends */
    KIND_COMPUTED = 4         /* everything else: never settable */
};

extern const char model_guid[];
extern const size_t model_n_variables;
extern const size_t model_n_reals;            /* Reals are r[0 .. model_n_reals-1] */
extern const size_t model_n_states;
extern const size_t model_n_relations;
extern const size_t model_largest_loop;
extern const size_t model_n_integers;
extern const size_t model_n_booleans;
extern const size_t model_n_samples;          /* sample(start, interval) clocks */
extern const size_t model_n_pre;              /* entries of ModelData.pre */
extern const size_t model_state_index[];      /* model_n_states entries (at least one) */
extern const size_t model_derivative_index[]; /* same order */
extern const double model_state_nominal[];
extern const size_t model_integer_index[];    /* Integer value reference -> index in r */
extern const size_t model_boolean_index[];    /* Boolean value reference -> index in r */
extern const unsigned char model_variable_kind[]; /* enum VariableKind, by index in r */
extern const char *const model_variable_name[];

/* Start values of parameters, inputs and exactly initialized states. */
void model_set_start_values(ModelData *m);
/* Calculated parameters and start values that depend on parameters. */
void model_compute_parameters(ModelData *m, int initialize_states);
/* The initialization system (initialization.py): the states and parameters it computes, from
 * the parameters, the fixed start values and the inputs; 0 on success (else m->failure says why). */
int model_initialize(ModelData *m);
/* All unknowns from time, states, inputs and parameters; 0 on success. */
int model_evaluate(ModelData *m);
/* model_n_relations event indicators from the current values. */
void model_event_indicators(ModelData *m, double *z);
/* Start time and interval [s] of each sample clock (from the parameters). */
void model_samples(ModelData *m, double *start, double *interval);
/* pre[] from the current values. */
void model_store_pre(ModelData *m);
/* The discrete updates of the clocks with active[i] nonzero, from pre[] and the parameters. */
void model_sample_update(ModelData *m, const int *active);

/* When-equations on state and time events (runtime/events.c iterates them):
 * model_when_conditions stores each branch's condition in when_pre (no branch fires);
 * model_when_update fires each chain's first branch whose condition became true (now and not
 * when_pre), assigning its discrete variables and reinitializing its states from the values
 * before the branch and pre[], then stores the conditions; bit 0 of the result: a branch fired,
 * bit 1: a state was reinitialized. */
extern const size_t model_n_when_branches;
void model_when_conditions(ModelData *m);
int model_when_update(ModelData *m);

/* terminate("message") in a user-defined function: the first request of an evaluation is kept; the
 * runtime re-evaluates at accepted points (fmi2CompletedIntegratorStep, fmi2NewDiscreteStates, the
 * end of fmi2DoStep) and ends the simulation there with the message (terminateSimulation in Model
 * Exchange; fmi2Discard with fmi2Terminated true in Co-Simulation). */
static inline void model_request_terminate(ModelData *m, const char *message)
{
    if (m->terminate_message == NULL) {
        m->terminate_message = message;
    }
}

/* Relation i with current value now: re-evaluated in event mode, frozen otherwise. */
static inline int model_relation(ModelData *m, size_t i, int now)
{
    if (m->event_mode) {
        m->relation[i] = now;
    }
    return m->relation[i];
}

/* Event indicator of relation i (true_when_positive: > or >=) with raw = lhs - rhs.
 *
 * The indicator is shifted by a hysteresis band away from the relation's current value, so it
 * changes sign only once lhs has passed rhs by the band: evaluated there in event mode, the
 * relation takes its new value for certain, even if the root finder put the event exactly on
 * lhs == rhs (where the relation would otherwise keep its old value, and the crossing be lost). */
#define MODEL_HYSTERESIS 1e-10
static inline double model_indicator(const ModelData *m, size_t i, double lhs, double rhs, int true_when_positive)
{
    double band = MODEL_HYSTERESIS * (1.0 + (lhs < 0 ? -lhs : lhs) + (rhs < 0 ? -rhs : rhs));
    double towards_true = true_when_positive ? 1.0 : -1.0;
    return (lhs - rhs) + towards_true * (m->relation[i] ? band : -band);
}

/* Directional derivatives at the current point (model_evaluate done): d[] holds a tangent per
 * variable, seeded at states and inputs (zero elsewhere); on return the tangents of every unknown.
 * 0 on success. */
int model_directional(ModelData *m, double *d);

/* Newton's method for an algebraic loop of n unknowns r[index[k]]. residual writes n values,
 * jacobian n*n values row-major (d residual_i / d unknown_j). Returns 0 on convergence. */
typedef void (*LoopFunction)(ModelData *m, double *out);
int model_solve_loop(ModelData *m, size_t n, const size_t *index, const double *nominal,
                     LoopFunction residual, LoopFunction jacobian, int linear);

#endif
