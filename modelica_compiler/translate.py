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

from modelica_compiler import arrays
from modelica_compiler.errors import BuildError
from modelica_compiler.symbolic import (
    RELATION_OPERATORS, IfExpr, EventRelation, make_event_relation, plain_relation)

TIME = sympy.Symbol("time", real=True)
INITIAL = sympy.Symbol("initial()", real=True)    # 1 during initialization (and its event iteration)
TERMINAL = sympy.Symbol("terminal()", real=True)  # 1 in fmi2Terminate
Matrix = sympy.ImmutableMatrix


def element_name(name: str, index: tuple[int, ...]) -> str:
    """Name of an array element, as FMI structured names write it: x[2], A[1,3] (1-based)."""
    return f"{name}[{','.join(str(i) for i in index)}]"


def pre_symbol(symbol: sympy.Symbol) -> sympy.Symbol:
    """The left limit pre(v) of variable ``symbol``."""
    return sympy.Symbol(f"pre({symbol})", real=True)


def as_number(value: sympy.Basic) -> sympy.Basic:
    """A Boolean expression as 1/0 (a Boolean variable's symbol already holds 1 or 0)."""
    if value is sympy.true or value is sympy.false:
        return sympy.Integer(1 if value is sympy.true else 0)
    if isinstance(value, sympy.logic.boolalg.Boolean) and not isinstance(value, sympy.Symbol):
        return IfExpr(value, sympy.Integer(1), sympy.Integer(0))
    return value


def as_boolean(value: sympy.Basic) -> sympy.Basic:
    """A Boolean operand as a sympy Boolean: a Boolean function's result (held as 1/0) becomes value != 0."""
    if isinstance(value, (bool, sympy.logic.boolalg.Boolean, sympy.Symbol)):
        return value       # a Boolean variable's symbol stands for itself, as before
    return sympy.Ne(value, 0, evaluate=False)


def _multiply(a: sympy.Basic, b: sympy.Basic) -> sympy.Basic:
    """Modelica's *: scalar products of vectors, matrix-vector and matrix-matrix products."""
    if isinstance(a, Matrix) and isinstance(b, Matrix):
        if a.shape[1] == 1 and b.shape[1] == 1:
            return (a.T * b)[0]          # vector * vector: scalar product
        if a.shape[1] == 1:
            return b.T * a               # vector * matrix
        return a * b
    return a * b

_FUNCTIONS: dict[str, Callable[..., sympy.Expr]] = {
    "Sqrt": sympy.sqrt, "Exp": sympy.exp, "Log": sympy.log,
    "Log10": lambda x: sympy.log(x, 10),
    "Sin": sympy.sin, "Cos": sympy.cos, "Tan": sympy.tan,
    "Asin": sympy.asin, "Acos": sympy.acos, "Atan": sympy.atan, "Atan2": sympy.atan2,
    "Sinh": sympy.sinh, "Cosh": sympy.cosh, "Tanh": sympy.tanh,
}

_ARITHMETIC = {
    "Add": lambda a, b: a + b, "Sub": lambda a, b: a - b,
    "Mul": _multiply, "Div": lambda a, b: a / b, "Exp": lambda a, b: a ** b,
    "AddElem": lambda a, b: a + b, "SubElem": lambda a, b: a - b,
    "MulElem": lambda a, b: a * b, "DivElem": lambda a, b: a / b, "ExpElem": lambda a, b: a ** b,
}
_SYMBOLS = {"Add": "+", "Sub": "-", "Mul": "*", "Div": "/", "Exp": "^", "AddElem": ".+", "SubElem": ".-",
            "MulElem": ".*", "DivElem": "./", "ExpElem": ".^"}


