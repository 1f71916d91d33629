"""Algorithm sections of models: each becomes a function of the variables it reads, whose outputs
are the variables it assigns (MLS 11.1: an algorithm section is one block that computes its
outputs from its inputs). shield.py gave rumoca the equation ``(v1, v2, ...) =
bbw_algorithm_<k>()`` in its place, so rumoca counts one equation per assigned variable; here the
call gets its real inputs, and sorting, solving and code generation treat it as the call of a
function with several outputs (functions.py).

At the start of each execution an assigned variable holds its start value (MLS 11.1.2), so
reading it before assigning it reads the start value. Relations in an algorithm would generate
events (the section is part of the model, not a function); the embedded back end refuses those on
time-varying values: write them inside noEvent(...) or as if-expressions in equations.
"""
from __future__ import annotations

import sympy

from modelica_compiler import mparse
from modelica_compiler.errors import BuildError
from modelica_compiler.functions import FunctionDef, FunctionTable, Local, BodyTranslator
from modelica_compiler.shield import AlgorithmText
from modelica_compiler.translate import TIME


def algorithm_call(table: FunctionTable, key: str, prefix: str, symbols: dict[str, sympy.Basic],
                   parameters: set[str], starts: dict[str, sympy.Expr | None],
                   value_types: dict[str, str]) -> tuple[list[sympy.Symbol], list[sympy.Expr]]:
    """(assigned variables, their values as calls) for algorithm ``key`` in the component ``prefix``.

    symbols: flat variable name -> symbol; parameters: the names of parameters and constants;
    starts: name -> start expression (None: 0).
    """
    section: AlgorithmText = table.library.algorithms[key]
    cache_key = f"{key}:{prefix}"
    if cache_key not in table.definitions:
        table.definitions[cache_key] = _definition(table, section, prefix, symbols, parameters, starts, value_types)
    definition = table.definitions[cache_key]
    args = definition.arguments
    outputs = [symbols[prefix + t] for t in section.targets]
    return outputs, [table.call(definition, args, definition.origin, k) for k in range(len(outputs))]


def _definition(table: FunctionTable, section: AlgorithmText, prefix: str, symbols: dict[str, sympy.Basic],
                parameters: set[str], starts: dict[str, sympy.Expr | None],
                value_types: dict[str, str]) -> FunctionDef:
    origin = mparse.where(section.path, section.text, section.start)
    scope = f"{section.class_name}" + (f" (as {prefix.rstrip('.')})" if prefix else "")
    index = len([d for d in table.order if d.c_name.startswith("algorithm_")]) + 1
    definition = FunctionDef(name=f"the algorithm section of {scope}", c_name=f"algorithm_{index}", origin=origin)
    arguments: list[sympy.Expr] = []
    steady: set[sympy.Symbol] = set()       # inputs that do not change in time (parameters)
    for target in section.targets:
        name = prefix + target
        if name not in symbols or not isinstance(symbols[name], sympy.Symbol):
            raise BuildError(f"{scope}, {origin}", f"the algorithm assigns '{target}', which is not a scalar variable "
                             "of the class", "assign scalar variables declared in the class")
        if value_types.get(name, "Real") != "Real":
            raise BuildError(f"{scope}, {origin}", f"the algorithm assigns {value_types[name]} variable '{target}'; "
                             "only Real variables are supported in algorithm sections by the embedded back end",
                             "compute the Integer or Boolean value in a when-equation, or build with COMPILER=omc")
        output = Local(target, "output", "Real", sympy.Symbol(f"v_{_c_name(target)}", real=True))
        start = Local(f"start({target})", "input", "Real", sympy.Symbol(f"s_{_c_name(target)}", real=True))
        definition.outputs.append(output)
        definition.inputs.append(start)
        arguments.append(starts.get(name) if starts.get(name) is not None else sympy.Integer(0))
        parameter_symbols = {symbols[p] for p in parameters if isinstance(symbols.get(p), sympy.Symbol)}
        if not arguments[-1].free_symbols - parameter_symbols:
            steady.add(start.symbol)
    reads: dict[str, Local] = {}

    def resolve(name: str, pos: int) -> Local | None:
        if name in reads:
            return reads[name]
        flat = "time" if name == "time" else prefix + name
        if flat != "time" and (flat not in symbols or not isinstance(symbols[flat], sympy.Symbol)):
            return None
        local = Local(name, "input", value_types.get(flat, "Real"), sympy.Symbol(f"v_{_c_name(name)}", real=True))
        reads[name] = local
        definition.inputs.append(local)
        arguments.append(TIME if flat == "time" else symbols[flat])
        if flat in parameters:
            steady.add(local.symbol)
        return local

    relations: list[tuple[sympy.Basic, int]] = []     # relations outside noEvent, checked below

    class _Translator(BodyTranslator):
        no_event = 0

        def expression(self, node: tuple) -> sympy.Basic:
            if node[0] == "call" and node[1] == "noEvent":
                self.no_event += 1
                try:
                    return super().expression(node)
                finally:
                    self.no_event -= 1
            value = super().expression(node)
            if node[0] == "bin" and node[1] in ("<", "<=", ">", ">=", "==", "<>") and not self.no_event:
                relations.append((value, node[-1]))
            return value

    body = _Translator(table, definition, scope, section.path, section.text, resolve=resolve)
    for output in definition.outputs:
        body.names[output.name] = output
    statements = body.statements(section.statements)
    prologue = [("assign", output, start.symbol, origin)
                for output, start in zip(definition.outputs, definition.inputs[:len(definition.outputs)])]
    varying = _varying(prologue + statements, {x.symbol for x in definition.inputs} - steady)
    for relation, pos in relations:
        if relation.free_symbols & varying:
            raise BuildError(body.at(pos), "a relation on time-varying values in an algorithm section: it would "
                             "generate events, which the embedded back end does not implement for algorithms",
                             "wrap the relation in noEvent(...) where no event is needed, or write it as an "
                             "if-expression in an equation")
    definition.body = prologue + statements
    definition.calls = [table._call_class(definition, k) for k in range(len(definition.outputs))]
    definition.arguments = arguments
    table.order.append(definition)
    return definition


