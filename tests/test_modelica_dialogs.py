"""The Modelica library as a tool's parameter dialog shows it: every parameter of the actuators and the
vehicle in the Dialog tab and group its origin in orchestrator.physics.parameters says (one
definition: the parameter table), and the connectors documented."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from orchestrator.physics.parameters import TABLE1, Parameter, parameters

LIBRARY = Path(__file__).resolve().parent.parent / "modelica" / "BrakeByWire"
DECLARING = {
    "EHB": ["Actuators/EHB.mo"], "EMB": ["Actuators/EMB.mo"], "EWB": ["Actuators/EWB.mo"],
    "Vehicle": ["Vehicle/BaseClasses/QuarterCarParameters.mo", "Vehicle/BaseClasses/BrakeParameters.mo"],
}
"""Where each model of the parameter table declares its parameters (the corners extend both)."""
DECLARATION = re.compile(r'^\s*parameter [\w.]+ (\w+)(?:\([^)]*\))? = [^"]*"[^"]*"'
                         r'(?: annotation \(Dialog\((?:tab="([^"]+)", )?group="([^"]+)"\)\))?;$', re.M)


def expected_dialog(model: str, p: Parameter) -> tuple[str, str]:
    """(tab, group) of ``p`` in the parameter dialog: Table 1's optimized parameters first, then the
    constants by origin (docs/parameters.md's sections), the numerical choices on a tab of their own;
    the vehicle's on the Vehicle tab of a corner."""
    if p.origin.startswith("numerical choice"):
        return "Numerics", "Regularization"
    tab = "Vehicle" if model == "Vehicle" else "General"
    if p.origin == TABLE1:
        return tab, "Table 1 (optimized by the paper)"
    if p.origin.startswith("Burckhardt"):
        return tab, "Road (Burckhardt, dry asphalt)"
    if "first author's public model" in p.origin:
        return tab, "First author's model (docs/parameters.md)"
    if "engineering estimate" in p.origin:
        return tab, "Estimates (docs/parameters.md)"
    return tab, "Other"


def declared_dialogs(model: str) -> dict[str, tuple[str, str] | None]:
    found = {}
    for relative in DECLARING[model]:
        for name, tab, group in DECLARATION.findall((LIBRARY / relative).read_text()):
            found[name] = (tab or "General", group) if group else None
    return found


@pytest.mark.parametrize("model", DECLARING)
def test_every_parameter_is_in_the_dialog_group_of_its_origin(model):
    declared = declared_dialogs(model)
    for p in parameters(model).values():
        assert p.name in declared, f"{model}.{p.name}: no one-line declaration found in {DECLARING[model]}"
        assert declared[p.name] == expected_dialog(model, p), f"{model}.{p.name} ({p.origin})"


CONNECTORS = sorted((LIBRARY / "Interfaces").glob("*.mo"))


@pytest.mark.parametrize("path", [p for p in CONNECTORS if re.search(r"^connector ", p.read_text(), re.M)],
                         ids=lambda p: p.stem)
def test_every_connector_is_documented(path):
    text = path.read_text()
    info = re.search(r'Documentation\(info="(.*?)"\)', text, re.S)
    assert info and len(re.sub(r"<[^>]+>", "", info.group(1)).split()) >= 15, f"{path.name} has no documentation"
