"""Fixed-communication-step closed loop: a plant, the sampled controllers and a reference.

The plant is any ``plants.Plant``: the reference equations (``plants.ReferencePlant``, the
default) or an actuator FMU (``fmi.plant.FMUPlant``). At each sample t_k the master
(``master.run_master``) reads the measurements, runs the controllers from the outside in
(``control.steps``) and applies their outputs over [t_k, t_k+1).
"""

from __future__ import annotations

from typing import Mapping

import numpy as np
import pandas as pd

from orchestrator import ACTUATORS
from orchestrator.control.cascade import CascadeDesign, design
from orchestrator.control.discrete import CONTROL_RATE, sampled_controllers
from orchestrator.control.steps import ehb_step, motor_aids, motor_step
from orchestrator.loop.frame import ClosedLoopRun, frame_columns
from orchestrator.loop.master import WALL_BUDGET, FailureWords, RowSignals, run_master
from orchestrator.loop.plants import Plant, ReferencePlant
from orchestrator.physics.parameters import check_values
from orchestrator.physics.scenarios import Scenario


def run(actuator: str, params: Mapping[str, float], scenario: Scenario, *, plant: Plant | None = None,
        rate: float = CONTROL_RATE, controller_design: CascadeDesign | None = None,
        compensate_friction: bool = True, wall_budget: float = WALL_BUDGET, checked: bool = False) -> ClosedLoopRun:
    """Run ``actuator`` with parameters ``params`` through ``scenario`` at ``rate`` [Hz].

    ``params`` are completed and checked (check_values) unless ``checked`` says they already are.
    The controllers are designed for them unless ``controller_design`` is given. Raises
    ValueError for bad input and ClosedLoopFailure when the loop diverges or takes more than
    ``wall_budget`` seconds.
    """
    if actuator not in ACTUATORS:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
    p = dict(params) if checked else check_values(actuator, dict(params))
    cascade = controller_design or design(actuator, p, checked=True)
    controllers = sampled_controllers(cascade, rate)
    plant = plant or ReferencePlant(actuator)
    plant.reset(p)
    if actuator == "EHB":
        step = ehb_step
    else:
        friction, approach = motor_aids(actuator, p, compensate_friction)
        step = lambda c, F_ref, y: motor_step(c, F_ref, y, friction, approach)  # noqa: E731

    def control(t: float, y: Mapping[str, float]):
        F_ref = scenario.reference(t)
        with np.errstate(over="ignore", invalid="ignore"):
            inputs, internal = step(controllers, F_ref, y)
        return (F_ref,), inputs, internal

    words = FailureWords(
        over_budget=lambda t: (f"{actuator} closed loop stopped at t = {t:.4f} s of {scenario.duration:g} s: "
                               f"over its wall-time budget of {wall_budget:g} s (the plant integrates too "
                               f"slowly at these parameters)"),
        integration_failed=lambda t, err: f"{actuator} plant integration failed at t = {t:.4f} s: {err}")
    rows = run_master(actuator, plant, control, h=1.0 / rate, n_steps=int(round(scenario.duration * rate)),
                      signals=RowSignals.of(actuator), words=words, wall_budget=wall_budget)
    return ClosedLoopRun(actuator, scenario, pd.DataFrame(rows, columns=frame_columns(actuator)))
