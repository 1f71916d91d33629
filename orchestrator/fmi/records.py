"""The Python design as Modelica records: ``BrakeByWire.ClosedLoop``'s generated classes.

For each actuator, ``ClosedLoop.BaseClasses.<A>Design`` declares one design's fields: the plant's
physical parameters (``orchestrator.physics.parameters``, units and descriptions from there) and its
controller block's parameters (``controllers.controller_values``: the matrices padded to ``ORDERS``,
the anti-windup gains, limits and aids). ``ClosedLoop.Designs.<A><Set>`` (``EMBInitial``,
``EMBPaperTF``, ...) extends it with one parameter set's values and the cascade designed for them;
``ClosedLoop.Controllers.<A>Controller`` is the actuator's controller block with the initial set's
design as its defaults (the controller FMUs of ``make fmus``). The Python design is the
definition: these files are only written here, and tests/test_closed_loop_models.py regenerates them
and compares them with the committed ones.

Command line: ``python -m orchestrator.fmi.records [--optimized results/table1.csv] [--output DIR]``
(``make records``): Table 1's sets always; with ``--optimized`` (the table1.csv ``make optimize``
writes) also our optimized sets ``ours_tf`` and ``ours_nl``.
"""

from __future__ import annotations

import argparse
import ast
import functools
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np

from orchestrator import ACTUATORS
from orchestrator.fmi.commands import run_writer
from orchestrator.fmi.controllers import (
    CONTROLLER_CLASSES, FRICTION_MODEL, ORDERS, SUFFIX, controller_values, scalar_parameters)
from orchestrator.paths import MODELICA_DIRECTORY
from orchestrator.physics.parameters import PARAMETER_SETS, check_values, parameter_set, parameters

CLOSED_LOOP_DIRECTORY = MODELICA_DIRECTORY / "BrakeByWire" / "ClosedLoop"
"""The Modelica package ``BrakeByWire.ClosedLoop``; its BaseClasses, Designs and Controllers are written here."""
OPTIMIZED_SETS = ("ours_tf", "ours_nl")
"""Our optimized sets: columns of make optimize's table1.csv."""
SET_CLASS_SUFFIX = {"initial": "Initial", "paper_tf": "PaperTF", "paper_nl": "PaperNL", "ours_tf": "OursTF",
                    "ours_nl": "OursNL"}
"""Record name of each set: ``<actuator><suffix>``."""
SET_TITLES = {"initial": "Table 1's initial set", "paper_tf": "the paper's optimum with the transfer-function model",
              "paper_nl": "the paper's optimum with the nonlinear model",
              "ours_tf": "our optimum with the transfer-function model (make optimize)",
              "ours_nl": "our optimum with the nonlinear model (make optimize)"}
GENERATED = "Written by <code>python -m orchestrator.fmi.records</code> (<code>make records</code>); do not edit."

_LOOP_TITLES = {"current": "Current controller", "speed": "Speed controller", "force": "Force controller"}
_FIELD_UNITS = {
    "Ts": ("s", "Sample period of the controllers (the control rate's inverse)"),
    "D_current": ("V/A", "Current controller: feed-through"),
    "D_speed": ("A.s/rad", "Speed controller: feed-through"),
    "k_aw_current": ("A/V", "Current controller: anti-windup gain"),
    "k_aw_speed": ("rad/(A.s)", "Speed controller: anti-windup gain"),
    "V_max": ("V", "Supply voltage limit"),
    "I_max": ("A", "Motor current limit"),
    "band": ("N", "Force error over which the friction feed-forward reaches its full value"),
    "omega_approach": ("rad/s", "Motor speed that closes the clearance at the approach speed"),
    "F_contact": ("N", "Clamp force that counts as first contact"),
    "approach_on": ("1", "1: close the clearance first; 0: the actuator has no clearance"),
    "compensate_friction": (None, "Add the friction feed-forward current to the speed loop"),
    "k_aw_force": ("N", "Force controller: anti-windup gain"),
    "deadband": ("N", "Both valves close while |F_ref - F_cl| is below this"),
}
_FORCE_D_UNIT = {"EHB": "1/N", "EMB": "rad/(N.s)", "EWB": "rad/(N.s)"}


@dataclass(frozen=True)
class Field:
    """One field of a design record: name, Modelica unit (None: a Boolean), shape, description, dialog group."""

    name: str
    unit: str | None
    shape: tuple[int, ...]
    description: str
    group: str


