"""ctypes binding of the closed-loop kernel (``c/kernel.h``): the structures and the three calls.

``KernelPlant`` owns one FMU instance inside the kernel; it is created once per FMU and process
and reused for every run (fmi2Reset between runs), so repeated evaluations allocate nothing in C.
"""

from __future__ import annotations

import ctypes
import functools
from ctypes import POINTER, c_char, c_char_p, c_double, c_int, c_long, c_size_t, c_uint, c_void_p

import numpy as np

from orchestrator.loop.fastloop.build import kernel_library
from orchestrator.loop.fastloop.plant import PlantFMU

MAX_OUTPUTS = 16
MESSAGE = 512

VALVES, MOTOR = 0, 1
"""enum bbw_kind."""
START_RHS, LAST_STEP = 0, 1
"""enum bbw_predictor."""
OK, NONFINITE_MEASUREMENT, FORCE_LIMIT, NONFINITE_CONTROL, INTEGRATION_FAILED, FMU_ERROR, BAD_PROBLEM = range(7)
"""enum bbw_status."""


class Problem(ctypes.Structure):
    """bbw_problem: one closed-loop run (see kernel.h for every field's unit)."""

    _fields_ = [("kind", c_int), ("n_steps", c_int), ("h", c_double), ("target", c_double),
                ("ramp_rate", c_double),
                ("n_params", c_int), ("param_refs", POINTER(c_uint)), ("param_values", POINTER(c_double)),
                ("n_inputs", c_int), ("input_refs", POINTER(c_uint)),
                ("n_outputs", c_int), ("output_refs", POINTER(c_uint)),
                ("n_states", c_int), ("state_scale", POINTER(c_double)),
                ("n_controllers", c_int), ("controllers", POINTER(c_double)),
                ("friction_on", c_int), ("friction", c_double * 6), ("friction_band", c_double),
                ("omega_approach", c_double), ("contact_force", c_double), ("approach_on", c_int), ("deadband", c_double), ("force_limit", c_double),
                ("newton_tol", c_double), ("newton_max_iter", c_int), ("max_splits", c_int),
                ("stage_predictor", c_int), ("refresh_iterations", c_int), ("retry_iterations", c_int),
                ("stop_on", c_int), ("driver_gain", c_double), ("demand", c_double), ("rise_time", c_double),
                ("v_stop", c_double), ("v_output", c_int), ("slip_output", c_int), ("slip_on", c_int),
                ("slip_every", c_int), ("slip_target", c_double), ("slip_road", c_double * 3), ("slip_controller", POINTER(c_double)),
                ("slip_rest", POINTER(c_double)), ("slip_cutoff", c_double), ("slip_low_force", c_double),
                ("hold_on", c_int), ("hold_valves", c_double * 4), ("hold_rest", POINTER(c_double))]


class Outcome(ctypes.Structure):
    """bbw_outcome: status, where the run stopped, the offending values and the work done."""

    _fields_ = [("status", c_int), ("step", c_int), ("values", c_double * MAX_OUTPUTS),
                ("rhs_evaluations", c_long), ("jacobian_evaluations", c_long), ("state_events", c_long),
                ("message", c_char * MESSAGE)]


@functools.cache
def _library() -> ctypes.CDLL:
    lib = ctypes.CDLL(str(kernel_library()))
    lib.bbw_open.restype = c_void_p
    lib.bbw_open.argtypes = [c_char_p, c_char_p, c_int, c_int, c_char_p, c_size_t]
    lib.bbw_run.restype = c_int
    lib.bbw_run.argtypes = [c_void_p, POINTER(Problem), POINTER(c_double), c_int, POINTER(Outcome)]
    lib.bbw_close.restype = None
    lib.bbw_close.argtypes = [c_void_p]
    lib.bbw_control_sequence.restype = c_int
    lib.bbw_control_sequence.argtypes = [POINTER(Problem), POINTER(c_double), c_int, POINTER(c_double), POINTER(c_int)]
    return lib


def control_sequence(problem: Problem, measured: np.ndarray, signals: np.ndarray) -> tuple[int, int]:
    """bbw_control_sequence: the controllers over ``measured`` (C-contiguous float64, one row per
    sample) into ``signals``; returns (status, failing sample or -1)."""
    if not (measured.flags.c_contiguous and signals.flags.c_contiguous and measured.dtype == signals.dtype == np.float64
            and measured.shape[0] == signals.shape[0]):
        raise ValueError("measured and signals must be C-contiguous float64 arrays with one row per sample")
    failing = c_int(-1)
    status = _library().bbw_control_sequence(ctypes.byref(problem), measured.ctypes.data_as(POINTER(c_double)),
                                             measured.shape[0], signals.ctypes.data_as(POINTER(c_double)),
                                             ctypes.byref(failing))
    return status, failing.value


def uints(values) -> ctypes.Array:
    """A C unsigned int array of ``values``."""
    return (c_uint * len(values))(*values)


def doubles(values) -> ctypes.Array:
    """A C double array of ``values``."""
    return (c_double * len(values))(*values)


class KernelPlant:
    """One Model Exchange instance of a plant FMU inside the kernel."""

    def __init__(self, fmu: PlantFMU):
        self.fmu = fmu
        lib = _library()
        message = ctypes.create_string_buffer(MESSAGE)
        with fmu.library() as path:       # dlopen maps it; the file may go once bbw_open returns
            self.handle = lib.bbw_open(path.encode(), fmu.guid.encode(), len(fmu.states), fmu.n_indicators, message,
                                       MESSAGE)
        if not self.handle:
            raise RuntimeError(f"cannot open {fmu.archive} for the fast closed loop: {message.value.decode()}; "
                               f"rebuild the FMUs with `make fmus`")

    def run(self, problem: Problem, rows: np.ndarray) -> Outcome:
        """Run ``problem`` recording into ``rows`` (C-contiguous float64, (n_steps + 1) x columns)."""
        if not (rows.flags.c_contiguous and rows.dtype == np.float64 and rows.shape[0] == problem.n_steps + 1):
            raise ValueError("rows must be a C-contiguous float64 array with n_steps + 1 rows")
        if not self.handle:
            raise RuntimeError(f"the fast closed loop's instance of {self.fmu.archive.name} is closed")
        outcome = Outcome()
        _library().bbw_run(self.handle, ctypes.byref(problem), rows.ctypes.data_as(POINTER(c_double)),
                           rows.shape[1], ctypes.byref(outcome))
        return outcome

    def close(self) -> None:
        """Free the FMU instance (the object is unusable afterwards)."""
        if self.handle:
            _library().bbw_close(self.handle)
            self.handle = None
