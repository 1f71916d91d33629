"""Where each variable lives in the FMU and which FMI attributes it gets.

All variables share one array r[] in the generated C. Real variables come first, so a Real
value reference is the index; Integer and Boolean parameters are stored after them and get
value references of their own type, numbered from 0 (Integer and Boolean parameters, then
Boolean discrete states, then Boolean unknowns). The FMI causality/variability/initial
combinations chosen here are ones the FMI 2.0 standard allows (section 2.2.7, table of combinations):

  parameter with a literal value     parameter / fixed / exact
  parameter that nothing uses        local / constant / exact (consumed by flattening)
  parameter bound to an expression   calculatedParameter / fixed / calculated
  top-level input                    input / continuous (start required, no initial)
  state, literal start               output or local / continuous / exact
  state, start from parameters       output or local / continuous / calculated
  state derivative, other unknowns   output or local / continuous / calculated
  discrete state (when-equations)    output or local / discrete / exact
  Integer or Boolean unknown         output or local / discrete / calculated

  state, parameter fixed=false, when   output or local / continuous / calculated, and
  the initialization system computes it  calculatedParameter / fixed / calculated (initialization.py)
"""
from __future__ import annotations

from dataclasses import dataclass

import networkx as nx
import sympy

from modelica_compiler.errors import BuildError
from modelica_compiler.frontend import FlatModel, Variable
from modelica_compiler.initialization import Initialization
from modelica_compiler.translate import derivative_symbol

KIND_PARAMETER, KIND_CALCULATED, KIND_INPUT, KIND_EXACT_START, KIND_COMPUTED = range(5)


@dataclass
class Slot:
    """One scalar variable of the FMU."""

    index: int                 # position in r[] (and in ModelVariables)
    value_reference: int       # within its value type
    name: str
    symbol: sympy.Symbol
    value_type: str            # Real, Integer or Boolean
    causality: str
    variability: str
    initial: str | None
    access: int                # KIND_* for the runtime's set checks
    start: float | None        # literal start written to the XML
    start_expression: sympy.Expr | None  # computed start (calculated parameters and states)
    unit: str | None
    description: str | None
    min: float | None
    max: float | None
    nominal: float | None
    derivative_of: int | None = None  # index of the state, for derivatives


@dataclass
class Layout:
    """Slots in index order, plus the orders the generated code needs."""

    slots: list[Slot]
    by_symbol: dict[sympy.Symbol, Slot]
    states: list[Slot]
    derivatives: list[Slot]
    calculated_order: list[Slot]   # calculated parameters in evaluation order


def _literal(expr: sympy.Expr | None) -> float | None:
    if expr is None or expr.free_symbols:
        return None
    if expr is sympy.true or expr is sympy.false:
        return 1.0 if expr is sympy.true else 0.0
    try:
        return float(expr)
    except TypeError:    # a call of a user-defined function of literals: computed in the FMU
        return None


