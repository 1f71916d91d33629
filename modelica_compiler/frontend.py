"""Front end: rumoca parses, checks and flattens; this module turns its flat IR into a FlatModel.

The FlatModel holds scalar variables with their FMI-relevant attributes (array variables are
scalarized into elements named ``A[i,j]``), the continuous equations as sympy residuals
(residual = lhs - rhs = 0), each with the source position and text that error messages quote,
and the when sample(...) equations as discrete updates (discrete.py).
"""
from __future__ import annotations

import pickle
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import rumoca
import sympy

from modelica_compiler.attributes import check_attributes
from modelica_compiler.discrete import DiscreteUpdate, Sample, WhenChain, when_equations
from modelica_compiler import arrays
from modelica_compiler.errors import BuildError
from modelica_compiler.calls import FlatCalls
from modelica_compiler.functions import FunctionTable
from modelica_compiler.shield import shield_library
from modelica_compiler.translate import Matrix, RelationTable, Translator, as_number, element_name

RUMOCA_CHILD = Path(__file__).with_name("rumoca_child.py")
"""The script ``_load_isolated`` runs rumoca in."""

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
    symbol: sympy.Symbol
    fixed: bool | None = None        # the declared fixed attribute (None: not given)
    state_select: str = "Default"    # Never, Avoid, Default, Prefer or Always
    final: bool = False              # a final parameter (not tunable)
    declaration: str = ""            # 'file:line: text' of the declaration, for messages
    nominal_given: bool = False      # a nominal attribute was written (literal or not)


@dataclass
class Equation:
    """A continuous equation ``residual = 0`` with where it came from (``file:line: text``)."""

    residual: sympy.Expr
    origin: str


@dataclass
class Assertion:
    """assert(condition, message): evaluation fails with the message where condition is false."""

    condition: sympy.Basic
    message: str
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
    samples: list[Sample]
    updates: list[DiscreteUpdate]
    whens: list[WhenChain]           # when-equations on state and time events (discrete.py)
    discrete: list[str]              # variables assigned only in when-equations (discrete states)
    pre: list[sympy.Symbol]          # variables whose left limit pre() the updates read
    assertions: list[Assertion]
    initial_equations: list[Equation]  # the initial equation sections (initialization.py solves them)
    functions: FunctionTable | None = None  # user-defined functions and algorithm sections (functions.py)


def load_flat_model(model_file: Path, class_name: str, library_root: Path,
                    library_path: tuple[Path, ...] = ()) -> FlatModel:
    """Parse and flatten ``class_name`` from ``model_file`` (a .mo file or package.mo).

    library_root: directory that holds the top-level package (rumoca's root for lookups);
    library_path: further directories holding packages it uses (as MODELICAPATH, Modelica 3.6 section 13.3.3).
    Raises BuildError naming the class for Modelica errors and unsupported constructs.
    """
    root, file, library, copy = shield_library(library_root, model_file, class_name)
    try:
        roots = library_roots(library_root, root, library_path)
        try:
            flat, dae = _load_isolated(roots, _class_file(file, class_name) if len(roots) > 1 else file, class_name)
        except rumoca.RumocaError as error:
            problem = _describe_rumoca_error(error, library.used_files)
            remedy = ("give every unknown exactly one equation (count the equations of the class and its components)"
                      if "unbalanced" in problem else "fix the Modelica source at the position given")
            refusal = arrays.rumoca_refusal(problem, library.used_files, class_name)
            if refusal is not None:
                places, remedy = refusal
                problem = "\n  ".join([problem.splitlines()[0], *places])
            refused = BuildError(class_name, problem, remedy)
            refused.front_end = True
            raise refused from None
        sources = _source_texts(dae, roots)
    finally:
        copy.cleanup()
    table = FunctionTable(library, class_name) if library.shielded or library.algorithms else None
    return _build_flat_model(class_name, flat, sources, table)


