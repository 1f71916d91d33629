"""The Modelica package: layout, parsing, flattening, balance, parameters and error messages."""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import pytest
import rumoca

from orchestrator.library import frontend as modelica
from orchestrator.physics.parameters import parameters

ROOT = modelica.MODELICA_ROOT
CLASSES = modelica.list_classes()
HEADER = re.compile(r"^(partial\s+)?(model|block|connector|package|class|record|function|type)\s+(\w+)\s*(=|\")",
                    re.MULTILINE)


def kind_of(class_name: str) -> tuple[bool, str]:
    """(partial, keyword) of a class from its file."""
    match = HEADER.search(modelica.class_file(class_name).read_text())
    assert match, f"{class_name}: no class header found"
    return bool(match.group(1)), match.group(2)


TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|//[^\n]*|/\*.*?\*/|\w+|\S', re.DOTALL)
PREFIXES = {"encapsulated", "partial", "final", "expandable", "operator", "pure", "impure", "redeclare",
            "replaceable", "inner", "outer"}
KEYWORDS = {"model", "block", "connector", "package", "class", "record", "function", "type"}


def tokens(text: str) -> list[str]:
    """Modelica tokens of ``text``: string literals whole, comments dropped."""
    return [t for t in TOKEN.findall(text) if not t.startswith(("//", "/*"))]


def parsed_header(text: str) -> tuple[str, str, str | None, list[str]]:
    """(keyword, name, description or None, tokens of the class's own annotation) of the class a
    file defines, read from its tokens: after `within ...;` the prefixes, the keyword and the name;
    the description is the string that follows the name (long form) or ends the short form
    `= type(modifiers) "description"`, outside any parentheses; the annotation is the last one at
    the class's level (just before `end <name>;`, or before `;` in the short form)."""
    t = tokens(text)
    if t[0] == "within":
        t = t[t.index(";") + 1:]
    i = 0
    while t[i] in PREFIXES:
        i += 1
    assert t[i] in KEYWORDS, f"no class keyword at {t[i]!r}"
    keyword, name, rest = t[i], t[i + 1], t[i + 2:]
    description = None
    if rest[0].startswith('"'):
        description = rest[0]
    elif rest[0] == "=":
        depth = 0
        for j, tok in enumerate(rest):
            depth += {"(": 1, ")": -1, "{": 1, "}": -1}.get(tok, 0)
            if depth == 0 and (tok == ";" or tok == "annotation"):
                break
            if depth == 0 and tok.startswith('"'):
                description = tok
    body = rest[:len(rest) - rest[::-1].index("end")] if "end" in rest else rest
    annotation = body[len(body) - body[::-1].index("annotation") - 1:] if "annotation" in body else []
    return keyword, name, description and description[1:-1], annotation


def flat_description(class_name: str) -> str | None:
    """The class description rumoca's flattened model carries (`class <Name> "description"`)."""
    flat = modelica.load(class_name).codegen("flat-modelica").files[0].content
    head = tokens(flat.split("\n", 1)[0])
    return head[2][1:-1] if len(head) > 2 and head[2].startswith('"') else None


def test_every_file_parses():
    for file in sorted((ROOT / "BrakeByWire").rglob("*.mo")):
        errors = [d.message for d in rumoca.validate(str(file)) if d.level == "error"]
        assert not errors, f"{file}: {errors}"


def test_msl_style_layout():
    # Resources/ holds files, not classes (as the MSL's Modelica/Resources).
    folders = [p for p in (ROOT / "BrakeByWire").rglob("*") if p.is_dir() and "Resources" not in p.parts]
    for folder in folders + [ROOT / "BrakeByWire"]:
        assert (folder / "package.mo").is_file(), f"{folder} has no package.mo"
        members = {p.stem for p in folder.glob("*.mo") if p.name != "package.mo"} | \
                  {p.name for p in folder.iterdir() if p.is_dir() and p.name != "Resources"}
        order = (folder / "package.order").read_text().split()
        assert sorted(order) == sorted(members), f"{folder}/package.order lists {order}, folder holds {sorted(members)}"
    for name in CLASSES:
        text = modelica.class_file(name).read_text()
        parent = name.rpartition(".")[0]
        assert text.startswith(f"within {parent};"), f"{name}: within clause must name {parent!r}"
        keyword, class_name, description, annotation = parsed_header(text)
        assert class_name == name.split(".")[-1], f"{name}: file holds class {class_name}"
        assert description and description.strip(), f"{name}: class has no description string"
        assert "Icon(" in text or "extends BrakeByWire.Icons." in text, f"{name}: no Icon annotation"
        if keyword != "connector":      # the MSL's connectors carry a description; Documentation is optional
            assert "Documentation" in annotation, f"{name}: no Documentation in the class annotation"
        if ".Examples." in name:
            assert "experiment(" in text, f"{name}: an example needs an experiment annotation"


def has_description(declaration: str) -> bool:
    """True when a one-line parameter declaration carries a description string after its modifiers."""
    head = re.match(r"\s*parameter\s+[\w.]+(?:\[[^\]]*\])?\s+\w+", declaration)
    rest = declaration[head.end():]
    if rest.startswith("("):
        depth, quoted = 0, False
        for i, ch in enumerate(rest):
            quoted ^= ch == '"'
            if not quoted:
                depth += {"(": 1, ")": -1}.get(ch, 0)
                if depth == 0:
                    rest = rest[i + 1:]
                    break
    return bool(re.match(r'\s*(=\s*[^"]+)?\s*"[^"]+"', rest))


