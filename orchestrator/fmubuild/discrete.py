"""when sample(start, interval) equations: periodic time events and the discrete updates they trigger.

Each when-equation whose condition is ``sample(start, interval)`` (parameter expressions, in
seconds) becomes a Sample, and each assignment in its body ``v = expr`` a DiscreteUpdate per
scalar element (``x = A*pre(x) + B*pre(v)`` gives one update per element of x). The variables
assigned there are discrete states: known during continuous evaluation, changed only at the
sample instants t = start + k*interval, k = 0, 1, ...

What the embedded back end accepts (anything else is refused, naming the class and equation):
the condition is one sample(...) call, there are no elsewhen branches, and the right-hand sides
read time-varying variables only through pre(), i.e. their left limits, the values held just
before the event. An update is then a function of values already known at the event, so one
pass (store pre, update, re-evaluate) is the whole event iteration.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any
from collections.abc import Callable

import sympy

from .errors import BuildError
from .translate import TIME, Matrix, Translator, as_number


@dataclass
class Sample:
    """sample(start, interval): time events at start + k*interval [s], k = 0, 1, ..."""

    start: sympy.Expr
    interval: sympy.Expr


@dataclass
class DiscreteUpdate:
    """At each event of samples[sample]: target := expression (pre() values and parameters)."""

    target: sympy.Symbol
    expression: sympy.Expr
    sample: int
    origin: str


OriginFunction = Callable[[dict[str, Any] | None, str], str]


def when_equations(class_name: str, chains: list[dict[str, Any]], variables: dict, translator: Translator,
                   origin_of: OriginFunction) -> tuple[list[Sample], list[DiscreteUpdate]]:
    """Samples and updates of the flat model's when-chains; BuildError for what is not supported."""
    samples: list[Sample] = []
    updates: list[DiscreteUpdate] = []
    parameters = {v.symbol for v in variables.values() if v.kind == "parameter"}
    for chain in chains:
        where = origin_of(chain.get("span"), "when-equation")
        translator.where = f"{class_name}, {where}"
        if chain.get("else_when"):
            raise BuildError(translator.where, "elsewhen branches are not supported by the embedded back end",
                             "write one when sample(...) equation per branch, or build with COMPILER=omc")
        condition = chain["first"]["condition"]
        (kind, body), = condition.items()
        if kind != "BuiltinCall" or body["function"] != "Sample" or len(body["args"]) != 2:
            raise BuildError(translator.where, "when-conditions other than sample(start, interval) are not "
                             "supported by the embedded back end", "use when sample(start, interval), or build "
                             "with COMPILER=omc")
        start, interval = (translator.expression(a, events=False) for a in body["args"])
        if (start.free_symbols | interval.free_symbols) - parameters:
            raise BuildError(translator.where, "sample(start, interval) needs parameter expressions",
                             "use parameters or literals for the start and the interval")
        samples.append(Sample(start=start, interval=interval))
        for equation in chain["first"]["equations"]:
            updates += _assignments(class_name, equation, len(samples) - 1, variables, parameters, translator,
                                    origin_of)
    _check_single_assignment(class_name, updates)
    return samples, updates


def _assignments(class_name: str, equation: dict[str, Any], sample: int, variables: dict,
                 parameters: set[sympy.Symbol], translator: Translator,
                 origin_of: OriginFunction) -> list[DiscreteUpdate]:
    (kind, body), = equation.items()
    where = origin_of(body.get("span") if isinstance(body, dict) else None, "when-equation")
    translator.where = f"{class_name}, when-equation {where}"
    if kind != "Assign":
        raise BuildError(translator.where, f"{kind} in a when-equation is not supported by the embedded back end",
                         "write assignments v = expression in when sample(...), or build with COMPILER=omc")
    target_name = body["target"]
    target = translator.symbols.get(target_name)
    if target is None:
        raise BuildError(translator.where, f"when-equation assigns unknown variable '{target_name}'",
                         "assign a declared variable")
    translator.in_when = True
    try:
        value = translator.expression(body["value"], events=False)
    finally:
        translator.in_when = False
    targets = list(target) if isinstance(target, Matrix) else [target]
    values = list(value) if isinstance(value, Matrix) else [value]
    if len(targets) != len(values):
        raise BuildError(translator.where, f"'{target_name}' has {len(targets)} elements, its value {len(values)}",
                         "assign a value of the variable's size")
    updates = []
    for symbol, expression in zip(targets, values):
        expression = as_number(expression)
        current = {s for s in expression.free_symbols if not str(s).startswith("pre(")} - parameters - {TIME}
        if current or TIME in expression.free_symbols:
            names = ", ".join(sorted(map(str, current | ({TIME} & expression.free_symbols))))
            raise BuildError(translator.where, f"the update of '{symbol}' reads {names} at the event",
                             "read time-varying variables through pre() in when sample(...) equations")
        if variables[str(symbol)].kind in ("parameter", "input"):
            raise BuildError(translator.where, f"when-equation assigns {variables[str(symbol)].kind} '{symbol}'",
                             "assign a discrete variable")
        updates.append(DiscreteUpdate(target=symbol, expression=expression, sample=sample, origin=where))
    return updates


def _check_single_assignment(class_name: str, updates: list[DiscreteUpdate]) -> None:
    seen: dict[sympy.Symbol, str] = {}
    for update in updates:
        if update.target in seen:
            raise BuildError(class_name, f"'{update.target}' is assigned in two when-equations:\n    "
                             f"{seen[update.target]}\n    {update.origin}", "assign each variable in one when-equation")
        seen[update.target] = update.origin
