"""Arrays in the embedded back end: subscripts and slices, the array built-ins, component arrays.

Arrays are sympy ImmutableMatrix values of their element symbols (a vector is a column, a matrix
row by row; elements are named as FMI 2.0 structured names write them: ``x[2]``, ``A[1,3]``).
Subscripts must evaluate to literal Integers once for-loop indices and Integer parameters with
literal values are substituted: an index that changes at run time has no fixed element to refer to.
A vector's slice is a vector; a matrix subscripted by one scalar and one range is a vector (a
column, as Modelica drops the scalar dimension); by two ranges, a matrix.

Elements of component arrays (``m[2].s``) are scalars of their own in the flat model; a reference
``m[i].s`` in a for-equation is resolved to the element's name once ``i`` is known.
"""
from __future__ import annotations

import itertools
import re
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import sympy

from modelica_compiler.errors import BuildError

if TYPE_CHECKING:
    from modelica_compiler.translate import Translator

Matrix = sympy.ImmutableMatrix
Subscript = int | list[int] | None     # one index, a list of indices (a slice), or all (':')


def is_array(value: Any) -> bool:
    """True for an array value (a Matrix of elements)."""
    return isinstance(value, Matrix)


def elements(value: sympy.Basic) -> list[sympy.Basic]:
    """The elements of an array row by row, or [value] for a scalar."""
    return list(value) if is_array(value) else [value]


def literal_integer(translator: Translator, value: sympy.Basic, what: str) -> int:
    """A value that must be a literal Integer (Integer parameters with literal values substituted:
    they become structural, see fix_structural_parameters)."""
    if isinstance(value, sympy.Basic):
        translator.structural |= value.free_symbols & set(translator.sizes)
        value = value.xreplace(translator.sizes)
    if isinstance(value, sympy.Basic) and not value.free_symbols and value.is_number:
        number = sympy.nsimplify(value)
        if number.is_integer:
            return int(number)
    raise BuildError(translator.where, f"{what} '{value}' is not a literal Integer",
                     "index with literal numbers, for-loop variables or Integer parameters with literal values "
                     "(an index that changes at run time selects no fixed element: write the choice as an "
                     "if-expression)")


def fix_structural_parameters(variables: dict[str, Any], structural: set[sympy.Symbol],
                              equations: list[Any]) -> None:
    """Make the Integer parameters that indices or ranges were computed from final (not tunable) where
    the equations also read them: the FMU's structure holds their values, so setting one would give
    equations that no longer match it."""
    read = set().union(*(e.residual.free_symbols for e in equations)) if equations else set()
    for variable in variables.values():
        if variable.symbol in structural and variable.symbol in read:
            variable.final = True


def _subscript_value(translator: Translator, node: dict[str, Any]) -> Subscript:
    (kind, body), = node.items()
    if kind == "Index":
        return int(body["value"])
    if kind == "Colon":
        return None
    if kind == "Expr":
        value = translator.expression(body["expr"], False)
        if is_array(value):
            return [literal_integer(translator, v, "array index") for v in value]
        return literal_integer(translator, value, "array index")
    raise BuildError(translator.where, f"unsupported array subscript {kind}", "use indices, ranges a:b or ':'")


def subscripts(translator: Translator, nodes: list[dict[str, Any]]) -> list[Subscript]:
    """The translated subscripts of a reference."""
    return [_subscript_value(translator, node) for node in nodes]


def _positions(translator: Translator, name: str, subscript: Subscript, size: int) -> list[int]:
    """0-based positions selected by one subscript, checked against the dimension's size."""
    chosen = list(range(1, size + 1)) if subscript is None else [subscript] if isinstance(subscript, int) else subscript
    for index in chosen:
        if not 1 <= index <= size:
            raise BuildError(translator.where, f"index {index} of '{name}' is out of range 1..{size}",
                             "index within the array's size")
    return [index - 1 for index in chosen]


