"""Fixed-communication-step closed loop: a plant, the sampled controllers and a reference.

The plant side is a small protocol (``Plant``): reset with parameters, set inputs, advance one
communication step, read measurements. ``ReferencePlant`` implements it with the project's
reference equations (``orchestrator.physics.reference``), integrated between samples by a fixed-step
L-stable SDIRK with the inputs held (zero-order hold); an FMU plant can implement the same four
methods. At each sample t_k the master reads the measurements, runs the controllers from the
outside in and applies their outputs over [t_k, t_k+1).
"""

from __future__ import annotations

import time
from typing import Mapping, Protocol

import numpy as np
import pandas as pd

from orchestrator import ACTUATORS
from orchestrator.control.cascade import CascadeDesign, design
from orchestrator.control.discrete import (
    APPROACH_SPEED, CONTROL_RATE, EHB_DEADBAND, ClearanceApproach, FrictionFeedforward, SampledController,
    sampled_controllers)
from orchestrator.control.plants import force_per_angle
from orchestrator.loop.frame import (
    ClosedLoopFailure, ClosedLoopRun, control_failure, frame_columns, internal_units, measurement_failure,
    plant_units)
from orchestrator.physics.parameters import check_values
from orchestrator.physics.reference import equations
from orchestrator.physics.scenarios import Scenario
from orchestrator.physics.stiff import IntegrationError, Sdirk3

WALL_BUDGET = 300.0
"""Wall time [s] a closed loop may take before it fails (the Python reference loop takes 2-6 s on
this machine for a 2 s scenario; a run past this is a stiff model crawling, not a result coming)."""
SUBSTEPS = 1
"""Integration steps of the reference plant per communication step (see tests/test_closed_loop_accuracy)."""


class Plant(Protocol):
    """What the master needs from a plant (the reference model here, an FMU later)."""

    actuator: str

    def reset(self, params: Mapping[str, float]) -> None:
        """Back to rest at t = 0 with the given physical parameters (SI)."""

    def set_inputs(self, values: Mapping[str, float]) -> None:
        """Inputs held over the next step: V_in [V], or u_b and u_d [1]."""

    def do_step(self, h: float) -> None:
        """Advance the plant by h [s]."""

    def measurements(self) -> dict[str, float]:
        """F_cl [N], P_usage [W], E_usage [J] and I_m [A], omega_m [rad/s] (or P_cyl [Pa])."""


class ReferencePlant:
    """The reference equations as a ``Plant``, SDIRK3 steps with zero-order-hold inputs."""

    def __init__(self, actuator: str, substeps: int = SUBSTEPS):
        self.actuator = actuator
        self.equations = equations(actuator)
        self.substeps = substeps
        self.params: dict[str, float] = {}
        self.inputs = {name: 0.0 for name, _ in self.equations.inputs}
        self.x = np.zeros(len(self.equations.states))
        self.integrator = Sdirk3(np.asarray(self.equations.state_scale, dtype=float))

    def reset(self, params: Mapping[str, float]) -> None:
        self.params = check_values(self.actuator, dict(params))
        self.x = np.zeros(len(self.equations.states))
        self.inputs = {name: 0.0 for name, _ in self.equations.inputs}
        self.integrator.reset()

    def set_inputs(self, values: Mapping[str, float]) -> None:
        unknown = set(values) - set(self.inputs)
        if unknown:
            raise ValueError(f"{self.actuator} has no input(s) {sorted(unknown)}; inputs: {sorted(self.inputs)}")
        self.inputs.update({k: float(v) for k, v in values.items()})

    def do_step(self, h: float) -> None:
        u, p, rhs = dict(self.inputs), self.params, self.equations.derivatives
        f = lambda x: rhs(x, u, p)  # noqa: E731 - the inputs are frozen for this step
        for _ in range(self.substeps):
            self.x = self.integrator.step(f, self.x, h / self.substeps)

    def measurements(self) -> dict[str, float]:
        return self.equations.signals(self.x, self.inputs, self.params)


