"""``run``: the closed loop of ``closed_loop.run`` computed by the compiled kernel.

Same inputs, same output (a ``ClosedLoopRun`` whose frame has the same columns, one row per
control sample at the control rate), same failures (``ClosedLoopFailure`` with the same kind of
message). The controllers are designed and discretized in Python exactly as for
``closed_loop.run``; their matrices, limits and anti-windup gains go to the kernel in one array.
"""

from __future__ import annotations

import atexit
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd

from orchestrator import ACTUATORS
from orchestrator.control.cascade import CascadeDesign, design
from orchestrator.control.discrete import (
    CONTACT_FORCE, CONTROL_RATE, EHB_DEADBAND, FRICTION_BAND, SampledController, sampled_controllers)
from orchestrator.control.steps import motor_aids
from orchestrator.errors import ClosedLoopFailure, MachineryFailure
from orchestrator.fmi.plant import FMU_DIRECTORY
from orchestrator.loop.fastloop import kernel
from orchestrator.loop.fastloop.plant import PlantFMU, plant_fmu
from orchestrator.loop.frame import FORCE_LIMIT, ClosedLoopRun, control_failure, frame_columns, measurement_failure
from orchestrator.paths import missing
from orchestrator.physics.corner import VEHICLE_OUTPUTS, vehicle_values
from orchestrator.physics.parameters import check_values
from orchestrator.physics.plant_signals import plant_units
from orchestrator.physics.scenarios import Scenario
from orchestrator.physics import stiff

MISUSE = ("must not be called in the current state", "cannot be set in the current state",
          "unknown value reference", "null array")
"""What the FMU runtime says when it was called wrongly (a machinery failure, not the design's)."""

_PLANTS: dict[tuple[int, str, Path], tuple[tuple[int, int], kernel.KernelPlant]] = {}
"""One kernel instance per (thread, actuator, FMU file), reused by every run of that thread, with
the file's (mtime, size) it was opened for: an FMU rebuilt by `make fmus` is opened afresh. An FMU
instance must never be entered from two threads at once (a Dask worker runs one task per thread);
one instance per thread lets them run in parallel, where a lock would take turns. Each instance
loads its own copy of the FMU's library (``PlantFMU.library``)."""
_PLANTS_LOCK = threading.Lock()
"""Guards ``_PLANTS`` itself (threads add and drop entries)."""


NEWTON_START = {"EHB": (kernel.START_RHS, 0), "EMB": (kernel.LAST_STEP, 3), "EWB": (kernel.LAST_STEP, 0)}
"""Per actuator, where the SDIRK's Newton iteration starts each stage (kernel.h's bbw_predictor) and
after how slow a stage the Jacobian is refreshed (bbw_problem.refresh_iterations; 0: only when Newton
fails, as stiff.py). Chosen by the right-hand-side evaluations per 50 us sample they cost on the
initial set's 2 s step (measured, `python -m orchestrator.bench`): the motor plants' stages are
stiff, so f at the step's start predicts them badly and the last step's stages well (EMB 7.14 -> 4.62,
EWB 6.62 -> 5.17); the EHB's stages jump with the valve commands from sample to sample, so the last step
predicts them worse, and it keeps stiff.py's start (4.49). Newton converges to the same tolerance
either way, so the result moves by less than that tolerance (tests/test_fastloop.py)."""


@dataclass(frozen=True)
class KernelWork:
    """What one kernel run did: its wall time [s], right-hand-side and Jacobian evaluations, and
    the steps split at an event indicator crossing."""

    kernel_s: float
    rhs_evaluations: int
    jacobian_evaluations: int
    state_events: int


