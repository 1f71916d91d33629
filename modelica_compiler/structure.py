"""Structural analysis: match equations to unknowns and sort them into blocks (BLT form).

Unknowns of the continuous equations are the state derivatives and every variable that is neither a
parameter, an input, a state nor a discrete state (assigned in when-equations). Each equation is
matched to one unknown it can be solved for (an unknown occurring outside if-conditions); the
strongly connected components of the dependency graph are the blocks, sorted so that every block
only uses values computed before it. A block of more than one equation is an algebraic loop.
"""
from __future__ import annotations

from dataclasses import dataclass

import networkx as nx
import sympy

from modelica_compiler.errors import BuildError
from modelica_compiler.frontend import FlatModel
from modelica_compiler.symbolic import IfExpr
from modelica_compiler.translate import derivative_symbol


@dataclass
class Block:
    """Equations (indices into FlatModel.equations) solved together for ``unknowns``."""

    equations: list[int]
    unknowns: list[sympy.Symbol]


@dataclass
class SortedModel:
    """The blocks in evaluation order, and for each unknown the states/inputs it depends on."""

    blocks: list[Block]
    unknowns: list[sympy.Symbol]
    dependencies: dict[sympy.Symbol, set[sympy.Symbol]]


def unknowns_of(model: FlatModel) -> list[sympy.Symbol]:
    """State derivatives first, then the other time-varying unknowns in declaration order."""
    derivatives = [derivative_symbol(name) for name in model.states]
    others = [v.symbol for v in model.variables.values()
              if v.kind in ("local", "output") and v.name not in model.states and v.name not in model.discrete]
    return derivatives + others


def solvable_symbols(residual: sympy.Expr) -> set[sympy.Symbol]:
    """Symbols that occur outside if-conditions (so the equation can be solved for them)."""
    conditions = {f.args[0]: sympy.Dummy("condition") for f in residual.atoms(IfExpr)}
    stripped = residual.xreplace(conditions)
    return {s for s in stripped.free_symbols if not isinstance(s, sympy.Dummy)}


def sort_equations(model: FlatModel) -> SortedModel:
    """Match and sort; BuildError names the equations or variables that cannot be matched."""
    unknowns = unknowns_of(model)
    unknown_set = set(unknowns)
    n_eq = len(model.equations)
    if n_eq != len(unknowns):
        raise BuildError(model.class_name,
                         f"unbalanced model: {n_eq} equations for {len(unknowns)} unknowns",
                         "add or remove equations so that every unknown has exactly one")
    # Candidates in a fixed order (sets of symbols iterate in hash order, which changes between
    # processes), so that matching, blocks and generated code are the same on every build.
    candidates = [sorted(solvable_symbols(eq.residual) & unknown_set, key=str) for eq in model.equations]
    solved_by = match(candidates)
    matched = set(solved_by.values())
    unmatched_equations = [i for i in range(n_eq) if i not in matched]
    if unmatched_equations:
        unmatched_unknowns = [str(u) for u in unknowns if u not in solved_by]
        listed = "\n    ".join(model.equations[i].origin for i in unmatched_equations)
        raise BuildError(model.class_name,
                         "structurally singular model: these equations cannot be matched to the unknowns "
                         f"{', '.join(unmatched_unknowns)}:\n    {listed}",
                         "check for equations that over-determine some variables while others have none "
                         "(a higher-index DAE also shows this; the embedded back end does no index reduction)")
    blocks = sorted_blocks([eq.residual for eq in model.equations], solved_by)
    dependencies: dict[sympy.Symbol, set[sympy.Symbol]] = {}
    known_inputs = {model.variables[n].symbol for n in model.states} | \
                   {v.symbol for v in model.variables.values() if v.kind == "input"}
    for block in blocks:
        used = set().union(*(model.equations[i].residual.free_symbols for i in block.equations))
        depends = used & known_inputs
        for symbol in used & unknown_set:
            if symbol not in block.unknowns:
                depends |= dependencies[symbol]
        for symbol in block.unknowns:
            dependencies[symbol] = depends
    return SortedModel(blocks=blocks, unknowns=unknowns, dependencies=dependencies)


def sorted_blocks(residuals: list[sympy.Expr], solved_by: dict[sympy.Symbol, int]) -> list[Block]:
    """The strongly connected components of the equations matched in ``solved_by`` (unknown ->
    index into residuals), in an evaluation order (each block after those computing what it uses)."""
    unknown_of = {i: symbol for symbol, i in solved_by.items()}
    indices = sorted(unknown_of)
    dependency_graph = nx.DiGraph()
    dependency_graph.add_nodes_from(indices)
    for i in indices:
        for symbol in sorted(residuals[i].free_symbols & set(solved_by), key=str):
            j = solved_by[symbol]
            if j != i:
                dependency_graph.add_edge(j, i)
    condensed = nx.condensation(dependency_graph)
    first_equation = {c: min(condensed.nodes[c]["members"]) for c in condensed}
    blocks = []
    for component in nx.lexicographical_topological_sort(condensed, key=first_equation.__getitem__):
        members = sorted(condensed.nodes[component]["members"])
        blocks.append(Block(equations=members, unknowns=[unknown_of[i] for i in members]))
    return blocks


def match(candidates: list[list[sympy.Symbol]], solved_by: dict[sympy.Symbol, int] | None = None,
          equations: range | None = None) -> dict[sympy.Symbol, int]:
    """Maximum matching unknown -> equation by augmenting paths, trying candidates in order.

    ``solved_by``: a matching to extend (its equations stay matched); ``equations``: the
    equations to add (all by default)."""
    solved_by = {} if solved_by is None else solved_by

    def augment(equation: int, visited: set[sympy.Symbol]) -> bool:
        for symbol in candidates[equation]:
            if symbol in visited:
                continue
            visited.add(symbol)
            if symbol not in solved_by or augment(solved_by[symbol], visited):
                solved_by[symbol] = equation
                return True
        return False

    for equation in range(len(candidates)) if equations is None else equations:
        augment(equation, set())
    return solved_by
