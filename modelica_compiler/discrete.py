"""when sample(start, interval) equations: periodic time events and the discrete updates they trigger.

Each when-equation whose condition is ``sample(start, interval)`` (parameter expressions, in
seconds) becomes a Sample, and each assignment in its body ``v = expr`` a DiscreteUpdate per
scalar element (``x = A*pre(x) + B*pre(v)`` gives one update per element of x). The variables
assigned there are discrete states: known during continuous evaluation, changed only at the
sample instants t = start + k*interval, k = 0, 1, ...

A when sample(...) equation has no elsewhen branches and its right-hand sides read time-varying
variables only through pre(), i.e. their left limits, the values held just before the event. An
update is then a function of values already known at the event, so one pass (store pre, update,
re-evaluate) is the whole event iteration.

Every other when-equation is a WhenChain (state and time events): its conditions are Boolean
expressions whose relations are event indicators, with ``edge(b)``, ``change(v)``, ``pre(v)``,
``initial()`` and ``terminal()``; each branch (``when``, then each ``elsewhen``) fires when its
condition becomes true and no earlier branch of the chain fires, and then assigns its discrete
variables (from values at the event, and from pre() of the when-assigned ones) and reinitializes
states (``reinit``). The runtime iterates to a fixed point: after a branch fired, pre() takes the
new values and the conditions are evaluated again, until no branch fires (runtime/events.c).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any
from collections.abc import Callable

import sympy

from modelica_compiler.errors import BuildError
from modelica_compiler.translate import TIME, Matrix, Translator, as_number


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


@dataclass
class Reinit:
    """At the event: state := expression."""

    state: sympy.Symbol
    expression: sympy.Expr
    origin: str


@dataclass
class WhenBranch:
    """One branch of a when-chain: condition, and what it does when the condition becomes true."""

    condition: sympy.Basic
    updates: list[DiscreteUpdate]     # DiscreteUpdate.sample is -1 for these
    reinits: list[Reinit]
    origin: str


@dataclass
class WhenChain:
    """when c1 then ... elsewhen c2 then ... end when: at most one branch fires per event step."""

    branches: list[WhenBranch]


OriginFunction = Callable[[dict[str, Any] | None, str], str]


def when_equations(class_name: str, chains: list[dict[str, Any]], variables: dict, translator: Translator,
                   origin_of: OriginFunction) -> tuple[list[Sample], list[DiscreteUpdate], list[WhenChain]]:
    """Samples and their updates, and the other when-chains; BuildError for what is not supported."""
    samples: list[Sample] = []
    updates: list[DiscreteUpdate] = []
    when_chains: list[WhenChain] = []
    parameters = {v.symbol for v in variables.values() if v.kind == "parameter"}
    sampled = [chain for chain in chains if _is_sample(chain["first"]["condition"])]
    assigned = _assigned_names(chains)
    for chain in chains:
        where = origin_of(chain.get("span"), "when-equation")
        translator.where = f"{class_name}, {where}"
        if chain in sampled:
            if chain.get("else_when"):
                raise BuildError(translator.where, "elsewhen branches of when sample(...) are not supported by the "
                                 "embedded back end", "write one when sample(...) equation per branch, or build "
                                 "with COMPILER=omc")
            body = chain["first"]["condition"]["BuiltinCall"]
            start, interval = (translator.expression(a, events=False) for a in body["args"])
            if (start.free_symbols | interval.free_symbols) - parameters:
                raise BuildError(translator.where, "sample(start, interval) needs parameter expressions",
                                 "use parameters or literals for the start and the interval")
            samples.append(Sample(start=start, interval=interval))
            for equation in chain["first"]["equations"]:
                updates += _assignments(class_name, equation, len(samples) - 1, variables, parameters, translator,
                                        origin_of)
        else:
            when_chains.append(_when_chain(class_name, chain, variables, assigned, translator, origin_of))
    # a variable may be assigned in every branch of one chain, and in no other when-equation
    per_chain = [u for c in when_chains for u in {str(u.target): u for b in c.branches for u in b.updates}.values()]
    _check_single_assignment(class_name, updates + per_chain)
    return samples, updates, when_chains


def _is_sample(condition: dict[str, Any]) -> bool:
    (kind, body), = condition.items()
    return kind == "BuiltinCall" and body["function"] == "Sample" and len(body["args"]) == 2


def _assigned_names(chains: list[dict[str, Any]]) -> set[str]:
    """Variables assigned in any when-equation."""
    names = set()
    for chain in chains:
        for branch in [chain["first"], *chain.get("else_when", [])]:
            for equation in branch["equations"]:
                (kind, body), = equation.items()
                if kind == "Assign":
                    names.add(body["target"])
    return names


def _when_chain(class_name: str, chain: dict[str, Any], variables: dict, assigned: set[str],
                translator: Translator, origin_of: OriginFunction) -> WhenChain:
    """A when-chain on state or time events (conditions other than sample(...))."""
    branches = []
    targets: list[set[str]] = []
    for raw in [chain["first"], *chain.get("else_when", [])]:
        where = origin_of(raw.get("span") or chain.get("span"), "when-equation")
        translator.where = f"{class_name}, {where}"
        if _contains_sample(raw["condition"]):
            raise BuildError(translator.where, "sample() combined with other conditions or in an elsewhen is not "
                             "supported by the embedded back end", "write when sample(start, interval) on its own")
        translator.in_when = True
        try:
            condition = translator.expression(raw["condition"], events=True)
        finally:
            translator.in_when = False
        if isinstance(condition, Matrix):
            raise BuildError(translator.where, "a vector of when-conditions is not supported by the embedded back end",
                             "write the conditions joined by 'or'")
        if not isinstance(condition, sympy.logic.boolalg.Boolean) and not isinstance(condition, sympy.Symbol):
            raise BuildError(translator.where, "the when-condition is not a Boolean expression",
                             "write a relation or a Boolean variable")
        updates, reinits = [], []
        for equation in raw["equations"]:
            (kind, body), = equation.items()
            if kind == "Reinit":
                reinits.append(_reinit(class_name, body, variables, assigned, translator, where))
            else:
                updates += _event_assignments(class_name, equation, variables, assigned, translator, origin_of)
        targets.append({str(u.target) for u in updates})
        branches.append(WhenBranch(condition=condition, updates=updates, reinits=reinits, origin=where))
    return WhenChain(branches=branches)


def _contains_sample(node: Any) -> bool:
    if isinstance(node, dict):
        if node.get("function") == "Sample":
            return True
        return any(_contains_sample(v) for v in node.values())
    if isinstance(node, list):
        return any(_contains_sample(v) for v in node)
    return False


def _reinit(class_name: str, body: dict[str, Any], variables: dict, assigned: set[str], translator: Translator,
            where: str) -> Reinit:
    target = translator.symbols.get(body["state"])
    translator.where = f"{class_name}, reinit({body['state']}) in the when-equation {where}"
    if not isinstance(target, sympy.Symbol) or variables[str(target)].kind == "parameter":
        raise BuildError(translator.where, f"reinit of '{body['state']}', which is not a scalar state",
                         "reinit a scalar variable that appears under der()")
    value = _event_value(body["value"], f"reinit({target}, ...)", assigned, translator)
    return Reinit(state=target, expression=value, origin=translator.where)


def _assignment(class_name: str, equation: dict[str, Any], translator: Translator, origin_of: OriginFunction,
                remedy: str) -> tuple[dict[str, Any], str]:
    """(body, position) of an assignment v = expression in a when-body; BuildError for anything else."""
    (kind, body), = equation.items()
    where = origin_of(body.get("span") if isinstance(body, dict) else None, "when-equation")
    translator.where = f"{class_name}, when-equation {where}"
    if kind != "Assign":
        raise BuildError(translator.where, f"{kind} in a when-equation is not supported by the embedded back end",
                         remedy)
    return body, where


def _event_value(node: dict[str, Any], what: str, assigned: set[str], translator: Translator) -> sympy.Expr:
    """The right-hand side of a when-body on events: pre() allowed, no when-assigned variable read as it is."""
    translator.in_when = True
    try:
        value = as_number(translator.expression(node, events=False))
    finally:
        translator.in_when = False
    if isinstance(value, Matrix):
        raise BuildError(translator.where, f"{what} has an array value", "assign scalars in when-equations on events")
    read_now = sorted(str(s) for s in value.free_symbols if str(s) in assigned)
    if read_now:
        raise BuildError(translator.where, f"{what} reads {', '.join(read_now)}, which when-equations assign, at the "
                         "event", f"read it as pre({read_now[0]}) (the value before the event)")
    return value


def _event_assignments(class_name: str, equation: dict[str, Any], variables: dict, assigned: set[str],
                       translator: Translator, origin_of: OriginFunction) -> list[DiscreteUpdate]:
    """v = expression in a state-event when: values at the event, pre() of when-assigned variables."""
    body, where = _assignment(class_name, equation, translator, origin_of,
                              "write assignments v = expression and reinit(x, expression), or build with COMPILER=omc")
    target = translator.symbols.get(body["target"])
    if not isinstance(target, sympy.Symbol):
        raise BuildError(translator.where, f"when-equation assigns '{body['target']}', which is not a declared scalar",
                         "assign scalar discrete variables in when-equations")
    value = _event_value(body["value"], f"the update of '{target}'", assigned, translator)
    if variables[str(target)].kind in ("parameter", "input"):
        raise BuildError(translator.where, f"when-equation assigns {variables[str(target)].kind} '{target}'",
                         "assign a discrete variable")
    return [DiscreteUpdate(target=target, expression=value, sample=-1, origin=where)]


def _assignments(class_name: str, equation: dict[str, Any], sample: int, variables: dict,
                 parameters: set[sympy.Symbol], translator: Translator,
                 origin_of: OriginFunction) -> list[DiscreteUpdate]:
    body, where = _assignment(class_name, equation, translator, origin_of,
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