@functools.cache
def record_fields(actuator: str) -> tuple[Field, ...]:
    """The fields of ``BaseClasses.<actuator>Design``: the plant's parameters, then the controller's
    (those ``controller_values`` gives for the initial set: the same for every set)."""
    fields = [Field(p.name, p.unit, (), p.description, "Plant") for p in parameters(actuator).values()]
    orders = {SUFFIX[loop]: order for loop, order in ORDERS.items() if _has_loop(actuator, loop)}
    for name in controller_values(actuator, parameter_set(actuator, "initial")):
        if name in FRICTION_MODEL:
            continue                                      # the plant's own fields, shared
        matrix, _, loop = name.partition("_")
        if matrix in ("A", "B", "C") and loop in orders:
            n = orders[loop]
            shape = (n, n) if matrix == "A" else (n,)
            what = {"A": "state matrix", "B": "input matrix (a column)", "C": "output matrix (a row)"}[matrix]
            fields.append(Field(name, "", shape, f"{_LOOP_TITLES[loop]}: {what}", "Controller"))
        elif name == "D_force":
            fields.append(Field(name, _FORCE_D_UNIT[actuator], (), "Force controller: feed-through", "Controller"))
        else:
            unit, description = _FIELD_UNITS[name]
            fields.append(Field(name, unit, (), description, "Controller"))
    return tuple(fields)


def _has_loop(actuator: str, loop: str) -> bool:
    return loop == "clamp force" if actuator == "EHB" else loop in ("current", "speed", "force")


def design_values(actuator: str, params: Mapping[str, float], set_name: str = "design") -> dict[str, object]:
    """Every field's value for physical parameters ``params``: the checked parameters and the designed
    controller. ValueError naming ``set_name`` and the parameter for values outside their domains."""
    try:
        p = check_values(actuator, dict(params))
    except ValueError as err:
        raise ValueError(f"{actuator} set {set_name!r}: {err}") from None
    values: dict[str, object] = dict(p)
    values |= {k: v for k, v in controller_values(actuator, p, checked=True).items() if k not in FRICTION_MODEL}
    values |= {f.name: bool(values[f.name]) for f in record_fields(actuator) if f.unit is None}
    check_record(actuator, record_name(actuator, set_name), values)
    return values


def record_name(actuator: str, set_name: str) -> str:
    """The Designs record of a set (``EMBPaperTF``); a set of one's own keeps its name."""
    return f"{actuator}{SET_CLASS_SUFFIX.get(set_name, set_name)}"


def check_record(actuator: str, record: str, values: Mapping[str, object]) -> None:
    """ValueError naming ``record`` and the field when ``values`` do not fit ``BaseClasses.<actuator>Design``:
    a field missing or unknown, or a matrix whose size is not the controller block's order."""
    fields = {f.name: f for f in record_fields(actuator)}
    missing, unknown = sorted(set(fields) - set(values)), sorted(set(values) - set(fields))
    if missing or unknown:
        raise ValueError(f"record {record}: fields missing {missing[:5]}, unknown {unknown[:5]}; "
                         f"the fields are those of BaseClasses.{actuator}Design")
    for name, field in fields.items():
        shape = np.shape(values[name])
        if shape != field.shape:
            raise ValueError(f"record {record}: {name} has shape {shape}, but the {CONTROLLER_CLASSES[actuator]} "
                             f"block's order makes it {field.shape}: pad the design with zeros to that order "
                             f"(orchestrator.fmi.controllers.ORDERS)")


def closed_loop_start_values(actuator: str, params: Mapping[str, float], set_name: str = "design") -> dict[str, float]:
    """The closed-loop FMU's design parameters (``design.A_force[1,1]``, ``design.K_t``, ...; Booleans as
    0/1) for physical parameters ``params``: what selects a set in ``fmus/<actuator>ClosedLoop.fmu``."""
    values = design_values(actuator, params, set_name)
    booleans = {name: float(value) for name, value in values.items() if isinstance(value, bool)}
    arrays = {name: value for name, value in values.items() if not isinstance(value, bool)}
    return {f"design.{name}": value for name, value in (scalar_parameters(arrays) | booleans).items()}


def optimized_sets(table1_csv: Path) -> dict[str, dict[str, dict[str, float]]]:
    """Our optimized sets from make optimize's ``table1.csv``: {actuator: {set: parameter values}}."""
    import pandas as pd

    path = Path(table1_csv)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such table; `make optimize` writes results/table1.csv")
    table = pd.read_csv(path)
    needed = {"actuator", "parameter", *OPTIMIZED_SETS}
    if not needed <= set(table.columns):
        raise ValueError(f"{path}: columns {sorted(needed - set(table.columns))} missing; "
                         f"expected make optimize's table1.csv")
    sets: dict[str, dict[str, dict[str, float]]] = {}
    for actuator, group in table.groupby("actuator", sort=False):
        for name in OPTIMIZED_SETS:
            sets.setdefault(str(actuator), {})[name] = parameter_set(str(actuator), "initial") | {
                str(r.parameter): float(getattr(r, name)) for r in group.itertuples()}
    return sets


