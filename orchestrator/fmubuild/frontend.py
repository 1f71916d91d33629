"""Front end: rumoca parses, checks and flattens; this module turns its flat IR into a FlatModel.

The FlatModel holds scalar variables with their FMI-relevant attributes and the continuous
equations as sympy residuals (residual = lhs - rhs = 0), each with the source position and text
that error messages quote.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import rumoca
import sympy

from .errors import BuildError
from .translate import TIME, RelationTable, Translator, derivative_symbol

VALUE_TYPES = ("Real", "Integer", "Boolean")


@dataclass
class Variable:
    """One scalar of the flat model.

    kind: 'parameter', 'input', 'output' or 'local' (top-level outputs are 'output'; outputs of
    components inside the model are 'local'). start and binding are sympy expressions or None.
    """

    name: str
    kind: str
    value_type: str
    unit: str | None
    description: str | None
    min: float | None
    max: float | None
    nominal: float | None
    start: sympy.Expr | None
    binding: sympy.Expr | None
    fixed: bool | None
    symbol: sympy.Symbol


@dataclass
class Equation:
    """A continuous equation ``residual = 0`` with where it came from (``file:line: text``)."""

    residual: sympy.Expr
    origin: str


@dataclass
class Experiment:
    """The model's experiment annotation [s]; None where the annotation does not say."""

    start_time: float | None = None
    stop_time: float | None = None
    tolerance: float | None = None
    step_size: float | None = None


@dataclass
class FlatModel:
    """A flattened, scalar Modelica model ready for structural analysis."""

    class_name: str
    description: str
    variables: dict[str, Variable]
    equations: list[Equation]
    relations: RelationTable
    states: list[str]
    experiment: Experiment
    sources: list[Path] = field(default_factory=list)


def load_flat_model(model_file: Path, class_name: str, library_root: Path) -> FlatModel:
    """Parse and flatten ``class_name`` from ``model_file`` (a .mo file or package.mo).

    library_root: directory that holds the top-level package (rumoca's root for lookups).
    Raises BuildError naming the class for Modelica errors and unsupported constructs.
    """
    session = rumoca.Session(roots=[str(library_root)])
    try:
        model = session.load(str(model_file), model=class_name)
        flat = model.to_dict("flat")
        dae = model.to_dict("dae")
    except rumoca.RumocaError as error:
        raise BuildError(class_name, _describe_rumoca_error(error, model_file, library_root),
                         "fix the Modelica source at the position given") from None
    sources = _source_texts(dae)
    return _build_flat_model(class_name, flat, sources)


def _describe_rumoca_error(error: Exception, model_file: Path, library_root: Path) -> str:
    """rumoca's message, plus file:line:column of syntax errors (its CompileError has none)."""
    lines = [str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__]
    files = sorted(model_file.parent.rglob("*.mo")) if model_file.name == "package.mo" else [model_file]
    for path in files:
        for diagnostic in rumoca.validate_source(path.read_text(), filename=str(path)):
            if diagnostic.level == "error":
                first = diagnostic.message.strip().splitlines()
                detail = next((l.strip(" ×") for l in first if "×" in l), first[0] if first else "")
                lines.append(f"{path}:{diagnostic.line}:{diagnostic.column}: {detail.strip()}")
    return "\n  ".join(lines)


def _source_texts(dae: dict[str, Any]) -> dict[int, tuple[str, str]]:
    """source id -> (path, text) from the DAE's source map."""
    return {int(entry[0]): (entry[1], entry[2]) for entry in dae.get("source_map", {}).get("files", [])}


def _origin(span: dict[str, Any] | None, sources: dict[int, tuple[str, str]], fallback: str) -> str:
    """'file:line: source text' for a span, or the fallback text."""
    if not span or int(span["source"]) not in sources:
        return fallback
    path, text = sources[int(span["source"])]
    line = text.count("\n", 0, span["start"]) + 1
    snippet = " ".join(text[span["start"]:span["end"]].split())
    return f"{path}:{line}: {snippet}"


def _keyword(value: Any) -> str:
    """rumoca writes enum-like fields either as a string or as {'Name': token}."""
    return value if isinstance(value, str) else next(iter(value))


