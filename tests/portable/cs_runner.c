/* A minimal FMI 2.0 Co-Simulation master, compiled for Linux (dlopen) and, with mingw-w64, for
 * Windows (LoadLibraryA), so that tests/test_fmu_portable.py can run an FMU's win64 DLL under wine
 * and its linux64 binary with the same master and compare the two.
 *
 *   cs_runner LIBRARY GUID STOP_TIME STEP OUTPUT_VR [INPUT_VR:TIME:VALUE ...]
 *
 * Each input entry sets Real INPUT_VR to VALUE from TIME [s] on (entries of one input in time
 * order; the last one due is set, once per communication point). At every communication point k*STEP the due inputs are set, Real OUTPUT_VR is
 * printed ("time value", %.17g) and the FMU steps by STEP, as modelica_compiler.harness does.
 * Exit status 1, with the reason on stderr, when a call fails.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "fmi2Functions.h"

#if defined(_WIN32)
#include <windows.h>
typedef HMODULE Library;
static Library open_library(const char *path) { return LoadLibraryA(path); }
static void *find_symbol(Library library, const char *name) { return (void *)GetProcAddress(library, name); }
#else
#include <dlfcn.h>
typedef void *Library;
static Library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *find_symbol(Library library, const char *name) { return dlsym(library, name); }
#endif

#define MAX_INPUTS 64

typedef struct {
    fmi2ValueReference vr;
    double time;
    double value;
} InputChange;

static void logger(fmi2ComponentEnvironment environment, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    va_list arguments;
    (void)environment;
    fprintf(stderr, "%s [%s] status %d: ", instance, category, (int)status);
    va_start(arguments, message);
    vfprintf(stderr, message, arguments);
    va_end(arguments);
    fputc('\n', stderr);
}

static void *symbol(Library library, const char *name)
{
    void *address = find_symbol(library, name);
    if (address == NULL) {
        fprintf(stderr, "the library exports no %s\n", name);
        exit(1);
    }
    return address;
}

static void check(fmi2Status status, const char *call)
{
    if (status > fmi2Warning) {
        fprintf(stderr, "%s returned status %d\n", call, (int)status);
        exit(1);
    }
}

int main(int argc, char **argv)
{
    if (argc < 6 || argc - 6 > MAX_INPUTS) {
        fprintf(stderr, "usage: %s LIBRARY GUID STOP_TIME STEP OUTPUT_VR [INPUT_VR:TIME:VALUE ...] (at most %d)\n",
                argv[0], MAX_INPUTS);
        return 2;
    }
    Library library = open_library(argv[1]);
    if (library == NULL) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 1;
    }
    double stop_time = atof(argv[3]);
    double step = atof(argv[4]);
    fmi2ValueReference output = (fmi2ValueReference)strtoul(argv[5], NULL, 10);
    InputChange inputs[MAX_INPUTS];
    int n_inputs = argc - 6;
    for (int i = 0; i < n_inputs; i++) {
        unsigned long vr;
        if (sscanf(argv[6 + i], "%lu:%lf:%lf", &vr, &inputs[i].time, &inputs[i].value) != 3) {
            fprintf(stderr, "input %s is not VR:TIME:VALUE\n", argv[6 + i]);
            return 2;
        }
        inputs[i].vr = (fmi2ValueReference)vr;
    }

    fmi2InstantiateTYPE *instantiate = (fmi2InstantiateTYPE *)symbol(library, "fmi2Instantiate");
    fmi2SetupExperimentTYPE *setup = (fmi2SetupExperimentTYPE *)symbol(library, "fmi2SetupExperiment");
    fmi2EnterInitializationModeTYPE *enter = (fmi2EnterInitializationModeTYPE *)symbol(library,
                                                                                        "fmi2EnterInitializationMode");
    fmi2ExitInitializationModeTYPE *leave = (fmi2ExitInitializationModeTYPE *)symbol(library,
                                                                                      "fmi2ExitInitializationMode");
    fmi2SetRealTYPE *set_real = (fmi2SetRealTYPE *)symbol(library, "fmi2SetReal");
    fmi2GetRealTYPE *get_real = (fmi2GetRealTYPE *)symbol(library, "fmi2GetReal");
    fmi2DoStepTYPE *do_step = (fmi2DoStepTYPE *)symbol(library, "fmi2DoStep");
    fmi2TerminateTYPE *terminate = (fmi2TerminateTYPE *)symbol(library, "fmi2Terminate");
    fmi2FreeInstanceTYPE *free_instance = (fmi2FreeInstanceTYPE *)symbol(library, "fmi2FreeInstance");

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component fmu = instantiate("runner", fmi2CoSimulation, argv[2], "", &callbacks, fmi2False, fmi2False);
    if (fmu == NULL) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        return 1;
    }
    check(setup(fmu, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
    check(enter(fmu), "fmi2EnterInitializationMode");
    check(leave(fmu), "fmi2ExitInitializationMode");
    long n_steps = (long)(stop_time / step + 0.5);
    for (long k = 0; k <= n_steps; k++) {
        double t = (double)k * step;
        for (int i = 0; i < n_inputs; i++) {
            /* One fmi2SetReal per input, with the value of its last entry due. */
            int first_of_vr = 1, due = -1;
            for (int j = 0; j < n_inputs; j++) {
                if (inputs[j].vr == inputs[i].vr) {
                    first_of_vr &= j >= i;
                    due = inputs[j].time <= t ? j : due;
                }
            }
            if (first_of_vr && due >= 0) {
                check(set_real(fmu, &inputs[due].vr, 1, &inputs[due].value), "fmi2SetReal");
            }
        }
        double value;
        check(get_real(fmu, &output, 1, &value), "fmi2GetReal");
        printf("%.17g %.17g\n", t, value);
        if (k < n_steps) {
            check(do_step(fmu, t, step, fmi2True), "fmi2DoStep");
        }
    }
    check(terminate(fmu), "fmi2Terminate");
    free_instance(fmu);
    return 0;
}
