"""A closed loop as an SSP 1.0 archive (plant, controller and reference FMUs), and running it in libcosim.

``export_ssp`` writes ``<name>.ssp``: a zip holding ``SystemStructure.ssd``, ``resources/<plant>.fmu``,
``resources/<controller>.fmu``, ``resources/ForceReference.fmu`` (the scenario's F_ref: step or
ramp) and one parameter file per component (``resources/plant.ssv``: the physical parameters;
``resources/controller.ssv``: the controller matrices, limits and friction model of
``controller_parameters``; ``resources/reference.ssv``: target and rate). The connections are the
reference to the controller's F_ref, the plant's measurements to the controller's inputs and the
controller's commands (V_in, or u_b and u_d) to the plant's inputs. The DefaultExperiment carries
libcosim's fixed-step algorithm annotation at the control rate.

``run_libcosim`` loads the archive with libcosim (libcosimpy's ``CosimExecution.from_ssp_file``),
runs it and returns the clamp force and the plant's other outputs at every communication point.

Communication in libcosim's fixed-step algorithm is Jacobi: all FMUs step from t_k, then outputs
are copied to inputs. The controller's output read at t_k is therefore computed from the
measurements of t_(k-1) (its state x_k is current), where ``fmu_loop.run`` sets the measurements of
t_k first; the feed-through D e of each loop lags one sample (50 us). tests/test_fmu_loop.py states
how much that moves the clamp force; ``JACOBI_TOLERANCE`` is what it allows.

``write_all`` (``make ssp``: ``python -m orchestrator.fmi.ssp [--output results/ssp]``) writes
``<actuator>_<set>_<scenario>.ssp`` for Table 1's sets and both scenarios, and beside them the parameter
files a user applies to the FMUs of ``make fmus`` alone: ``<actuator>_<set>_controller.ssv`` (the
controller FMU ``fmus/<actuator>Controller.fmu``: the set's designed coefficients) and
``<actuator>_<set>_closed_loop.ssv`` (the closed-loop FMU ``fmus/<actuator>ClosedLoop.fmu``: its
``design.*`` parameters).
"""

from __future__ import annotations

import argparse
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path
from typing import Mapping

import pandas as pd
from fmpy import read_model_description

from orchestrator.control.discrete import CONTROL_RATE
from orchestrator.fmi.commands import run_writer
from orchestrator.fmi.controllers import CONTROLLER_FMUS, CONTROLLER_INPUTS, controller_parameters
from orchestrator.fmi.plant import FMU_DIRECTORY, fmu_path
from orchestrator.fmi.records import closed_loop_start_values
from orchestrator.physics.parameters import PARAMETER_SETS, check_values, parameter_set
from orchestrator.physics.plant_signals import plant_units
from orchestrator.physics.scenarios import SCENARIOS, Scenario

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSP = "http://opensimulationplatform.com/SSP/OSPAnnotations"
PLANT, CONTROLLER, REFERENCE = "plant", "controller", "reference"
"""Component names in the SSD."""
REFERENCE_FMU = "ForceReference"
"""fmus/ForceReference.fmu (BrakeByWire.Control.ForceReference, `make fmus`)."""
SSP_DIRECTORY = Path("results") / "ssp"
"""Where ``make ssp`` writes."""
JACOBI_TOLERANCE = {"EHB": 1e-2, "EMB": 1e-5, "EWB": 2e-4}
"""Largest deviation of libcosim's run from ``fmu_loop.run``'s, F_cl and E_usage as fractions of their peak:
the one-sample lag of the Jacobi exchange (measured in tests/test_fmu_loop.py, about ten times the largest
there per actuator)."""