def test_every_parameter_has_a_description_and_no_msl():
    declaration = re.compile(r"^\s*parameter\s+[\w.]+(?:\[[^\]]*\])?\s+\w+.*$", re.MULTILINE)
    for file in sorted((ROOT / "BrakeByWire").rglob("*.mo")):
        text = file.read_text()
        assert "Modelica." not in text.replace("modelica://", ""), f"{file} depends on the MSL"
        for decl in declaration.findall(text):
            assert has_description(decl), \
                f"{file}: parameter without description: {decl.strip()}"


# rumoca flattens no record on its own; a record is flattened where a model uses it (Vehicle.Roads.Burckhardt:
# Examples.CornerStops).
@pytest.mark.parametrize("name", [c for c in CLASSES if kind_of(c)[1] not in ("package", "connector", "record")])
def test_class_flattens(name):
    partial, _ = kind_of(name)
    assert flat_description(name) == parsed_header(modelica.class_file(name).read_text())[2], \
        f"{name}: the description read from the file is not the one rumoca reads"
    info = modelica.load(name).structure()
    if not partial:
        assert info.is_balanced, f"{name}: {info.n_equations} equations for {info.n_unknowns} unknowns"


# Physical states plus E_usage, the integral of P_usage.
EXPECTED = {
    "EHB": ({"fluid.q", "padMass.p", "caliper.x", "E_usage"}, {"u_b", "u_d"}, {"F_cl", "P_usage", "P_cyl"}),
    "EMB": ({"drive.inductance.p", "drive.inertia.p", "drive.friction.z", "caliper.x", "E_usage"}, {"V_in"},
            {"F_cl", "P_usage", "I_m", "omega_m"}),
    "EWB": ({"drive.inductance.p", "drive.inertia.p", "drive.friction.z", "shaftStiffness.q", "wedgeMass.p",
             "caliper.x", "E_usage"}, {"V_in"}, {"F_cl", "P_usage", "I_m", "omega_m"}),
}


@pytest.mark.parametrize("actuator", sorted(EXPECTED))
def test_actuator_states_inputs_outputs(actuator):
    states, inputs, outputs = EXPECTED[actuator]
    s = modelica.structure(f"BrakeByWire.Actuators.{actuator}")
    assert s.balanced
    assert set(s.states) == states and s.n_states == len(states)
    assert set(s.inputs) == inputs
    # rumoca lists an output that is also a state (E_usage) among the states only, and the outputs of
    # components (a detector's y) among the outputs: the model's interface is its top-level outputs.
    assert {name for name in s.outputs if "." not in name} == outputs


@pytest.mark.parametrize("model, class_name", [("EHB", "BrakeByWire.Actuators.EHB"), ("EMB", "BrakeByWire.Actuators.EMB"),
                                               ("EWB", "BrakeByWire.Actuators.EWB"), ("Vehicle", "BrakeByWire.Vehicle.OneWheel")])
def test_modelica_defaults_match_python_parameters(model, class_name):
    flat = modelica.load(class_name).parameters
    for p in parameters(model).values():
        name = p.name if p.name in flat else f"tyre.{p.name}"
        assert name in flat, f"{class_name} has no parameter {p.name}"
        info = flat[name]
        assert info.value == pytest.approx(p.value, rel=1e-12, abs=1e-300), f"{class_name}.{p.name}"
        assert info.unit == p.unit, f"{class_name}.{p.name}: unit {info.unit!r} != {p.unit!r}"
        assert info.description, f"{class_name}.{p.name} has no description"
        if p.optimized:     # min/max: the physical domain; Table 1's bounds are the optimizer's box
            upper = None if math.isinf(p.domain.upper) else pytest.approx(p.domain.upper)
            assert (info.min, info.max) == (p.domain.lower, upper), f"{class_name}.{p.name}: min/max are not its domain"


def broken_copy(tmp_path: Path, relative: str, old: str, new: str) -> Path:
    root = tmp_path / "modelica"
    shutil.copytree(ROOT, root)
    file = root / relative
    text = file.read_text()
    assert old in text
    file.write_text(text.replace(old, new, 1))
    return root


def line_of(root: Path, relative: str, snippet: str) -> int:
    return next(i for i, ln in enumerate((root / relative).read_text().splitlines(), 1) if snippet in ln)


def test_unresolved_reference_names_class_file_and_line(tmp_path):
    rel = "BrakeByWire/Actuators/EMB.mo"
    root = broken_copy(tmp_path, rel, "P_usage = V_in*I_m;", "P_usage = V_in*I_motor;")
    with pytest.raises(modelica.ModelicaError) as err:
        modelica.load("BrakeByWire.Actuators.EMB", root)
    assert err.value.class_name == "BrakeByWire.Actuators.EMB"
    assert err.value.file == root / rel
    assert err.value.line == line_of(root, rel, "I_motor")
    assert "I_motor" in str(err.value) and f"EMB.mo:{err.value.line}" in str(err.value)


def test_syntax_error_in_a_used_class_names_its_file_and_line(tmp_path):
    rel = "BrakeByWire/Actuators/EWB.mo"
    root = broken_copy(tmp_path, rel, "der(E_usage) = P_usage;", "der(E_usage) = P_usage +;")
    with pytest.raises(modelica.ModelicaError) as err:
        modelica.load("BrakeByWire.Examples.EWBVoltageSteps", root)
    assert err.value.class_name == "BrakeByWire.Examples.EWBVoltageSteps"
    assert err.value.file == root / rel
    assert err.value.line == line_of(root, rel, "P_usage +;")


def test_unknown_class_is_reported():
    with pytest.raises(modelica.ModelicaError, match="no such class"):
        modelica.load("BrakeByWire.Actuators.XYZ")
