"""A closed-loop FMU of ``make fmus`` (``fmus/<actuator>ClosedLoop.fmu``, ``BrakeByWire.ClosedLoop``) run in FMPy.

The FMU holds the whole loop: plant, controller (sampled inside the model at 20 kHz) and force
reference. ``run`` sets the reference (``F_target``, ``rate``: 0 for the step) and the design
(``design.*``, ``records.closed_loop_start_values``: the set's physical parameters and the cascade
designed for them), runs it in FMPy's Co-Simulation for the scenario's duration and returns a
``ClosedLoopRun`` whose frame has the FMU's outputs at every communication point, so
``metrics.metrics`` applies. With the default output interval (one control sample) the frame has a
row per sample like ``fastloop.run``'s.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import pandas as pd
from fmpy import simulate_fmu

from orchestrator import ACTUATORS
from orchestrator.control.discrete import CONTROL_RATE
from orchestrator.fmi.archive import check_fmu
from orchestrator.fmi.plant import FMU_DIRECTORY, fmu_path
from orchestrator.fmi.records import closed_loop_start_values
from orchestrator.loop.frame import ClosedLoopRun
from orchestrator.physics.scenarios import Scenario

CLOSED_LOOP_FMUS = {actuator: f"{actuator}ClosedLoop" for actuator in ACTUATORS}
"""fmus/<name>.fmu of each actuator's closed loop."""
CLOSED_LOOP_MODELS = {actuator: f"BrakeByWire.ClosedLoop.{name}" for actuator, name in CLOSED_LOOP_FMUS.items()}
"""The Modelica class (the FMU's modelName) of each."""
OUTPUTS = {"EMB": (("F_cl", "N"), ("P_usage", "W"), ("E_usage", "J"), ("I_m", "A"), ("omega_m", "rad/s"),
                   ("V_in", "V"), ("F_ref", "N")),
           "EWB": (("F_cl", "N"), ("P_usage", "W"), ("E_usage", "J"), ("I_m", "A"), ("omega_m", "rad/s"),
                   ("V_in", "V"), ("F_ref", "N")),
           "EHB": (("F_cl", "N"), ("P_usage", "W"), ("E_usage", "J"), ("P_cyl", "Pa"), ("u_b", "1"), ("u_d", "1"),
                   ("F_ref", "N"))}
"""(name, unit) of each closed-loop FMU's outputs."""


def reference_values(scenario: Scenario) -> dict[str, float]:
    """The closed-loop FMU's reference parameters for ``scenario``: rate 0 is the step."""
    return {"F_target": float(scenario.target), "rate": 0.0 if scenario.rate == float("inf") else float(scenario.rate)}


def run(actuator: str, params: Mapping[str, float], scenario: Scenario, *, fmu_directory: Path = FMU_DIRECTORY,
        output_interval: float = 1.0 / CONTROL_RATE, set_name: str = "design") -> ClosedLoopRun:
    """Run ``fmus/<actuator>ClosedLoop.fmu`` with the design for ``params`` through ``scenario`` in FMPy (CS).

    ValueError for an unknown actuator or parameters outside their domains (naming ``set_name`` and the
    parameter), FileNotFoundError or FMUFileError (naming ``make fmus``) for a missing or foreign FMU;
    all before the run starts."""
    if actuator not in ACTUATORS:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
    start = closed_loop_start_values(actuator, params, set_name) | reference_values(scenario)
    path = fmu_path(CLOSED_LOOP_FMUS[actuator], fmu_directory)
    check_fmu(path, CLOSED_LOOP_MODELS[actuator])
    names = [name for name, _ in OUTPUTS[actuator]]
    result = simulate_fmu(str(path), fmi_type="CoSimulation", stop_time=scenario.duration,
                          output_interval=output_interval, start_values=start, output=names)
    frame = pd.DataFrame({"time [s]": result["time"]} | {f"{name} [{unit}]": result[name]
                                                         for name, unit in OUTPUTS[actuator]})
    return ClosedLoopRun(actuator, scenario, frame)
