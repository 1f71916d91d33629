"""The all-FMU closed loop: the actuator FMU and its controller FMU, co-simulated at the control rate.

A fixed-step co-simulation master (Jacobi order with the controller's outputs algebraic in its
inputs): at each communication point t_k = k h (h = 1/rate, 50 us) it reads the plant FMU's
measurements, sets them and F_ref(t_k) as the controller FMU's inputs, reads the controller's
outputs u_k = C x_k + D e_k (limited), sets them as the plant's inputs, records the row and advances
both FMUs by h. The controller FMU (``fmus/<actuator>Controller.fmu``,
``make fmus``) updates its discrete states at its sample ticks t_(k+1) from the values held over
[t_k, t_(k+1)), so the sequence is that of ``closed_loop.run``'s Python controllers; its matrices and
limits are the parameters ``controller_parameters`` gives for the physical parameter set.

``FMUClosedLoop`` instantiates both FMUs once and reuses them through fmi2Reset; ``run`` is one run.
Both return a ``frame.ClosedLoopRun`` with the columns of ``frame.frame_columns``.
"""

from __future__ import annotations

import ctypes
from pathlib import Path
from typing import Mapping

import pandas as pd
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Boolean, fmi2ValueReference

from orchestrator import ACTUATORS
from orchestrator.control.discrete import CONTROL_RATE
from orchestrator.errors import IntegrationError
from orchestrator.fmi.controllers import CONTROLLER_FMUS, CONTROLLER_INPUTS, CONTROLLER_MODELS, controller_parameters
from orchestrator.fmi.plant import FMU_DIRECTORY, FMUPlant, FMUSlave, fmu_path
from orchestrator.loop.frame import ClosedLoopRun, frame_columns, internal_units
from orchestrator.loop.master import WALL_BUDGET, FailureWords, RowSignals, run_master
from orchestrator.physics.parameters import check_values
from orchestrator.physics.plant_signals import plant_units
from orchestrator.physics.scenarios import Scenario


class ControllerFMU:
    """A controller FMU's Co-Simulation instance: parameters (Real and Boolean), inputs, outputs."""

    def __init__(self, actuator: str, fmu: Path):
        self.actuator = actuator
        self.fmu = FMUSlave(fmu, f"{actuator}_controller", CONTROLLER_MODELS[actuator])
        self.types = {v.name: v.type for v in self.fmu.description.modelVariables}
        self.input_names = ["F_ref", *CONTROLLER_INPUTS[actuator]]
        self.output_names = [name for name, _ in plant_units(actuator, "inputs") + internal_units(actuator)]
        self._inputs = self.fmu.vector(self.input_names)
        self._outputs = self.fmu.vector(self.output_names)
        self.time = 0.0

    def reset(self, parameters: Mapping[str, float]) -> None:
        """Back to t = 0 with ``parameters`` (names as controller_parameters gives them)."""
        unknown = sorted(set(parameters) - set(self.types))
        if unknown:
            raise ValueError(f"{self.fmu.path.name} has no parameter(s) {unknown[:5]}: rebuild it with `make fmus`")
        reals = {n: v for n, v in parameters.items() if self.types[n] == "Real"}
        booleans = {n: v for n, v in parameters.items() if self.types[n] == "Boolean"}
        if self.fmu.initialized:
            self.fmu.slave.reset()
        self.fmu.slave.setupExperiment(startTime=0.0)
        if reals:
            references, values = self.fmu.vector(list(reals))
            values[:] = [float(v) for v in reals.values()]
            self.fmu.set(references, values)
        if booleans:
            references = (fmi2ValueReference * len(booleans))(*(self.fmu.references[n] for n in booleans))
            flags = (fmi2Boolean * len(booleans))(*(1 if v else 0 for v in booleans.values()))
            self.fmu.slave.fmi2SetBoolean(self.fmu.slave.component, references, len(booleans), flags)
        self.fmu.slave.enterInitializationMode()
        self.fmu.slave.exitInitializationMode()
        self.fmu.initialized = True
        self.time = 0.0

    def outputs(self, inputs: list[float]) -> ctypes.Array:
        """Set F_ref and the measurements, return the outputs (plant inputs first, then internal signals)."""
        references, buffer = self._inputs
        buffer[:] = inputs
        self.fmu.set(references, buffer)
        references, values = self._outputs
        self.fmu.get(references, values)
        return values

    def do_step(self, h: float) -> None:
        """Advance by h [s] (the controller's sample tick at the end of the step)."""
        try:
            self.fmu.step(self.time, h)
        except FMICallException as err:
            raise IntegrationError(f"{self.fmu.path.name}: fmi2DoStep from t = {self.time:.6g} s failed ({err})") \
                from err
        self.time += h

    def close(self) -> None:
        """Free the FMU instance."""
        self.fmu.close()


