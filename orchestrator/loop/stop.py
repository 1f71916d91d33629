"""The stop in the Python master: driver demand, optional slip loop, the actuator's cascade, the corner.

Per control sample t_k (the actuators' 20 kHz), as ``closed_loop.run``: read the corner plant's
measurements and check them, compute the driver's force F_driver = ``brake_force_per_deceleration``
times the demanded deceleration, let the slip loop lower it (ABS on), run the actuator's cascade on
the resulting F_ref, apply its inputs and integrate to t_k+1 with them held. The run ends at the
sample where the vehicle speed falls below ``stop.V_STOP`` or at the stop's time limit, whichever
comes first; ``metrics.stop_metrics`` then says whether it stopped.

The plant is any ``plants.Plant`` whose measurements add the vehicle's outputs (v, omega,
slip, x, T_b, E_brake, E_tyre) to the actuator's: the corner reference (``plants.CornerPlant``) or
a corner FMU.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Mapping

import numpy as np
import pandas as pd

from orchestrator import ACTUATORS
from orchestrator.control import slip as slip_control
from orchestrator.control.cascade import CascadeDesign, design
from orchestrator.control.discrete import CONTROL_RATE, sampled_controllers
from orchestrator.control.steps import ehb_step, motor_aids, motor_step
from orchestrator.loop.frame import internal_units
from orchestrator.loop.master import WALL_BUDGET, FailureWords, RowSignals, run_master
from orchestrator.loop.plants import Plant
from orchestrator.loop.stop_metrics import StopMetrics, stop_metrics
from orchestrator.physics.parameters import check_values
from orchestrator.physics.plant_signals import plant_units
from orchestrator.physics.corner import VEHICLE_OUTPUTS, vehicle_values
from orchestrator.physics.stop import V_STOP, Stop, brake_force_per_deceleration, check_stop, time_limit

DRIVER_SIGNALS = (("a_demand", "m/s2"), ("F_driver", "N"), ("F_ref", "N"))
"""(name, unit) of the outer loop's recorded signals: the demanded deceleration, the driver's clamp
force and the reference the cascade follows (F_driver, or less where the slip loop lowers it)."""


@dataclass(frozen=True)
class StopRun:
    """One simulated stop: what was asked, every sample, and the metrics."""

    actuator: str
    stop: Stop
    frame: pd.DataFrame
    metrics: StopMetrics


def stop_columns(actuator: str) -> list[str]:
    """Columns of a stop's frame: time, the driver signals, the cascade's internal signals, the plant
    inputs, the actuator's outputs and the vehicle's."""
    named = (DRIVER_SIGNALS + internal_units(actuator) + plant_units(actuator, "inputs")
             + plant_units(actuator, "outputs") + VEHICLE_OUTPUTS)
    return ["time [s]"] + [f"{n} [{u}]" for n, u in named]


@dataclass(frozen=True)
class StopSetup:
    """Everything a stop's loop needs, checked and designed before any simulation."""

    actuator: str
    params: dict[str, float]
    """The actuator's parameters, completed and checked."""
    vehicle: dict[str, float]
    """The vehicle's, with the road's c1, c2, c3 and v_start = stop.v_start."""
    stop: Stop
    cascade: CascadeDesign
    slip: slip_control.SlipDesign | None
    driver_gain: float
    """Clamp force per demanded deceleration [N s^2/m]."""
    n_steps: int
    """Control samples to the time limit."""


def prepare(actuator: str, params: Mapping[str, float], stop: Stop, *, vehicle: Mapping[str, float] | None = None,
            controller_design: CascadeDesign | None = None, rate: float = CONTROL_RATE) -> StopSetup:
    """Check the input (ValueError naming what is wrong) and design the controllers of a stop."""
    if actuator not in ACTUATORS:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
    p = check_values(actuator, dict(params))
    check_stop(stop)                            # the road, the speed and the demand, before the vehicle's values
    vp = vehicle_values({**dict(vehicle or {}), "v_start": stop.v_start}, stop.road)
    check_stop(stop, vp)
    cascade = controller_design or design(actuator, p, checked=True)
    slip = slip_control.design(cascade, vp, stop.road, stop.v_start) if stop.slip_control else None
    return StopSetup(actuator, p, vp, stop, cascade, slip, brake_force_per_deceleration(actuator, p, vp),
                     int(np.ceil(time_limit(stop, vp) * rate - 1e-9)))


