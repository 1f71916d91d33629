"""User-defined Modelica functions: parsed (mparse.py), translated to sympy statement lists, called
from equations as sympy nodes, differentiated, and generated as C functions.

A call ``f(a, b)`` in an equation becomes the sympy node ``Call_f_1(a, b)`` (output 1; output k
of a function with several outputs is ``Call_f_k``). Its partial derivative with respect to an
input is the matching output of a *tangent function* called with a unit seed for that input:
the function named by ``annotation(derivative=...)`` where one is given, else the forward-mode
derivative of the algorithm formed here (each assignment ``v := e`` preceded by
``d_v := sum(de/du * d_u)``, the control flow kept). So Newton loops, the explicit solution of
scalar equations and fmi2GetDirectionalDerivative see exact derivatives. Where no derivative
can be formed (an external function without a derivative annotation, an input the annotation
lists as noDerivative or zeroDerivative, an order other than 1) the generated code is refused
when the derivative is needed, naming the function and the remedy.

Relations inside functions are evaluated directly: function calls generate no events (as in
OpenModelica for functions that are not inlined). ``assert`` in a function fails the evaluation
with its message (the FMI call returns fmi2Error and logs it); ``terminate`` ends the
simulation with its message (fmi2Terminate semantics, see runtime/model.h).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

import sympy

from modelica_compiler import mparse
from modelica_compiler.cprinter import ModelCodePrinter
from modelica_compiler.errors import BuildError
from modelica_compiler.shield import ClassText, Library
from modelica_compiler.symbolic import IfExpr, plain_relation
from modelica_compiler.translate import as_number

VALUE_TYPES = ("Real", "Integer", "Boolean")

_ELEMENTARY = {
    "sqrt": sympy.sqrt, "exp": sympy.exp, "log": sympy.log, "log10": lambda x: sympy.log(x, 10),
    "sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan, "asin": sympy.asin, "acos": sympy.acos,
    "atan": sympy.atan, "atan2": sympy.atan2, "sinh": sympy.sinh, "cosh": sympy.cosh, "tanh": sympy.tanh,
}
_RELATIONS = {"<": "<", "<=": "<=", ">": ">", ">=": ">="}


@dataclass
class Local:
    """A variable of a function: input, output, protected, or a for-loop index."""

    name: str
    role: str
    value_type: str
    symbol: sympy.Symbol
    default: sympy.Expr | None = None
    tangent: sympy.Symbol | None = None   # d_name in the tangent function
    dims: tuple[int, ...] = ()            # array inputs: their size (fixed per call's specialization)
    element: type | None = None           # array inputs: the sympy node class of their elements


@dataclass
class FunctionDef:
    """A function ready for code generation."""

    name: str                         # qualified Modelica name
    c_name: str
    origin: str                       # 'file:line: function Name' for messages
    inputs: list[Local] = field(default_factory=list)
    outputs: list[Local] = field(default_factory=list)
    protected: list[Local] = field(default_factory=list)
    body: list[tuple] = field(default_factory=list)
    external: dict | None = None
    derivative: tuple | None = None   # ('derivative', FunctionDef, options) once resolved
    calls: list[type] = field(default_factory=list)   # the Call classes, one per output
    tangent_def: FunctionDef | None = None
    tangent_of: FunctionDef | None = None
    seeded: list[int] = field(default_factory=list)   # tangent functions: the inputs that have a seed input
    support: list[tuple[str, str]] = field(default_factory=list)   # external functions: (key, C code) they need

    @property
    def locals(self) -> list[Local]:
        return self.inputs + self.outputs + self.protected

    @property
    def flat_inputs(self) -> list[tuple[Local, tuple[int, ...] | None]]:
        """The scalar arguments of a call: each scalar input, and each element of an array input
        (row by row), as (input, 1-based index or None)."""
        return _flat(self.inputs)

    def locals_in_declaration_order(self, text: mparse.FunctionText) -> list[Local]:
        by_name = {local.name: local for local in self.locals}
        return [by_name[d.name] for d in text.declarations]

    @property
    def flat_outputs(self) -> list[tuple[Local, tuple[int, ...] | None]]:
        """The scalar results of a call (array outputs element by element), as for flat_inputs."""
        return _flat(self.outputs)


def _flat(locals_: list[Local]) -> list[tuple[Local, tuple[int, ...] | None]]:
    flat: list[tuple[Local, tuple[int, ...] | None]] = []
    for local in locals_:
        if not local.dims:
            flat.append((local, None))
        elif len(local.dims) == 1:
            flat += [(local, (i + 1,)) for i in range(local.dims[0])]
        else:
            flat += [(local, (i + 1, j + 1)) for i in range(local.dims[0]) for j in range(local.dims[1])]
    return flat


def _offsets(locals_: list[Local]) -> list[int]:
    """The offset of each local's first scalar in the flat list."""
    offsets, n = [], 0
    for local in locals_:
        offsets.append(n)
        n += _count(local.dims)
    return offsets


class UserCall(sympy.Function):
    """Output ``output`` (0-based) of ``definition`` applied to the arguments (see module doc)."""

    definition: FunctionDef
    output: int
    table: "FunctionTable"

    def fdiff(self, argindex: int = 1) -> sympy.Expr:
        return self.table.partial(self.definition, self.output, argindex - 1, self.args)

    def _ccode(self, printer: Any) -> str:
        """C: the output's wrapper function, called with the model data (for failure messages)."""
        return f"{type(self).__name__}({', '.join(['m'] + [printer._print(a) for a in self.args])})"

    def _eval_is_real(self) -> bool:
        return True

    def _eval_derivative(self, s):
        # the chain rule over the arguments, skipping arguments that do not depend on s
        total = sympy.Integer(0)
        for i, argument in enumerate(self.args):
            d = argument.diff(s)
            if d != 0:
                total += self.fdiff(i + 1) * d
        return total


class DerivativeUnavailable(BuildError):
    """Code for a derivative that cannot be formed was asked for (see MissingDerivative)."""


REMEDY_DERIVATIVE = ("give the function annotation(derivative=...) naming a function that computes its derivative "
                     "(MLS 12.7.1), or keep the call out of algebraic loops, or build with COMPILER=omc")