def run(actuator: str, params: Mapping[str, float], scenario: Scenario, *, plant: Plant | None = None,
        rate: float = CONTROL_RATE, controller_design: CascadeDesign | None = None,
        compensate_friction: bool = True, wall_budget: float = WALL_BUDGET) -> ClosedLoopRun:
    """Run ``actuator`` with parameters ``params`` through ``scenario`` at ``rate`` [Hz].

    The controllers are designed for ``params`` unless ``controller_design`` is given. Raises
    ValueError for bad input and ClosedLoopFailure when the loop diverges or takes more than
    ``wall_budget`` seconds.
    """
    if actuator not in ACTUATORS:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
    p = check_values(actuator, dict(params))
    cascade = controller_design or design(actuator, p)
    controllers = sampled_controllers(cascade, rate)
    plant = plant or ReferencePlant(actuator)
    plant.reset(p)
    h = 1.0 / rate
    n = int(round(scenario.duration * rate))
    if actuator == "EHB":
        step = _ehb_step
    else:
        friction, approach = motor_aids(actuator, p, compensate_friction)
        step = lambda c, F_ref, y: _motor_step(c, F_ref, y, friction, approach)  # noqa: E731
    internal_names = [name for name, _ in internal_units(actuator)]
    input_names = [name for name, _ in plant_units(actuator, "inputs")]
    output_names = [name for name, _ in plant_units(actuator, "outputs")]
    rows = []
    deadline = time.monotonic() + wall_budget
    for k in range(n + 1):
        t = k * h
        if time.monotonic() > deadline:
            raise ClosedLoopFailure(f"{actuator} closed loop stopped at t = {t:.4f} s of {scenario.duration:g} s: "
                                    f"over its wall-time budget of {wall_budget:g} s (the plant integrates too "
                                    f"slowly at these parameters)")
        y = plant.measurements()
        F_ref = scenario.reference(t)
        failure = measurement_failure(actuator, t, y)
        if failure:
            raise failure
        with np.errstate(over="ignore", invalid="ignore"):
            inputs, internal = step(controllers, F_ref, y)
        failure = control_failure(actuator, t, inputs | internal)
        if failure:
            raise failure
        plant.set_inputs(inputs)
        y = plant.measurements()        # power with the inputs now applied
        rows.append((t, F_ref, *(internal[c] for c in internal_names), *(inputs[c] for c in input_names),
                     *(y[c] for c in output_names)))
        if k < n:
            try:
                plant.do_step(h)
            except IntegrationError as err:
                raise ClosedLoopFailure(f"{actuator} plant integration failed at t = {t:.4f} s: {err}") from err
    return ClosedLoopRun(actuator, scenario, pd.DataFrame(rows, columns=frame_columns(actuator)))


def motor_aids(actuator: str, p: Mapping[str, float],
               compensate_friction: bool = True) -> tuple[FrictionFeedforward | None, ClearanceApproach]:
    """The friction feed-forward (None when not compensated) and clearance approach of a motor actuator."""
    friction = (FrictionFeedforward(p["C"], p["G"], p["tau_s"], p["omega_s"], p["j"], p["K_t"])
                if compensate_friction else None)
    return friction, ClearanceApproach(APPROACH_SPEED * p["K_cal"] / force_per_angle(actuator, p),
                                       enabled=p["x_0"] > 0)


def _motor_step(controllers: list[SampledController], F_ref: float, y: Mapping[str, float],
                friction: FrictionFeedforward | None, approach: ClearanceApproach):
    current, speed, force = controllers
    error = F_ref - y["F_cl"]
    if approach.active(F_ref, y["F_cl"]):
        force.reset()
        omega_ref = approach.omega_approach
    else:
        _, omega_ref = force.step(error)
    I_ff = friction.current(error, y["F_cl"], y["omega_m"]) if friction else 0.0
    _, I_ref = speed.step(omega_ref - y["omega_m"], I_ff)
    _, V_in = current.step(I_ref - y["I_m"])
    return {"V_in": V_in}, {"omega_ref": omega_ref, "I_ref": I_ref}


def _ehb_step(controllers: list[SampledController], F_ref: float, y: Mapping[str, float], hold=None):
    """Fig. 5's valve loop; ``hold`` (a ``vehicle.abs.ValveHold``, while a slip loop is engaged only)
    sets the controller's state while the dead band holds the valves closed, and otherwise passes the
    duty through one valve at a time."""
    (force,) = controllers
    error = F_ref - y["F_cl"]
    u, u_b = force.step(error)
    if abs(error) < EHB_DEADBAND:       # Fig. 5: hold the pressure with both valves closed
        if hold is not None:
            force.x = hold.state(y["P_cyl"])
        return {"u_b": 0.0, "u_d": 0.0}, {"u_ctrl": u}
    if hold is not None:
        u_b, u_d = hold.valves(u_b, y["P_cyl"])
        return {"u_b": u_b, "u_d": u_d}, {"u_ctrl": u}
    return {"u_b": u_b, "u_d": 1.0 - u_b}, {"u_ctrl": u}