class StopControllers:
    """The stop's sampled controllers, outside in: the driver, the slip loop (ABS on), the cascade."""

    def __init__(self, setup: StopSetup, rate: float = CONTROL_RATE):
        self.setup = setup
        self.controllers = sampled_controllers(setup.cascade, rate)
        self.slip_loop = slip_control.sampled(setup.slip, rate) if setup.slip else None
        self.hold = None
        if setup.actuator == "EHB":
            self.hold = slip_control.valve_hold(setup.params, self.controllers[0]) if self.slip_loop else None
            self.cascade_step = lambda c, F_ref, y: ehb_step(c, F_ref, y, self._modulating_hold())  # noqa: E731
        else:
            friction, approach = motor_aids(setup.actuator, setup.params)
            self.cascade_step = lambda c, F_ref, y: motor_step(c, F_ref, y, friction, approach)  # noqa: E731

    def _modulating_hold(self) -> slip_control.ValveHold | None:
        """The EHB's ValveHold while the slip loop is engaged; None otherwise (Fig. 5's valve loop)."""
        return self.hold if self.hold and self.slip_loop.engaged else None

    def step(self, t: float, y: Mapping[str, float]) -> tuple[tuple[float, float, float], dict, dict]:
        """((a_demand [m/s^2], F_driver [N], F_ref [N]), plant inputs, internal signals) at t [s] for
        the measurements ``y``."""
        a_demand = self.setup.stop.demand_at(t)
        F_driver = self.setup.driver_gain * a_demand
        F_ref = self.slip_loop.step(y["slip"], F_driver, y["v"]) if self.slip_loop else F_driver
        with np.errstate(over="ignore", invalid="ignore"):
            inputs, internal = self.cascade_step(self.controllers, F_ref, y)
        return (a_demand, F_driver, F_ref), inputs, internal


def run_stop(actuator: str, params: Mapping[str, float], stop: Stop, plant_factory: Callable[..., Plant], *,
             vehicle: Mapping[str, float] | None = None, controller_design: CascadeDesign | None = None,
             rate: float = CONTROL_RATE, wall_budget: float = WALL_BUDGET) -> StopRun:
    """Simulate ``stop`` with ``actuator`` (parameters ``params``) on the plant
    ``plant_factory(actuator, vehicle_values)``, a ``Plant`` whose reset puts the vehicle at v_start.

    ``vehicle`` overrides the vehicle's parameters (the road's c1, c2, c3 come from ``stop.road``,
    v_start from ``stop``). Raises ValueError for bad input (before any simulation) and
    ClosedLoopFailure when the loop diverges or takes more than ``wall_budget`` seconds.
    """
    setup = prepare(actuator, params, stop, vehicle=vehicle, controller_design=controller_design, rate=rate)
    control = StopControllers(setup, rate)
    plant = plant_factory(actuator, setup.vehicle)
    plant.reset(setup.params)
    words = FailureWords(
        over_budget=lambda t: (f"{actuator} stop ({stop.label}) stopped at t = {t:.4f} s: over its "
                               f"wall-time budget of {wall_budget:g} s"),
        integration_failed=lambda t, err: (f"{actuator} stop ({stop.label}): plant integration failed at "
                                           f"t = {t:.4f} s: {err}"))
    rows = run_master(actuator, plant, control.step, h=1.0 / rate, n_steps=setup.n_steps,
                      signals=RowSignals.of(actuator, [name for name, _ in VEHICLE_OUTPUTS]), words=words,
                      wall_budget=wall_budget, until=lambda y: y["v"] < V_STOP)
    frame = pd.DataFrame(rows, columns=stop_columns(actuator))
    return StopRun(actuator, stop, frame, stop_metrics(frame))
