"""Translate rumoca's flat expression trees (``Model.to_dict('flat')``) into sympy.

The flat stage keeps ``noEvent`` and ``smooth`` (the Base Modelica text drops them), and every
node carries a source span, so errors can name the equation. Relations outside ``noEvent`` whose
operands vary in time become numbered EventRelations; ``min``, ``max``, ``abs`` and ``sign``
are rewritten as if-expressions on such relations, because their derivatives jump there.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any
from collections.abc import Callable

import sympy

from .errors import BuildError
from .symbolic import RELATION_OPERATORS, IfExpr, EventRelation, make_event_relation, plain_relation

TIME = sympy.Symbol("time", real=True)

_FUNCTIONS: dict[str, Callable[..., sympy.Expr]] = {
    "Sqrt": sympy.sqrt, "Exp": sympy.exp, "Log": sympy.log,
    "Log10": lambda x: sympy.log(x, 10),
    "Sin": sympy.sin, "Cos": sympy.cos, "Tan": sympy.tan,
    "Asin": sympy.asin, "Acos": sympy.acos, "Atan": sympy.atan, "Atan2": sympy.atan2,
    "Sinh": sympy.sinh, "Cosh": sympy.cosh, "Tanh": sympy.tanh,
}

_ARITHMETIC = {
    "Add": lambda a, b: a + b, "Sub": lambda a, b: a - b,
    "Mul": lambda a, b: a * b, "Div": lambda a, b: a / b, "Exp": lambda a, b: a ** b,
    "AddElem": lambda a, b: a + b, "SubElem": lambda a, b: a - b,
    "MulElem": lambda a, b: a * b, "DivElem": lambda a, b: a / b, "ExpElem": lambda a, b: a ** b,
}


def derivative_symbol(name: str) -> sympy.Symbol:
    """The unknown der(name)."""
    return sympy.Symbol(f"der({name})", real=True)


@dataclass
class RelationTable:
    """The event-generating relations of one model, numbered in order of appearance."""

    relations: list[EventRelation] = field(default_factory=list)

    def get(self, operator: str, lhs: sympy.Expr, rhs: sympy.Expr) -> EventRelation:
        """The relation ``lhs operator rhs``, numbered once however often it occurs."""
        for relation in self.relations:
            if relation.operator == operator and relation.lhs == lhs and relation.rhs == rhs:
                return relation
        relation = make_event_relation(len(self.relations), operator, lhs, rhs)
        self.relations.append(relation)
        return relation


@dataclass
class Translator:
    """Turns flat expression JSON into sympy for one model.

    symbols: variable name -> sympy Symbol; time_varying: names whose value changes in time
    (relations on anything else need no event); where: text naming the class, for errors.
    """

    symbols: dict[str, sympy.Symbol]
    time_varying: set[str]
    relations: RelationTable
    where: str

    def expression(self, node: dict[str, Any], events: bool = True) -> sympy.Basic:
        """Translate ``node``; ``events`` is False inside noEvent and in parameter bindings."""
        (kind, body), = node.items()
        method = getattr(self, f"_{kind}", None)
        if method is None:
            raise BuildError(self.where, f"unsupported expression kind '{kind}'",
                             "rewrite the equation with scalar arithmetic, if-expressions and built-in functions")
        return method(body, events)

    def _Literal(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        (kind, value), = body["value"].items()
        if kind == "Real":
            return sympy.Float(value, 17)
        if kind == "Integer":
            return sympy.Integer(value)
        if kind == "Boolean":
            return sympy.true if value else sympy.false
        raise BuildError(self.where, f"unsupported literal {kind} {value!r}", "use Real, Integer or Boolean literals")

    def _VarRef(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        name = body["name"]["name"]
        if body.get("subscripts"):
            raise BuildError(self.where, f"array access {name}[...] is not supported",
                             "use scalar variables in the models compiled to FMUs")
        if name == "time":
            return TIME
        if name not in self.symbols:
            raise BuildError(self.where, f"reference to unknown variable '{name}'",
                             "check that the variable is declared in the class")
        return self.symbols[name]

    def _Unary(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        operand = self.expression(body["rhs"], events)
        op = body["op"]
        if op in ("Minus", "MinusElem"):
            return -operand
        if op in ("Plus", "PlusElem"):
            return operand
        if op == "Not":
            return sympy.Not(operand)
        raise BuildError(self.where, f"unsupported unary operator {op}", "use -, + or not")

    def _Binary(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        op = body["op"]
        lhs = self.expression(body["lhs"], events)
        rhs = self.expression(body["rhs"], events)
        if op in _ARITHMETIC:
            return _ARITHMETIC[op](lhs, rhs)
        if op in RELATION_OPERATORS:
            return self.relation(RELATION_OPERATORS[op], lhs, rhs, events)
        if op == "And":
            return sympy.And(lhs, rhs)
        if op == "Or":
            return sympy.Or(lhs, rhs)
        if op == "Eq":
            return sympy.Eq(lhs, rhs, evaluate=False)
        if op == "Neq":
            return sympy.Ne(lhs, rhs, evaluate=False)
        raise BuildError(self.where, f"unsupported binary operator {op}", "use arithmetic, relations, and/or")

    def relation(self, operator: str, lhs: sympy.Expr, rhs: sympy.Expr, events: bool) -> sympy.Basic:
        """A relation; event-generating when ``events`` and an operand varies in time."""
        varying = {str(s) for s in (lhs - rhs).free_symbols} & (self.time_varying | {"time"})
        if events and varying:
            return self.relations.get(operator, lhs, rhs)
        return plain_relation(operator, lhs, rhs)

    def _If(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        result = self.expression(body["else_branch"], events)
        for condition, value in reversed(body["branches"]):
            result = IfExpr(self.expression(condition, events), self.expression(value, events), result)
        return result

    def _BuiltinCall(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        name = body["function"]
        raw = body["args"]
        if name == "NoEvent":
            return self.expression(raw[0], False)
        if name == "Smooth":
            return self.expression(raw[1], events)
        if name == "Homotopy":
            return self.expression(raw[0], events)
        args = [self.expression(a, events) for a in raw]
        if name == "Der":
            if not isinstance(args[0], sympy.Symbol):
                raise BuildError(self.where, "der() of an expression is not supported",
                                 "introduce a variable for the expression and take der() of it")
            return derivative_symbol(str(args[0]))
        if name in _FUNCTIONS:
            return _FUNCTIONS[name](*args)
        if name == "Abs":
            x, = args
            return IfExpr(self.relation(">=", x, sympy.Integer(0), events), x, -x)
        if name == "Sign":
            x, = args
            return IfExpr(self.relation(">", x, sympy.Integer(0), events), sympy.Integer(1),
                          IfExpr(self.relation("<", x, sympy.Integer(0), events), sympy.Integer(-1), sympy.Integer(0)))
        if name in ("Max", "Min") and len(args) == 2:
            a, b = args
            operator = ">" if name == "Max" else "<"
            return IfExpr(self.relation(operator, a, b, events), a, b)
        raise BuildError(self.where, f"built-in function {name.lower()}() is not supported",
                         "use der, abs, sign, min, max, sqrt, exp, log, trigonometric functions, noEvent or smooth")

    def _FunctionCall(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        raise BuildError(self.where,
                         "calls of user-defined Modelica functions are not supported by the embedded back end",
                         "write the function body inline as an equation, or build with COMPILER=omc")
