"""The plants the Python master drives: the ``Plant`` protocol and the reference plants.

A plant is reset with parameters, given inputs, advanced one communication step and read. The
reference plants integrate the project's reference equations between samples by a fixed-step
L-stable SDIRK with the inputs held (zero-order hold): ``ReferencePlant`` for an actuator
(``orchestrator.physics.reference``), ``CornerPlant`` for an actuator braking the one-wheel vehicle
(``orchestrator.physics.corner``). ``fmi.plant.FMUPlant`` implements the same four methods over an
actuator FMU.
"""

from __future__ import annotations

from typing import Mapping, Protocol

import numpy as np

from orchestrator.physics.corner import corner_equations, initial_state, vehicle_values
from orchestrator.physics.reference import equations
from orchestrator.physics.roads import Road
from orchestrator.physics.stiff import Sdirk3

SUBSTEPS = 1
"""Integration steps of the reference plant per communication step (see tests/test_closed_loop_accuracy)."""


class Plant(Protocol):
    """What the master needs from a plant (the reference model, an FMU)."""

    actuator: str

    def reset(self, params: Mapping[str, float]) -> None:
        """Back to rest at t = 0 with the physical parameters ``params``: checked values (check_values) [SI]."""

    def set_inputs(self, values: Mapping[str, float]) -> None:
        """Inputs held over the next step: V_in [V], or u_b and u_d [1]."""

    def do_step(self, h: float) -> None:
        """Advance the plant by h [s]; IntegrationError when it cannot."""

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
        """Back to rest at t = 0; ``params``: checked values (check_values) of the actuator [SI]."""
        self.params = dict(params)
        self.x = np.zeros(len(self.equations.states))
        self.inputs = {name: 0.0 for name, _ in self.equations.inputs}
        self.integrator.reset()

    def set_inputs(self, values: Mapping[str, float]) -> None:
        """Inputs held over the next step: V_in [V], or u_b and u_d [1]; ValueError for an unknown name."""
        unknown = set(values) - set(self.inputs)
        if unknown:
            raise ValueError(f"{self.actuator} has no input(s) {sorted(unknown)}; inputs: {sorted(self.inputs)}")
        self.inputs.update({k: float(v) for k, v in values.items()})

    def do_step(self, h: float) -> None:
        """Advance by h [s] in ``substeps`` SDIRK3 steps; IntegrationError when they do not converge."""
        u, p, rhs = dict(self.inputs), self.params, self.equations.derivatives
        f = lambda x: rhs(x, u, p)  # noqa: E731 - the inputs are frozen for this step
        for _ in range(self.substeps):
            self.x = self.integrator.step(f, self.x, h / self.substeps)

    def measurements(self) -> dict[str, float]:
        """The equations' outputs at the current state and inputs."""
        return self.equations.signals(self.x, self.inputs, self.params)


class CornerPlant(ReferencePlant):
    """The corner (actuator and one-wheel vehicle) as a ``Plant``: SDIRK3 steps with zero-order-hold inputs.

    ``reset(params)`` takes the actuator's parameters (what ``closed_loop.run`` passes); the
    vehicle's and the road come with the constructor (checked there, ``corner.vehicle_values``).
    ``measurements()`` adds the vehicle's outputs (VEHICLE_OUTPUTS and E_bearing) to the actuator's."""

    def __init__(self, actuator: str, vehicle: Mapping[str, float] | None = None,
                 road: str | Road | None = None, substeps: int = SUBSTEPS):
        super().__init__(actuator, substeps)
        self.vehicle = vehicle_values(vehicle, road)
        self.equations = corner_equations(actuator)
        self.x = np.zeros(len(self.equations.states))
        self.integrator = Sdirk3(np.asarray(self.equations.state_scale, dtype=float))

    def reset(self, params: Mapping[str, float]) -> None:
        """Back to t = 0, the vehicle at v_start; ``params``: checked values (check_values) of the actuator."""
        super().reset(params)
        self.params = self.params | self.vehicle
        self.x = initial_state(self.actuator, self.params)