def make_layout(model: FlatModel, init: Initialization | None = None) -> Layout:
    """Assign indices: parameters, inputs, states, derivatives, then the other unknowns.

    ``init``: the initialization system, which computes some states and the free parameters."""
    where = model.class_name
    computed_states = init.computed_states if init else set()
    free_parameters = init.free_parameters if init else set()
    variables = model.variables
    parameters = [v for v in variables.values() if v.kind == "parameter"]
    inputs = [v for v in variables.values() if v.kind == "input"]
    states = [variables[n] for n in model.states]
    discrete = [variables[n] for n in model.discrete]
    others = [v for v in variables.values() if v.kind in ("local", "output") and v.name not in model.states
              and v.name not in model.discrete]
    for v in inputs + states:
        if v.value_type != "Real":
            raise BuildError(where, f"{v.value_type} {v.kind} '{v.name}' is not supported by the embedded back end",
                             "declare it as Real (Integer and Boolean are supported for discrete and algebraic "
                             "variables)")
    slots: list[Slot] = []
    counters = {"Real": 0, "Integer": 0, "Boolean": 0}

    def add(name: str, symbol: sympy.Symbol, value_type: str, causality: str, variability: str,
            initial: str | None, access: int, start: float | None, start_expression: sympy.Expr | None,
            source: Variable | None) -> Slot:
        slot = Slot(index=len(slots), value_reference=counters[value_type], name=name, symbol=symbol,
                    value_type=value_type, causality=causality, variability=variability, initial=initial,
                    access=access, start=start, start_expression=start_expression,
                    unit=source.unit if source and value_type == "Real" else None,
                    description=source.description if source else None,
                    min=source.min if source else None, max=source.max if source else None,
                    nominal=source.nominal if source else None)
        counters[value_type] += 1
        slots.append(slot)
        return slot

    # A parameter that no equation, binding or start value uses was consumed by flattening
    # (an array size, say): changing it would change nothing, so it is exposed as a constant. A
    # parameter read only by such parameters' bindings (n_force in `force(n = n_force)`) is consumed
    # too, so the bindings count only once their own variable is used (a fixpoint below).
    used: set[sympy.Symbol] = set().union(*(e.residual.free_symbols for e in model.equations),
                                          *(u.expression.free_symbols for u in model.updates),
                                          *(e.residual.free_symbols for e in model.initial_equations),
                                          *(b.condition.free_symbols for c in model.whens for b in c.branches),
                                          *(u.expression.free_symbols for c in model.whens for b in c.branches
                                            for u in b.updates),
                                          *(r.expression.free_symbols for c in model.whens for b in c.branches
                                            for r in b.reinits),
                                          *(a.condition.free_symbols for a in model.assertions),
                                          *(s.start.free_symbols | s.interval.free_symbols for s in model.samples))
    parameter_symbols = {v.symbol for v in parameters}
    pending = list(variables.values())
    while pending:
        reached = [v for v in pending if v.symbol not in parameter_symbols or v.symbol in used]
        if not reached:
            break
        pending = [v for v in pending if not (v.symbol not in parameter_symbols or v.symbol in used)]
        for v in reached:
            for expr in (v.binding, v.start):
                if expr is not None and expr.free_symbols - {v.symbol}:
                    used |= expr.free_symbols

    def add_parameter(v: Variable) -> None:
        if v.name in free_parameters:   # fixed=false: computed by the initialization system
            add(v.name, v.symbol, v.value_type, "calculatedParameter", "fixed", "calculated", KIND_CALCULATED,
                None, None, v)
            return
        value = v.binding if v.binding is not None else v.start
        if value is None:
            raise BuildError(where, f"parameter '{v.name}' has no value", "give it a binding, e.g. = 1.0")
        literal = _literal(value)
        if v.final:   # not tunable: computed from its binding, never set
            add(v.name, v.symbol, v.value_type, "calculatedParameter", "fixed", "calculated", KIND_CALCULATED,
                None, value, v)
        elif literal is not None and v.symbol not in used:
            add(v.name, v.symbol, v.value_type, "local", "constant", "exact", KIND_COMPUTED, literal, None, v)
        elif literal is not None:
            add(v.name, v.symbol, v.value_type, "parameter", "fixed", "exact", KIND_PARAMETER, literal, None, v)
        else:
            add(v.name, v.symbol, v.value_type, "calculatedParameter", "fixed", "calculated", KIND_CALCULATED,
                None, value, v)

    for v in parameters:
        if v.value_type == "Real":
            add_parameter(v)
    for v in inputs:
        start = _literal(v.start)
        add(v.name, v.symbol, "Real", "input", "continuous", None, KIND_INPUT, start if start is not None else 0.0,
            None, v)
    state_slots = []
    for v in states:
        causality = "output" if v.kind == "output" else "local"
        literal = _literal(v.start) if v.start is not None else 0.0
        if v.name in computed_states:
            slot = add(v.name, v.symbol, "Real", causality, "continuous", "calculated", KIND_COMPUTED, None, None, v)
        elif literal is not None:
            slot = add(v.name, v.symbol, "Real", causality, "continuous", "exact", KIND_EXACT_START, literal, None, v)
        else:
            slot = add(v.name, v.symbol, "Real", causality, "continuous", "calculated", KIND_COMPUTED, None,
                       v.start, v)
        state_slots.append(slot)
    derivative_slots = []
    for state in state_slots:
        source = variables[state.name]
        slot = add(f"der({state.name})", derivative_symbol(state.name), "Real", "local", "continuous",
                   "calculated", KIND_COMPUTED, None, None, None)
        slot.unit = _derivative_unit(source.unit)
        slot.description = f"time derivative of {state.name}"
        slot.derivative_of = state.index
        derivative_slots.append(slot)

    def add_discrete(v: Variable) -> None:
        start = _literal(v.start) if v.start is not None else 0.0
        if start is None:
            raise BuildError(where, f"discrete state '{v.name}' has a start value that is not a literal",
                             "give it a literal start value")
        add(v.name, v.symbol, v.value_type, "output" if v.kind == "output" else "local", "discrete", "exact",
            KIND_EXACT_START, start, None, v)

    def add_unknown(v: Variable) -> None:
        add(v.name, v.symbol, v.value_type, "output" if v.kind == "output" else "local",
            "continuous" if v.value_type == "Real" else "discrete", "calculated", KIND_COMPUTED, None, None, v)

    for v in discrete:
        if v.value_type == "Real":
            add_discrete(v)
    for v in others:
        if v.value_type == "Real":
            add_unknown(v)
    # Integer and Boolean variables last: Real value references are then the indices 0..n_reals-1.
    for v in parameters:
        if v.value_type != "Real":
            add_parameter(v)
    for v in discrete:
        if v.value_type != "Real":
            add_discrete(v)
    for v in others:
        if v.value_type != "Real":
            add_unknown(v)
    by_symbol = {s.symbol: s for s in slots}
    return Layout(slots=slots, by_symbol=by_symbol, states=state_slots, derivatives=derivative_slots,
                  calculated_order=_calculated_order(where, slots))


def _derivative_unit(unit: str | None) -> str | None:
    """Unit of der(x) for x in ``unit``."""
    if unit is None or unit == "":
        return None
    if unit == "1":
        return "1/s"
    return f"({unit})/s" if "/" in unit else f"{unit}/s"


def _calculated_order(where: str, slots: list[Slot]) -> list[Slot]:
    """Calculated parameters sorted so that each comes after those it uses."""
    calculated = {s.symbol: s for s in slots if s.causality == "calculatedParameter" and s.start_expression is not None}
    graph = nx.DiGraph()
    graph.add_nodes_from(calculated)
    for symbol, slot in calculated.items():
        for used in sorted(slot.start_expression.free_symbols & set(calculated), key=str):
            graph.add_edge(used, symbol)
    try:
        order = nx.lexicographical_topological_sort(graph, key=lambda s: calculated[s].index)
        return [calculated[s] for s in order]
    except nx.NetworkXUnfeasible:
        cycle = " -> ".join(str(a) for a, _ in nx.find_cycle(graph))
        raise BuildError(where, f"parameter bindings depend on each other in a cycle: {cycle}",
                         "give one of them a literal value") from None