def arithmetic(op: str, a: sympy.Basic, b: sympy.Basic) -> sympy.Basic:
    """Modelica's arithmetic operators on scalars and arrays (MLS 10.6).

    Elementwise operators (.+ .- .* ./ .^) apply element by element, a scalar operand to every
    element; + and - need operands of one shape; * is also the scalar, matrix-vector and matrix
    product; / divides an array by a scalar; ^ raises a scalar, or a square matrix to an Integer
    power. Raises ValueError naming what does not fit.
    """
    a_array, b_array = isinstance(a, Matrix), isinstance(b, Matrix)
    if op.endswith("Elem") and (a_array or b_array):
        if a_array and b_array and a.shape != b.shape:
            raise ValueError(f"the operands of {_SYMBOLS[op]} have sizes {a.shape} and {b.shape}")
        shape = a.shape if a_array else b.shape
        scalar = _ARITHMETIC[op]
        return Matrix(*shape, lambda i, j: scalar(a[i, j] if a_array else a, b[i, j] if b_array else b))
    if op in ("Add", "Sub") and a_array != b_array:
        raise ValueError(f"{_SYMBOLS[op]} of an array and a scalar (MLS 10.6.2: use .{_SYMBOLS[op]})")
    if op in ("Add", "Sub") and a_array and a.shape != b.shape:
        raise ValueError(f"the operands of {_SYMBOLS[op]} have sizes {a.shape} and {b.shape}")
    if op == "Div" and b_array:
        raise ValueError("division by an array (MLS 10.6.5: only an array divided by a scalar; use ./)")
    if op == "Exp" and b_array:
        raise ValueError("an array as exponent (MLS 10.6.6: use .^)")
    if op == "Exp" and a_array:
        if a.shape[0] != a.shape[1] or not (b.is_Integer and b >= 0):
            raise ValueError("^ of an array other than a square matrix to a literal non-negative Integer power "
                             "(MLS 10.6.6: use .^ for elementwise powers)")
        return Matrix(a ** int(b))
    if op == "Mul" and a_array and b_array:
        inner_a = a.shape[0] if a.shape[1] == 1 else a.shape[1]
        if (a.shape[1] == 1 and b.shape[1] == 1 and a.shape != b.shape) or \
                (a.shape[1] == 1 and b.shape[1] != 1 and a.shape[0] != b.shape[0]) or \
                (a.shape[1] != 1 and inner_a != b.shape[0]):
            raise ValueError(f"the operands of * have sizes {a.shape} and {b.shape}, which do not multiply")
    result = _ARITHMETIC[op](a, b)
    return Matrix(result) if isinstance(result, sympy.MatrixBase) else result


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

    symbols: variable name -> sympy Symbol (or, for an array, the Matrix of its elements);
    time_varying: names whose value changes in time (relations on anything else need no event);
    where: text naming the class, for errors; sizes: literal Integer parameters (array sizes);
    in_when: translating a when-equation (pre() allowed); pre_used: symbols read through pre();
    indices: the values of the for-loop variables of the equation being translated; structural:
    the Integer parameters whose values indices and ranges were computed from (arrays.py).
    """

    symbols: dict[str, sympy.Basic]
    time_varying: set[str]
    relations: RelationTable
    where: str
    sizes: dict[sympy.Symbol, sympy.Integer] = field(default_factory=dict)
    in_when: bool = False
    pre_used: set[sympy.Symbol] = field(default_factory=set)
    indices: dict[str, sympy.Integer] = field(default_factory=dict)
    structural: set[sympy.Symbol] = field(default_factory=set)   # Integer parameters an index or range read
    calls: Callable[..., sympy.Expr] | None = None   # user-defined function calls (calls.FlatCalls)
    component: str = ""                             # the component whose equation is translated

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
        if name == "time":
            return TIME
        if name in self.indices:
            return self.indices[name]
        if name not in self.symbols and body.get("subscripts"):
            return arrays.named_element(self, {"VarRef": body})
        if name not in self.symbols:
            raise BuildError(self.where, f"reference to unknown variable '{name}'",
                             "check that the variable is declared in the class")
        if body.get("subscripts"):
            return arrays.subscripted(self, name, self.symbols[name], arrays.subscripts(self, body["subscripts"]))
        return self.symbols[name]

    def _Index(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        return arrays.index_expression(self, body, events)

    def _FieldAccess(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        return arrays.named_element(self, {"FieldAccess": body})

    def _Range(self, body: dict[str, Any], events: bool) -> Matrix:
        return arrays.integer_range(self, body)

    def _size(self, value: sympy.Basic) -> int:
        """A literal array size (Integer parameters with literal values substituted)."""
        value = value.xreplace(self.sizes) if isinstance(value, sympy.Basic) else value
        if not isinstance(value, sympy.Basic) or value.free_symbols or not value.is_integer:
            raise BuildError(self.where, f"array size '{value}' is not a literal Integer",
                             "give the Integer parameter that sets it a literal value")
        return int(value)

    def _Array(self, body: dict[str, Any], events: bool) -> Matrix:
        """{a, b}: a column vector; {{a, b}, {c, d}}: a matrix, row by row."""
        elements = [self.expression(e, events) for e in body["elements"]]
        if all(isinstance(e, Matrix) and e.shape[1] == 1 for e in elements):
            if len({len(e) for e in elements}) != 1:
                raise BuildError(self.where, "the rows of an array literal differ in length", "give every row "
                                 "the same number of elements")
            return Matrix([list(e) for e in elements])
        if any(isinstance(e, Matrix) for e in elements):
            raise BuildError(self.where, "array literal of mixed scalars and arrays", "use vectors or matrices")
        return Matrix(elements)

    def _Unary(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        operand = self.expression(body["rhs"], events)
        op = body["op"]
        if op in ("Minus", "MinusElem"):
            return -operand
        if op in ("Plus", "PlusElem"):
            return operand
        if op == "Not":
            if isinstance(operand, Matrix):     # elementwise on Boolean arrays (MLS 10.6.9)
                return Matrix(*operand.shape, lambda i, j: sympy.Not(as_boolean(operand[i, j])))
            return sympy.Not(as_boolean(operand))
        raise BuildError(self.where, f"unsupported unary operator {op}", "use -, + or not")

    def _Binary(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        op = body["op"]
        lhs = self.expression(body["lhs"], events)
        rhs = self.expression(body["rhs"], events)
        if op in _ARITHMETIC:
            try:
                return arithmetic(op, as_number(lhs), as_number(rhs))
            except (ValueError, sympy.ShapeError) as error:
                raise BuildError(self.where, str(error), "check the operands' sizes (MLS 10.6)") from None
        if op in RELATION_OPERATORS:
            return self.relation(RELATION_OPERATORS[op], lhs, rhs, events)
        if op in ("And", "Or"):
            logical = sympy.And if op == "And" else sympy.Or
            if isinstance(lhs, Matrix) or isinstance(rhs, Matrix):    # elementwise (MLS 10.6.9)
                if not (isinstance(lhs, Matrix) and isinstance(rhs, Matrix) and lhs.shape == rhs.shape):
                    raise BuildError(self.where, f"'{op.lower()}' of operands of different sizes",
                                     "give both operands the same size (MLS 10.6.9)")
                return Matrix(*lhs.shape, lambda i, j: logical(as_boolean(lhs[i, j]), as_boolean(rhs[i, j])))
            return logical(as_boolean(lhs), as_boolean(rhs))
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
        if name == "Pre":
            return self._pre(raw[0])
        if name in ("Edge", "Change", "Initial", "Terminal"):
            return self._event_operator(name, raw)
        if name in ("Zeros", "Ones", "Fill"):
            return self._filled(name, raw)
        array_value = arrays.array_builtin(self, name, raw, events)
        if array_value is not None:
            return array_value
        args = [self.expression(a, events) for a in raw]
        if name == "Der":
            return arrays.derivative(self, args[0], derivative_symbol)
        if name in _FUNCTIONS:
            return arrays.elementwise(_FUNCTIONS[name], args)
        if name == "Abs":
            return arrays.elementwise(lambda x: IfExpr(self.relation(">=", x, sympy.Integer(0), events), x, -x), args)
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

    def _pre(self, node: dict[str, Any]) -> sympy.Basic:
        if not self.in_when:
            raise BuildError(self.where, "pre() outside a when-equation is not supported by the embedded back end",
                             "use pre() only in when-equations, or build with COMPILER=omc")
        value = self.expression(node, False)
        variables = list(value) if isinstance(value, Matrix) else [value]
        if not all(isinstance(v, sympy.Symbol) for v in variables):
            raise BuildError(self.where, "pre() of an expression", "apply pre() to a variable")
        self.pre_used.update(variables)
        if isinstance(value, Matrix):
            return value.applyfunc(pre_symbol)
        return pre_symbol(value)

    def _event_operator(self, name: str, raw: list[dict[str, Any]]) -> sympy.Basic:
        """edge(b), change(v), initial(), terminal(): in when-conditions (and bodies) only."""
        if not self.in_when:
            raise BuildError(self.where, f"{name.lower()}() outside a when-equation is not supported by the embedded "
                             "back end", f"use {name.lower()}() in a when-condition, or build with COMPILER=omc")
        if name in ("Initial", "Terminal"):
            return INITIAL if name == "Initial" else TERMINAL
        value, before = self.expression(raw[0], False), self._pre(raw[0])
        if isinstance(value, Matrix):
            raise BuildError(self.where, f"{name.lower()}() of an array", "apply it to a scalar variable")
        if name == "Edge":
            return sympy.And(plain_relation(">", value, sympy.Float(0.5)), plain_relation("<", before, sympy.Float(0.5)))
        return sympy.Ne(value, before, evaluate=False)

    def _filled(self, name: str, raw: list[dict[str, Any]]) -> Matrix:
        """zeros(n[, m]), ones(n[, m]), fill(value, n[, m])."""
        value = {"Zeros": sympy.Integer(0), "Ones": sympy.Integer(1)}.get(name)
        if name == "Fill":
            value, raw = self.expression(raw[0], False), raw[1:]
        sizes = [self._size(self.expression(a, False)) for a in raw]
        if len(sizes) not in (1, 2):
            raise BuildError(self.where, f"{name.lower()}() with {len(sizes)} sizes", "use vectors or matrices")
        rows, columns = sizes[0], sizes[1] if len(sizes) == 2 else 1
        return Matrix(rows, columns, [value] * (rows * columns))

    def _FunctionCall(self, body: dict[str, Any], events: bool) -> sympy.Basic:
        if self.calls is not None:
            return self.calls(self, body, events)
        raise BuildError(self.where,
                         "calls of user-defined Modelica functions are not supported by the embedded back end",
                         "write the function body inline as an equation, or build with COMPILER=omc")
