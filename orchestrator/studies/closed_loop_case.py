"""One closed-loop case (actuator x parameter set x scenario) and what running it gave."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

from orchestrator.loop.frame import ClosedLoopRun


@dataclass(frozen=True)
class Case:
    """One closed-loop run to make: ``params`` are complete physical parameters (SI)."""

    actuator: str
    set_name: str
    scenario: str
    params: Mapping[str, float]


@dataclass(frozen=True)
class CaseResult:
    """A case and its run, or the reason it failed (never a number for a failed run)."""

    case: Case
    run: ClosedLoopRun | None
    failure: str = ""
