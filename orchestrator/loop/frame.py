"""What every closed-loop path shares: the recorded frame (its columns and their units), the run that
carries it, and the failure checks.

The paths are ``closed_loop.run`` (Python master, reference or FMU plant), ``fastloop.run`` (the
compiled kernel, whose bbw_run applies the same checks in C: tests/test_controller_implementations.py
holds the two to each other) and ``fmu_loop.run`` (plant and controller FMUs). The plant's inputs
and outputs are those of ``orchestrator.physics.plant_signals``, the reference model's too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import pandas as pd

from orchestrator.errors import ClosedLoopFailure
from orchestrator.physics.plant_signals import plant_units
from orchestrator.physics.scenarios import Scenario

FORCE_LIMIT = 50e3
"""A clamp force beyond this [N] (five times the target) means the loop has diverged."""

INTERNAL_SIGNALS = {"EHB": (("u_ctrl", "1"),), "EMB": (("omega_ref", "rad/s"), ("I_ref", "A")),
                    "EWB": (("omega_ref", "rad/s"), ("I_ref", "A"))}
"""(name, unit) of the controllers' recorded internal signals: the EHB force controller's unlimited
output, or the motor cascade's speed and current references."""


@dataclass(frozen=True)
class ClosedLoopRun:
    """One closed-loop run: every sampled signal, with units in the column names."""

    actuator: str
    scenario: Scenario
    frame: pd.DataFrame


def internal_units(actuator: str) -> tuple[tuple[str, str], ...]:
    """(name, unit) of the controllers' internal signals recorded in the frame."""
    return INTERNAL_SIGNALS[actuator]


def frame_columns(actuator: str) -> list[str]:
    """Columns of a run's frame: time, F_ref, the internal signals, the plant inputs and outputs."""
    return (["time [s]", "F_ref [N]"] + [f"{name} [{unit}]" for name, unit in internal_units(actuator)]
            + [f"{name} [{unit}]" for name, unit in plant_units(actuator, "inputs")]
            + [f"{name} [{unit}]" for name, unit in plant_units(actuator, "outputs")])


def measurement_failure(actuator: str, t: float, y: Mapping[str, float]) -> ClosedLoopFailure | None:
    """The failure of the measurements ``y`` read at ``t`` [s] (a non-finite signal, or |F_cl| beyond
    FORCE_LIMIT), checked before the controllers run; None when they pass."""
    bad = [name for name, value in y.items() if not math.isfinite(value)]
    if bad:
        return ClosedLoopFailure(f"{actuator} closed loop diverged at t = {t:.4f} s: non-finite signal(s) {bad}")
    if abs(y["F_cl"]) > FORCE_LIMIT:
        return ClosedLoopFailure(f"{actuator} closed loop diverged at t = {t:.4f} s: F_cl = {y['F_cl']:.4g} N "
                                 f"beyond {FORCE_LIMIT:g} N")
    return None


def control_failure(actuator: str, t: float, signals: Mapping[str, float]) -> ClosedLoopFailure | None:
    """The failure of the controllers' outputs at ``t`` [s] (plant inputs first, then the internal
    signals): any of them not finite; None when all are."""
    if all(math.isfinite(v) for v in signals.values()):
        return None
    return ClosedLoopFailure(f"{actuator} closed loop diverged at t = {t:.4f} s: controller signals "
                             f"not finite ({ {name: float(v) for name, v in signals.items()} })")
