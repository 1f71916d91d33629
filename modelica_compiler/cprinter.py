"""Print sympy expressions of a model as C that reads and writes the variable array r[]."""
from __future__ import annotations

import sympy
from sympy.printing.c import C99CodePrinter

from modelica_compiler.errors import BuildError
from modelica_compiler.symbolic import EventRelation, IfExpr
from modelica_compiler.translate import INITIAL, TERMINAL, TIME


class ModelCodePrinter(C99CodePrinter):
    """C99 printer: variables as r[index], pre(v) as m->pre[k], time as m->time, IfExpr as ?:,
    EventRelation frozen."""

    def __init__(self, index_of: dict[sympy.Symbol, int], where: str,
                 pre_index: dict[sympy.Symbol, int] | None = None) -> None:
        super().__init__({"strict": False, "math_macros": {}})
        self.index_of = index_of
        self.pre_index = pre_index or {}
        self.where = where

    def _print_Symbol(self, expr: sympy.Symbol) -> str:
        if expr == TIME:
            return "m->time"
        if expr == INITIAL:
            return "m->initial"
        if expr == TERMINAL:
            return "m->terminal"
        if expr in self.pre_index:
            return f"m->pre[{self.pre_index[expr]}]"
        if expr not in self.index_of:
            raise BuildError(self.where, f"generated code refers to '{expr}', which has no place in the FMU",
                             "this is a back-end bug; please report it with the model")
        return f"r[{self.index_of[expr]}]"

    def _print_Float(self, expr: sympy.Float) -> str:
        return repr(float(expr))

    def _print_Integer(self, expr: sympy.Integer) -> str:
        return f"{int(expr)}.0"

    def _print_Rational(self, expr: sympy.Rational) -> str:
        return f"({int(expr.p)}.0 / {int(expr.q)}.0)"

    def _print_Half(self, expr: sympy.Rational) -> str:
        return "0.5"

    def _print_BooleanTrue(self, expr: sympy.Basic) -> str:
        return "1"

    def _print_BooleanFalse(self, expr: sympy.Basic) -> str:
        return "0"

    def _print_IfExpr(self, expr: IfExpr) -> str:
        condition, then, otherwise = expr.args
        return f"(({self._print(condition)}) ? ({self._print(then)}) : ({self._print(otherwise)}))"

    def _print_EventRelation(self, expr: EventRelation) -> str:
        return (f"model_relation(m, {expr.index}, "
                f"({self._print(expr.lhs)}) {expr.operator} ({self._print(expr.rhs)}))")

    def code(self, expr: sympy.Basic) -> str:
        """C for ``expr``; BuildError for anything C cannot express."""
        if isinstance(expr, sympy.Basic) and expr.has(sympy.I):
            raise BuildError(self.where, f"the expression {expr} is not real (a constant such as sqrt(-1) "
                             "evaluated when the model was flattened)", "give the function an argument in its domain")
        text = self.doprint(expr)
        if self._not_supported:
            names = ", ".join(sorted(str(e) for e in self._not_supported))
            self._not_supported.clear()
            raise BuildError(self.where, f"no C translation for {names}",
                             "use elementary functions supported by C99 math.h")
        return text
