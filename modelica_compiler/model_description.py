"""Write modelDescription.xml (FMI 2.0) for a generated model.

ModelStructure: Outputs and Derivatives list the states and inputs each one depends on
(from the sorted equations); InitialUnknowns lists, in index order, the outputs, calculated
parameters, states and derivatives whose initial value is calculated, without a dependencies
attribute (it depends on all knowns, which is always correct).
"""
from __future__ import annotations

import xml.etree.ElementTree as ET

import rumoca

from modelica_compiler.frontend import FlatModel
from modelica_compiler.layout import Layout, Slot
from modelica_compiler.structure import SortedModel
from modelica_compiler.errors import BuildError
from modelica_compiler.metadata import attributes as metadata_attributes
from modelica_compiler.producer import DEFAULT_PRODUCER, Producer
from modelica_compiler.sources import source_files
from modelica_compiler.units import BASE_NAMES, base_unit


# The categories runtime/*.c log under.
LOG_CATEGORIES = {
    "logEvents": "state events found by the Co-Simulation integrator",
    "logStatusWarning": "warnings of the Co-Simulation integrator (CVODE)",
    "logStatusError": "calls the FMU refused and failures of the equations or the integrator",
}


TOOL = "modelica_compiler"
"""The generationTool of every FMU, before the front end's version."""


def _number(value: float) -> str:
    return repr(float(value))


def model_description_xml(model: FlatModel, layout: Layout, sorted_model: SortedModel,
                          model_identifier: str, guid: str, producer: Producer = DEFAULT_PRODUCER) -> bytes:
    """The complete modelDescription.xml as UTF-8 bytes."""
    root = ET.Element("fmiModelDescription", {
        "fmiVersion": "2.0",
        "modelName": model.class_name,
        "guid": guid,
        "description": model.description or model.class_name,
        **metadata_attributes(producer),
        "generationTool": f"{TOOL} (rumoca {rumoca.version()} front end)",
        "variableNamingConvention": "structured",
        "numberOfEventIndicators": str(len(model.relations.relations)),
    })
    common = {"modelIdentifier": model_identifier, "canGetAndSetFMUstate": "true",
              "canSerializeFMUstate": "true", "providesDirectionalDerivative": "false" if model.functions is not None and
              model.functions.directional_unavailable else "true",
              "canNotUseMemoryManagementFunctions": "false"}
    ET.SubElement(root, "ModelExchange", common)
    ET.SubElement(root, "CoSimulation", {**common, "canHandleVariableCommunicationStepSize": "true",
                                         "canInterpolateInputs": "false", "maxOutputDerivativeOrder": "0"})
    for interface in (*root.iter("ModelExchange"), *root.iter("CoSimulation")):
        files = ET.SubElement(interface, "SourceFiles")
        for name in source_files(model_identifier):
            ET.SubElement(files, "File", {"name": name})
    units = sorted({s.unit for s in layout.slots if s.unit})
    if units:
        definitions = ET.SubElement(root, "UnitDefinitions")
        for name in units:
            try:
                unit = base_unit(name)
            except BuildError as error:
                users = ", ".join(s.name for s in layout.slots if s.unit == name)
                raise BuildError(f"{model.class_name} ({users})", error.problem, error.remedy) from None
            attributes = {k: str(unit.exponents[k]) for k in BASE_NAMES if unit.exponents.get(k)}
            if unit.factor != 1.0:
                attributes["factor"] = _number(unit.factor)
            ET.SubElement(ET.SubElement(definitions, "Unit", {"name": name}), "BaseUnit", attributes)
    categories = ET.SubElement(root, "LogCategories")
    for name, text in LOG_CATEGORIES.items():
        ET.SubElement(categories, "Category", {"name": name, "description": text})
    experiment = model.experiment
    default = {key: _number(value) for key, value in (
        ("startTime", experiment.start_time), ("stopTime", experiment.stop_time),
        ("tolerance", experiment.tolerance), ("stepSize", experiment.step_size)) if value is not None}
    if default:
        ET.SubElement(root, "DefaultExperiment", default)
    variables = ET.SubElement(root, "ModelVariables")
    for slot in layout.slots:
        _scalar_variable(variables, slot)
    _model_structure(root, layout, sorted_model)
    ET.indent(root)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8") + b"\n"


def _scalar_variable(parent: ET.Element, slot: Slot) -> None:
    attributes = {"name": slot.name, "valueReference": str(slot.value_reference)}
    if slot.description:
        attributes["description"] = slot.description
    attributes["causality"] = slot.causality
    attributes["variability"] = slot.variability
    if slot.initial:
        attributes["initial"] = slot.initial
    element = ET.SubElement(parent, "ScalarVariable", attributes)
    typed: dict[str, str] = {}
    if slot.value_type == "Real":
        if slot.unit:
            typed["unit"] = slot.unit
        if slot.min is not None:
            typed["min"] = _number(slot.min)
        if slot.max is not None:
            typed["max"] = _number(slot.max)
        if slot.nominal is not None:
            typed["nominal"] = _number(slot.nominal)
        if slot.derivative_of is not None:
            typed["derivative"] = str(slot.derivative_of + 1)
        if slot.start is not None:
            typed["start"] = _number(slot.start)
    elif slot.value_type == "Integer":
        if slot.min is not None:
            typed["min"] = str(int(slot.min))
        if slot.max is not None:
            typed["max"] = str(int(slot.max))
        if slot.start is not None:
            typed["start"] = str(int(slot.start))
    elif slot.start is not None:
        typed["start"] = "true" if slot.start else "false"
    ET.SubElement(element, slot.value_type, typed)


def _model_structure(root: ET.Element, layout: Layout, sorted_model: SortedModel) -> None:
    structure = ET.SubElement(root, "ModelStructure")
    state_symbols = {s.symbol for s in layout.states}

    def dependencies(slot: Slot) -> str:
        if slot.symbol in state_symbols:
            return str(slot.index + 1)
        known = sorted(layout.by_symbol[s].index + 1 for s in sorted_model.dependencies.get(slot.symbol, set()))
        return " ".join(map(str, known))

    outputs = [s for s in layout.slots if s.causality == "output"]
    if outputs:
        element = ET.SubElement(structure, "Outputs")
        for slot in outputs:
            ET.SubElement(element, "Unknown", {"index": str(slot.index + 1), "dependencies": dependencies(slot)})
    if layout.derivatives:
        element = ET.SubElement(structure, "Derivatives")
        for slot in layout.derivatives:
            ET.SubElement(element, "Unknown", {"index": str(slot.index + 1), "dependencies": dependencies(slot)})
    initial = [s for s in layout.slots
               if (s.causality == "output" and s.initial != "exact") or s.causality == "calculatedParameter"
               or (s.symbol in state_symbols and s.initial == "calculated") or s.derivative_of is not None]
    if initial:
        element = ET.SubElement(structure, "InitialUnknowns")
        for slot in sorted(initial, key=lambda s: s.index):
            ET.SubElement(element, "Unknown", {"index": str(slot.index + 1)})
