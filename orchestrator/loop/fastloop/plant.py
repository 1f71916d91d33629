"""The actuator FMU as the kernel's plant: its binary, value references and state scales.

The FMU (``fmus/<actuator>.fmu``, ``make fmus``) stays the single model source: the kernel loads
its Model Exchange shared library, copied out of the archive only for the moment of the dlopen,
so no unpacked FMU is left on disk. Each Model Exchange state gets the typical magnitude the
SDIRK's Newton test uses.
"""

from __future__ import annotations

import math
import tempfile
import zipfile
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator, Mapping

from orchestrator.fmi.archive import actuator_model, check_fmu
from orchestrator.physics.reference import equations
from orchestrator.physics.corner import corner_equations


ScaleRule = Callable[[Mapping[str, float], Mapping[str, float]], float]
"""(reference state scales by name, parameters) -> scale of one FMU state."""

STATE_SCALES: dict[str, dict[str, ScaleRule]] = {
    # The FMU's bond-graph states are the reference model's states or their momenta; a momentum
    # scales with its flow times the inertance. The FMU's nominals (modelica/BrakeByWire) are
    # fixed magnitudes; these scales follow the parameters of each evaluation.
    "EHB": {
        "E_usage": lambda s, p: s["E_usage"],
        "fluid.q": lambda s, p: s["q_cyl"],
        "padMass.p": lambda s, p: s["p_p"],
        "caliper.x": lambda s, p: s["x_cal"],
    },
    "EMB": {
        "E_usage": lambda s, p: s["E_usage"],
        "drive.inductance.p": lambda s, p: s["I_m"] * p["L_m"],       # flux linkage L_m I_m [Wb]
        "drive.inertia.p": lambda s, p: s["omega_m"] * p["J_m"],      # angular momentum [N m s]
        "drive.friction.z": lambda s, p: s["z"],
        "caliper.x": lambda s, p: s["X_cal"],
    },
    "EWB": {
        "E_usage": lambda s, p: s["E_usage"],
        "drive.inductance.p": lambda s, p: s["I_m"] * p["L_m"],
        "drive.inertia.p": lambda s, p: s["omega_m"] * p["J_m"],
        "drive.friction.z": lambda s, p: s["z"],
        "shaftStiffness.q": lambda s, p: s["q_ax"],
        "wedgeMass.p": lambda s, p: s["V_w"] * p["m_w"] * (1 + math.tan(p["alpha"]) ** 2),
        "caliper.x": lambda s, p: s["X_w"] * math.tan(p["alpha"]),     # X_cal = X_w tan(alpha)
    },
}


VEHICLE_SCALES: dict[str, ScaleRule] = {
    # The corner FMUs' vehicle states (Vehicle.BaseClasses.PartialCorner, Vehicle.QuarterCar): the
    # reference corner's states (orchestrator.physics.corner) or their momenta.
    "E_brake": lambda s, p: s["E_brake"],
    "car.x": lambda s, p: s["x"],
    "car.wheelInertia.p": lambda s, p: s["omega"] * p["J_y"],     # angular momentum [N m s]
    "car.mass.p": lambda s, p: s["v"] * p["M"],                    # momentum [kg m/s]
    "car.E_tyre": lambda s, p: s["E_tyre"],
    "car.E_bearing": lambda s, p: s["E_bearing"],
}


def corner_model(actuator: str) -> str:
    """The modelName of ``actuator``'s corner FMU (the actuator braking the one-wheel vehicle)."""
    return f"BrakeByWire.Vehicle.{actuator}Corner"


@dataclass(frozen=True)
class PlantFMU:
    """What the kernel needs to know about one actuator FMU."""

    actuator: str
    archive: Path
    binary: str
    """The Model Exchange shared library's name inside the archive."""
    guid: str
    references: dict[str, int]
    """Value reference of every Real variable, by name."""
    states: tuple[str, ...]
    """Model Exchange states in the FMU's order."""
    n_indicators: int
    corner: bool = False
    """True for a corner FMU (``fmus/<actuator>Corner.fmu``): the actuator's states and the vehicle's."""

    def refs(self, names: list[str]) -> list[int]:
        """Value references of ``names``; ValueError naming the missing ones."""
        missing = [n for n in names if n not in self.references]
        if missing:
            raise ValueError(f"{self.archive.name} has no variable(s) {missing}: rebuild the FMUs with `make fmus`")
        return [self.references[n] for n in names]

    def state_scales(self, params: Mapping[str, float]) -> list[float]:
        """Typical magnitude of each state for the parameters ``params`` [SI]."""
        rules = STATE_SCALES[self.actuator] | (VEHICLE_SCALES if self.corner else {})
        unknown = [s for s in self.states if s not in rules]
        if unknown:
            raise ValueError(f"{self.archive.name} state(s) {unknown} have no scale: add them to "
                             f"orchestrator.loop.fastloop.plant.{'VEHICLE_SCALES' if self.corner else 'STATE_SCALES'}")
        eq = corner_equations(self.actuator) if self.corner else equations(self.actuator)
        reference = dict(zip(eq.state_names, eq.state_scale))
        return [float(rules[s](reference, params)) for s in self.states]

    @contextmanager
    def library(self) -> Iterator[str]:
        """A path to a copy of the shared library, removed when the ``with`` block ends.

        dlopen maps the file, so it can go as soon as it is loaded; the path is unique (a fresh
        temporary directory), because the dynamic loader returns an already loaded library for a
        path it has seen, and two FMUs' binaries must never be taken for one another."""
        with zipfile.ZipFile(self.archive) as z:
            data = z.read(self.binary)
        with tempfile.TemporaryDirectory(prefix="bbw-fastloop-") as directory:
            path = Path(directory) / Path(self.binary).name
            path.write_bytes(data)
            yield str(path)


def plant_fmu(actuator: str, archive: Path, corner: bool = False) -> PlantFMU:
    """The FMU ``archive`` of ``actuator`` (``corner``: of its corner), checked (``fmi.archive.check_fmu``)
    and described."""
    description = check_fmu(archive, corner_model(actuator) if corner else actuator_model(actuator))
    if description.modelExchange is None:
        raise ValueError(f"{archive} has no Model Exchange interface, which the fast closed loop needs: "
                         f"rebuild it with `make fmus`")
    binary = f"binaries/linux64/{description.modelExchange.modelIdentifier}.so"
    with zipfile.ZipFile(archive) as z:
        names = z.namelist()
    if binary not in names:
        raise FileNotFoundError(f"{archive} has no {binary}: rebuild it with `make fmus`")
    if any(n.startswith("resources/") for n in names):
        raise ValueError(f"{archive} has resources/, which the fast closed loop does not unpack; "
                         f"use closed_loop.run with an FMU plant instead")
    return PlantFMU(actuator=actuator, archive=archive, binary=binary, guid=description.guid,
                    references={v.name: v.valueReference for v in description.modelVariables
                                if v.type == "Real"},
                    states=tuple(d.variable.derivative.name for d in description.derivatives),
                    n_indicators=description.numberOfEventIndicators, corner=corner)