def subscripted(translator: Translator, name: str, value: sympy.Basic, subs: list[Subscript]) -> sympy.Basic:
    """``value[subs]``: an element, a vector (column) or a matrix."""
    if not is_array(value):
        raise BuildError(translator.where, f"'{name}' is a scalar and cannot be subscripted", "remove the subscript")
    rows, columns = value.shape
    if len(subs) == 1 and columns == 1:
        positions = _positions(translator, name, subs[0], rows)
        return value[positions[0]] if isinstance(subs[0], int) else Matrix([value[p] for p in positions])
    if len(subs) != 2:
        raise BuildError(translator.where, f"'{name}' ({rows}x{columns}) takes two subscripts, not {len(subs)}",
                         "subscript a matrix as A[i, j], A[i, :] or A[:, j]")
    row_positions = _positions(translator, name, subs[0], rows)
    column_positions = _positions(translator, name, subs[1], columns)
    block = Matrix([[value[i, j] for j in column_positions] for i in row_positions])
    if isinstance(subs[0], int) and isinstance(subs[1], int):
        return block[0, 0]
    if isinstance(subs[0], int):
        return block.T    # a row selected: Modelica's result is a vector
    return block


def reference_name(translator: Translator, node: dict[str, Any]) -> str:
    """The flat name of a component-array reference: ``m[i].a.s`` -> 'm[2].a.s' for i = 2."""
    (kind, body), = node.items()
    if kind == "VarRef":
        name = body["name"]["name"]
        subs = subscripts(translator, body.get("subscripts") or [])
    elif kind == "Index":
        name = reference_name(translator, body["base"])
        subs = subscripts(translator, body["subscripts"])
    elif kind == "FieldAccess":
        return f"{reference_name(translator, body['base'])}.{body['field']}"
    else:
        raise BuildError(translator.where, f"unsupported reference {kind}", "refer to components by name and index")
    if not subs:
        return name
    if not all(isinstance(s, int) for s in subs):
        raise BuildError(translator.where, f"a slice of the component array '{name}'",
                         "refer to one component at a time (m[i].x in a for-equation)")
    return f"{name}[{','.join(str(s) for s in subs)}]"


def named_element(translator: Translator, node: dict[str, Any]) -> sympy.Basic:
    """The variable a component-array reference names (m[i].v, or m[i] inside a longer reference)."""
    name = reference_name(translator, node)
    if name not in translator.symbols:
        raise BuildError(translator.where, f"reference to unknown variable '{name}'",
                         "check the component array's size and the field's name")
    return translator.symbols[name]


def index_expression(translator: Translator, body: dict[str, Any], events: bool) -> sympy.Basic:
    """``(expression)[subs]``, or an element of a component array when the base is one."""
    base = body["base"]
    (kind, base_body), = base.items()
    if kind == "VarRef" and base_body["name"]["name"] not in translator.symbols:
        name = reference_name(translator, {"Index": body})
        if name in translator.symbols:
            return translator.symbols[name]
    value = translator.expression(base, events)
    return subscripted(translator, "expression", value, subscripts(translator, body["subscripts"]))


def integer_range(translator: Translator, body: dict[str, Any]) -> Matrix:
    """a:b and a:step:b as a vector of Integers."""
    start = literal_integer(translator, translator.expression(body["start"], False), "range start")
    end = literal_integer(translator, translator.expression(body["end"], False), "range end")
    step = 1 if body.get("step") is None else literal_integer(translator, translator.expression(body["step"], False),
                                                              "range step")
    if step == 0:
        raise BuildError(translator.where, "range with step 0", "use a non-zero step")
    values = list(range(start, end + (1 if step > 0 else -1), step))
    if not values:
        raise BuildError(translator.where, f"the range {start}:{step}:{end} is empty",
                         "use a range with at least one element")
    return Matrix([sympy.Integer(v) for v in values])


def derivative(translator: Translator, value: sympy.Basic, make: Callable[[str], sympy.Symbol]) -> sympy.Basic:
    """der() of a variable or, element by element, of an array of variables."""
    if is_array(value):
        if not all(isinstance(v, sympy.Symbol) for v in value):
            raise BuildError(translator.where, "der() of an array expression is not supported",
                             "introduce an array variable for the expression and take der() of it")
        return value.applyfunc(lambda v: make(str(v)))
    if not isinstance(value, sympy.Symbol):
        raise BuildError(translator.where, "der() of an expression is not supported",
                         "introduce a variable for the expression and take der() of it")
    return make(str(value))


def _vector(translator: Translator, value: sympy.Basic, function: str) -> Matrix:
    if not is_array(value):
        raise BuildError(translator.where, f"{function}() of a scalar", f"give {function}() an array")
    return value