def run(actuator: str, params: Mapping[str, float], scenario: Scenario, *, rate: float = CONTROL_RATE,
        controller_design: CascadeDesign | None = None, compensate_friction: bool = True,
        fmu: Path | None = None, vehicle: Mapping[str, float] | None = None, checked: bool = False) -> ClosedLoopRun:
    """Run ``actuator`` with parameters ``params`` through ``scenario`` at ``rate`` [Hz] in the kernel.

    The plant is ``fmu`` (default ``fmus/<actuator>.fmu``, built by ``make fmus``). With ``vehicle``
    (the vehicle's parameters, ``orchestrator.physics.corner.vehicle_values``) the plant is the
    actuator braking the one-wheel vehicle (default ``fmus/<actuator>Corner.fmu``) under the same
    cascade, and the frame gains the vehicle's outputs (``corner_columns``). ``params`` are completed
    and checked (check_values) unless ``checked`` says they already are. Raises ValueError for
    bad input and ClosedLoopFailure when the loop diverges or the plant fails.
    """
    return simulate(actuator, params, scenario, rate=rate, controller_design=controller_design,
                    compensate_friction=compensate_friction, fmu=fmu, vehicle=vehicle, checked=checked)[0]


def simulate(actuator: str, params: Mapping[str, float], scenario: Scenario, *, rate: float = CONTROL_RATE,
             controller_design: CascadeDesign | None = None, compensate_friction: bool = True,
             fmu: Path | None = None, vehicle: Mapping[str, float] | None = None,
             checked: bool = False) -> tuple[ClosedLoopRun, KernelWork]:
    """``run``, and the kernel's work counts (for the benchmark's profile)."""
    if actuator not in ACTUATORS:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
    p = dict(params) if checked else check_values(actuator, dict(params))
    corner = vehicle is not None
    vehicle_p = vehicle_values(vehicle) if corner else {}
    controllers = sampled_controllers(controller_design or design(actuator, p, checked=True), rate)
    plant = kernel_plant(actuator, fmu, corner)
    problem = kernel_problem(actuator, p | vehicle_p, scenario, rate, controllers, compensate_friction, plant.fmu)
    columns = corner_columns(actuator) if corner else frame_columns(actuator)
    rows, outcome, kernel_s = run_kernel(actuator, plant, problem, len(columns), corner)
    work = KernelWork(kernel_s, outcome.rhs_evaluations, outcome.jacobian_evaluations, outcome.state_events)
    return ClosedLoopRun(actuator, scenario, pd.DataFrame(rows, columns=columns, copy=False)), work


def run_kernel(actuator: str, plant: kernel.KernelPlant, problem: kernel.Problem, n_columns: int,
               corner: bool = False) -> tuple[np.ndarray, kernel.Outcome, float]:
    """Run ``problem`` on ``plant`` (of ``kernel_plant``): the recorded rows (one per sample, ``n_columns``
    values each), the kernel's outcome and its wall time [s].

    A run the kernel stopped raises what closed_loop.run raises at the same sample (``kernel_failure``);
    a MachineryFailure also drops the plant instance (one in a state it should not be in is not reused)."""
    rows = np.empty((problem.n_steps + 1, n_columns))
    start = time.perf_counter()
    outcome = plant.run(problem, rows)
    kernel_s = time.perf_counter() - start
    if outcome.status != kernel.OK:
        failure = kernel_failure(actuator, outcome, problem.h, corner)
        if isinstance(failure, MachineryFailure):
            drop_plant(plant)
        raise failure
    return rows, outcome, kernel_s


def corner_columns(actuator: str) -> list[str]:
    """Columns of a corner run's frame: ``frame_columns(actuator)`` and the vehicle's outputs."""
    return frame_columns(actuator) + [f"{name} [{unit}]" for name, unit in VEHICLE_OUTPUTS]


def _output_names(actuator: str, corner: bool) -> list[str]:
    """The plant outputs the kernel reads, in its order: the actuator's, then a corner's vehicle outputs."""
    return [n for n, _ in plant_units(actuator, "outputs")] + ([n for n, _ in VEHICLE_OUTPUTS] if corner else [])


