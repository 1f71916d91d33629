"""Sympy building blocks for flat Modelica equations.

Two node types extend sympy so that Modelica's event semantics survive symbolic work:

* ``IfExpr(cond, a, b)``: a Modelica if-expression. Sympy's Piecewise would be rewritten and
  merged by sympy; this one stays as written and differentiates branch by branch.
* ``EventRelation(index, operator, lhs, rhs)``: a relation outside ``noEvent``. In generated code
  its value is frozen between events and ``lhs - rhs`` (shifted by a hysteresis band, see
  runtime/model.h) is its event indicator. The operands are arguments so that dependency
  analysis sees them; the index identifies the relation in the generated C.
"""
from __future__ import annotations

import sympy
from sympy.logic.boolalg import Boolean, BooleanFunction

RELATION_OPERATORS = {"Gt": ">", "Lt": "<", "Ge": ">=", "Le": "<="}
_OPERATOR_CODES = (">", "<", ">=", "<=")


class IfExpr(sympy.Function):
    """if cond then a else b; cond is a sympy boolean (relational, And/Or/Not, EventRelation)."""

    nargs = 3

    @classmethod
    def eval(cls, cond, a, b):
        if cond is sympy.true:
            return a
        if cond is sympy.false:
            return b
        if a == b:
            return a
        return None

    def _eval_derivative(self, s):
        cond, a, b = self.args
        return IfExpr(cond, a.diff(s), b.diff(s))

    def _eval_is_real(self):
        return True


class EventRelation(BooleanFunction):
    """Relation number ``index`` (``lhs op rhs``) that generates events.

    Arguments: index, operator code (position in _OPERATOR_CODES; an Integer so that it is no
    free symbol), lhs, rhs.
    """

    nargs = 4

    @property
    def index(self) -> int:
        return int(self.args[0])

    @property
    def operator(self) -> str:
        return _OPERATOR_CODES[int(self.args[1])]

    @property
    def lhs(self) -> sympy.Expr:
        return self.args[2]

    @property
    def rhs(self) -> sympy.Expr:
        return self.args[3]


def make_event_relation(index: int, operator: str, lhs: sympy.Expr, rhs: sympy.Expr) -> EventRelation:
    """Build relation ``index``; ``operator`` is one of >, <, >=, <=."""
    return EventRelation(sympy.Integer(index), sympy.Integer(_OPERATOR_CODES.index(operator)), lhs, rhs)


def plain_relation(operator: str, lhs: sympy.Expr, rhs: sympy.Expr) -> Boolean:
    """A relation evaluated directly (inside noEvent, or on parameters only)."""
    return {">": sympy.StrictGreaterThan, "<": sympy.StrictLessThan,
            ">=": sympy.GreaterThan, "<=": sympy.LessThan}[operator](lhs, rhs, evaluate=False)

