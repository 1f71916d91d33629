"""One closed loop as a user asks for it: a Table 1 set with any physical changes, on a chosen plant.

``simulate`` is what ``python -m orchestrator simulate`` runs and what a notebook calls. Table 1's
bounds are the optimizer's search box, not a limit of the model: a physical value outside them is
simulated with an ``OutsideTable1Bounds`` warning naming the bound; what is not physical (a negative
mass, a wedge angle outside (0, pi/2)) is refused before any work.
"""

from __future__ import annotations

import dataclasses
import warnings
from pathlib import Path
from typing import Callable

from orchestrator.fmi.plant import FMUPlant
from orchestrator.loop import fastloop
from orchestrator.loop.closed_loop import run
from orchestrator.loop.metrics import metrics
from orchestrator.physics.parameters import (OutsideTable1Bounds, check_values, parameter_set, profile_values,
                                             table1_excursions)
from orchestrator.physics.scenarios import scenario
from orchestrator.studies.outputs import check_output_file

PLANTS = {
    "fast": "the compiled closed loop over the plant FMU's Model Exchange interface (fastloop)",
    "fmu": "the Python master over the plant FMU's Co-Simulation interface (FMUPlant)",
    "reference": "the Python master over the Python reference equations (ReferencePlant)",
}
"""The ways ``simulate`` can run a closed loop; 'fast' is the default (what the optimizer runs)."""


class OutputWriteError(OSError):
    """The run finished but its signals could not be written; ``metrics`` holds its result."""

    def __init__(self, message: str, metrics: dict):
        super().__init__(message)
        self.metrics = metrics


def simulate(actuator: str, set_name: str = "initial", scenario_name: str = "step",
             overrides: dict[str, float] | None = None, output: Path | None = None, plant: str = "fast",
             show: Callable[[dict], None] | None = None, profile: str | None = None) -> dict:
    """Run one closed loop of an actuator under its cascade controllers and return its metrics.

    Parameters
    ----------
    actuator : str
        'EHB', 'EMB' or 'EWB'.
    set_name : str
        Table 1's parameter set: 'initial', 'paper_tf' or 'paper_nl'.
    scenario_name : str
        'step' (10 kN step) or 'ramp' (10 kN/s ramp to 10 kN), 2 s each.
    overrides : dict of str to float, optional
        Parameter values [SI units] that replace the set's. Values outside Table 1's bounds are
        simulated with an ``OutsideTable1Bounds`` warning; values that are not physical are refused.
    output : Path, optional
        CSV file for the recorded signals (columns with their units), checked before the run.
    plant : str
        A key of ``PLANTS``: 'fast' (default), 'fmu' or 'reference'.
    show : callable, optional
        Called with the metrics before the CSV is written.
    profile : str, optional
        A key of ``orchestrator.physics.parameters.PROFILES`` (e.g. the calibration 'paper-fit'): the
        values it names replace the defaults; ``overrides`` win over both. None (default): no profile.

    Returns
    -------
    dict
        The metrics of ``orchestrator.loop.metrics.metrics``: E_usage_J [J], max_power_W [W],
        settling_time_s [s], overshoot_pct [%], ...

    Raises
    ------
    ValueError
        A bad input (unknown actuator, set, scenario, plant or parameter; a value that is not
        physical; an output path that cannot be written), before any run.
    orchestrator.control.youla.DesignError
        Physical values whose controllers cannot be designed.
    orchestrator.errors.ClosedLoopFailure
        A loop that cannot go on (divergence, integration failure, wall-time budget).
    OutputWriteError
        The run finished but the CSV could not be written; it carries the metrics.
    """
    if plant not in PLANTS:
        raise ValueError(f"unknown plant {plant!r}: choose one of {', '.join(PLANTS)}")
    params = check_values(actuator, {**parameter_set(actuator, set_name), **profile_values(actuator, profile),
                                     **(overrides or {})}, box=False)
    run_scenario = scenario(scenario_name)
    if output is not None:
        check_output_file(output)
    for excursion in table1_excursions(actuator, overrides or {}):
        warnings.warn(f"{excursion}, the paper's search box; simulated anyway", OutsideTable1Bounds, stacklevel=2)
    if plant == "fast":
        result = fastloop.run(actuator, params, run_scenario, checked=True)
    elif plant == "fmu":
        with FMUPlant(actuator) as fmu:
            result = run(actuator, params, run_scenario, plant=fmu, checked=True)
    else:
        result = run(actuator, params, run_scenario, checked=True)
    values = dataclasses.asdict(metrics(result))
    if show is not None:
        show(values)
    if output is not None:
        try:
            result.frame.to_csv(output, index=False)
        except OSError as err:
            raise OutputWriteError(f"the signals could not be written to {output} ({err.strerror or err}); the run's "
                                   f"metrics: {values}", values) from None
    return values