class FMUClosedLoop:
    """The plant FMU and the controller FMU of one actuator, instantiated once and reused through fmi2Reset."""

    def __init__(self, actuator: str, fmu_directory: Path = FMU_DIRECTORY):
        if actuator not in ACTUATORS:
            raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
        self.actuator = actuator
        plant_fmu = fmu_path(actuator, fmu_directory)
        controller_fmu = fmu_path(CONTROLLER_FMUS[actuator], fmu_directory)
        self.plant = FMUPlant(actuator, plant_fmu)
        try:
            self.controller = ControllerFMU(actuator, controller_fmu)
        except BaseException:
            self.plant.close()
            raise

    def run(self, params: Mapping[str, float], scenario: Scenario, *, rate: float = CONTROL_RATE,
            compensate_friction: bool = True, checked: bool = False) -> ClosedLoopRun:
        """One run through ``scenario`` with physical parameters ``params`` (completed and checked,
        check_values, unless ``checked`` says they already are); ClosedLoopFailure on divergence."""
        p = dict(params) if checked else check_values(self.actuator, dict(params))
        parameters = controller_parameters(self.actuator, p, rate=rate, compensate_friction=compensate_friction,
                                           checked=True)
        self.plant.reset(p)
        self.controller.reset(parameters)
        return ClosedLoopRun(self.actuator, scenario, self._co_simulate(scenario, rate))

    def close(self) -> None:
        """Free both FMU instances."""
        self.plant.close()
        self.controller.close()

    def _co_simulate(self, scenario: Scenario, rate: float) -> pd.DataFrame:
        """The master over both FMUs (reset already): the controller FMU's outputs at t_k from F_ref(t_k)
        and the plant's measurements at t_k, both FMUs advanced together."""
        actuator, plant, controller = self.actuator, self.plant, self.controller
        n_commands = len(plant.input_names)
        measured = CONTROLLER_INPUTS[actuator]

        def control(t: float, y: Mapping[str, float]):
            F_ref = scenario.reference(t)
            u = list(controller.outputs([F_ref, *(y[name] for name in measured)]))
            return ((F_ref,), dict(zip(plant.input_names, u[:n_commands])),
                    dict(zip(controller.output_names[n_commands:], u[n_commands:])))

        def advance(h: float) -> None:
            plant.do_step(h)
            controller.do_step(h)

        words = FailureWords(
            over_budget=lambda t: (f"{actuator} all-FMU loop stopped at t = {t:.4f} s: over its wall-time "
                                   f"budget of {WALL_BUDGET:g} s"),
            integration_failed=lambda t, err: f"{actuator} all-FMU loop failed at t = {t:.4f} s: {err}")
        rows = run_master(actuator, plant, control, h=1.0 / rate, n_steps=int(round(scenario.duration * rate)),
                          signals=RowSignals.of(actuator), words=words, advance=advance)
        return pd.DataFrame(rows, columns=frame_columns(actuator))


def run(actuator: str, params: Mapping[str, float], scenario: Scenario, *, rate: float = CONTROL_RATE,
        fmu_directory: Path = FMU_DIRECTORY, compensate_friction: bool = True, checked: bool = False) -> ClosedLoopRun:
    """Co-simulate the plant FMU and the controller FMU of ``actuator`` through ``scenario`` (one run).

    ``params`` are completed and checked (check_values) unless ``checked`` says they already are.

    ValueError for an unknown actuator or parameters outside Table 1's bounds, FileNotFoundError
    (naming ``make fmus``) for a missing FMU, ClosedLoopFailure when the loop diverges or an FMU fails.
    """
    loop = FMUClosedLoop(actuator, fmu_directory)
    try:
        return loop.run(params, scenario, rate=rate, compensate_friction=compensate_friction, checked=checked)
    finally:
        loop.close()