def _varying(statements: list[tuple], varying: set[sympy.Symbol]) -> set[sympy.Symbol]:
    """The variables whose value may change in time: read from varying values, or assigned under a
    condition (or in a loop) that reads them. Iterated to the fixed point."""
    varying = set(varying)

    def visit(body: list[tuple], control: bool) -> bool:
        changed = False
        for statement in body:
            kind = statement[0]
            if kind == "assign":
                target, value = statement[1].symbol, statement[2]
                if target not in varying and (control or value.free_symbols & varying):
                    varying.add(target)
                    changed = True
            elif kind == "multi":
                inputs = set().union(*(a.free_symbols for a in statement[3]))
                for target in statement[1]:
                    if target is not None and target.symbol not in varying and (control or inputs & varying):
                        varying.add(target.symbol)
                        changed = True
            elif kind == "if":
                inner = control
                for condition, branch in statement[1]:
                    inner = inner or bool(condition.free_symbols & varying)
                    changed |= visit(branch, inner)
                changed |= visit(statement[2], inner)
            elif kind == "for":
                _, index, start, step, stop, inner_body, _ = statement
                inner = control or bool((start.free_symbols | step.free_symbols | stop.free_symbols) & varying)
                if inner and index.symbol not in varying:
                    varying.add(index.symbol)
                    changed = True
                changed |= visit(inner_body, inner)
            elif kind == "while":
                changed |= visit(statement[2], control or bool(statement[1].free_symbols & varying))
            elif kind in ("break", "return") and control and not jumps:
                jumps.append(kind)    # what follows depends on the condition too: everything assigned varies
                changed = True
        return changed

    jumps: list[str] = []
    while visit(statements, False):
        if jumps:
            varying |= _assigned_symbols(statements)
    return varying


def _assigned_symbols(statements: list[tuple]) -> set[sympy.Symbol]:
    found = set()
    for statement in statements:
        if statement[0] == "assign":
            found.add(statement[1].symbol)
        elif statement[0] == "multi":
            found |= {t.symbol for t in statement[1] if t is not None}
        elif statement[0] == "if":
            for _, branch in statement[1]:
                found |= _assigned_symbols(branch)
            found |= _assigned_symbols(statement[2])
        elif statement[0] == "for":
            found |= _assigned_symbols(statement[5]) | {statement[1].symbol}
        elif statement[0] == "while":
            found |= _assigned_symbols(statement[2])
    return found


def _c_name(name: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in name)