def kernel_plant(actuator: str, fmu: Path | None, corner: bool = False) -> kernel.KernelPlant:
    """This thread's kernel instance of ``fmu`` (default ``fmus/<actuator>.fmu``, or
    ``fmus/<actuator>Corner.fmu`` for a ``corner``), opened on first use."""
    path = (Path(fmu) if fmu else FMU_DIRECTORY / f"{actuator}{'Corner' if corner else ''}.fmu").resolve()
    try:
        stat = path.stat()
    except FileNotFoundError:
        raise FileNotFoundError(missing(path)) from None
    version = (stat.st_mtime_ns, stat.st_size)
    key = (threading.get_ident(), actuator, path)
    live = {t.ident for t in threading.enumerate()}
    with _PLANTS_LOCK:
        entry = _PLANTS.get(key)
        stale = [k for k in _PLANTS if k[0] not in live]          # instances of finished threads
        stale += [key] if entry is not None and entry[0] != version else []    # of a rebuilt FMU
        closing = [_PLANTS.pop(k)[1] for k in stale]
        current = _PLANTS.get(key)
    for plant in closing:
        plant.close()
    if current is not None:
        return current[1]
    plant = kernel.KernelPlant(plant_fmu(actuator, path, corner))
    with _PLANTS_LOCK:
        _PLANTS[key] = (version, plant)
    return plant


def drop_plant(plant: kernel.KernelPlant) -> None:
    """Forget and free ``plant`` (an instance in a state it should not be in is not reused)."""
    with _PLANTS_LOCK:
        for key in [k for k, (_, p) in _PLANTS.items() if p is plant]:
            del _PLANTS[key]
    plant.close()


def open_plants() -> list[kernel.KernelPlant]:
    """The kernel FMU instances this process holds open now (every thread's), a snapshot."""
    with _PLANTS_LOCK:
        return [plant for _, plant in _PLANTS.values()]


@atexit.register
def close_plants() -> None:
    """Free every kernel FMU instance of this process."""
    with _PLANTS_LOCK:
        plants = [plant for _, plant in _PLANTS.values()]
        _PLANTS.clear()
    for plant in plants:
        plant.close()


def kernel_problem(actuator: str, p: Mapping[str, float], scenario: Scenario, rate: float,
                   controllers: list[SampledController], compensate_friction: bool,
                   fmu: PlantFMU | None) -> kernel.Problem:
    """The kernel's description of a run of ``actuator`` through ``scenario`` at ``rate`` [Hz] with the
    sampled ``controllers`` (ctypes keeps the arrays it points to alive with it).

    ``p``: checked values (check_values) of the plant's parameters, set on ``fmu`` (the plant of
    ``kernel_plant``); ``fmu`` None: the controllers, reference and limits only (``control_sequence``)."""
    names = lambda which: [n for n, _ in plant_units(actuator, which)]  # noqa: E731
    param_names = list(p) if fmu else []
    arrays = {
        "param_refs": kernel.uints(fmu.refs(param_names) if fmu else []),
        "param_values": kernel.doubles([p[n] for n in param_names]),
        "input_refs": kernel.uints(fmu.refs(names("inputs")) if fmu else [0] * len(names("inputs"))),
        "output_refs": kernel.uints(fmu.refs(_output_names(actuator, fmu.corner)) if fmu
                                    else [0] * len(names("outputs"))),
        "state_scale": kernel.doubles(fmu.state_scales(p) if fmu else []),
        "controllers": kernel.doubles(pack_controllers(controllers)),
    }
    problem = kernel.Problem(
        kind=kernel.VALVES if actuator == "EHB" else kernel.MOTOR,
        n_steps=int(round(scenario.duration * rate)), h=1.0 / rate, target=scenario.target,
        ramp_rate=scenario.rate,
        n_params=len(param_names), n_inputs=len(arrays["input_refs"]), n_outputs=len(arrays["output_refs"]),
        n_states=len(fmu.states) if fmu else 0, n_controllers=len(controllers),
        deadband=EHB_DEADBAND, force_limit=FORCE_LIMIT, friction_band=FRICTION_BAND,
        newton_tol=stiff.TOLERANCE, newton_max_iter=stiff.MAX_ITERATIONS, max_splits=stiff.MAX_SPLITS,
        stage_predictor=NEWTON_START[actuator][0], refresh_iterations=NEWTON_START[actuator][1], **arrays)
    if actuator != "EHB":
        friction, approach = motor_aids(actuator, p, compensate_friction)
        problem.omega_approach = approach.omega_approach
        problem.contact_force = CONTACT_FORCE
        problem.approach_on = int(approach.enabled)
        if friction is not None:
            problem.friction_on = 1
            problem.friction[:] = [friction.C, friction.G, friction.tau_s, friction.omega_s, friction.j, friction.K_t]
    return problem


