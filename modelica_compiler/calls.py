"""Calls of user-defined functions in the flat equations: the front end's hook into the function
table (:mod:`modelica_compiler.functions`) and the algorithm sections (:mod:`modelica_compiler.algorithms`).

Kept apart from both so that imports point one way: algorithms builds on functions, this on both.
"""
from __future__ import annotations

from typing import Any

import sympy

from modelica_compiler.algorithms import algorithm_call
from modelica_compiler.errors import BuildError
from modelica_compiler.functions import FunctionTable, shape
from modelica_compiler.translate import as_number


class FlatCalls:
    """Function calls in rumoca's flat equations -> UserCall nodes (the shielded names mapped back).

    flat_functions: the flat IR's function table (name as called -> entry with the shielded
    external name); context(): (symbols, parameter names, start values, value types) of the model,
    for algorithm sections.
    """

    def __init__(self, table: FunctionTable, flat_functions: dict[str, Any], context: Any) -> None:
        self.table = table
        self.flat_functions = flat_functions
        self.context = context
        self.origin: str | None = None     # the last call's algorithm section ('file:line: algorithm'), if any

    def outputs(self, translator: Any, body: dict[str, Any], events: bool) -> tuple[list | None, list[sympy.Expr]]:
        """(assigned variables of an algorithm section or None, the call's value per output)."""
        name = body["name"]["name"]
        self.origin = None
        entry = self.flat_functions.get(name) or {}
        shielded = (entry.get("external") or {}).get("function_name", "")
        if shielded in self.table.library.algorithms:
            symbols, parameters, starts, types = self.context()
            prefix = f"{translator.component}." if translator.component else ""
            targets, values = algorithm_call(self.table, shielded, prefix, symbols, parameters, starts, types)
            self.origin = values[0].definition.origin
            return targets, values
        if shielded not in self.table.library.shielded:
            raise BuildError(translator.where, f"call of function '{name}', which is not a function of the library "
                             "being built", "declare the function in the library, or build with COMPILER=omc")
        args = [as_number(translator.expression(a, events)) for a in body["args"]]
        shapes = tuple(shape(a) for a in args)
        try:
            definition = self.table.by_class(self.table.library.classes[self.table.library.shielded[shielded]],
                                             shapes if any(shapes) else None)
        except BuildError as error:     # name the call too
            raise BuildError(f"{translator.where}: in {error.where}", error.problem, error.remedy) from None
        return None, [self.table.call(definition, args, translator.where, k) for k in range(len(definition.outputs))]

    def __call__(self, translator: Any, body: dict[str, Any], events: bool) -> sympy.Expr:
        targets, values = self.outputs(translator, body, events)
        if targets is not None and len(targets) > 1:
            raise BuildError(translator.where, "an algorithm section's call used as one value",
                             "this is a back-end bug; please report it with the model")
        return values[0]

    def tuple_equation(self, translator: Any, residual: dict[str, Any]) -> list[tuple[sympy.Expr, sympy.Expr]] | None:
        """[(lhs, rhs)] for ``(a, b, ...) = f(...)``; None for other equations."""
        binary = residual.get("Binary") if isinstance(residual, dict) else None
        if not binary or binary["op"] != "Sub" or "Tuple" not in binary["lhs"] or "FunctionCall" not in binary["rhs"]:
            return None
        targets, values = self.outputs(translator, binary["rhs"]["FunctionCall"], True)
        elements = binary["lhs"]["Tuple"]["elements"]
        if len(elements) > len(values):
            raise BuildError(translator.where, f"{len(elements)} variables assigned from a call with {len(values)} "
                             "outputs", "assign at most as many variables as the function has outputs")
        pairs = []
        for element, value in zip(elements, values):
            if element is None or element == "Empty" or (isinstance(element, dict) and "Empty" in element):
                continue
            pairs.append((translator.expression(element, True), value))
        return pairs