def export_ssp(actuator: str, params: Mapping[str, float], scenario: Scenario, destination: Path, *,
               rate: float = CONTROL_RATE, fmu_directory: Path = FMU_DIRECTORY) -> Path:
    """Write the closed loop of ``actuator`` with parameters ``params`` through ``scenario`` as the
    SSP ``destination``; FileNotFoundError (naming ``make fmus``) for a missing FMU."""
    p = check_values(actuator, dict(params))
    fmus = {PLANT: fmu_path(actuator, fmu_directory), CONTROLLER: fmu_path(CONTROLLER_FMUS[actuator], fmu_directory),
            REFERENCE: fmu_path(REFERENCE_FMU, fmu_directory)}
    values = {PLANT: p, CONTROLLER: controller_parameters(actuator, p, rate=rate, checked=True),
              REFERENCE: {"F_target": scenario.target, "rate": 0.0 if scenario.rate == float("inf") else scenario.rate}}
    types = {name: _types(fmu) for name, fmu in fmus.items()}
    ssd = _system_structure(actuator, scenario, rate, {name: fmu.name for name, fmu in fmus.items()}, types)
    destination = Path(destination)
    destination.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(destination, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("SystemStructure.ssd", ssd)
        for name, fmu in fmus.items():
            archive.write(fmu, f"resources/{fmu.name}")
            archive.writestr(f"resources/{name}.ssv", _parameter_set(name, values[name], types[name]))
    return destination


def connections(actuator: str) -> list[tuple[str, str, str, str]]:
    """(start element, start connector, end element, end connector) of the closed loop."""
    commands = [name for name, _ in plant_units(actuator, "inputs")]
    return ([(REFERENCE, "F_ref", CONTROLLER, "F_ref")]
            + [(PLANT, name, CONTROLLER, name) for name in CONTROLLER_INPUTS[actuator]]
            + [(CONTROLLER, name, PLANT, name) for name in commands])


def run_libcosim(ssp: Path, actuator: str, duration: float, rate: float = CONTROL_RATE) -> pd.DataFrame:
    """Run the SSP in libcosim for ``duration`` [s]: time [s] and the plant's outputs at every step."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)

    step_ns = int(round(1e9 / rate))
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=step_ns)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    index = execution.slave_index_from_instance_name(PLANT)
    if index is None or execution.num_slaves() != 3:
        raise RuntimeError(f"libcosim loaded {execution.num_slaves()} component(s) from {ssp}, expected "
                           f"'{PLANT}', '{CONTROLLER}' and '{REFERENCE}'")
    references = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    names = [name for name, _ in plant_units(actuator, "outputs")]
    units = dict(plant_units(actuator, "outputs"))
    vrs = [references[name] for name in names]
    n = int(round(duration * rate))
    rows = []
    for k in range(n + 1):
        if k > 0 and not execution.step():
            raise RuntimeError(f"libcosim failed at step {k} (t = {k / rate:.6g} s) of {ssp}")
        rows.append([k / rate, *observer.last_real_values(index, vrs)])
    return pd.DataFrame(rows, columns=["time [s]"] + [f"{name} [{units[name]}]" for name in names])


def _types(fmu: Path) -> dict[str, str]:
    return {v.name: v.type for v in read_model_description(str(fmu)).modelVariables}


def _system_structure(actuator: str, scenario: Scenario, rate: float, sources: dict[str, str],
                      types: dict[str, dict[str, str]]) -> bytes:
    for prefix, uri in (("ssd", SSD), ("ssc", SSC), ("ssv", SSV), ("osp", OSP)):
        ET.register_namespace(prefix, uri)
    root = ET.Element(f"{{{SSD}}}SystemStructureDescription", {"name": f"{actuator}_closed_loop", "version": "1.0"})
    system = ET.SubElement(root, f"{{{SSD}}}System", {"name": f"{actuator}_closed_loop",
                                                      "description": f"{actuator} with its controller, "
                                                                     f"{scenario.name} to {scenario.target:g} N"})
    elements = ET.SubElement(system, f"{{{SSD}}}Elements")
    wiring = connections(actuator)
    for name, source in sources.items():
        component = ET.SubElement(elements, f"{{{SSD}}}Component",
                                  {"name": name, "source": f"resources/{source}",
                                   "type": "application/x-fmu-sharedlibrary"})
        connectors = ET.SubElement(component, f"{{{SSD}}}Connectors")
        used = [(c, "output") for s, c, _, _ in wiring if s == name] + [(c, "input") for _, _, e, c in wiring
                                                                          if e == name]
        for connector, kind in used:
            ET.SubElement(ET.SubElement(connectors, f"{{{SSD}}}Connector", {"name": connector, "kind": kind}),
                          f"{{{SSC}}}{types[name][connector]}")
        bindings = ET.SubElement(component, f"{{{SSD}}}ParameterBindings")
        ET.SubElement(bindings, f"{{{SSD}}}ParameterBinding", {"source": f"resources/{name}.ssv"})
    links = ET.SubElement(system, f"{{{SSD}}}Connections")
    for start, start_connector, end, end_connector in wiring:
        ET.SubElement(links, f"{{{SSD}}}Connection", {"startElement": start, "startConnector": start_connector,
                                                      "endElement": end, "endConnector": end_connector})
    experiment = ET.SubElement(root, f"{{{SSD}}}DefaultExperiment", {"startTime": "0.0",
                                                                     "stopTime": repr(float(scenario.duration))})
    annotation = ET.SubElement(ET.SubElement(experiment, f"{{{SSD}}}Annotations"), f"{{{SSC}}}Annotation",
                               {"type": "com.opensimulationplatform"})
    ET.SubElement(ET.SubElement(annotation, f"{{{OSP}}}Algorithm"), f"{{{OSP}}}FixedStepAlgorithm",
                  {"baseStepSize": repr(1.0 / rate)})
    ET.indent(root)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8") + b"\n"


def _parameter_set(name: str, values: Mapping[str, float], types: dict[str, str]) -> bytes:
    """An SSV parameter set; a name the FMU does not have is an error (libcosim would only warn)."""
    unknown = sorted(set(values) - set(types))
    if unknown:
        raise ValueError(f"the {name} FMU has no variable(s) {unknown[:5]}: rebuild the FMUs with `make fmus`")
    ET.register_namespace("ssv", SSV)
    root = ET.Element(f"{{{SSV}}}ParameterSet", {"version": "1.0", "name": name})
    parameters = ET.SubElement(root, f"{{{SSV}}}Parameters")
    for variable, value in values.items():
        element = ET.SubElement(parameters, f"{{{SSV}}}Parameter", {"name": variable})
        if types[variable] == "Boolean":
            ET.SubElement(element, f"{{{SSV}}}Boolean", {"value": "true" if value else "false"})
        else:
            ET.SubElement(element, f"{{{SSV}}}Real", {"value": repr(float(value))})
    ET.indent(root)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8") + b"\n"


def parameter_file(values: Mapping[str, float], fmu: Path, name: str) -> bytes:
    """An SSV parameter set named ``name`` of ``values`` for ``fmu``; ValueError for a name ``fmu`` does not have."""
    return _parameter_set(name, values, _types(fmu))


def write_parameter_files(actuator: str, set_name: str, directory: Path, *,
                          fmu_directory: Path = FMU_DIRECTORY) -> list[Path]:
    """``<actuator>_<set>_controller.ssv`` and ``<actuator>_<set>_closed_loop.ssv`` under ``directory``."""
    params = check_values(actuator, parameter_set(actuator, set_name))
    files = {"controller": (controller_parameters(actuator, params, checked=True), CONTROLLER_FMUS[actuator]),
             "closed_loop": (closed_loop_start_values(actuator, params, set_name), f"{actuator}ClosedLoop")}
    paths = []
    for kind, (values, fmu) in files.items():
        path = Path(directory) / f"{actuator}_{set_name}_{kind}.ssv"
        path.write_bytes(parameter_file(values, fmu_path(fmu, fmu_directory), f"{actuator}_{set_name}"))
        paths.append(path)
    return paths


def write_all(directory: Path = SSP_DIRECTORY, sets=PARAMETER_SETS, scenarios=tuple(SCENARIOS), *,
              actuators=("EHB", "EMB", "EWB"), fmu_directory: Path = FMU_DIRECTORY) -> list[Path]:
    """`make ssp`: every actuator's ``<actuator>_<set>_<scenario>.ssp`` and its parameter files."""
    unknown = sorted(set(sets) - set(PARAMETER_SETS)) + sorted(set(scenarios) - set(SCENARIOS))
    if unknown:
        raise ValueError(f"unknown set or scenario {unknown}: the sets are {', '.join(PARAMETER_SETS)}, "
                         f"the scenarios {', '.join(SCENARIOS)}")
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    paths = []
    for actuator in actuators:
        for set_name in sets:
            for scenario in scenarios:
                paths.append(export_ssp(actuator, parameter_set(actuator, set_name), SCENARIOS[scenario],
                                        directory / f"{actuator}_{set_name}_{scenario}.ssp",
                                        fmu_directory=fmu_directory))
            paths += write_parameter_files(actuator, set_name, directory, fmu_directory=fmu_directory)
    return paths


def main(argv: list[str] | None = None) -> int:
    """`make ssp`."""
    parser = argparse.ArgumentParser(prog="python -m orchestrator.fmi.ssp",
                                     description="Write the closed loops of Table 1's sets as SSP archives and "
                                                 "the sets' parameter files for the controller and closed-loop FMUs.")
    parser.add_argument("--output", type=Path, default=SSP_DIRECTORY)
    parser.add_argument("--fmus", type=Path, default=FMU_DIRECTORY, help="the directory of make fmus")
    parser.add_argument("--sets", nargs="+", default=list(PARAMETER_SETS), metavar="SET")
    args = parser.parse_args(argv)
    return run_writer(lambda: write_all(args.output, args.sets, fmu_directory=args.fmus), args.output)


if __name__ == "__main__":
    sys.exit(main())
