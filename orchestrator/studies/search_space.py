"""The space the optimizations search: Table 1's optimized parameters of an actuator, within their bounds."""

from __future__ import annotations

from orchestrator.physics.parameters import parameters
from orchestrator.studies.optimization.space import ParameterSpace


def search_space(actuator: str) -> ParameterSpace:
    """Table 1's parameters of ``actuator`` and their bounds."""
    table = [p for p in parameters(actuator).values() if p.optimized]
    return ParameterSpace(tuple(p.name for p in table), tuple(p.lower for p in table),
                          tuple(p.upper for p in table))