def _build_flat_model(class_name: str, flat: dict[str, Any], sources: dict[int, tuple[str, str]]) -> FlatModel:
    for key, construct in (("when_chains", "when-equations"), ("algorithms", "algorithm sections"),
                           ("structured_equations", "if- or for-equations"),
                           ("initial_algorithms", "initial algorithms")):
        if flat.get(key):
            raise BuildError(class_name, f"{construct} are not supported by the embedded back end",
                             "express them as continuous equations with if-expressions, or build with COMPILER=omc")
    raw_variables: dict[str, dict[str, Any]] = flat["variables"]
    type_names: dict[str, str] = flat.get("variable_type_names", {})
    symbols = {name: sympy.Symbol(name, real=True) for name in raw_variables}
    constants = {name for name, v in raw_variables.items() if _keyword(v["variability"]) == "Constant"}
    parameters = {name for name, v in raw_variables.items() if _keyword(v["variability"]) == "Parameter"}
    for name, raw in raw_variables.items():
        if raw.get("dims"):
            raise BuildError(class_name, f"array variable '{name}' is not supported", "use scalar variables")
        if type_names.get(name, "Real") not in VALUE_TYPES:
            raise BuildError(class_name, f"variable '{name}' has type {type_names.get(name)}",
                             "use Real, Integer or Boolean")
        if _keyword(raw["variability"]) == "Discrete":
            raise BuildError(class_name, f"discrete variable '{name}' is not supported by the embedded back end",
                             "make it a continuous variable or a parameter")
    relations = RelationTable()
    time_varying = set(raw_variables) - constants - parameters
    translator = Translator(symbols, time_varying, relations, class_name)

    # Constants are inlined: the translator maps their names to their values.
    constant_values: dict[sympy.Symbol, sympy.Expr] = {}
    for name in constants:
        raw = raw_variables[name]
        value = raw.get("binding") or raw.get("start")
        if value is None:
            raise BuildError(class_name, f"constant '{name}' has no value", "give it a binding equation")
        constant_values[symbols[name]] = translator.expression(value, events=False)
    for _ in range(len(constant_values)):
        constant_values = {s: e.subs(constant_values) for s, e in constant_values.items()}
    translator.symbols = {**symbols, **{str(s): v for s, v in constant_values.items()}}

    def attribute(raw: dict[str, Any], key: str) -> sympy.Expr | None:
        node = raw.get(key)
        return None if node is None else translator.expression(node, events=False)

    variables: dict[str, Variable] = {}
    for name, raw in raw_variables.items():
        if name in constants:
            continue
        causality = _keyword(raw["causality"])
        if name in parameters:
            kind = "parameter"
        elif causality == "Input" and "." not in name:
            kind = "input"
        elif causality == "Output" and "." not in name:
            kind = "output"
        else:
            kind = "local"
        fixed = raw.get("fixed")
        variables[name] = Variable(
            name=name, kind=kind, value_type=type_names.get(name, "Real"),
            unit=raw.get("unit") or None, description=raw.get("description") or None,
            min=_number(attribute(raw, "min")), max=_number(attribute(raw, "max")),
            nominal=_number(attribute(raw, "nominal")),
            start=attribute(raw, "start"), binding=attribute(raw, "binding"),
            fixed=bool(fixed[0]) if isinstance(fixed, list) and fixed else None,
            symbol=symbols[name])

    equations = []
    for raw in flat["equations"]:
        fallback = _fallback_origin(raw.get("origin"))
        generated = isinstance(raw.get("origin"), dict) and next(iter(raw["origin"])) in ("Connection", "FlowSum")
        where = fallback if generated else _origin(raw.get("span"), sources, fallback)
        translator.where = f"{class_name}, equation {where}"
        residual = translator.expression(raw["residual"])
        equations.append(Equation(residual=residual, origin=where))
    if flat.get("initial_equations"):
        raise BuildError(class_name, "initial equations are not supported by the embedded back end",
                         "give the states start values (with fixed=true) instead, or build with COMPILER=omc")

    derivative_names = {str(s) for eq in equations for s in eq.residual.free_symbols if str(s).startswith("der(")}
    states = [name for name in variables if f"der({name})" in derivative_names]
    for name in states:
        if variables[name].kind in ("parameter", "input"):
            raise BuildError(class_name, f"der() of {variables[name].kind} '{name}'", "take der() of continuous variables only")
    return FlatModel(class_name=class_name, description=str(flat.get("model_description") or ""),
                     variables=variables, equations=equations, relations=relations, states=states,
                     experiment=_experiment(class_name, sources),
                     sources=sorted({Path(p) for p, _ in sources.values()}))


def _fallback_origin(origin: Any) -> str:
    """Text for equations that rumoca generated (connections, flow sums)."""
    if isinstance(origin, dict):
        kind, detail = next(iter(origin.items()))
        if kind == "Connection":
            return f"connection {detail['lhs']} = {detail['rhs']}"
        if kind == "FlowSum":
            return f"flow balance {detail['description']}"
        return f"{kind} {detail}"
    return "generated equation"


def _number(expr: sympy.Expr | None) -> float | None:
    """A literal attribute value, or None."""
    if expr is None:
        return None
    if expr.free_symbols:
        return None
    return float(expr)


_EXPERIMENT_KEYS = {"StartTime": "start_time", "StopTime": "stop_time",
                    "Tolerance": "tolerance", "Interval": "step_size"}


def _experiment(class_name: str, sources: dict[int, tuple[str, str]]) -> Experiment:
    """Read experiment(...) from the class's annotation (the flat IR does not carry annotations)."""
    short = class_name.split(".")[-1]
    pattern = re.compile(rf"\b(?:model|block|class)\s+{re.escape(short)}\b(.*?)\bend\s+{re.escape(short)}\s*;", re.S)
    experiment = Experiment()
    for _, text in sources.values():
        match = pattern.search(text)
        if not match:
            continue
        annotation = re.search(r"experiment\s*\(([^)]*)\)", match.group(1))
        if annotation:
            for key, value in re.findall(r"(\w+)\s*=\s*([-+0-9.eE]+)", annotation.group(1)):
                if key in _EXPERIMENT_KEYS:
                    setattr(experiment, _EXPERIMENT_KEYS[key], float(value))
        break
    return experiment


__all__ = ["Variable", "Equation", "Experiment", "FlatModel", "load_flat_model", "TIME", "derivative_symbol"]