def _extreme(translator: Translator, function: str, values: list[sympy.Basic], events: bool) -> sympy.Basic:
    """max/min of several values as nested if-expressions on relations (events where they vary)."""
    from modelica_compiler.symbolic import IfExpr
    operator = ">" if function == "max" else "<"
    result = values[-1]
    for value in reversed(values[:-1]):
        result = IfExpr(translator.relation(operator, value, result, events), value, result)
    return result


def array_builtin(translator: Translator, name: str, raw: list[dict[str, Any]], events: bool) -> sympy.Basic | None:
    """The array built-ins; None when ``name`` is none of them."""
    if name not in _ARRAY_BUILTINS:
        return None
    if name == "Size":
        value = translator.expression(raw[0], False)
        shape = value.shape if is_array(value) else ()
        if len(raw) == 1:
            return Matrix([sympy.Integer(s) for s in shape])
        dimension = literal_integer(translator, translator.expression(raw[1], False), "size() dimension")
        if not 1 <= dimension <= len(shape):
            raise BuildError(translator.where, f"size() of dimension {dimension} of an array of {len(shape)}",
                             "ask for an existing dimension")
        return sympy.Integer(shape[dimension - 1])
    if name == "Linspace":
        start, stop = (translator.expression(a, events) for a in raw[:2])
        n = literal_integer(translator, translator.expression(raw[2], False), "linspace() size")
        if n < 2:
            raise BuildError(translator.where, f"linspace() with n = {n}", "use n >= 2")
        return Matrix([start + (stop - start) * sympy.Integer(k) / (n - 1) for k in range(n)])
    if name == "Identity":
        n = literal_integer(translator, translator.expression(raw[0], False), "identity() size")
        return Matrix(sympy.eye(n))
    if name == "Cat":
        dimension = literal_integer(translator, translator.expression(raw[0], False), "cat() dimension")
        if dimension not in (1, 2):
            raise BuildError(translator.where, f"cat() along dimension {dimension}", "use dimension 1 or 2")
        parts = [_vector(translator, translator.expression(a, events), "cat") for a in raw[1:]]
        try:
            joined = parts[0]
            for part in parts[1:]:
                joined = joined.col_join(part) if dimension == 1 else joined.row_join(part)
        except sympy.ShapeError as error:
            raise BuildError(translator.where, f"cat() of arrays whose sizes do not match: {error}",
                             "give the arrays equal sizes in the other dimension") from None
        return Matrix(joined)
    args = [translator.expression(a, events) for a in raw]
    if name in ("Max", "Min") and len(args) == 1:
        return _extreme(translator, name.lower(), elements(_vector(translator, args[0], name.lower())), events)
    if name in ("Max", "Min"):
        return None
    if name == "Sum":
        return sympy.Add(*elements(args[0]))
    if name == "Product":
        return sympy.Mul(*elements(args[0]))
    if name == "Transpose":
        return _vector(translator, args[0], "transpose").T
    if name == "Cross":
        a, b = (_vector(translator, v, "cross") for v in args)
        if a.shape != (3, 1) or b.shape != (3, 1):
            raise BuildError(translator.where, "cross() of vectors that do not have 3 elements",
                             "give cross() two 3-vectors")
        return Matrix(a.cross(b))
    if name == "Diagonal":
        return Matrix(sympy.diag(*elements(_vector(translator, args[0], "diagonal"))))
    if name == "OuterProduct":
        a, b = (_vector(translator, v, "outerProduct") for v in args)
        return Matrix(a * b.T)
    if name == "Skew":
        x = _vector(translator, args[0], "skew")
        if x.shape != (3, 1):
            raise BuildError(translator.where, "skew() of a vector that does not have 3 elements",
                             "give skew() a 3-vector")
        return Matrix([[0, -x[2], x[1]], [x[2], 0, -x[0]], [-x[1], x[0], 0]])
    if name == "Vector":
        return Matrix(elements(args[0]))
    raise AssertionError(name)


_ARRAY_BUILTINS = ("Size", "Linspace", "Identity", "Cat", "Max", "Min", "Sum", "Product", "Transpose", "Cross",
                   "Diagonal", "OuterProduct", "Skew", "Vector")


def elementwise(function: Callable[..., sympy.Basic], args: list[sympy.Basic]) -> sympy.Basic:
    """A scalar function applied to each element of an array argument (Modelica's vectorized call)."""
    if len(args) == 1 and is_array(args[0]):
        return args[0].applyfunc(function)
    return function(*args)