class ArrayElement(sympy.Function):
    """Element of an array input of a function: the arguments are the 1-based indices (an index that
    is not a literal is checked at run time: out of range fails the evaluation with ``where``)."""

    local: Local
    where: str = ""

    @property
    def _diff_wrt(self) -> bool:
        return True                  # the forward mode differentiates with respect to elements

    def _eval_is_real(self) -> bool:
        return True

    def fdiff(self, argindex: int = 1) -> sympy.Expr:
        return sympy.Integer(0)      # indices are Integers: piecewise constant

    def _ccode(self, printer: Any) -> str:
        dims = self.local.dims
        if len(self.args) != len(dims):
            raise BuildError(self.where, f"'{self.local.name}' has {len(dims)} dimensions, {len(self.args)} "
                             "subscripts are given", "give one subscript per dimension")
        parts = []
        for index, size in zip(self.args, dims):
            if isinstance(index, sympy.Integer):
                if not 1 <= int(index) <= size:
                    raise BuildError(self.where, f"subscript {index} of '{self.local.name}' is outside 1..{size}",
                                     "use subscripts within the array's size")
                parts.append(str(int(index) - 1))
            else:
                message = f"subscript of {self.local.name} outside 1..{size} ({self.where})"
                parts.append(f"bbw_index(m, {printer._print(index)}, {size}, {_c_string(message)})")
        offset = parts[0] if len(parts) == 1 else f"({parts[0]}) * {dims[1]} + {parts[1]}"
        return f"{self.local.symbol}[{offset}]"


def _array_local(name: str, role: str, symbol: sympy.Symbol, dims: tuple[int, ...], where: str) -> Local:
    local = Local(name, role, "Real", symbol, dims=dims)
    local.element = type(f"element_{symbol}", (ArrayElement,), {"local": local, "where": where})
    return local


class MissingDerivative(sympy.Function):
    """A derivative the back end cannot form; refused when code for it is generated (``reason``)."""

    reason: str = ""

    def _eval_is_real(self) -> bool:
        return True

    def _eval_derivative(self, s):
        return self

    def _ccode(self, printer: Any) -> str:
        raise DerivativeUnavailable(printer.where, f"a derivative is needed that cannot be formed: {self.reason}",
                                    REMEDY_DERIVATIVE)