def _load_isolated(roots: list[Path], file: Path, class_name: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """rumoca's flat and DAE forms of the class, computed in a child process (``rumoca_child.py``, a
    fresh interpreter; its docstring says why not a fork): rumoca 0.10.2 crashes the whole process on
    some models (a segmentation fault on a class extends of a replaceable class, ModelicaCompliance's
    Redeclare.ClassExtends.ClassExtends), which becomes a refusal naming the front end. RumocaError is
    raised again here with rumoca's message."""
    request = pickle.dumps(([str(r) for r in roots], str(file), class_name))
    child = subprocess.run([sys.executable, str(RUMOCA_CHILD)], input=request, capture_output=True, check=False)
    try:
        outcome, first, second = pickle.loads(child.stdout)
    except (pickle.UnpicklingError, EOFError, ValueError):
        last = child.stderr.decode(errors="replace").strip().splitlines()[-1:] or [""]
        refused = BuildError(class_name, f"rumoca 0.10.2, the front end, crashed on this model (exit "
                             f"{child.returncode}) instead of refusing or flattening it"
                             + (f": {last[0]}" if last[0] else ""),
                             "build with COMPILER=omc, or simplify the class's redeclarations and class extends")
        refused.front_end = True
        raise refused from None
    if outcome == "error":
        raise rumoca.RumocaError(first)
    if outcome == "exception":
        raise RuntimeError(f"reading rumoca's result: {first}")
    return first, second


def _describe_rumoca_error(error: Exception, files: list[Path]) -> str:
    """rumoca's message, plus file:line:column of syntax errors in ``files`` (the files the build
    read; rumoca's CompileError has no position)."""
    lines = [str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__]
    for path in files:
        for diagnostic in rumoca.validate_source(path.read_text(), filename=str(path)):
            if diagnostic.level == "error":
                text = diagnostic.message.strip()
                detail = next((ln.strip(" ×") for ln in text.splitlines() if "×" in ln), text.splitlines()[0])
                # The diagnostic's line field says 1 for parse errors; the rendered snippet
                # carries the real position as [file:line:column].
                position = re.search(r"\[[^\]]*:(\d+):(\d+)\]", text)
                line, column = (position.group(1), position.group(2)) if position else (diagnostic.line,
                                                                                        diagnostic.column)
                lines.append(f"{path}:{line}:{column}: {detail.strip()}")
    if len(lines) == 1:
        lines += _places_of_quoted_names(lines[0], files)
    return "\n  ".join(lines)


def _places_of_quoted_names(message: str, files: list[Path], most: int = 3) -> list[str]:
    """'file:line: text' where the names quoted in a compile error appear (rumoca gives no line)."""
    places = []
    for name in re.findall(r"'([^']+)'", message):
        token = re.compile(rf"(?<![\w.]){re.escape(name.split('.')[-1])}(?!\w)")
        for path in files:
            for number, text in enumerate(path.read_text().splitlines(), start=1):
                code = text.split("//")[0]
                if token.search(code) and not code.lstrip().startswith("within"):
                    places.append(f"{path}:{number}: {text.strip()}  ('{name}' appears here)")
    return places[:most]


def library_roots(library_root: Path, root: Path, library_path: tuple[Path, ...] = ()) -> list[Path]:
    """Where rumoca looks up classes: ``root`` (the library's directory, or its shielded copy), then
    each directory of ``library_path`` other than the library's own (so that a library, such as a
    test suite, can build on another's classes)."""
    roots = [root.resolve()]
    for directory in library_path:
        if directory.resolve() != library_root.resolve() and directory.resolve() not in roots and directory.is_dir():
            roots.append(directory.resolve())
    return roots


def _class_file(model_file: Path, class_name: str) -> Path:
    """The class's own file (one class per file) in the package that model_file (package.mo) opens,
    else model_file. rumoca 0.10.2 resolves classes of the other roots (BrakeByWire) only when it
    loads the class's own file, not through another package's package.mo."""
    if model_file.name != "package.mo":
        return model_file
    own = model_file.parent.joinpath(*class_name.split(".")[1:]).with_suffix(".mo")
    return own if own.is_file() else model_file


def _source_texts(dae: dict[str, Any], roots: list[Path]) -> dict[int, tuple[str, str]]:
    """source id -> (path, text) from the DAE's source map.

    Paths are relative to the directory above the library root that holds them (e.g.
    modelica/BrakeByWire/...), so that generated code, and with it the GUID, does not depend on
    where the checkout is.
    """
    texts = {}
    for source_id, path, text in dae.get("source_map", {}).get("files", []):
        resolved = Path(path).resolve()
        base = next((root.parent for root in roots if resolved.is_relative_to(root)), None)
        shown = resolved.relative_to(base) if base is not None else resolved
        texts[int(source_id)] = (str(shown), text)
    return texts


def _origin(span: dict[str, Any] | None, sources: dict[int, tuple[str, str]], fallback: str,
            scalar: sympy.Expr | None = None) -> str:
    """'file:line: equation' for a span, or the fallback text.

    The equation is the source text from the span to its semicolon; for the equations of a
    for-loop (rumoca points them at the loop variable) it is the scalar residual = 0 instead.
    """
    if not span or int(span["source"]) not in sources:
        return fallback
    path, text = sources[int(span["source"])]
    line = text.count("\n", 0, span["start"]) + 1
    end = text.find(";", span["start"])
    snippet = " ".join(text[span["start"]:end if end >= 0 else span["end"]].split())
    if scalar is not None and ("=" not in snippet or re.search(r"\bloop\b", snippet)):
        snippet = f"{scalar} = 0 (an equation of a for-loop)"
    return f"{path}:{line}: {snippet}"


def _keyword(value: Any) -> str:
    """rumoca writes enum-like fields either as a string or as {'Name': token}."""
    return value if isinstance(value, str) else next(iter(value))


def _build_flat_model(class_name: str, flat: dict[str, Any], sources: dict[int, tuple[str, str]],
                      table: FunctionTable | None = None) -> FlatModel:
    _check_supported(class_name, flat, sources)
    raw_variables: dict[str, dict[str, Any]] = flat["variables"]
    constants = {name for name, v in raw_variables.items() if _keyword(v["variability"]) == "Constant"}
    parameters = {name for name, v in raw_variables.items() if _keyword(v["variability"]) == "Parameter"}
    symbols = {name: _symbols(name, raw.get("dims") or []) for name, raw in raw_variables.items()}
    time_varying = {str(e) for name in set(raw_variables) - constants - parameters
                    for e in (symbols[name] if isinstance(symbols[name], Matrix) else [symbols[name]])}
    relations = RelationTable()
    translator = Translator(symbols, time_varying, relations, class_name)
    translator.symbols = {**symbols, **_constant_values(class_name, raw_variables, constants, translator)}
    translator.sizes = _sizes(raw_variables, parameters, flat.get("variable_type_names", {}), translator)
    if table is not None:   # the context is read when equations are translated (variables exist by then)
        type_names = flat.get("variable_type_names", {})
        translator.calls = FlatCalls(table, flat.get("functions") or {}, lambda: (
            {name: v.symbol for name, v in variables.items()},
            {name for name, v in variables.items() if v.kind == "parameter"},
            {name: v.start for name, v in variables.items()},
            {name: type_names.get(name.split("[")[0], v.value_type) for name, v in variables.items()}))
    variables = _variables(raw_variables, flat.get("variable_type_names", {}), constants, parameters, translator,
                           flat.get("variable_final_flags") or {}, sources)
    equations = _equations(class_name, arrays.for_equations(class_name, flat["equations"],
                                                            flat.get("structured_equations", [])),
                           raw_variables, variables, sources, translator)
    samples, updates, whens = when_equations(class_name, flat.get("when_chains", []), variables, translator,
                                             lambda span, fallback: _origin(span, sources, fallback))
    event_updates = [u for chain in whens for branch in chain.branches for u in branch.updates]
    discrete = list(dict.fromkeys(str(u.target) for u in updates + event_updates))
    derivative_names = {str(s) for eq in equations for s in eq.residual.free_symbols if str(s).startswith("der(")}
    states = [name for name in variables if f"der({name})" in derivative_names]
    for name in states:
        if variables[name].kind in ("parameter", "input"):
            raise BuildError(class_name, f"der() of {variables[name].kind} '{name}'",
                             "take der() of continuous variables only")
    for reinit in (r for chain in whens for branch in chain.branches for r in branch.reinits):
        if str(reinit.state) not in states:
            raise BuildError(reinit.origin, f"reinit of '{reinit.state}', which is not a state (it appears under no "
                             "der())", "reinit a variable that appears under der()")
    check_attributes(class_name, variables, states, discrete)
    initial_equations = _initial_equations(class_name, arrays.for_equations(
        class_name, flat.get("initial_equations", []), flat.get("initial_structured_equations", [])),
        sources, translator)
    arrays.fix_structural_parameters(variables, translator.structural, equations + initial_equations)
    return FlatModel(class_name=class_name, description=str(flat.get("model_description") or ""),
                     variables=variables, equations=equations, relations=relations, states=states,
                     experiment=_experiment(class_name, sources), samples=samples, updates=updates,
                     discrete=discrete, pre=sorted(translator.pre_used, key=str), whens=whens,
                     assertions=_assertions(class_name, flat.get("assert_equations", []), sources, translator),
                     initial_equations=initial_equations, functions=table)


def _class_position(class_name: str, sources: dict[int, tuple[str, str]]) -> str:
    """', file:line' of the class's declaration, or '' where it is not found."""
    pattern = re.compile(rf"^[ \t]*(?:\w+\s+)*(?:model|block|class)\s+{re.escape(class_name.split('.')[-1])}\b", re.M)
    for path, text in sources.values():
        match = pattern.search(text)
        if match:
            line = text.count("\n", 0, match.start()) + 1
            return f", {path}:{line}"
    return ""


def _check_supported(class_name: str, flat: dict[str, Any], sources: dict[int, tuple[str, str]]) -> None:
    """BuildError for the constructs the embedded back end does not translate."""
    for key, construct in (("algorithms", "algorithm sections"), ("initial_algorithms", "initial algorithms")):
        if flat.get(key):
            raise BuildError(class_name, f"{construct} are not supported by the embedded back end",
                             "express them as continuous equations with if-expressions, or build with COMPILER=omc")
    if flat.get("is_partial"):
        raise BuildError(f"{class_name}{_class_position(class_name, sources)}",
                         "the class is partial (incomplete by declaration)",
                         "build a class that extends it and completes it")
    if flat.get("initial_assert_equations"):
        raise BuildError(class_name, "assert() in an initial equation section is not supported by the embedded "
                         "back end", "move the assert to the equation section (it is then checked at every "
                         "evaluation, initialization included)")
    type_names: dict[str, str] = flat.get("variable_type_names", {})
    for name, raw in flat["variables"].items():
        if len(raw.get("dims") or []) > 2:
            where = _origin(raw.get("source_span"), sources, f"declaration of {name}")
            raise BuildError(f"{class_name}, {where}", f"array variable '{name}' has {len(raw['dims'])} dimensions "
                             "(the embedded back end takes vectors and matrices)",
                             "split it into matrices (Real X1[2, 2], X2[2, 2] for X[2, 2, 2]), or make it a field of "
                             "a component array (each component holding a matrix)")
        if type_names.get(name, "Real") not in VALUE_TYPES:
            raise BuildError(class_name, f"variable '{name}' has type {type_names.get(name)}",
                             "use Real, Integer or Boolean")


def _symbols(name: str, dims: list[int]) -> sympy.Basic:
    """The symbol of a scalar, or the Matrix of element symbols of an array (a vector is a column)."""
    if not dims:
        return sympy.Symbol(name, real=True)
    rows, columns = int(dims[0]), int(dims[1]) if len(dims) == 2 else 1
    return Matrix(rows, columns, [sympy.Symbol(element_name(name, (i + 1,) if len(dims) == 1 else (i + 1, j + 1)),
                                               real=True) for i in range(rows) for j in range(columns)])


def _sizes(raw_variables: dict[str, dict[str, Any]], parameters: set[str], type_names: dict[str, str],
           translator: Translator) -> dict[sympy.Symbol, sympy.Integer]:
    """Integer parameters with literal values, which array sizes (zeros(n, n)) may use."""
    sizes = {}
    for name in parameters:
        node = raw_variables[name].get("binding") or raw_variables[name].get("start")
        if type_names.get(name) == "Integer" and not raw_variables[name].get("dims") and node is not None:
            value = translator.expression(node, events=False)
            if isinstance(value, sympy.Integer):
                sizes[translator.symbols[name]] = value
    return sizes


def _constant_values(class_name: str, raw_variables: dict[str, dict[str, Any]], constants: set[str],
                     translator: Translator) -> dict[str, sympy.Expr]:
    """Constants are inlined: name -> value, with constants that use constants resolved."""
    values: dict[sympy.Symbol, sympy.Expr] = {}
    for name in constants:
        raw = raw_variables[name]
        value = raw.get("binding") or raw.get("start")
        if value is None:
            raise BuildError(class_name, f"constant '{name}' has no value", "give it a binding equation")
        values[sympy.Symbol(name, real=True)] = translator.expression(value, events=False)
    for _ in range(len(values)):
        values = {s: e.subs(values) for s, e in values.items()}
    return {str(s): v for s, v in values.items()}


def _variables(raw_variables: dict[str, dict[str, Any]], type_names: dict[str, str], constants: set[str],
               parameters: set[str], translator: Translator, finals: dict[str, bool],
               sources: dict[int, tuple[str, str]]) -> dict[str, Variable]:
    """The non-constant variables, arrays as their elements; inputs and outputs of components inside
    the model are locals."""
    variables: dict[str, Variable] = {}
    class_name = translator.where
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
        symbol = translator.symbols[name]
        elements = list(symbol) if isinstance(symbol, Matrix) else [symbol]
        translator.where = f"{class_name}, {_origin(raw.get('source_span'), sources, f'declaration of {name}')}"
        attributes = {key: _elements(translator, raw.get(key), len(elements), name)
                      for key in ("min", "max", "nominal", "start", "binding")}
        for k, element in enumerate(elements):
            variables[str(element)] = Variable(
                name=str(element), kind=kind, value_type=type_names.get(name, "Real"),
                unit=raw.get("unit") or None, description=raw.get("description") or None,
                min=_number(attributes["min"][k]), max=_number(attributes["max"][k]),
                nominal=_number(attributes["nominal"][k]), start=attributes["start"][k],
                binding=attributes["binding"][k], symbol=element, fixed=_fixed(raw.get("fixed"), k),
                state_select=_keyword(raw.get("state_select") or "Default"),
                final=bool(finals.get(name)), declaration=_origin(raw.get("source_span"), sources,
                                                                   f"declaration of {name}"),
                nominal_given=raw.get("nominal") is not None)
    translator.where = class_name
    return variables


def _fixed(raw: Any, k: int) -> bool | None:
    """The fixed attribute of element k (rumoca gives a list, one entry or one per element)."""
    if raw is None:
        return None
    values = raw if isinstance(raw, list) else [raw]
    if not values:
        return None
    return bool(values[k] if k < len(values) else values[0])


def _elements(translator: Translator, node: dict[str, Any] | None, n: int, name: str) -> list[sympy.Basic | None]:
    """An attribute for each of the n elements of a variable (a scalar value applies to all: 'each')."""
    if node is None:
        return [None] * n
    value = translator.expression(node, events=False)
    if not isinstance(value, Matrix):
        return [value] * n
    if len(value) != n:
        raise BuildError(translator.where, f"the value of '{name}' has {len(value)} elements, the variable {n}",
                         "give the array a value of its size")
    return list(value)


def _equations(class_name: str, raw_equations: list[tuple[dict[str, Any], dict[str, int]]],
               raw_variables: dict[str, dict[str, Any]], variables: dict[str, Variable],
               sources: dict[int, tuple[str, str]], translator: Translator) -> list[Equation]:
    """The continuous equations (array equations element by element), then the declaration
    equations of non-parameters (Real P = ...)."""
    equations = []
    for raw, indices in raw_equations:
        fallback = _fallback_origin(raw.get("origin"))
        generated = isinstance(raw.get("origin"), dict) and next(iter(raw["origin"])) in ("Connection", "FlowSum")
        where = fallback if generated else _loop_origin(raw, indices, sources, fallback)
        translator.where = f"{class_name}, equation {where}"
        translator.indices = {name: sympy.Integer(value) for name, value in indices.items()}
        component = raw.get("origin", {}).get("ComponentEquation", {}) if isinstance(raw.get("origin"), dict) else {}
        translator.component = component.get("component") or ""
        pairs = translator.calls.tuple_equation(translator, raw["residual"]) if translator.calls else None
        if pairs is not None:
            # rumoca's span of (a, b) = f(x) starts after the parenthesis
            where = translator.calls.origin or re.sub(r"(:\d+: )(?!\()", r"\1(", where, count=1)
            for lhs, rhs in pairs:
                equations += [Equation(residual=r, origin=o) for r, o in _element_equations(lhs - rhs, where)]
            continue
        residual = translator.expression(raw["residual"])
        if translator.calls is not None and translator.calls.origin is not None:
            equations.append(Equation(residual=residual, origin=translator.calls.origin))
            continue
        if not isinstance(residual, Matrix) and not generated and not indices:
            where = _origin(raw.get("span"), sources, fallback, residual)
        equations += [Equation(residual=r, origin=o) for r, o in _element_equations(residual, where)]
    translator.indices = {}
    bound = [name for name, raw in raw_variables.items() if raw.get("binding") is not None and
             any(variables.get(str(e)) is not None and variables[str(e)].kind != "parameter"
                 for e in arrays.elements(translator.symbols[name]))]
    for name in bound:
        origin = _origin(raw_variables[name].get("source_span"), sources, f"declaration of {name}")
        translator.where = f"{class_name}, {origin}"
        value = translator.expression(raw_variables[name]["binding"])
        variable = translator.symbols[name]
        if isinstance(variable, Matrix) != isinstance(value, Matrix) or \
                (isinstance(value, Matrix) and len(value) != len(variable)):
            shape = lambda v: f"an array of size {v.shape}" if isinstance(v, Matrix) else "a scalar"  # noqa: E731
            raise BuildError(translator.where, f"'{name}' is {shape(variable)}, its binding {shape(value)} "
                             "(MLS 10.1: a binding has the size of its variable)", "give them the same size")
        if isinstance(value, Matrix) and value.shape != variable.shape:
            if min(value.shape) != 1 or min(variable.shape) != 1:
                raise BuildError(translator.where, f"'{name}' has the size {variable.shape}, its binding "
                                 f"{value.shape} (MLS 10.1)", "give them the same size")
            value = Matrix(*variable.shape, list(value))      # a vector bound to an n x 1 or 1 x n matrix
        residual = variable - value.applyfunc(as_number) if isinstance(value, Matrix) else variable - as_number(value)
        equations += [Equation(residual=r, origin=o) for r, o in _element_equations(residual, origin)]
    return equations


def _loop_origin(raw: dict[str, Any], indices: dict[str, int], sources: dict[int, tuple[str, str]],
                 fallback: str) -> str:
    """'file:line: equation', with the loop variables' values for an equation of a for-loop."""
    where = _origin(raw.get("span"), sources, fallback)
    if indices:
        where += " (" + ", ".join(f"{name} = {value}" for name, value in indices.items()) + ")"
    return where


def _element_equations(residual: sympy.Basic, origin: str) -> list[tuple[sympy.Expr, str]]:
    """(residual, origin) of a scalar equation, or of each element of an array equation."""
    if not isinstance(residual, Matrix):
        return [(as_number(residual), origin)]
    rows, columns = residual.shape
    return [(as_number(residual[i, j]), f"{origin} (element [{i + 1}])" if columns == 1 else
             f"{origin} (element [{i + 1},{j + 1}])") for i in range(rows) for j in range(columns)]


def _initial_equations(class_name: str, raw_equations: list[tuple[dict[str, Any], dict[str, int]]],
                       sources: dict[int, tuple[str, str]], translator: Translator) -> list[Equation]:
    """The initial equations as residuals (relations evaluated directly: initialization is one instant)."""
    equations = []
    for raw, indices in raw_equations:
        where = _loop_origin(raw, indices, sources, "initial equation")
        translator.where = f"{class_name}, initial equation {where}"
        translator.indices = {name: sympy.Integer(value) for name, value in indices.items()}
        residual = translator.expression(raw["residual"], events=False)
        equations += [Equation(residual=r, origin=o) for r, o in _element_equations(residual, where)]
    translator.indices = {}
    translator.where = class_name
    return equations


def _assertions(class_name: str, raw_asserts: list[dict[str, Any]], sources: dict[int, tuple[str, str]],
                translator: Translator) -> list[Assertion]:
    """assert(condition, "message") of the equation sections (conditions evaluated without events)."""
    assertions = []
    for raw in raw_asserts:
        where = _origin(raw.get("span"), sources, "assert")
        translator.where = f"{class_name}, {where}"
        if raw.get("level") is not None:
            raise BuildError(translator.where, "assert() with a level argument is not supported by the embedded "
                             "back end", "drop the level argument (an assert is then an error)")
        (kind, body), = raw["message"].items()
        if kind != "Literal" or "String" not in body["value"]:
            raise BuildError(translator.where, "assert() with a message that is not a string literal is not "
                             "supported by the embedded back end", "write the message as one string literal")
        condition = translator.expression(raw["condition"], events=False)
        assertions.append(Assertion(condition=condition, message=body["value"]["String"], origin=where))
    translator.where = class_name
    return assertions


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