def all_sets(table1_csv: Path | None = None) -> dict[str, dict[str, dict[str, float]]]:
    """Table 1's sets of every actuator, and our optimized ones from ``table1_csv`` when given."""
    sets = {a: {name: parameter_set(a, name) for name in PARAMETER_SETS} for a in ACTUATORS}
    if table1_csv is not None:
        for actuator, extra in optimized_sets(table1_csv).items():
            sets[actuator] |= extra
    return sets


def literal(value: object) -> str:
    """A Modelica literal: a Real, Boolean or nested array of Reals."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    array = np.asarray(value, dtype=float)
    if array.ndim == 0:
        return repr(float(array)).replace("e+", "e")
    return "{" + ", ".join(literal(row) for row in array) + "}"


def base_record(actuator: str) -> str:
    """``BaseClasses.<actuator>Design``."""
    lines = [f"within BrakeByWire.ClosedLoop.BaseClasses;",
             f'record {actuator}Design "One {actuator} design: the physical parameters and the controller designed for them"']
    for f in record_fields(actuator):
        dims = "[" + ", ".join(str(n) for n in f.shape) + "]" if f.shape else ""
        kind = "Boolean" if f.unit is None else "Real"
        unit = "" if f.unit is None or f.unit == "" else f'(unit="{f.unit}")'
        lines.append(f'  parameter {kind}{dims} {f.name}{unit} "{f.description}"'
                     f' annotation (Dialog(group="{f.group}"));')
    lines += [f'  annotation (Documentation(info="<html><p>The fields of one {actuator} design: the plant\'s parameters',
              f"(<code>orchestrator.physics.parameters</code>) and the parameters of <code>{CONTROLLER_CLASSES[actuator]}</code>",
              "(<code>orchestrator.fmi.controllers.controller_values</code>), the matrices padded with zeros to the block's",
              f"orders. The sets are the records of <code>ClosedLoop.Designs</code>. {GENERATED}</p></html>\"),",
              _ICON.format(text=f"{actuator} design") + ");",
              f"end {actuator}Design;", ""]
    return "\n".join(lines)


def set_record(actuator: str, set_name: str, values: Mapping[str, object]) -> str:
    """``Designs.<actuator><Set>``: the base record with one set's values."""
    if set_name not in SET_CLASS_SUFFIX:
        raise ValueError(f"unknown parameter set {set_name!r}: choose one of {', '.join(SET_CLASS_SUFFIX)}")
    name = record_name(actuator, set_name)
    check_record(actuator, name, values)
    return _extends_class("record", "Designs", name, f"BrakeByWire.ClosedLoop.BaseClasses.{actuator}Design",
                          f"{actuator}, {SET_TITLES[set_name]}, with the cascade designed for it", values,
                          [f.name for f in record_fields(actuator)],
                          f"<p>{actuator} with {SET_TITLES[set_name]} (<code>{set_name}</code>) and its controllers as "
                          "<code>orchestrator.control</code> designs and discretizes them at the control rate. "
                          f"{GENERATED}</p>", f"{actuator} {set_name}")


def controller_block(actuator: str, values: Mapping[str, object]) -> str:
    """``Controllers.<actuator>Controller``: the controller block with ``values`` (the initial set's) as defaults."""
    block = CONTROLLER_CLASSES[actuator]
    own = [f.name for f in record_fields(actuator) if f.group == "Controller"]
    own += list(FRICTION_MODEL) if actuator != "EHB" else []
    return _extends_class("block", "Controllers", f"{actuator}Controller", block,
                          f"{block.rsplit('.', 1)[-1]} with the {actuator}'s cascade designed for Table 1's initial set",
                          values, own,
                          f"<p>The controller FMU of <code>make fmus</code> for the {actuator}: <code>{block}</code> whose "
                          "defaults are the designed coefficients of Table 1's initial set (record "
                          f"<code>Designs.{actuator}Initial</code>). Other sets: set the parameters from that set's record "
                          "or from its SSP parameter file (<code>make ssp</code>). "
                          f"{GENERATED}</p>", f"{actuator} controller")


def _extends_class(keyword: str, package: str, name: str, base: str, description: str, values: Mapping[str, object],
                   names: list[str], info: str, icon: str) -> str:
    modifiers = ",\n".join(f"    {n}={literal(values[n])}" for n in names)
    return "\n".join([f"within BrakeByWire.ClosedLoop.{package};",
                      f'{keyword} {name} "{description}"',
                      f"  extends {base}(\n{modifiers});",
                      f'  annotation (Documentation(info="<html>{info}</html>"),',
                      _ICON.format(text=icon) + ");",
                      f"end {name};", ""])


