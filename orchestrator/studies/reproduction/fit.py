"""What the paper's own numbers allow: the open choices fitted to its energies, per actuator.

For each actuator a grid over the open plant constants that move its energies (the sensitivity
table says which) is run through its six cells; the fit is the grid point with the least RMS of
log(ours / paper) over the six, inside the physical range. Points beyond the range are run too and
reported, never chosen. The result is a calibration: ``parameters.PROFILES['paper-fit']`` holds it,
labelled as one, and a test holds it to this fit.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

from orchestrator.errors import ClosedLoopFailure
from orchestrator.physics.parameters import PARAMETER_SETS
from orchestrator.studies.reproduction.cells import SCENARIO_NAMES, CellRun, run_cell
from orchestrator.studies.reproduction.runs import Choices

FIT_GRIDS = {
    "EHB": {"P_in": ((8e6, 10e6, 12e6, 14e6, 16e6), (20e6, 25e6, 30e6, 35e6))},
    "EMB": {"x_0": ((0.0, 0.025e-3, 0.05e-3, 0.1e-3, 0.15e-3, 0.3e-3), ())},
    "EWB": {"x_0": ((0.0, 0.01e-3, 0.02e-3, 0.05e-3), ())},
}
"""Per actuator and constant: (values inside the physical range, values beyond it) [SI]. P_in:
8-16 MPa is the range of brake supplies (docs/parameters.md); beyond it, up to 35 MPa, to show what
the step alone would need. EMB: x_0 from none to twice the first author's 0.15 mm (the LuGre
constants move its energies by under 1 %). EWB: x_0, the only open constant that moves its energies
(Eq 9h carries one; Eqs 9e and 9g, our default's reading, none), up to a third of the EMB's."""
GOAL = 0.15
"""The issue's goal: within 15 % of the paper."""


@dataclass(frozen=True)
class FitPoint:
    """One grid point: its values, whether all are in the physical range, its six cells and RMS."""

    actuator: str
    values: dict[str, float]
    physical: bool
    runs: tuple[CellRun, ...]
    failure: str = ""

    @property
    def rms_log(self) -> float:
        """RMS of log(ours / paper) over the six cells (inf if a run failed)."""
        if self.failure:
            return math.inf
        return math.sqrt(sum(math.log(r.ratio) ** 2 for r in self.runs) / len(self.runs))

    def within(self, goal: float = GOAL) -> list[str]:
        """The cells ('step initial', ...) within ``goal`` of the paper."""
        return [f"{r.scenario} {r.set_name}" for r in self.runs if abs(r.ratio - 1) <= goal]


def cells_of(actuator: str) -> list[tuple[str, str, str]]:
    return [(sc, actuator, s) for sc in SCENARIO_NAMES for s in PARAMETER_SETS]


def fit_grid(actuator: str, progress=None) -> list[FitPoint]:
    """Every point of ``FIT_GRIDS[actuator]``, run through the actuator's six cells."""
    grid = FIT_GRIDS[actuator]
    names = list(grid)
    axes = [[(v, True) for v in inside] + [(v, False) for v in beyond] for inside, beyond in grid.values()]
    points = []
    combos = list(itertools.product(*axes))
    for i, combo in enumerate(combos):
        values = {n: v for n, (v, _) in zip(names, combo)}
        physical = all(ok for _, ok in combo)
        try:
            runs = tuple(run_cell(*cell, Choices(params=values)) for cell in cells_of(actuator))
            points.append(FitPoint(actuator, values, physical, runs))
        except (ClosedLoopFailure, ValueError) as err:
            points.append(FitPoint(actuator, values, physical, (), str(err).splitlines()[0][:120]))
        if progress:
            progress(i + 1, len(combos))
    return points


def best(points: list[FitPoint], physical_only: bool = True) -> FitPoint:
    """The point of least ``rms_log`` (inside the physical range unless ``physical_only`` is False)."""
    return min((p for p in points if p.physical or not physical_only), key=lambda p: p.rms_log)


def best_for(points: list[FitPoint], scenario: str) -> FitPoint:
    """The physical point whose cells of ``scenario`` alone are closest to the paper."""
    def rms(p: FitPoint) -> float:
        own = [r for r in p.runs if r.scenario == scenario]
        return math.sqrt(sum(math.log(r.ratio) ** 2 for r in own) / len(own)) if own else math.inf
    return min((p for p in points if p.physical), key=rms)
