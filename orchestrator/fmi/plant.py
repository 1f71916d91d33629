"""An actuator FMU as the closed loop's ``Plant``: Co-Simulation through FMPy, one instance reused.

``FMUPlant`` implements ``loop.plants.Plant`` with the Co-Simulation interface of
``fmus/<actuator>.fmu`` (``make fmus``). One FMU2Slave is instantiated per plant and reused:
``reset`` calls fmi2Reset (after the first run), sets the physical parameters before
initialization and initializes at t = 0; ``set_inputs`` writes the inputs, which the FMU holds
over the next ``do_step``. The measurements carry the reference model's names (F_cl, P_usage,
E_usage and I_m, omega_m or P_cyl).

Per-step cost: the FMI functions are called through ctypes with value-reference and value
arrays built once, so a communication step costs one fmi2SetReal, one fmi2DoStep and one
fmi2GetReal call (tests/test_fmu_plant.py measures it).

Safety: the FMU is checked before it is loaded (intact archive, the actuator's model, the GUID of
its build: ``fmi.archive.check_fmu``), unpacked into a private temporary directory that ``close``
removes; ``close`` is idempotent and any use after it raises ``RuntimeError`` (FMPy unloads the
library on fmi2FreeInstance, so a second call would jump into unmapped code). Each plant's calls
hold its own lock, so a plant shared between threads is never entered twice at once; a plant per
thread runs in parallel, each on its own copy of the library.
"""

from __future__ import annotations

import ctypes
import threading
import weakref
from pathlib import Path
from typing import Mapping

from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Real, fmi2True, fmi2ValueReference

from orchestrator.fmi.archive import Unpacked, actuator_model, check_fmu
from orchestrator.paths import FMU_DIRECTORY, missing  # noqa: F401 - FMU_DIRECTORY re-exported
from orchestrator.physics.reference import equations
from orchestrator.errors import IntegrationError

RELATIVE_TOLERANCE = 1e-6
"""CVODE relative tolerance passed to fmi2SetupExperiment."""


def fmu_path(name: str, directory: Path = FMU_DIRECTORY) -> Path:
    """``directory/<name>.fmu``; FileNotFoundError naming ``make fmus`` when it is not there."""
    path = Path(directory) / f"{name}.fmu"
    if not path.is_file():
        raise FileNotFoundError(missing(path))
    return path


class FMUSlave:
    """One Co-Simulation instance of an FMU with ctypes fast paths for fixed lists of variables.

    ``model_name``: the modelName the FMU must have (FMUFileError naming the file otherwise)."""

    def __init__(self, fmu: Path, instance_name: str, model_name: str | None = None):
        self.path = Path(fmu)
        self.description = check_fmu(self.path, model_name)
        self.references = {v.name: v.valueReference for v in self.description.modelVariables}
        self.lock = threading.RLock()
        self._unpacked = Unpacked(self.path)
        self._finalizer = weakref.finalize(self, self._unpacked.remove)
        try:
            slave = FMU2Slave(guid=self.description.guid, unzipDirectory=self._unpacked.directory,
                              modelIdentifier=self.description.coSimulation.modelIdentifier,
                              instanceName=instance_name)
            slave.instantiate()
        except BaseException:
            self._finalizer()
            raise
        self._slave: FMU2Slave | None = slave
        self.initialized = False

    @property
    def slave(self) -> FMU2Slave:
        """The FMPy instance; RuntimeError once closed."""
        if self._slave is None:
            raise RuntimeError(f"the {self.path.name} instance is closed: create a new one")
        return self._slave

    @property
    def closed(self) -> bool:
        return self._slave is None

    def vector(self, names: list[str]) -> tuple[ctypes.Array, ctypes.Array]:
        """(value references, value buffer) for ``names``; ValueError naming any unknown name."""
        unknown = [n for n in names if n not in self.references]
        if unknown:
            raise ValueError(f"{self.path.name} has no variable(s) {unknown}; rebuild with `make fmus` if the "
                             f"Modelica model has them")
        return (fmi2ValueReference * len(names))(*(self.references[n] for n in names)), (fmi2Real * len(names))()

    def start(self, parameters: Mapping[str, float], tolerance: float = RELATIVE_TOLERANCE) -> None:
        """Back to t = 0 (fmi2Reset after the first run), set ``parameters``, initialize."""
        with self.lock:
            slave = self.slave
            if self.initialized:
                slave.reset()
            slave.setupExperiment(tolerance=tolerance, startTime=0.0)
            if parameters:
                references, values = self.vector(list(parameters))
                values[:] = [float(v) for v in parameters.values()]
                slave.fmi2SetReal(slave.component, references, len(references), values)
            slave.enterInitializationMode()
            slave.exitInitializationMode()
            self.initialized = True

    def set(self, references: ctypes.Array, values: ctypes.Array) -> None:
        """fmi2SetReal of prepared arrays (FMPy raises FMICallException on an error status)."""
        with self.lock:
            slave = self.slave
            slave.fmi2SetReal(slave.component, references, len(references), values)

    def get(self, references: ctypes.Array, values: ctypes.Array) -> None:
        """fmi2GetReal into the prepared buffer ``values``."""
        with self.lock:
            slave = self.slave
            slave.fmi2GetReal(slave.component, references, len(references), values)

    def step(self, t: float, h: float) -> None:
        """fmi2DoStep from t [s] by h [s]."""
        with self.lock:
            slave = self.slave
            slave.fmi2DoStep(slave.component, t, h, fmi2True)

    def close(self) -> None:
        """Free the instance, unload the library and remove the unpacked files; again: nothing."""
        with self.lock:
            slave, self._slave = self._slave, None
            if slave is None:
                return
            try:
                if self.initialized:
                    slave.terminate()
            except FMICallException:
                pass  # an instance in the error state may refuse fmi2Terminate; freeing it is still allowed
            finally:
                self.initialized = False
                slave.freeInstance()
                self._finalizer()