class FunctionTable:
    """The functions of one build: found in the library, translated on first use."""

    def __init__(self, library: Library, where: str) -> None:
        self.library = library
        self.where = where
        self.definitions: dict[str, FunctionDef] = {}
        self.order: list[FunctionDef] = []      # in order of definition (C prototypes come first anyway)
        self._missing: dict[str, type] = {}
        self.directional_unavailable: str | None = None   # why fmi2GetDirectionalDerivative is not provided
        self._texts: dict[str, mparse.FunctionText] = {}

    # -- lookup and translation --
    def function_class(self, name: str, scope: str, at: str) -> ClassText:
        """The class of function ``name`` as seen from class ``scope``."""
        cls = self.library.lookup(name, scope)
        if cls is None or cls.kind != "function":
            raise BuildError(at, f"function '{name}' is not a function of the library being built",
                             "declare the function in the library (the embedded back end compiles the library's "
                             "own functions), or build with COMPILER=omc")
        return cls

    def function(self, name: str, scope: str, at: str,
                 shapes: tuple[tuple[int, ...], ...] | None = None) -> FunctionDef:
        """The function ``name`` as seen from class ``scope`` (translated on first use)."""
        return self.by_class(self.function_class(name, scope, at), shapes)

    def parsed(self, cls: ClassText) -> mparse.FunctionText:
        """The parsed declaration of a function (once per build)."""
        key = f"text:{cls.name}"
        if key not in self._texts:
            try:
                self._texts[key] = mparse.parse_function(cls.text, cls.start, cls.end)
            except mparse.SyntaxError as error:
                raise mparse.syntax_error(cls.name, cls.path, cls.text, error) from None
        return self._texts[key]

    def by_class(self, cls: ClassText, shapes: tuple[tuple[int, ...], ...] | None = None) -> FunctionDef:
        """The function, specialized for the shapes of its inputs where it has array inputs
        (shapes: one per input, () for scalars; None: all scalar)."""
        text = self.parsed(cls)
        arrays = any(d.dims for d in text.declarations)
        key = f"{cls.name}{shapes}" if arrays else cls.name
        if key in self.definitions:
            return self.definitions[key]
        origin = mparse.where(cls.path, cls.text, cls.start)
        at = f"{cls.name}, {origin}"
        if text.extends:
            raise BuildError(at, "a function that extends another function is not supported by the embedded "
                             "back end", "write the inputs and outputs in the function itself")
        c_name = "f_" + re.sub(r"\W", "_", cls.name)
        if arrays:
            c_name += f"_s{sum(k.startswith(cls.name + '(') for k in self.definitions) + 1}"
        definition = FunctionDef(name=cls.name, c_name=c_name, origin=origin)
        self.definitions[key] = definition
        scope = cls.name
        inputs = [d for d in text.declarations if d.role == "input"]
        for declaration in text.declarations:
            value_type = self._value_type(declaration.type_name, scope, cls, declaration.pos)
            symbol = sympy.Symbol(f"v_{declaration.name}", real=True)
            if declaration.dims:
                place = f"{cls.name}, {mparse.where(cls.path, cls.text, declaration.pos)}"
                if value_type != "Real":
                    raise BuildError(place, f"array variable '{declaration.name}' in a function: Integer and Boolean "
                                     "arrays are not supported by the embedded back end yet",
                                     "use a Real array, or build with COMPILER=omc")
                shape = (shapes[inputs.index(declaration)] if shapes else ()) if declaration.role == "input" else None
                dims = self._dims(declaration, shape, definition, place)
                {"input": definition.inputs, "output": definition.outputs, "protected": definition.protected}[
                    declaration.role].append(_array_local(declaration.name, declaration.role, symbol, dims, place))
                continue
            if shapes and declaration.role == "input" and shapes[inputs.index(declaration)]:
                raise BuildError(at, f"an array passed for the scalar input '{declaration.name}'",
                                 "pass a scalar")
            local = Local(declaration.name, declaration.role, value_type, symbol)
            {"input": definition.inputs, "output": definition.outputs,
             "protected": definition.protected}[declaration.role].append(local)
        if not definition.outputs:
            raise BuildError(at, "a function without outputs cannot be called in an equation",
                             "give the function an output")
        definition.calls = [self._call_class(definition, k) for k in range(len(definition.flat_outputs))]
        body = BodyTranslator(self, definition, cls.name, cls.path, cls.text)
        for declaration, local in zip(text.declarations, definition.locals_in_declaration_order(text)):
            if declaration.default is not None:
                local.default = body.expression(declaration.default)
        if text.external is not None:
            if text.has_algorithm:
                raise BuildError(at, "a function with both an algorithm and an external clause", "keep one of them")
            definition.external = text.external
        elif not text.has_algorithm:
            raise BuildError(at, "a function without an algorithm section or external clause",
                             "give it an algorithm section")
        # outputs and protected variables start from their bindings (statements, so that the
        # tangent function differentiates them too); inputs keep theirs for calls that omit them
        prologue = [("assign", local, as_number(local.default), origin) for local in definition.outputs +
                    definition.protected if local.default is not None]
        definition.body = prologue + body.statements(text.body)
        for local in definition.outputs + definition.protected:
            local.default = None
        if text.derivative is not None:
            _, name, options, pos = text.derivative
            derivative_at = f"{cls.name}, {mparse.where(cls.path, cls.text, pos)}"
            excluded = set(options.get("noDerivative", [])) | set(options.get("zeroDerivative", []))
            derivative_shapes = None
            if arrays:
                derivative_shapes = tuple(x.dims for x in definition.inputs) + tuple(
                    x.dims for x in definition.inputs if x.value_type == "Real" and x.name not in excluded)
            definition.derivative = ("derivative", self.function(name, scope, derivative_at, derivative_shapes),
                                     options, derivative_at)
        if definition.external is not None:
            from modelica_compiler.external import prepare_external  # noqa: PLC0415 (external C only where used)
            definition.support = prepare_external(definition, cls, self.library.root, at)
        self.order.append(definition)
        return definition

    def _dims(self, declaration: mparse.Declaration, shape: tuple[int, ...], definition: FunctionDef,
              place: str) -> tuple[int, ...]:
        """The size of an array input: the call's, checked against the declaration (':', a literal, or
        size(earlier input, k)); of an output or protected array (shape None): the declaration's."""
        if shape is None:
            shape = tuple(self._declared_size(d, definition, declaration, place) for d in declaration.dims)
        if len(declaration.dims) not in (1, 2) or len(shape) != len(declaration.dims):
            raise BuildError(place, f"input '{declaration.name}' has {len(declaration.dims)} dimensions, the "
                             f"call passes {len(shape) or 'a scalar'}" if shape else
                             f"input '{declaration.name}' is an array: the call must pass one",
                             "pass a vector or matrix of the declared size")
        by_name = {x.name: x for x in definition.inputs}
        for declared, actual in zip(declaration.dims, shape):
            if declared[0] == "colon":
                continue
            expected = None
            if declared[0] == "num" and declared[2]:
                expected = declared[1]
            elif declared[0] == "call" and declared[1] == "size" and len(declared[2]) == 2 and \
                    declared[2][0][0] == "name" and declared[2][0][1] in by_name and declared[2][1][0] == "num":
                source_dims = by_name[declared[2][0][1]].dims
                if 1 <= declared[2][1][1] <= len(source_dims):
                    expected = source_dims[declared[2][1][1] - 1]
            if expected is None:
                raise BuildError(place, f"the size of input '{declaration.name}' is not ':', a literal or "
                                 "size(input, k)", "declare it as x[:] (the call's size) or x[n] with a literal n")
            if expected != actual:
                raise BuildError(place, f"input '{declaration.name}' is declared with size {expected}, the call "
                                 f"passes {actual}", "pass an array of the declared size")
        return tuple(shape)

    def _declared_size(self, declared: tuple, definition: FunctionDef, declaration: mparse.Declaration,
                       place: str) -> int:
        by_name = {x.name: x for x in definition.inputs}
        if declared[0] == "num" and declared[2]:
            return declared[1]
        if declared[0] == "call" and declared[1] == "size" and len(declared[2]) == 2 and \
                declared[2][0][0] == "name" and declared[2][0][1] in by_name and declared[2][1][0] == "num" and \
                1 <= declared[2][1][1] <= len(by_name[declared[2][0][1]].dims):
            return by_name[declared[2][0][1]].dims[declared[2][1][1] - 1]
        raise BuildError(place, f"the size of '{declaration.name}' is not a literal or size(input, k)",
                         "declare it with a literal size or the size of an input array")

    def _value_type(self, type_name: str, scope: str, cls: ClassText, pos: int) -> str:
        seen = 0
        while type_name not in VALUE_TYPES:
            found = self.library.lookup(type_name, scope)
            if found is None or found.short_base is None or seen > 10:
                raise BuildError(f"{cls.name}, {mparse.where(cls.path, cls.text, pos)}",
                                 f"type '{type_name}' in a function: only Real, Integer, Boolean and types derived "
                                 "from them are supported",
                                 "use Real, Integer or Boolean (or a type derived from them)")
            type_name, scope, seen = found.short_base, found.name, seen + 1
        return type_name

    def _call_class(self, definition: FunctionDef, k: int) -> type:
        name = f"{definition.c_name}__{k + 1}"
        return type(name, (UserCall,), {"definition": definition, "output": k, "table": self,
                                        "nargs": len(definition.flat_inputs)})

    def call(self, definition: FunctionDef, args: list[sympy.Expr], at: str, output: int = 0) -> sympy.Basic:
        """The value of output ``output`` of a call (``args``: one value per input, arrays as Matrix): a
        node, or for an array output a Matrix of nodes (a vector as a column)."""
        args = flatten(args)
        if len(args) != len(definition.flat_inputs):
            raise BuildError(at, f"{definition.name} takes {len(definition.inputs)} inputs, the call gives "
                             f"{len(args)}", "pass one value per input (or rely on the input's default)")
        local = definition.outputs[output]
        first = _offsets(definition.outputs)[output]
        nodes = [definition.calls[first + j](*args) for j in range(_count(local.dims))]
        if not local.dims:
            return nodes[0]
        rows = local.dims[0]
        return sympy.ImmutableMatrix(rows, _count(local.dims) // rows, nodes)

    # -- derivatives --
    def partial(self, definition: FunctionDef, output: int, argument: int, args: tuple) -> sympy.Expr:
        """d output / d input ``argument`` at ``args``."""
        local = definition.flat_inputs[argument][0]
        if local.value_type != "Real":
            return sympy.Integer(0)
        tangent = self.tangent(definition, definition.inputs.index(local))
        if isinstance(tangent, str):
            return self._missing_class(tangent)(*args)
        flat_outputs = definition.flat_outputs
        if flat_outputs[output][0].value_type != "Real":
            return sympy.Integer(0)
        real_output = [k for k, (o, _) in enumerate(flat_outputs) if o.value_type == "Real"].index(output)
        seeds = [sympy.Integer(1 if i == argument else 0) for i in tangent.seeded]
        return tangent.calls[real_output](*args, *seeds)

    def tangent(self, definition: FunctionDef, argument: int) -> FunctionDef | str:
        """The tangent function of ``definition`` (or the reason why there is none)."""
        if definition.derivative is not None:
            _, derivative, options, at = definition.derivative
            name = definition.inputs[argument].name
            if options.get("order", 1) != 1:
                return f"{definition.name}: its derivative annotation ({at}) has an order other than 1"
            excluded = set(options.get("noDerivative", [])) | set(options.get("zeroDerivative", []))
            if name in excluded:
                return (f"{definition.name}: its derivative annotation ({at}) excludes input '{name}' "
                        "(noDerivative/zeroDerivative), and the derivative with respect to it is needed")
            seeded = [i for i, (x, _) in enumerate(definition.flat_inputs)
                      if x.value_type == "Real" and x.name not in excluded]
            n_seeded = len({definition.flat_inputs[i][0].name for i in seeded})
            real_outputs = [o for o in definition.outputs if o.value_type == "Real"]
            if len(derivative.inputs) != len(definition.inputs) + n_seeded or \
                    len(derivative.outputs) != len(real_outputs):
                raise BuildError(at, f"the derivative function {derivative.name} has {len(derivative.inputs)} inputs "
                                 f"and {len(derivative.outputs)} outputs; {definition.name} needs "
                                 f"{len(definition.inputs) + n_seeded} and {len(real_outputs)}",
                                 "give the derivative function the inputs of the function, then one derivative per "
                                 "Real input, and one output per Real output (MLS 12.7.1)")
            derivative.seeded = seeded
            return derivative
        if definition.external is not None:
            return (f"{definition.name} is an external function without annotation(derivative=...), and its "
                    "derivative is needed")
        if definition.tangent_def is None:
            definition.tangent_def = _forward_mode(self, definition)
        return definition.tangent_def

    def _missing_class(self, reason: str) -> type:
        if reason not in self._missing:
            self._missing[reason] = type(f"missing_derivative_{len(self._missing)}", (MissingDerivative,),
                                         {"reason": reason})
        return self._missing[reason]


class BodyTranslator:
    """AST of a function body (or a model's algorithm) -> statement tuples over sympy expressions.

    Statements: ('assign', Local, expr, origin), ('multi', [Local | None], FunctionDef, [expr], origin),
    ('if', [(condition, body)], else_body), ('for', Local, start, step, stop, body, origin),
    ('while', condition, body), ('break',), ('return',), ('assert', condition, message, origin),
    ('terminate', message, origin).
    """

    def __init__(self, table: FunctionTable, definition: FunctionDef, scope: str, path: str, text: str,
                 resolve: Any = None) -> None:
        """scope: the class whose names calls are looked up from; path, text: the source, for messages."""
        self.table = table
        self.definition = definition
        self.scope = scope
        self.path = path
        self.text = text
        self.names = {local.name: local for local in definition.locals}
        self.resolve = resolve        # algorithms: model variable names -> Local
        self.loop_depth = 0

    def at(self, pos: int) -> str:
        return f"{self.scope}, {mparse.where(self.path, self.text, pos)}"

    def statements(self, body: list[tuple]) -> list[tuple]:
        return [s for statement in body for s in self.statement(statement)]

    def statement(self, node: tuple) -> list[tuple]:
        kind, pos = node[0], node[-1]
        origin = mparse.where(self.path, self.text, pos)
        if kind == "assign" and (node[1][2] or self.local(node[1][1], pos).dims):
            return [self.array_assignment(node[1], self.expression(node[2]), origin, pos)]
        if kind == "assign":
            target = self.target(node[1])
            value = self.expression(node[2])
            if isinstance(value, sympy.MatrixBase):
                raise BuildError(self.at(pos), f"an array assigned to the scalar '{target.name}'",
                                 "assign a scalar (an element, or sum(...))")
            if isinstance(value, sympy.logic.boolalg.Boolean) and not isinstance(value, sympy.Symbol) and \
                    target.value_type != "Boolean":
                raise BuildError(self.at(pos), f"a Boolean value assigned to {target.value_type} '{target.name}'",
                                 "assign a number")
            return [("assign", target, as_number(value), origin)]
        if kind == "multi":
            targets = [self.target(t) if t is not None else None for t in node[1]]
            definition, args = self.call_arguments(node[2])
            if len(targets) > len(definition.outputs):
                raise BuildError(self.at(pos), f"{definition.name} has {len(definition.outputs)} outputs, "
                                 f"{len(targets)} are assigned", "assign at most as many outputs as it has")
            return [("multi", targets, definition, args, origin)]
        if kind == "call":
            name = node[1][1]
            if name == "assert":
                positional, named = node[1][2], node[1][3]
                if len(positional) < 2 or positional[1][0] != "str" or "level" in named or len(positional) > 2:
                    raise BuildError(self.at(pos), "assert() in a function needs a condition and one string literal "
                                     "(no level)", 'write assert(condition, "message")')
                return [("assert", self.condition(positional[0]), positional[1][1], origin)]
            if name == "terminate":
                positional = node[1][2]
                if len(positional) != 1 or positional[0][0] != "str":
                    raise BuildError(self.at(pos), "terminate() needs one string literal", 'write terminate("why")')
                return [("terminate", positional[0][1], origin)]
            definition, args = self.call_arguments(node[1])
            return [("multi", [], definition, args, origin)]
        if kind == "if":
            return [("if", [(self.condition(c), self.statements(b)) for c, b in node[1]], self.statements(node[2]))]
        if kind == "for":
            iteration = node[2]
            if iteration[0] != "range":
                raise BuildError(self.at(pos), "for-loops in algorithms must run over a range a:b or a:step:b",
                                 "write the range as start:stop or start:step:stop")
            start = self.expression(iteration[1])
            step = self.expression(iteration[2]) if iteration[2] is not None else sympy.Integer(1)
            stop = self.expression(iteration[3])
            index = Local(node[1], "index", "Integer", sympy.Symbol(f"i_{node[1]}_{pos}", real=True))
            saved = self.names.get(node[1])
            self.names[node[1]] = index
            self.definition.protected.append(index)
            self.loop_depth += 1
            body = self.statements(node[3])
            self.loop_depth -= 1
            if saved is None:
                del self.names[node[1]]
            else:
                self.names[node[1]] = saved
            return [("for", index, start, step, stop, body, origin)]
        if kind == "while":
            condition = self.condition(node[1])
            self.loop_depth += 1
            body = self.statements(node[2])
            self.loop_depth -= 1
            return [("while", condition, body)]
        if kind == "break":
            if not self.loop_depth:
                raise BuildError(self.at(pos), "break outside a loop", "use break only inside for and while loops")
            return [("break",)]
        if kind == "return":
            return [("return",)]
        raise BuildError(self.at(pos), f"unsupported statement {kind}", "use :=, if, for, while, break and return")

    def array_assignment(self, target: tuple, value: sympy.Basic, origin: str, pos: int) -> tuple:
        """x[i] := e (('assign_elem', x, indices, e)) or x := {…} (('assign_array', x, values))."""
        local = self.local(target[1], pos)
        if not local.dims or local.role in ("input", "index"):
            raise BuildError(self.at(pos), f"assignment to an element of '{target[1]}', which is not an output or "
                             "protected array", "assign elements of output and protected arrays only")
        if target[2]:
            if isinstance(value, sympy.MatrixBase) or any(s[0] == "colon" for s in target[2]):
                raise BuildError(self.at(pos), "assignment of an array to a slice", "assign the elements one by one")
            return ("assign_elem", local, tuple(as_number(self.expression(s)) for s in target[2]), as_number(value),
                    origin)
        if not isinstance(value, sympy.MatrixBase) or len(value) != _count(local.dims):
            raise BuildError(self.at(pos), f"'{local.name}' has {_count(local.dims)} elements; the value assigned "
                             f"{'has ' + str(len(value)) if isinstance(value, sympy.MatrixBase) else 'is a scalar'}",
                             "assign an array of the same size")
        return ("assign_array", local, [as_number(v) for v in value], origin)

    def target(self, node: tuple) -> Local:
        if node[0] != "name" or node[2]:
            raise BuildError(self.at(node[-1]), "assignment to something other than a variable",
                             "assign outputs and protected variables (whole)")
        local = self.local(node[1], node[-1])
        if local.role in ("input", "index"):
            raise BuildError(self.at(node[-1]), f"assignment to {'loop index' if local.role == 'index' else 'input'} "
                             f"'{node[1]}'", "assign outputs and protected variables only")
        return local

    def local(self, name: str, pos: int) -> Local:
        if name in self.names:
            return self.names[name]
        if self.resolve is not None:
            found = self.resolve(name, pos)
            if found is not None:
                return found
        raise BuildError(self.at(pos), f"unknown name '{name}'",
                         "use the function's inputs, outputs and protected variables (or literal constants)")

    def condition(self, node: tuple) -> sympy.Basic:
        """A Boolean scalar condition (MLS 11.2.6, 11.2.5); anything else is refused at its file:line."""
        value = self.expression(node)
        if isinstance(value, sympy.Symbol):
            local = next((x for x in self.names.values() if getattr(x, "symbol", None) == value), None)
            if local is not None and local.value_type not in ("Boolean", None):
                raise BuildError(self.at(node[-1]), f"the condition '{local.name}' is {local.value_type}, not "
                                 "Boolean (MLS 11.2.6: conditions of if and while are Boolean scalars)",
                                 "compare it (x > 0) or use a Boolean variable")
            return sympy.Ne(value, 0, evaluate=False)
        if isinstance(value, sympy.MatrixBase) or \
                (value.is_number and not isinstance(value, sympy.logic.boolalg.Boolean)):
            raise BuildError(self.at(node[-1]), "the condition is not a Boolean scalar (MLS 11.2.6: conditions of "
                             "if and while are Boolean scalars)", "write a scalar Boolean expression")
        return value

    def call_arguments(self, node: tuple) -> tuple[FunctionDef, list[sympy.Expr]]:
        _, name, positional, named, pos = node
        cls = self.table.function_class(name, self.scope, self.at(pos))
        names = [d.name for d in self.table.parsed(cls).declarations if d.role == "input"]
        args: list[sympy.Expr | None] = [None] * len(names)
        if len(positional) > len(names):
            raise BuildError(self.at(pos), f"{cls.name} takes {len(names)} inputs, the call gives "
                             f"{len(positional)}", "pass one value per input")
        for k, value in enumerate(positional):
            args[k] = as_number(self.expression(value))
        for key, value in named.items():
            if key not in names:
                raise BuildError(self.at(pos), f"{cls.name} has no input '{key}'", f"use one of {names}")
            args[names.index(key)] = as_number(self.expression(value))
        shapes = tuple(shape(a) for a in args)
        definition = self.table.by_class(cls, shapes if any(shapes) else None)
        for k, value in enumerate(args):
            if value is None:
                default = definition.inputs[k].default
                if default is None:
                    raise BuildError(self.at(pos), f"the call of {definition.name} gives no value for input "
                                     f"'{names[k]}', which has no default", "pass a value for it")
                # defaults may read earlier inputs: substitute the call's values
                args[k] = default.xreplace({x.symbol: a for x, a in zip(definition.inputs, args) if a is not None})
        return definition, args

    def expression(self, node: tuple) -> sympy.Basic:
        kind, pos = node[0], node[-1]
        if kind == "num":
            return sympy.Integer(node[1]) if node[2] else sympy.Float(node[1], 17)
        if kind == "bool":
            return sympy.true if node[1] else sympy.false
        if kind == "name":
            local = self.local(node[1], pos)
            if local.dims:
                if node[2]:
                    if any(s[0] == "colon" for s in node[2]):
                        raise BuildError(self.at(pos), "slices of arrays in functions are not supported yet",
                                         "index the elements one by one")
                    return local.element(*[as_number(self.expression(s)) for s in node[2]])
                return _whole(local)
            if node[2]:
                raise BuildError(self.at(pos), f"'{node[1]}' is not an array", "remove the subscripts")
            return local.symbol
        if kind == "un":
            operand = self.expression(node[2])
            if node[1] == "not":
                return sympy.Not(operand)
            return -as_number(operand) if node[1] == "-" else operand
        if kind == "bin":
            op = node[1]
            lhs, rhs = self.expression(node[2]), self.expression(node[3])
            if op in ("and", "or"):
                return (sympy.And if op == "and" else sympy.Or)(lhs, rhs)
            if op in _RELATIONS:
                return plain_relation(_RELATIONS[op], as_number(lhs), as_number(rhs))
            if op == "==":
                return sympy.Eq(as_number(lhs), as_number(rhs), evaluate=False)
            if op == "<>":
                return sympy.Ne(as_number(lhs), as_number(rhs), evaluate=False)
            lhs, rhs = as_number(lhs), as_number(rhs)
            if isinstance(lhs, sympy.MatrixBase) or isinstance(rhs, sympy.MatrixBase):
                raise BuildError(self.at(pos), "arithmetic on whole arrays in a function is not supported yet",
                                 "loop over the elements (for i in 1:size(x, 1) loop ... x[i] ... end for)")
            return {"+": lhs + rhs, "-": lhs - rhs, "*": lhs * rhs, "/": lhs / rhs,
                    "^": lhs ** rhs}[op.lstrip(".")]
        if kind == "if":
            result = as_number(self.expression(node[2]))
            for condition, value in reversed(node[1]):
                result = IfExpr(self.condition(condition), as_number(self.expression(value)), result)
            return result
        if kind == "call":
            return self.call_expression(node)
        if kind == "array":     # {a, b}: a vector (column); {{a, b}, {c, d}}: a matrix, row by row
            elements = [as_number(self.expression(e)) for e in node[1]]
            if elements and all(isinstance(e, sympy.MatrixBase) and e.shape[1] == 1 for e in elements) and \
                    len({len(e) for e in elements}) == 1:
                return sympy.ImmutableMatrix([list(e) for e in elements])
            if not elements or any(isinstance(e, sympy.MatrixBase) for e in elements):
                raise BuildError(self.at(pos), "an empty or ragged array literal", "give every row the same length")
            return sympy.ImmutableMatrix([[e] for e in elements])
        if kind == "str":
            raise BuildError(self.at(pos), "a string outside assert() and terminate()",
                             "use strings only as the message of assert and terminate")
        raise BuildError(self.at(pos), f"unsupported expression ({kind}) in a function",
                         "use scalar arithmetic, relations, if-expressions and function calls")

    def call_expression(self, node: tuple) -> sympy.Basic:
        _, name, positional, named, pos = node
        if name in ("noEvent", "smooth", "homotopy") and not named:
            return self.expression(positional[1] if name == "smooth" else positional[0])
        if name in _ELEMENTARY and not named:
            return _ELEMENTARY[name](*[as_number(self.expression(a)) for a in positional])
        if name in ("abs", "sign", "min", "max") and not named:
            args = [as_number(self.expression(a)) for a in positional]
            if name == "abs" and len(args) == 1:
                return IfExpr(plain_relation(">=", args[0], 0), args[0], -args[0])
            if name == "sign" and len(args) == 1:
                return IfExpr(plain_relation(">", args[0], 0), sympy.Integer(1),
                              IfExpr(plain_relation("<", args[0], 0), sympy.Integer(-1), sympy.Integer(0)))
            if name in ("min", "max") and len(args) == 2:
                return IfExpr(plain_relation(">" if name == "max" else "<", args[0], args[1]), args[0], args[1])
        if name == "size" and not named and positional and positional[0][0] == "name":
            local = self.local(positional[0][1], pos)
            if len(positional) == 2:
                k = self.expression(positional[1])
                if not isinstance(k, sympy.Integer) or not 1 <= int(k) <= len(local.dims):
                    raise BuildError(self.at(pos), f"size({local.name}, {k}): no such dimension",
                                     "ask for a dimension the array has")
                return sympy.Integer(local.dims[int(k) - 1])
            if len(local.dims) == 1:
                return sympy.Integer(local.dims[0])
        if name in ("sum", "product") and len(positional) == 1 and not named:
            value = self.expression(positional[0])
            if isinstance(value, sympy.MatrixBase):
                return sympy.Add(*value) if name == "sum" else sympy.Mul(*value)
        if name in ("der", "pre", "edge", "change", "sample", "initial", "terminal", "reinit", "delay"):
            raise BuildError(self.at(pos), f"{name}() inside a function or algorithm",
                             f"{name}() belongs in equations of the model")
        if name in ("assert", "terminate"):
            raise BuildError(self.at(pos), f"{name}() in an expression", f"write {name}(...) as a statement")
        if self.table.library.lookup(name, self.scope) is None and "." not in name:
            raise BuildError(self.at(pos), f"the built-in function {name}() is not supported in functions by the "
                             "embedded back end", "use sqrt, exp, log, log10, trigonometric and hyperbolic functions, "
                             "abs, sign, min, max, noEvent, smooth, or a function of the library")
        definition, args = self.call_arguments(node)
        return self.table.call(definition, args, self.at(pos), 0)


def _whole(local: Local) -> sympy.ImmutableMatrix:
    """An array input as a matrix of its element nodes (a vector as a column)."""
    if len(local.dims) == 1:
        return sympy.ImmutableMatrix([[local.element(sympy.Integer(i + 1))] for i in range(local.dims[0])])
    return sympy.ImmutableMatrix([[local.element(sympy.Integer(i + 1), sympy.Integer(j + 1))
                                   for j in range(local.dims[1])] for i in range(local.dims[0])])


def shape(value: sympy.Basic | None) -> tuple[int, ...]:
    """() for scalars (and missing arguments), (n,) for vectors (column matrices), (n, m) for matrices."""
    if not isinstance(value, sympy.MatrixBase):
        return ()
    return (value.shape[0],) if value.shape[1] == 1 else tuple(value.shape)


def flatten(values: list[sympy.Basic]) -> list[sympy.Basic]:
    """One entry per scalar: the elements of arrays (Matrix) row by row."""
    flat = []
    for value in values:
        flat += list(value) if isinstance(value, sympy.MatrixBase) else [value]
    return flat


def _forward_mode(table: FunctionTable, definition: FunctionDef) -> FunctionDef:
    """The tangent function of an algorithm: inputs, then a seed per Real input; one output per Real output."""
    tangent = FunctionDef(name=f"{definition.name} (derivative)", c_name=f"{definition.c_name}__d",
                          origin=definition.origin, tangent_of=definition)
    copies = {}
    seeds = []
    elements: dict[type, type] = {}
    for local in definition.locals:
        copy = Local(local.name, local.role, local.value_type, local.symbol, local.default, dims=local.dims,
                     element=local.element)
        if local.value_type == "Real" and local.role != "index":
            copy.tangent = sympy.Symbol(f"d_{local.symbol}", real=True)
        copies[local.symbol] = copy
        if local.role == "input" and local.value_type == "Real":
            if local.dims:
                seed = _array_local(f"d_{local.name}", "input", copy.tangent, local.dims, local.element.where)
                elements[local.element] = seed.element
            else:
                seed = Local(f"d_{local.name}", "input", "Real", copy.tangent)
            seeds.append(seed)
    tangent.inputs = [copies[x.symbol] for x in definition.inputs]
    tangent.seeded = [i for i, (x, _) in enumerate(definition.flat_inputs) if x.value_type == "Real"]
    tangent.inputs += seeds
    def tangent_local(x: Local, role: str) -> Local:
        if x.dims:
            local = _array_local(f"d_{x.name}", role, copies[x.symbol].tangent, x.dims, x.element.where)
            elements[x.element] = local.element
            return local
        return Local(f"d_{x.name}", role, "Real", copies[x.symbol].tangent)

    tangent.outputs = [tangent_local(o, "output") for o in definition.outputs if o.value_type == "Real"]
    tangent.protected = [Local(o.name, "protected", o.value_type, o.symbol, o.default, dims=o.dims, element=o.element)
                         for o in definition.outputs] + \
        [copies[x.symbol] for x in definition.protected] + \
        [tangent_local(x, "protected") for x in definition.protected if copies[x.symbol].tangent is not None]
    tangents: dict[Any, Any] = {symbol: copy.tangent for symbol, copy in copies.items()
                                if copy.tangent is not None and not copy.dims}
    tangents.update(elements)
    tangent.body = _tangent_statements(table, definition.body, tangents)
    tangent.calls = [table._call_class(tangent, k) for k in range(len(tangent.flat_outputs))]
    table.order.append(tangent)
    return tangent


def _tangent(expression: sympy.Expr, tangents: dict[sympy.Symbol, sympy.Symbol]) -> sympy.Expr:
    """sum of d expression / d u * d_u over the Real variables u it reads."""
    total = sympy.Integer(0)
    for symbol in sorted(expression.free_symbols & set(tangents), key=str):
        total += expression.diff(symbol) * tangents[symbol]
    for element in sorted(expression.atoms(ArrayElement), key=str):   # elements of array inputs
        if type(element) in tangents:
            total += expression.diff(element) * tangents[type(element)](*element.args)
    return total


def _tangent_statements(table: FunctionTable, body: list[tuple],
                        tangents: dict[sympy.Symbol, sympy.Symbol]) -> list[tuple]:
    """Each statement preceded by the tangents of what it assigns (computed from the values before it)."""
    out: list[tuple] = []
    for statement in body:
        kind = statement[0]
        if kind == "assign":
            _, target, value, origin = statement
            if target.symbol in tangents:
                out.append(("assign_tangent", tangents[target.symbol], _tangent(value, tangents), origin))
            out.append(statement)
        elif kind == "assign_elem":
            _, local, indices, value, origin = statement
            if local.element in tangents:
                out.append(("assign_elem", tangents[local.element].local, indices, _tangent(value, tangents), origin))
            out.append(statement)
        elif kind == "assign_array":
            _, local, values, origin = statement
            if local.element in tangents:
                out.append(("assign_array", tangents[local.element].local, [_tangent(v, tangents) for v in values],
                            origin))
            out.append(statement)
        elif kind == "multi":
            _, targets, definition, args, origin = statement
            seeds = [_tangent(a, tangents) for a in flatten(args)]
            flat_args = tuple(flatten(args))
            offsets = _offsets(definition.outputs)
            for j, target in enumerate(targets):
                if target is None:
                    continue
                for e, index in enumerate([None] if not target.dims else [i for x, i in _flat([target])]):
                    value = sum((table.partial(definition, offsets[j] + e, i, flat_args) * seed
                                 for i, seed in enumerate(seeds) if seed != 0), sympy.Integer(0))
                    if index is None and target.symbol in tangents:
                        out.append(("assign_tangent", tangents[target.symbol], value, origin))
                    elif index is not None and target.element in tangents:
                        out.append(("assign_elem", tangents[target.element].local,
                                    tuple(sympy.Integer(i) for i in index), value, origin))
            out.append(statement)
        elif kind == "if":
            out.append(("if", [(c, _tangent_statements(table, b, tangents)) for c, b in statement[1]],
                        _tangent_statements(table, statement[2], tangents)))
        elif kind == "for":
            _, index, start, step, stop, inner, origin = statement
            out.append(("for", index, start, step, stop, _tangent_statements(table, inner, tangents), origin))
        elif kind == "while":
            out.append(("while", statement[1], _tangent_statements(table, statement[2], tangents)))
        else:
            out.append(statement)
    return out


class _FunctionPrinter(ModelCodePrinter):
    """C for expressions over a function's locals (C variables named like their symbols)."""

    def __init__(self, where: str, names: set[sympy.Symbol]) -> None:
        super().__init__({}, where)
        self.names = names

    def _print_Symbol(self, expr: sympy.Symbol) -> str:
        if expr in self.names:
            return str(expr)
        return super()._print_Symbol(expr)


def _c_string(text: str) -> str:
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ")
    return f'"{escaped}"'


def _signature(definition: FunctionDef) -> str:
    parameters = ["ModelData *m"] + [f"const double *{x.symbol}" if x.dims else f"double {x.symbol}"
                                     for x in definition.inputs] + \
        [f"double *out_{k}" for k in range(len(definition.outputs))]
    return f"static int {definition.c_name}({', '.join(parameters)})"


def _flat_name(local: Local, index: tuple[int, ...] | None) -> str:
    """The C parameter of one scalar argument of a wrapper (an array's element: v_x_2, v_A_1_3)."""
    return str(local.symbol) if index is None else f"{local.symbol}_{'_'.join(map(str, index))}"


def _wrapper_signature(definition: FunctionDef, k: int) -> str:
    parameters = ["ModelData *m"] + [f"double {_flat_name(x, i)}" for x, i in definition.flat_inputs]
    return f"static inline double {definition.calls[k].__name__}({', '.join(parameters)})"


def functions_c(table: FunctionTable | None) -> list[str]:
    """C of every function the build uses: prototypes, then each function and its output wrappers."""
    if table is None or not table.order:
        return []
    # tangent functions are formed while code is printed (a derivative is needed); print until none is added
    bodies: dict[str, list[str]] = {}
    while len(bodies) < len(table.order):
        for definition in list(table.order):
            if definition.c_name not in bodies:
                bodies[definition.c_name] = _function_c(definition)
    lines = ["", "/* user-defined functions (modelica_compiler.functions) */"]
    if any(x.dims for definition in table.order for x in definition.inputs):
        lines += ["/* 1-based Modelica subscript -> C offset; out of range fails the evaluation with where */",
                  "static inline long bbw_index(ModelData *m, double index, long size, const char *where)", "{",
                  "    long k = (long)index;", "    if (k < 1 || k > size) {", "        if (m->failure == NULL) {",
                  "            m->failure = where;", "        }", "        return 0;", "    }", "    return k - 1;",
                  "}",
                  ""]
    support = {key: code for definition in table.order for key, code in definition.support}
    lines += list(support.values())
    for definition in table.order:
        lines.append(f"{_signature(definition)};")
        lines += [f"{_wrapper_signature(definition, k)};" for k in range(len(definition.flat_outputs))]
    lines.append("")
    for definition in table.order:
        lines += bodies[definition.c_name]
    return lines


def _function_c(definition: FunctionDef) -> list[str]:
    if definition.external is not None:
        from modelica_compiler.external import external_c  # noqa: PLC0415
        body = external_c(definition)
    else:
        body = _algorithm_c(definition)
    lines = [f"/* {definition.name}: {definition.origin} */", _signature(definition), "{"] + body + ["}", ""]
    arrays = [x for x in definition.inputs if x.dims]
    n_flat = len(definition.flat_outputs)
    for k in range(n_flat):
        outputs = ", ".join(f"&o[{j}]" for j in _offsets(definition.outputs))
        args = ", ".join(["m"] + [str(x.symbol) for x in definition.inputs] + [outputs])
        packed = [f"    const double {x.symbol}[{_count(x.dims)}] = "
                  f"{{{', '.join(_flat_name(y, i) for y, i in definition.flat_inputs if y is x)}}};" for x in arrays]
        lines += [_wrapper_signature(definition, k), "{", *packed, f"    double o[{n_flat}];",
                  f"    if ({definition.c_name}({args}) != 0) {{", "        return NAN;", "    }",
                  f"    return o[{k}];", "}", ""]
    return lines


def _algorithm_c(definition: FunctionDef) -> list[str]:
    symbols = {x.symbol for x in definition.locals}
    printer = _FunctionPrinter(f"{definition.name}, {definition.origin}", symbols)
    lines = [f"    double {x.symbol}[{_count(x.dims)}] = {{0.0}};" if x.dims else f"    double {x.symbol} = 0.0;"
             for x in definition.outputs + definition.protected]
    state = {"loops": 0, "returns": False}
    lines += _statements_c(definition, definition.body, printer, "    ", state)
    if state["returns"]:
        lines.append("finish:")
    for k, x in enumerate(definition.outputs):
        if x.dims:
            lines += [f"    out_{k}[{j}] = {x.symbol}[{j}];" for j in range(_count(x.dims))]
        else:
            lines.append(f"    *out_{k} = {x.symbol};")
    lines += ["    (void)m;"] + [f"    (void){x.symbol};" for x in definition.inputs + definition.protected]
    lines.append("    return 0;")
    return lines


def _statements_c(definition: FunctionDef, body: list[tuple], printer: _FunctionPrinter, indent: str,
                  state: dict) -> list[str]:
    lines = []
    for statement in body:
        kind = statement[0]
        if kind == "assign_elem":
            _, local, indices, value, origin = statement
            lines.append(f"{indent}{printer.code(local.element(*indices))} = {printer.code(value)}; "
                         f"/* {_comment(origin)} */")
        elif kind == "assign_array":
            _, local, values, origin = statement
            k = state["loops"] = state["loops"] + 1     # all values first: they may read the array
            elements = ", ".join(printer.code(v) for v in values)
            lines += [f"{indent}{{ /* {_comment(origin)} */",
                      f"{indent}    const double t{k}[{len(values)}] = {{{elements}}};"]
            lines += [f"{indent}    {local.symbol}[{j}] = t{k}[{j}];" for j in range(len(values))]
            lines.append(f"{indent}}}")
        elif kind in ("assign", "assign_tangent"):
            target = statement[1].symbol if kind == "assign" else statement[1]
            lines.append(f"{indent}{target} = {printer.code(statement[2])}; /* {_comment(statement[3])} */")
        elif kind == "multi":
            _, targets, callee, args, origin = statement
            n = len(callee.outputs)
            k = state["loops"] = state["loops"] + 1
            packed, values = [], []
            for j, a in enumerate(args):     # arrays passed as C arrays of their elements
                if isinstance(a, sympy.MatrixBase):
                    packed.append(f"{indent}    const double a{k}_{j}[{len(a)}] = "
                                  f"{{{', '.join(printer.code(e) for e in a)}}};")
                    values.append(f"a{k}_{j}")
                else:
                    values.append(printer.code(a))
            n = len(callee.flat_outputs)
            offsets = _offsets(callee.outputs)
            call = ", ".join(["m"] + values + [f"&o{k}[{j}]" for j in offsets])
            lines += [f"{indent}{{ /* {_comment(origin)} */", *packed, f"{indent}    double o{k}[{n}];",
                      f"{indent}    if ({callee.c_name}({call}) != 0) {{", f"{indent}        return 1;",
                      f"{indent}    }}"]
            for j, target in enumerate(targets):
                if target is None:
                    continue
                if _count(target.dims) != _count(callee.outputs[j].dims):
                    raise BuildError(definition.name, f"'{target.name}' and output {callee.outputs[j].name} of "
                                     f"{callee.name} differ in size", "assign an array of the output's size")
                if target.dims:
                    lines += [f"{indent}    {target.symbol}[{e}] = o{k}[{offsets[j] + e}];"
                              for e in range(_count(target.dims))]
                else:
                    lines.append(f"{indent}    {target.symbol} = o{k}[{offsets[j]}];")
            lines.append(f"{indent}}}")
        elif kind == "if":
            keyword = "if"
            for condition, inner in statement[1]:
                lines.append(f"{indent}{keyword} ({printer.code(condition)}) {{")
                lines += _statements_c(definition, inner, printer, indent + "    ", state)
                keyword = "} else if"
            if statement[2]:
                lines.append(f"{indent}}} else {{")
                lines += _statements_c(definition, statement[2], printer, indent + "    ", state)
            lines.append(f"{indent}}}")
        elif kind == "for":
            _, index, start, step, stop, inner, origin = statement
            k = state["loops"] = state["loops"] + 1
            lines += [f"{indent}{{ /* {_comment(origin)} */",
                      f"{indent}    const double start{k} = {printer.code(start)};",
                      f"{indent}    const double step{k} = {printer.code(step)};",
                      f"{indent}    const double stop{k} = {printer.code(stop)};",
                      f"{indent}    /* Modelica's range: start, start + step, ... up to stop (none if step has the "
                      "wrong sign) */",
                      f"{indent}    const double count{k} = step{k} != 0.0 ? floor((stop{k} - start{k}) / step{k} "
                      f"+ 1e-12) + 1.0 : 0.0;",
                      f"{indent}    for (double k{k} = 0.0; k{k} < count{k}; k{k} += 1.0) {{",
                      f"{indent}        {index.symbol} = start{k} + k{k} * step{k};"]
            lines += _statements_c(definition, inner, printer, indent + "        ", state)
            lines += [f"{indent}    }}", f"{indent}}}"]
        elif kind == "while":
            lines.append(f"{indent}while ({printer.code(statement[1])}) {{")
            lines += _statements_c(definition, statement[2], printer, indent + "    ", state)
            lines.append(f"{indent}}}")
        elif kind == "break":
            lines.append(f"{indent}break;")
        elif kind == "return":
            state["returns"] = True
            lines.append(f"{indent}goto finish;")
        elif kind == "assert":
            _, condition, message, origin = statement
            text = f"assertion failed: {message} (in {definition.name}, {origin})"
            lines += [f"{indent}if (!({printer.code(condition)})) {{", f"{indent}    m->failure = {_c_string(text)};",
                      f"{indent}    return 1;", f"{indent}}}"]
        elif kind == "terminate":
            _, message, origin = statement
            text = f"terminate: {message} (in {definition.name}, {origin})"
            lines.append(f"{indent}model_request_terminate(m, {_c_string(text)});")
        else:
            raise BuildError(definition.name, f"no C for statement {kind}", "this is a back-end bug; please report it")
    return lines


def _count(dims: tuple[int, ...]) -> int:
    count = 1
    for size in dims:
        count *= size
    return count


def _comment(text: str) -> str:
    return text.replace("*/", "* /").replace("\n", " ")
