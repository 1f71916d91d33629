"""Clamp-force reference signals of the paper's closed-loop tests (Tables 2-3, Figs 8-13)."""

from __future__ import annotations

from dataclasses import dataclass

F_TARGET = 10e3
"""Clamp-force target [N]."""
DURATION = 2.0
"""Length of every scenario [s]."""


@dataclass(frozen=True)
class Scenario:
    """F_ref(t) = min(rate t, target) for rate > 0, or the step to ``target`` at t = 0 (rate = inf)."""

    name: str
    target: float = F_TARGET
    """Final clamp force [N]."""
    rate: float = float("inf")
    """Ramp rate [N/s]; inf for a step."""
    duration: float = DURATION
    """Simulated time [s]."""

    def reference(self, t: float) -> float:
        """F_ref [N] at time t [s]."""
        return self.target if self.rate == float("inf") else min(self.rate * t, self.target)


SCENARIOS = {
    "step": Scenario("step"),
    "ramp": Scenario("ramp", rate=10e3),
}


def scenario(name: str) -> Scenario:
    """The scenario called ``name`` ('step': 10 kN step; 'ramp': 10 kN/s saturating at 10 kN)."""
    try:
        return SCENARIOS[name]
    except KeyError:
        raise ValueError(f"unknown scenario {name!r}: choose one of {', '.join(SCENARIOS)}") from None
