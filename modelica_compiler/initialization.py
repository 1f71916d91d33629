"""The initialization problem as one system of equations, solved in fmi2ExitInitializationMode.

Unknowns: the state derivatives and algebraic variables (as in continuous evaluation), the states
that are not ``fixed=true``, and the parameters declared ``fixed=false``. Equations:

* every continuous equation;
* every initial equation (steady state ``der(x) = 0``, implicit equations, any mix of states,
  derivatives, algebraic variables and free parameters);
* ``v = start`` for every variable that is not a state and has ``fixed=true``;
* ``x = start`` for a state that is not ``fixed=true``, only where the equations above leave it
  undetermined (Modelica tools do the same for an under-determined initialization).

The equations are matched to the unknowns with the mandatory ones first; an initial equation that
finds no unknown makes the initialization over-determined, an unknown that no equation determines
under-determined; both are refused naming the equations or the unknowns. The matched system is
sorted into blocks and solved as the continuous equations are (solve.py): explicit assignments,
and Newton's method with the analytic Jacobian for the algebraic loops, whose start guesses are
the unknowns' start values. A Newton that does not converge fails fmi2ExitInitializationMode with
a message naming its equations.

States that are ``fixed=true``, and those that keep their start value, are not unknowns: they are
set (and settable, for a literal start) as before; a model without initial equations, fixed
algebraic variables or free parameters has no initialization system at all.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from modelica_compiler.errors import BuildError
from modelica_compiler.frontend import Equation, FlatModel
from modelica_compiler.solve import SolvedBlock, solve_blocks
from modelica_compiler.structure import match, solvable_symbols, sorted_blocks, unknowns_of
from modelica_compiler.translate import as_number


@dataclass
class Initialization:
    """The solved initialization system; states and parameters in the sets are computed by it."""

    blocks: list[SolvedBlock]
    guesses: list[tuple[sympy.Symbol, sympy.Expr]]   # unknown := start value before solving
    computed_states: set[str]
    free_parameters: set[str]


def initialization(model: FlatModel) -> Initialization | None:
    """The initialization system of ``model``, or None when every state keeps its start value and
    nothing else is to be determined. BuildError for over- and under-determined initialization."""
    variables = model.variables
    free_parameters = [v for v in variables.values() if v.kind == "parameter" and v.fixed is False]
    fixed_algebraic = [v for v in variables.values() if v.fixed and v.kind in ("local", "output")
                       and v.name not in model.states and v.name not in model.discrete]
    if not model.initial_equations and not free_parameters and not fixed_algebraic:
        return None
    _check_free_parameters(model, free_parameters)
    free_states = [variables[n] for n in model.states if not variables[n].fixed]
    unknowns = unknowns_of(model) + [v.symbol for v in free_states] + [v.symbol for v in free_parameters]
    mandatory = list(model.equations) + list(model.initial_equations)
    for v in fixed_algebraic:
        mandatory.append(Equation(residual=v.symbol - as_number(_start(model, v)),
                                  origin=f"{v.declaration} (fixed=true: {v.name} = its start value at the start)"))
    optional = [Equation(residual=v.symbol - as_number(_start(model, v)),
                         origin=f"{v.declaration} (start value of a state that is not fixed)") for v in free_states]
    equations = mandatory + optional
    unknown_set = set(unknowns)
    candidates = [sorted(solvable_symbols(eq.residual) & unknown_set, key=str) for eq in equations]
    solved_by = match(candidates, equations=range(len(mandatory)))
    matched = set(solved_by.values())
    fixed_states = {variables[n].symbol: variables[n] for n in model.states if variables[n].fixed}
    unmatched = [_conflict(i, equations, candidates, solved_by, fixed_states)
                 for i in range(len(mandatory)) if i not in matched]
    if unmatched:
        listed = "\n    ".join(unmatched)
        raise BuildError(model.class_name, "over-determined initialization: these equations determine nothing "
                         f"that the other equations leave open:\n    {listed}",
                         "remove the initial equation or the fixed=true that duplicates another, or make a "
                         "variable it names free (fixed=false, or parameter fixed=false)")
    match(candidates, solved_by, range(len(mandatory), len(equations)))
    undetermined = [u for u in unknowns if u not in solved_by]
    if undetermined:
        names = ", ".join(map(str, undetermined))
        raise BuildError(model.class_name, f"under-determined initialization: nothing determines {names} at the start",
                         f"add an initial equation that determines {names}, or give it a value (a start value with "
                         "fixed=true; for a parameter, drop fixed=false and bind it)")
    # States that keep their start value are no unknowns: their start is set as without this system.
    kept = {v.symbol for k, v in enumerate(free_states) if solved_by.get(v.symbol) == len(mandatory) + k}
    for symbol in kept:
        del solved_by[symbol]
    computed_states = {v.name for v in free_states if v.symbol not in kept}
    blocks = solve_blocks(model.class_name, equations, sorted_blocks([eq.residual for eq in equations], solved_by),
                          discrete_unknowns(model))
    guess_of = {v.symbol: _start(model, v) for v in variables.values() if v.start is not None}
    guesses = [(u, as_number(guess_of[u])) for u in unknowns if u in solved_by and u in guess_of]
    return Initialization(blocks=blocks, guesses=guesses, computed_states=computed_states,
                          free_parameters={v.name for v in free_parameters})


def _conflict(i: int, equations: list[Equation], candidates: list[list[sympy.Symbol]],
              solved_by: dict[sympy.Symbol, int], fixed_states: dict) -> str:
    """Equation i, which found no unknown: what already determines its unknowns, and the fixed
    states among the variables involved."""
    lines = [equations[i].origin]
    involved = set(equations[i].residual.free_symbols)
    for symbol in candidates[i]:
        other = equations[solved_by[symbol]]
        lines.append(f"  ({symbol} is determined by {other.origin})")
        involved |= other.residual.free_symbols
    for symbol in sorted(involved & set(fixed_states), key=str):
        lines.append(f"  ({symbol} is fixed=true: {fixed_states[symbol].declaration})")
    return "\n    ".join(lines)


def _start(model: FlatModel, v) -> sympy.Expr:
    """The start value of variable v (0 where none is given, as Modelica's default)."""
    return v.start if v.start is not None else sympy.Integer(0)


def _check_free_parameters(model: FlatModel, free_parameters: list) -> None:
    """A parameter binding that reads a free parameter would be computed before initialization."""
    free = {v.symbol for v in free_parameters}
    for v in model.variables.values():
        if v.kind == "parameter" and v.fixed is not False and v.binding is not None and v.binding.free_symbols & free:
            names = ", ".join(sorted(map(str, v.binding.free_symbols & free)))
            raise BuildError(f"{model.class_name}, {v.declaration}",
                             f"parameter '{v.name}' is bound to {names}, which initialization computes "
                             "(fixed=false); the embedded back end computes bindings before initialization",
                             f"declare '{v.name}' with fixed=false too and write its binding as an initial equation")


def discrete_unknowns(model: FlatModel) -> frozenset[sympy.Symbol]:
    """The Integer and Boolean variables the equations compute (not parameters, not when-assigned)."""
    return frozenset(v.symbol for v in model.variables.values()
                     if v.value_type != "Real" and v.kind in ("local", "output") and v.name not in model.discrete)
