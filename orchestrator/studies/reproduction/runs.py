"""One closed loop of the paper's tests under a chosen set of the paper's open choices.

The paper leaves constants and design choices open (docs/reproduction.md lists them). A ``Choices``
names the values this project's defaults take for some of them and changes them for one run: plant
constants (``params``, checked by ``check_values``), the loop's clearance handling, the control
rate, the EHB's dead band and the Youla filters' W_1-W_3. The run is the compiled loop's
(``fastloop``), with the kernel's problem changed only where a choice asks for it.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass, field
from typing import Iterator, Mapping

import pandas as pd

from orchestrator.control import cascade
from orchestrator.control.cascade import design
from orchestrator.control.discrete import CONTROL_RATE, EHB_DEADBAND, sampled_controllers
from orchestrator.loop.fastloop.loop import kernel_plant, kernel_problem, run_kernel
from orchestrator.loop.frame import ClosedLoopRun, frame_columns
from orchestrator.loop.metrics import Metrics, metrics
from orchestrator.physics.parameters import check_values, parameter_set
from orchestrator.physics.scenarios import scenario

FILTER_RATIOS = {"W_1": "ORIGIN_RATIO", "W_2": "SPEED_FILTER_RATIO", "W_3": "FORCE_FILTER_RATIO",
                 "W_EHB": "EHB_FILTER_RATIO"}
"""The Youla filters' corners as ratios of their loop's omega_n (``control.cascade``): W_1 = 1/5 omega_n2
(Eq 21b), W_2 = 5 omega_n2 (Eq 21a), W_3 = 10 omega_n3 (Eq 23), the EHB's first-order factor 10 omega_n."""


@dataclass(frozen=True)
class Choices:
    """Values of the paper's open choices for one run; what is not named keeps this project's default.

    ``params``: plant constants [SI] (x_0, P_in, LuGre's sigma_0 ..., b_p, S_d, rho, beta_hf).
    ``approach``: False runs the paper's loop, the force loop in charge from t = 0 through the
    clearance; True (the default) closes it at the approach speed first (``discrete.ClearanceApproach``).
    ``rate`` [Hz], ``deadband`` [N] (EHB), ``ratios``: W_1, W_2, W_3 or W_EHB as ratios of omega_n.
    ``friction_feedforward``: False drops the speed loop's friction feed-forward current (ours, not the
    paper's; ``discrete.FrictionFeedforward``).
    """

    params: Mapping[str, float] = field(default_factory=dict)
    approach: bool = True
    rate: float = CONTROL_RATE
    deadband: float = EHB_DEADBAND
    ratios: Mapping[str, float] = field(default_factory=dict)
    friction_feedforward: bool = True

    def label(self) -> str:
        """A short description, e.g. 'P_in = 1.4e+07' or 'default'."""
        parts = [f"{k} = {v:.3g}" for k, v in self.params.items()]
        parts += [] if self.approach else ["force loop from t = 0 (no approach)"]
        parts += [] if self.rate == CONTROL_RATE else [f"rate = {self.rate:g} Hz"]
        parts += [] if self.deadband == EHB_DEADBAND else [f"dead band = {self.deadband:g} N"]
        parts += [f"{k} = {v:g} omega_n" for k, v in self.ratios.items()]
        parts += [] if self.friction_feedforward else ["no friction feed-forward"]
        return ", ".join(parts) or "default"


DEFAULT = Choices()


@contextlib.contextmanager
def filter_ratios(ratios: Mapping[str, float]) -> Iterator[None]:
    """Set the cascade's Youla filter ratios (``FILTER_RATIOS``) for the designs made inside.

    The design reads them as module constants (``cascade.loop_specs``), so they are swapped for the
    duration and restored after; not for use from several threads at once."""
    unknown = sorted(set(ratios) - set(FILTER_RATIOS))
    if unknown:
        raise ValueError(f"unknown filter ratio(s) {unknown}: choose from {sorted(FILTER_RATIOS)}")
    saved = {name: getattr(cascade, FILTER_RATIOS[name]) for name in ratios}
    try:
        for name, value in ratios.items():
            if not value > 0:
                raise ValueError(f"filter ratio {name} = {value} must be positive")
            setattr(cascade, FILTER_RATIOS[name], float(value))
        yield
    finally:
        for name, value in saved.items():
            setattr(cascade, FILTER_RATIOS[name], value)


def run_choice(actuator: str, set_name: str, scenario_name: str, choices: Choices = DEFAULT) -> ClosedLoopRun:
    """Table 1's ``set_name`` of ``actuator`` through the paper's ``scenario_name`` under ``choices``."""
    p = check_values(actuator, parameter_set(actuator, set_name) | dict(choices.params))
    sc = scenario(scenario_name)
    with filter_ratios(choices.ratios):
        controllers = sampled_controllers(design(actuator, p, checked=True), choices.rate)
    plant = kernel_plant(actuator, None)
    problem = kernel_problem(actuator, p, sc, choices.rate, controllers, choices.friction_feedforward, plant.fmu)
    problem.deadband = choices.deadband
    if actuator != "EHB" and not choices.approach:
        problem.approach_on = 0
    columns = frame_columns(actuator)
    rows, _, _ = run_kernel(actuator, plant, problem, len(columns))
    return ClosedLoopRun(actuator, sc, pd.DataFrame(rows, columns=columns, copy=False))


def cell_metrics(actuator: str, set_name: str, scenario_name: str, choices: Choices = DEFAULT) -> Metrics:
    """The metrics (E_usage, peak power, settling, overshoot) of ``run_choice``."""
    return metrics(run_choice(actuator, set_name, scenario_name, choices))
