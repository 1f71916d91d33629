"""The open-loop examples of ``BrakeByWire.Examples`` as inputs for the reference model.

Each entry mirrors the Step blocks of the Modelica example of the same name; the tests check
that rumoca's recorded inputs equal these signals, so the two cannot drift apart unnoticed.
"""

from __future__ import annotations

from dataclasses import dataclass

from orchestrator.physics.signals import Step, StepInputs


@dataclass(frozen=True)
class OpenLoopExample:
    """An actuator driven open loop by step inputs for ``stop_time`` seconds."""

    model: str
    """Modelica class name of the example."""
    actuator: str
    instance: str
    """Name of the actuator component inside the example."""
    inputs: StepInputs
    stop_time: float = 2.0


EXAMPLES = {
    "EHBValveSteps": OpenLoopExample(
        "BrakeByWire.Examples.EHBValveSteps", "EHB", "ehb",
        StepInputs({"u_b": (Step(0.2, 0.05), Step(-0.2, 0.3)), "u_d": (Step(0.2, 1.0),)})),
    "EMBVoltageSteps": OpenLoopExample(
        "BrakeByWire.Examples.EMBVoltageSteps", "EMB", "emb",
        StepInputs({"V_in": (Step(2.0, 0.05), Step(-2.0, 0.6), Step(-1.0, 1.2))})),
    "EWBVoltageSteps": OpenLoopExample(
        "BrakeByWire.Examples.EWBVoltageSteps", "EWB", "ewb",
        StepInputs({"V_in": (Step(2.0, 0.1), Step(-2.0, 0.8), Step(-2.0, 1.4))})),
}