def control_sequence(actuator: str, params: Mapping[str, float], scenario: Scenario, measured: np.ndarray, *,
                     rate: float = CONTROL_RATE, controller_design: CascadeDesign | None = None,
                     compensate_friction: bool = True) -> tuple[np.ndarray, int, int]:
    """The kernel's controllers alone, without a plant, over ``measured`` (row k: the plant outputs
    at t_k = k / rate, in the order of ``plant_units(actuator, 'outputs')``).

    Returns (signals, status, failing sample): row k of signals is F_ref(t_k), the plant inputs (V_in;
    or u_b, u_d) and the internal signals (omega_ref, I_ref; or u_ctrl); status is kernel.OK or the
    failure of bbw_run's checks at ``failing sample`` (-1 when none failed; rows from there on are zero)."""
    p = check_values(actuator, dict(params))
    controllers = sampled_controllers(controller_design or design(actuator, p, checked=True), rate)
    problem = kernel_problem(actuator, p, scenario, rate, controllers, compensate_friction, None)
    measured = np.ascontiguousarray(measured, dtype=float)
    if measured.ndim != 2 or measured.shape[1] != problem.n_outputs:
        raise ValueError(f"measured must have one column per plant output "
                         f"({[n for n, _ in plant_units(actuator, 'outputs')]}), got shape {measured.shape}")
    signals = np.zeros((measured.shape[0], 1 + problem.n_inputs + (1 if actuator == "EHB" else 2)))
    status, failing = kernel.control_sequence(problem, measured, signals)
    return signals, status, failing


def pack_controllers(controllers: list[SampledController]) -> list[float]:
    """The sampled controllers as the kernel reads them: per controller n, D, lower, upper, k_aw,
    A (row-major), B, C (kernel.h's layout; the units of each controller's signals)."""
    out: list[float] = []
    for c in controllers:
        A = np.asarray(c.A, dtype=float)
        out += [A.shape[0], c.D, c.lower, c.upper, c.k_aw, *A.ravel(), *c.B, *c.C]
    return out


def kernel_failure(actuator: str, outcome: kernel.Outcome, h: float, corner: bool = False) -> Exception:
    """The kernel's stop (``outcome``, at sample ``outcome.step`` of step ``h`` [s]) as the exception
    closed_loop.run raises at the same sample (the frame module's checks, with the values the kernel
    reports); ``corner``: the plant is a corner FMU (its outputs include the vehicle's)."""
    t = outcome.step * h
    values = list(outcome.values)
    message = outcome.message.decode(errors="replace")
    if outcome.status in (kernel.NONFINITE_MEASUREMENT, kernel.FORCE_LIMIT):
        return measurement_failure(actuator, t, dict(zip(_output_names(actuator, corner), values)))
    if outcome.status == kernel.NONFINITE_CONTROL:
        signal_names = [c.split(" [")[0] for c in frame_columns(actuator)[2:-len(plant_units(actuator, "outputs"))]]
        named = dict(zip(signal_names, values))     # the kernel's order: internal signals, then inputs
        named = {n: named[n] for n, _ in plant_units(actuator, "inputs")} | named   # closed_loop's order
        return control_failure(actuator, t, named)
    if outcome.status == kernel.INTEGRATION_FAILED:
        return ClosedLoopFailure(f"{actuator} plant integration failed at t = {t:.4f} s: {message}")
    if outcome.status == kernel.FMU_ERROR:
        if any(sign in message for sign in MISUSE):
            return MachineryFailure(f"{actuator} plant FMU instance misused at t = {t:.4f} s: {message}")
        return ClosedLoopFailure(f"{actuator} plant FMU failed at t = {t:.4f} s: {message}")
    return ValueError(f"the fast closed loop refused the problem: {message}")