def _points(binders: list[dict[str, Any]]) -> list[dict[str, int]]:
    """Every combination of the loop variables' values, the first variable outermost."""
    ranges = [range(b["lower"], b["upper"] + (1 if b["step"] > 0 else -1), b["step"]) for b in binders]
    return [dict(zip((b["display_name"] for b in binders), values)) for values in itertools.product(*ranges)]


def for_equations(where: str, raw_equations: list[dict[str, Any]],
                  structured: list[dict[str, Any]]) -> list[tuple[dict[str, Any], dict[str, int]]]:
    """The equations as (equation node, values of its for-loop variables).

    rumoca 0.10.2 writes the scalar equations of some for-equations wrongly (with der() in the
    body, the last points can lose their right-hand side: ``der(x[3]) = 0.0`` for
    ``der(x[i]) = v[i]``) and marks them as not materialized; those are expanded here from the
    loop's template instead, each point with its own loop values. The others are rumoca's.
    """
    instances: list[tuple[dict[str, Any], dict[str, int]]] = [(raw, {}) for raw in raw_equations]
    replacements: dict[int, list[tuple[dict[str, Any], dict[str, int]]]] = {}
    for loop in structured:
        if loop.get("interiors_materialized"):
            continue
        binders = [b for b in loop["domain"]["binders"] if not b["display_name"].startswith("__array_")]
        body = loop["template"]["body"]
        points = _points(binders)
        first, count = loop["first_equation_index"], len(points) * len(body)
        if len(body) != loop["equations_per_point"] or first + count > len(raw_equations) or any(
                raw.get("span") != loop["span"] for raw in raw_equations[first:first + count]):
            raise BuildError(where, "a for-equation whose template does not match its expanded equations",
                             "write the loop's equations without a for-loop, or build with COMPILER=omc")
        replacements[first] = [({"residual": residual, "span": residual.get(next(iter(residual)), {}).get("span")
                                 or loop["span"], "origin": loop["origin"], "loop": True}, point)
                               for point in points for residual in body]
        for k in range(first + 1, first + count):
            replacements[k] = []
    expanded: list[tuple[dict[str, Any], dict[str, int]]] = []
    for k, instance in enumerate(instances):
        expanded.extend(replacements.get(k, [instance]))
    return expanded


# rumoca's refusals of array constructs: (text of its message, what to do, source lines to point at).
# rumoca gives no position for these; the lines that match the pattern are quoted instead.
RUMOCA_REFUSALS = (
    ("der(...) must have exactly one resolved variable-reference operand",
     "take der() of a variable only: for an expression, introduce a variable (Real e = x + y; der(e)); for a "
     "field of a component array inside a for-loop (der(m[i].v)), write the der() in the component's class "
     "(Real a = der(v) there) and read m[i].a in the loop",
     r"\bder\s*\((?![\w.]+(?:\[[\w\s,+\-*]*\])?\s*\))|\bder\s*\([\w.]+\[[^\]]*\]\s*\.", ),
    ("range requires an integer literal bound",
     "give the range literal or parameter bounds (1:n with parameter Integer n): a bound that changes at run "
     "time (a discrete Integer) makes the array's size change; write the sum or slice over the whole array with "
     "an if-expression per element instead",
     r"\b\w+(?:\[[^\]]*\])?\s*\[[^\]]*:[^\]]*\]|\bfor\b.*\bin\b"),
)


def rumoca_refusal(message: str, files: list[Path], class_name: str,
                   most: int = 3) -> tuple[list[str], str] | None:
    """(places 'file:line: text', remedy) for a refusal of rumoca's listed in RUMOCA_REFUSALS, else None.

    The places are searched in the class's own file where there is one (one class per file), else in
    all the files; string literals (descriptions) are skipped."""
    own = [path for path in files if path.stem == class_name.split(".")[-1]]
    for text, remedy, pattern in RUMOCA_REFUSALS:
        if text in message:
            places = []
            for path in own or files:
                for number, line in enumerate(path.read_text().splitlines(), start=1):
                    code = re.sub(r'"[^"]*"', '""', line.split("//")[0])
                    if re.search(pattern, code):
                        places.append(f"{path}:{number}: {line.strip()}")
            return places[:most], remedy
    return None
