"""The stop in the compiled closed loop: the kernel of ``orchestrator.loop.fastloop`` over a corner FMU.

``run_stop(actuator, params, stop)`` takes the same inputs as ``loop.run_stop`` and returns the same
``StopRun`` (same frame columns, same metrics), the whole loop (driver, slip controller, cascade,
SDIRK3 over the corner FMU's Model Exchange interface) in C: ``fastloop/c/loop.c``'s stop fields
(``stop_on``, the driver's gain, demand and rise time, the slip controller and its rest state).
The controllers are designed and discretized here in Python, exactly as for ``loop.run_stop``.

``control_sequence`` drives the C outer loop and cascade without a plant over given measurements,
so a test holds them to ``abs.SlipLoop`` and the Python cascade sample for sample.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd

from orchestrator.control.cascade import CascadeDesign
from orchestrator.control.discrete import CONTROL_RATE, sampled_controllers
from orchestrator.control import slip as slip_control
from orchestrator.loop.fastloop import kernel
from orchestrator.loop.fastloop.loop import kernel_plant, kernel_problem, pack_controllers, run_kernel
from orchestrator.loop.stop import StopRun, StopSetup, prepare, stop_columns
from orchestrator.loop.stop_metrics import stop_metrics
from orchestrator.physics.corner import VEHICLE_OUTPUTS
from orchestrator.physics.plant_signals import plant_units
from orchestrator.physics.scenarios import Scenario
from orchestrator.physics.stop import V_STOP

RETRY_ITERATIONS = 30
"""Newton iterations of the stop's last try of a step before it is halved (bbw_problem.retry_iterations).
The corner's stages can converge slowly, not diverge: with stiff.py's 6 iterations and then halving,
the EHB's full-braking stop on snow with ABS (paper_nl) halved 308,000 of its 315,000 steps and cost
154 model evaluations per sample; with 30 iterations first, 5,600 steps are halved, 60 evaluations
per sample (measured minutes apart at the same load: 95 s against 25 s). Both are Newton solutions to the
same tolerance, but a stop under ABS amplifies differences that small: its energy moved by 1.4e-4
relative, its stopping distance by 1.7e-6, its peak power (a spike) by 13 %. No other loop of the
kernel retries. The stops keep stiff.py's Newton start (not loop.NEWTON_START's): the motors' last-step
start moved test_vehicle_abs_stops's compiled EMB stop 3 samples (brake work 5.7e-4) from the Python
stop, beyond their agreement, since a slip-loop decision turns on differences that small."""


def corner_outputs(actuator: str) -> list[str]:
    """The corner outputs the kernel reads, in its order: the actuator's, then the vehicle's."""
    return [n for n, _ in plant_units(actuator, "outputs")] + [n for n, _ in VEHICLE_OUTPUTS]


def _stop_problem(setup: StopSetup, rate: float, fmu) -> kernel.Problem:
    """The kernel's problem of a stop (``fmu`` None: controllers only, for ``control_sequence``)."""
    duration = setup.n_steps / rate
    controllers = sampled_controllers(setup.cascade, rate)
    params = setup.params | setup.vehicle if fmu else setup.params
    problem = kernel_problem(setup.actuator, params, Scenario("stop", duration=duration), rate, controllers, True, fmu)
    outputs = corner_outputs(setup.actuator)
    if not fmu:     # the controller-only problem reads every output the stop reads
        problem.n_outputs = len(outputs)
    stop = setup.stop
    problem.stop_on = 1
    problem.retry_iterations = RETRY_ITERATIONS
    problem.stage_predictor = kernel.START_RHS    # stiff.py's start in the corners (RETRY_ITERATIONS says why)
    problem.refresh_iterations = 0
    problem.driver_gain = setup.driver_gain
    problem.demand = stop.demand
    problem.rise_time = stop.rise_time
    problem.v_stop = V_STOP
    problem.v_output = outputs.index("v")
    problem.slip_output = outputs.index("slip")
    if setup.slip:
        loop = slip_control.sampled(setup.slip, rate)
        problem.slip_on = 1
        problem.slip_every = loop.every
        problem.slip_target = loop.error.target
        problem.slip_road[:] = [loop.error.c1, loop.error.c2, loop.error.c3]
        problem.slip_controller = kernel.doubles(pack_controllers([loop.controller]))
        problem.slip_rest = kernel.doubles(loop.rest)
        problem.slip_cutoff = loop.cutoff
        problem.slip_low_force = loop.low_speed_force
        if setup.actuator == "EHB":
            hold = slip_control.valve_hold(setup.params, controllers[0])
            problem.hold_on = 1
            problem.hold_valves[:] = [hold.S_b, hold.S_d, hold.P_in, hold.dp_smooth]
            problem.hold_rest = kernel.doubles(hold.rest)
    return problem


def run_stop(actuator: str, params: Mapping[str, float], stop, *, vehicle: Mapping[str, float] | None = None,
             controller_design: CascadeDesign | None = None, rate: float = CONTROL_RATE,
             fmu: Path | None = None) -> StopRun:
    """``loop.run_stop`` in the kernel, on ``fmu`` (default ``fmus/<actuator>Corner.fmu``, ``make fmus``).

    Raises ValueError for bad input (before any simulation) and ClosedLoopFailure when the loop
    diverges or the plant fails."""
    setup = prepare(actuator, params, stop, vehicle=vehicle, controller_design=controller_design, rate=rate)
    plant = kernel_plant(actuator, fmu, True)
    problem = _stop_problem(setup, rate, plant.fmu)
    columns = stop_columns(actuator)
    rows, outcome, _ = run_kernel(actuator, plant, problem, len(columns), True)
    frame = pd.DataFrame(rows[:outcome.step + 1], columns=columns)
    return StopRun(actuator, stop, frame, stop_metrics(frame))


def control_sequence(actuator: str, params: Mapping[str, float], stop, measured: np.ndarray, *,
                     vehicle: Mapping[str, float] | None = None, rate: float = CONTROL_RATE) -> tuple[np.ndarray, int, int]:
    """The kernel's stop controllers alone over ``measured`` (row k: the corner's outputs at t_k, in the
    order of ``corner_outputs(actuator)``).

    Returns (signals, status, failing sample): row k of signals is a_demand, F_driver, F_ref, the
    plant inputs and the cascade's internal signals at t_k."""
    setup = prepare(actuator, params, stop, vehicle=vehicle, rate=rate)
    problem = _stop_problem(setup, rate, None)
    measured = np.ascontiguousarray(measured, dtype=float)
    if measured.ndim != 2 or measured.shape[1] != problem.n_outputs:
        raise ValueError(f"measured must have one column per corner output ({corner_outputs(actuator)}), "
                         f"got shape {measured.shape}")
    n_internal = 1 if actuator == "EHB" else 2
    signals = np.zeros((measured.shape[0], 3 + len(plant_units(actuator, "inputs")) + n_internal))
    status, failing = kernel.control_sequence(problem, measured, signals)
    return signals, status, failing
