"""The one fixed-communication-step master every Python closed loop runs.

At each sample t_k = k h, k = 0 .. n_steps: read the plant's measurements and check them
(``frame.measurement_failure``), run the controllers (``control``), check their outputs
(``frame.control_failure``), apply the plant inputs, read the measurements again (the power with
the inputs now applied), record the row, and, unless the run ends here, advance the plant (and
whatever else steps with it) by h with the inputs held. A run ends at k = n_steps or where
``until`` says so. What differs between the loops (``closed_loop.run``, ``fmu_loop.run``,
``stop.run_stop``) comes in as arguments: the controllers, the row's leading columns, the outputs
recorded, the stop condition, and the wording of the failure messages.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

from orchestrator.errors import ClosedLoopFailure, IntegrationError
from orchestrator.loop.frame import control_failure, internal_units, measurement_failure
from orchestrator.loop.plants import Plant
from orchestrator.physics.plant_signals import plant_units

WALL_BUDGET = 300.0
"""Wall time [s] a closed loop may take before it fails (the Python reference loop takes 2-6 s on
this machine for a 2 s scenario; a run past this is a stiff model crawling, not a result coming)."""

Control = Callable[[float, Mapping[str, float]], tuple[tuple[float, ...], dict[str, float], dict[str, float]]]
"""control(t [s], measurements) -> (leading values of the row, plant inputs, internal signals): one
sample of the controllers, their states advanced."""


@dataclass(frozen=True)
class FailureWords:
    """How one loop words its ClosedLoopFailure messages (tests match them)."""

    over_budget: Callable[[float], str]
    """The message at t [s] when the run is over its wall-time budget."""
    integration_failed: Callable[[float, IntegrationError], str]
    """The message when advancing from t [s] raised the IntegrationError given."""


@dataclass(frozen=True)
class RowSignals:
    """The names of the signals a row records after its leading values, in the frame's order."""

    internal: Sequence[str]
    """The controllers' internal signals."""
    inputs: Sequence[str]
    """The plant inputs."""
    outputs: Sequence[str]
    """The plant measurements (read after the inputs are applied)."""

    @classmethod
    def of(cls, actuator: str, extra_outputs: Sequence[str] = ()) -> "RowSignals":
        """The actuator's internal signals, plant inputs and outputs, and ``extra_outputs`` after them."""
        return cls([name for name, _ in internal_units(actuator)], [name for name, _ in plant_units(actuator, "inputs")],
                   [name for name, _ in plant_units(actuator, "outputs")] + list(extra_outputs))


def run_master(actuator: str, plant: Plant, control: Control, *, h: float, n_steps: int, signals: RowSignals,
               words: FailureWords, wall_budget: float = WALL_BUDGET,
               advance: Callable[[float], None] | None = None,
               until: Callable[[Mapping[str, float]], bool] | None = None) -> list[tuple]:
    """Run the closed loop of ``plant`` (reset already) and ``control`` over samples 0 .. ``n_steps``.

    Parameters
    ----------
    actuator : names the actuator in the failure messages.
    plant : the plant, at t = 0.
    control : one sample of the controllers (``Control``).
    h : communication step [s].
    n_steps : the last sample's index (the run has at most n_steps + 1 rows).
    signals : what each row records after the time and the leading values.
    words : the failure messages' wording.
    wall_budget : wall time [s] from the start of the loop after which it fails.
    advance : advances everything by h [s] (default ``plant.do_step``); IntegrationError when it cannot.
    until : the run ends at the first sample whose measurements (after the inputs are applied) it holds for.

    Returns
    -------
    The rows: (t [s], *leading values, *internal signals, *plant inputs, *plant outputs).
    Raises ClosedLoopFailure when the loop diverges, the plant fails or the budget is spent.
    """
    advance = advance or plant.do_step
    rows = []
    deadline = time.monotonic() + wall_budget
    for k in range(n_steps + 1):
        t = k * h
        if time.monotonic() > deadline:
            raise ClosedLoopFailure(words.over_budget(t))
        y = plant.measurements()
        failure = measurement_failure(actuator, t, y)
        if failure:
            raise failure
        lead, inputs, internal = control(t, y)
        failure = control_failure(actuator, t, inputs | internal)
        if failure:
            raise failure
        plant.set_inputs(inputs)
        y = plant.measurements()        # power with the inputs now applied
        rows.append((t, *lead, *(internal[c] for c in signals.internal), *(inputs[c] for c in signals.inputs),
                     *(y[c] for c in signals.outputs)))
        if k == n_steps or (until is not None and until(y)):
            break
        try:
            advance(h)
        except IntegrationError as err:
            raise ClosedLoopFailure(words.integration_failed(t, err)) from err
    return rows