_ICON = ("    Icon(graphics={{Rectangle(extent={{{{-100,60}},{{100,-60}}}}, lineColor={{0,0,0}}, fillColor={{255,255,220}}, "
         "fillPattern=FillPattern.Solid),\n"
         "                   Text(extent={{{{-150,110}},{{150,70}}}}, textString=\"%name\", lineColor={{0,0,255}}),\n"
         "                   Text(extent={{{{-90,40}},{{90,-40}}}}, textString=\"{text}\", lineColor={{0,0,0}})}})")


_RECORD = re.compile(r"^record (\w+) .*?^  extends BrakeByWire\.ClosedLoop\.BaseClasses\.(\w+)Design\((.*?)\);",
                     re.MULTILINE | re.DOTALL)
_MODIFIER = re.compile(r"^\s*(\w+)=(.*?),?$", re.MULTILINE)


def read_record(path: Path) -> tuple[str, str, dict[str, object]]:
    """(record name, actuator, field values) of a Designs record in the form ``set_record`` writes;
    ValueError naming the file for another form."""
    match = _RECORD.search(Path(path).read_text())
    if match is None or match[2] not in ACTUATORS:
        raise ValueError(f"{path}: not a design record (record NAME extends "
                         f"BrakeByWire.ClosedLoop.BaseClasses.<EHB|EMB|EWB>Design(...))")
    values: dict[str, object] = {}
    for name, text in _MODIFIER.findall(match[3]):
        python = text.replace("{", "[").replace("}", "]").replace("true", "True").replace("false", "False")
        try:
            value = ast.literal_eval(python)
        except (ValueError, SyntaxError):
            raise ValueError(f"{path}: record {match[1]}: {name} = {text} is not a number, Boolean or array of "
                             "numbers") from None
        values[name] = value if isinstance(value, bool) else np.asarray(value, dtype=float)
    return match[1], match[2], values


def record_problems(directory: Path = CLOSED_LOOP_DIRECTORY) -> list[str]:
    """What is wrong with the design records under ``directory/Designs`` (their fields and matrix sizes
    against the controller blocks' orders), one message per record; empty when all fit."""
    problems = []
    for path in sorted((Path(directory) / "Designs").glob("*.mo")):
        if path.name == "package.mo":
            continue
        try:
            name, actuator, values = read_record(path)
            check_record(actuator, name, values)
        except ValueError as err:
            problems.append(f"{path}: {err}")
    return problems


def generated_files(table1_csv: Path | None = None) -> dict[str, str]:
    """Every generated file of ``ClosedLoop``, by path relative to it: base records, set records,
    controller blocks and the package.order of each of those packages."""
    files: dict[str, str] = {}
    designs: list[str] = []
    for actuator, sets in all_sets(table1_csv).items():
        files[f"BaseClasses/{actuator}Design.mo"] = base_record(actuator)
        for set_name, params in sets.items():
            values = design_values(actuator, params, set_name)
            record = f"{actuator}{SET_CLASS_SUFFIX[set_name]}"
            files[f"Designs/{record}.mo"] = set_record(actuator, set_name, values)
            designs.append(record)
            if set_name == "initial":
                files[f"Controllers/{actuator}Controller.mo"] = controller_block(actuator, values)
    files["BaseClasses/package.order"] = "".join(f"{a}Design\n" for a in ACTUATORS)
    files["Designs/package.order"] = "".join(f"{d}\n" for d in designs)
    files["Controllers/package.order"] = "".join(f"{a}Controller\n" for a in ACTUATORS)
    return files


def write_records(directory: Path = CLOSED_LOOP_DIRECTORY, table1_csv: Path | None = None) -> list[Path]:
    """Write ``generated_files`` under ``directory``; set records of sets no longer generated are removed."""
    files = generated_files(table1_csv)
    directory = Path(directory)
    written = []
    for relative, text in files.items():
        path = directory / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.is_file() or path.read_text() != text:
            path.write_text(text)
        written.append(path)
    for stale in (directory / "Designs").glob("*.mo"):
        if f"Designs/{stale.name}" not in files and stale.name != "package.mo":
            stale.unlink()
    return written


def main(argv: list[str] | None = None) -> int:
    """`make records`."""
    parser = argparse.ArgumentParser(prog="python -m orchestrator.fmi.records",
                                     description="Write BrakeByWire.ClosedLoop's design records from the Python design.")
    parser.add_argument("--optimized", type=Path, help="make optimize's table1.csv: also write our optimized sets")
    parser.add_argument("--output", type=Path, default=CLOSED_LOOP_DIRECTORY, help="the ClosedLoop package directory")
    args = parser.parse_args(argv)
    return run_writer(lambda: write_records(args.output, args.optimized), args.output)


if __name__ == "__main__":
    sys.exit(main())
