"""Piecewise-constant test signals (sums of steps), the Python twin of ``BrakeByWire.Blocks.Step``."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence


@dataclass(frozen=True)
class Step:
    """``height`` added from ``start_time`` [s] on (Modelica: y = offset + (if time < startTime then 0 else height))."""

    height: float
    start_time: float


@dataclass(frozen=True)
class StepInputs:
    """Named input signals, each a sum of steps; callable as inputs(t) -> {name: value}."""

    steps: Mapping[str, Sequence[Step]]

    def __call__(self, t: float) -> dict[str, float]:
        return {name: sum(s.height for s in steps if t >= s.start_time) for name, steps in self.steps.items()}

    @property
    def breakpoints(self) -> list[float]:
        """Times [s] where some input jumps."""
        return sorted({s.start_time for steps in self.steps.values() for s in steps})
