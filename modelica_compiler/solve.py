"""Solve each sorted block: explicitly where sympy can, numerically (Newton) in generated C where not.

A scalar block linear in its unknown becomes an assignment; a scalar nonlinear block gets an
explicit solution when sympy finds exactly one. Everything else is an algebraic loop, solved in
the generated code by Newton's method with the analytic Jacobian sympy gives. Loops whose
Jacobian is singular at a random point, or that are too large to solve densely, are refused
with a message naming their equations.
"""
from __future__ import annotations

import random
from dataclasses import dataclass

import sympy

from modelica_compiler.errors import BuildError
from modelica_compiler.frontend import Equation
from modelica_compiler.functions import REMEDY_DERIVATIVE, MissingDerivative, UserCall
from modelica_compiler.structure import Block
from modelica_compiler.symbolic import EventRelation, IfExpr

LARGEST_LOOP = 60  # dense Newton in generated code; larger loops need tearing, which we do not do


@dataclass
class Assignment:
    """unknown := expression."""

    unknown: sympy.Symbol
    expression: sympy.Expr
    origin: str


@dataclass
class Loop:
    """Solve residuals(unknowns) = 0 by Newton; jacobian[i][j] = d residual_i / d unknown_j."""

    unknowns: list[sympy.Symbol]
    residuals: list[sympy.Expr]
    jacobian: list[list[sympy.Expr]]
    linear: bool
    origins: list[str]


SolvedBlock = Assignment | Loop


def solve_blocks(class_name: str, equations: list[Equation], blocks: list[Block],
                 discrete: frozenset[sympy.Symbol] = frozenset()) -> list[SolvedBlock]:
    """One Assignment or Loop per block (indices into ``equations``), in evaluation order.

    discrete: the Integer and Boolean unknowns, which only an explicit assignment may compute (Newton
    on them would give non-integral values)."""
    solved: list[SolvedBlock] = []
    for block in blocks:
        residuals = [equations[i].residual for i in block.equations]
        origins = [equations[i].origin for i in block.equations]
        if len(block.unknowns) == 1:
            explicit = _solve_scalar(residuals[0], block.unknowns[0])
            if explicit is not None:
                solved.append(Assignment(block.unknowns[0], explicit, origins[0]))
                continue
        among = [u for u in block.unknowns if u in discrete]
        if among:
            listed = "\n    ".join(origins)
            raise BuildError(class_name, f"the Integer or Boolean variable{'s' * (len(among) > 1)} "
                             f"{', '.join(map(str, among))} must be solved from an equation system (a loop or an "
                             f"implicit equation), which the embedded back end does not do:\n    {listed}",
                             "write the equation as 'variable = expression', or build with COMPILER=omc")
        solved.append(_loop(class_name, block.unknowns, residuals, origins))
    return solved


def _solve_scalar(residual: sympy.Expr, unknown: sympy.Symbol) -> sympy.Expr | None:
    """Explicit solution of residual(unknown) = 0, or None when there is no unique one."""
    slope = residual.diff(unknown)
    if slope != 0 and unknown not in slope.free_symbols:
        return -residual.xreplace({unknown: sympy.Integer(0)}) / slope
    if residual.atoms(IfExpr, EventRelation, UserCall):
        return None
    try:
        solutions = sympy.solve(residual, unknown, dict=False, rational=False)
    except (NotImplementedError, ValueError, TypeError):
        return None
    real = [s for s in solutions if not s.has(sympy.I)]
    return real[0] if len(real) == 1 else None


def _loop(class_name: str, unknowns: list[sympy.Symbol], residuals: list[sympy.Expr], origins: list[str]) -> Loop:
    listed = "\n    ".join(origins)
    if len(unknowns) > LARGEST_LOOP:
        raise BuildError(class_name,
                         f"algebraic loop of {len(unknowns)} equations, more than the embedded back end solves "
                         f"({LARGEST_LOOP}):\n    {listed}",
                         "break the loop (e.g. add a small capacitance or inertia), or build with COMPILER=omc")
    jacobian = [[r.diff(u) for u in unknowns] for r in residuals]
    missing = sorted({m.reason for row in jacobian for e in row for m in e.atoms(MissingDerivative)})
    if missing:
        raise BuildError(class_name, f"algebraic loop in {', '.join(map(str, unknowns))} needs a derivative that "
                         f"cannot be formed: {'; '.join(missing)}; the loop's equations:\n    {listed}",
                         REMEDY_DERIVATIVE)
    linear = all(not (entry.free_symbols & set(unknowns)) for row in jacobian for entry in row)
    if _numerically_singular(jacobian, unknowns):
        raise BuildError(class_name,
                         f"algebraic loop in {', '.join(map(str, unknowns))} with a singular Jacobian; "
                         f"the equations do not determine these unknowns:\n    {listed}",
                         "check the equations for redundancy or a missing relation between the unknowns")
    return Loop(unknowns=unknowns, residuals=residuals, jacobian=jacobian, linear=linear, origins=origins)


def _numerically_singular(jacobian: list[list[sympy.Expr]], unknowns: list[sympy.Symbol]) -> bool:
    """Rank test at a random point: a structurally singular Jacobian is singular at every point."""
    symbols = set().union(*(e.free_symbols for row in jacobian for e in row))
    rng = random.Random(1)
    for _ in range(3):
        point = {s: sympy.Float(rng.uniform(0.5, 1.5)) for s in symbols}
        try:
            values = sympy.Matrix([[_evaluate(e, point) for e in row] for row in jacobian])
        except (TypeError, ValueError, ZeroDivisionError):
            continue
        if values.rank(iszerofunc=lambda x: abs(x) < 1e-12) == len(unknowns):
            return False
    return True


def _evaluate(expr: sympy.Expr, point: dict[sympy.Symbol, sympy.Expr]) -> float:
    """Numeric value at ``point``; relations whose value is open take their first branch."""
    value = expr.xreplace(point)
    value = value.replace(lambda e: isinstance(e, EventRelation), lambda _: sympy.true)
    # function calls and their derivatives as generic values (the test is structural)
    calls = sorted(value.atoms(UserCall, MissingDerivative), key=str)
    rng = random.Random(len(calls))
    value = value.xreplace({call: sympy.Float(rng.uniform(0.5, 1.5)) for call in calls})
    return complex(sympy.N(value)).real