class FMUPlant:
    """An actuator FMU as a ``loop.plants.Plant`` (inputs held over each communication step)."""

    def __init__(self, actuator: str, fmu: Path | None = None, tolerance: float = RELATIVE_TOLERANCE):
        self.actuator = actuator
        model = equations(actuator)
        self.fmu = FMUSlave(fmu or fmu_path(actuator), f"{actuator}_plant", actuator_model(actuator))
        self.tolerance = tolerance
        self.input_names = [name for name, _ in model.inputs]
        self.output_names = [name for name, _ in model.outputs]
        self._inputs = self.fmu.vector(self.input_names)
        self._outputs = self.fmu.vector(self.output_names)
        self._input_index = {name: i for i, name in enumerate(self.input_names)}
        self.time = 0.0

    def reset(self, params: Mapping[str, float]) -> None:
        """Back to rest at t = 0 with the physical parameters ``params`` (checked values, check_values;
        SI), inputs zero."""
        self.fmu.start(dict(params), self.tolerance)
        self.time = 0.0
        references, values = self._inputs
        values[:] = [0.0] * len(values)
        self.fmu.set(references, values)

    def set_inputs(self, values: Mapping[str, float]) -> None:
        """Inputs held over the next step: V_in [V], or u_b and u_d [1]."""
        references, buffer = self._inputs
        try:
            for name, value in values.items():
                buffer[self._input_index[name]] = value
        except KeyError:
            raise ValueError(f"{self.actuator} has no input(s) {sorted(set(values) - set(self._input_index))}; "
                             f"inputs: {self.input_names}") from None
        self.fmu.set(references, buffer)

    def do_step(self, h: float) -> None:
        """Advance the FMU by h [s]; IntegrationError (the master's failure) when the FMU's CVODE fails."""
        try:
            self.fmu.step(self.time, h)
        except FMICallException as err:
            raise IntegrationError(f"{self.fmu.path.name}: fmi2DoStep from t = {self.time:.6g} s failed ({err})") from err
        self.time += h

    def measurements(self) -> dict[str, float]:
        """F_cl [N], P_usage [W], E_usage [J] and I_m [A], omega_m [rad/s] (or P_cyl [Pa])."""
        references, values = self._outputs
        self.fmu.get(references, values)
        return dict(zip(self.output_names, values))

    def close(self) -> None:
        """Free the FMU instance and remove its files (idempotent; the plant is unusable afterwards)."""
        self.fmu.close()

    def __enter__(self) -> "FMUPlant":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
