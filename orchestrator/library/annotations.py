"""The graphical side of the Modelica library, read from its source: components, connections, annotations.

rumoca flattens the equations but does not give the annotations, so this module reads them from the
one-class-per-file sources itself. It understands what the library writes (and what a Modelica tool
writes back): component declarations with a ``Placement``, ``connect`` equations with a ``Line``,
``extends`` clauses and the class's ``Icon``/``Diagram`` annotations. Annotation values become plain
Python: numbers, strings, lists for arrays, :class:`Record` for calls such as ``Line(points=...)``,
dotted names (``FillPattern.Solid``) as strings.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

from orchestrator.library import frontend as modelica

_TOKEN = re.compile(r"""
    (?P<space>\s+|//[^\n]*|/\*.*?\*/)
  | (?P<string>"(?:[^"\\]|\\.)*")
  | (?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<name>[A-Za-z_][\w]*(?:\.[A-Za-z_][\w]*)*)
  | (?P<symbol>==|<=|>=|<>|:=|[-+*/^(){}\[\],;=<>:.])
""", re.VERBOSE | re.DOTALL)

PREFIXES = {"parameter", "constant", "input", "output", "discrete", "flow", "stream", "final", "replaceable",
            "inner", "outer", "redeclare", "each"}
SECTIONS = {"equation", "algorithm", "protected", "public", "initial"}
PREDEFINED = {"Real", "Integer", "Boolean", "String"}


class AnnotationError(ValueError):
    """A class's source could not be read; names the file and what was expected."""


@dataclass(frozen=True)
class Token:
    kind: str
    text: str
    position: int


def tokenize(text: str) -> list[Token]:
    """Modelica tokens without whitespace and comments; strings keep their quotes."""
    tokens, position = [], 0
    while position < len(text):
        match = _TOKEN.match(text, position)
        if not match:
            raise AnnotationError(f"unexpected character {text[position]!r} at offset {position}")
        if match.lastgroup != "space":
            tokens.append(Token(match.lastgroup, match.group(), position))
        position = match.end()
    return tokens


@dataclass
class Record:
    """A call in an annotation, ``Name(key=value, ...)``; positional arguments in ``args``."""

    name: str
    fields: dict[str, Any] = field(default_factory=dict)
    args: list[Any] = field(default_factory=list)

    def get(self, key: str, default: Any = None) -> Any:
        return self.fields.get(key, default)


class _Parser:
    """Recursive descent over a token list, for annotation values."""

    def __init__(self, tokens: list[Token], where: str):
        self.tokens, self.i, self.where = tokens, 0, where

    def peek(self, offset: int = 0) -> Token | None:
        k = self.i + offset
        return self.tokens[k] if k < len(self.tokens) else None

    def take(self, text: str | None = None) -> Token:
        token = self.peek()
        if token is None or (text is not None and token.text != text):
            raise AnnotationError(f"{self.where}: expected {text!r}, found {token.text if token else 'the end'!r}")
        self.i += 1
        return token

    def value(self) -> Any:
        token = self.peek()
        if token is None:
            raise AnnotationError(f"{self.where}: a value is missing")
        if token.text == "-":
            self.take()
            return -self.value()
        if token.text == "{":
            self.take()
            items = []
            while self.peek().text != "}":
                items.append(self.value())
                if self.peek().text == ",":
                    self.take()
            self.take("}")
            return items
        if token.kind == "number":
            self.take()
            number = float(token.text)
            return int(number) if number.is_integer() and re.fullmatch(r"\d+", token.text) else number
        if token.kind == "string":
            self.take()
            return token.text[1:-1].replace('\\"', '"')
        if token.kind == "name":
            self.take()
            if self.peek() is not None and self.peek().text == "(":
                return self.record(token.text)
            return {"true": True, "false": False}.get(token.text, token.text)
        raise AnnotationError(f"{self.where}: unexpected {token.text!r} in an annotation")

    def record(self, name: str) -> Record:
        self.take("(")
        record = Record(name)
        while self.peek().text != ")":
            if self.peek().kind == "name" and self.peek(1) is not None and self.peek(1).text == "=":
                key = self.take().text
                self.take("=")
                record.fields[key] = self.value()
            elif self.peek().kind == "name" and self.peek(1) is not None and self.peek(1).text == "(":
                key = self.take().text
                record.fields[key] = self.record(key)
            else:
                record.args.append(self.value())
            if self.peek().text == ",":
                self.take()
        self.take(")")
        return record


@dataclass
class Component:
    """A component declaration: its class, name, array size (as written) and placement annotation."""

    type_name: str
    name: str
    placement: Record | None
    is_connector_prefix: bool = False   # declared with input/output (a connector of a predefined type)
    modifiers: dict[str, str] = field(default_factory=dict)   # name -> value as written: drive(L_m=L_m)
    binding: str | None = None          # the value after '=' (a parameter's default)


@dataclass
class Connection:
    """``connect(a, b)`` with its Line annotation (None when it has none) and the file line."""

    a: str
    b: str
    line: Record | None
    source_line: int


@dataclass
class ClassSource:
    """What the graphical layers need of one class."""

    name: str
    kind: str
    file: Path
    extends: list[str]
    components: list[Component]
    connections: list[Connection]
    annotation: Record
    equations: list[str]          # equation-section statements other than connect, as source text

    @property
    def icon(self) -> list[Record]:
        layer = self.annotation.get("Icon")
        return list(layer.get("graphics", [])) if isinstance(layer, Record) else []

    @property
    def diagram(self) -> list[Record]:
        layer = self.annotation.get("Diagram")
        return list(layer.get("graphics", [])) if isinstance(layer, Record) else []


def _statements(tokens: list[Token]) -> list[list[Token]]:
    """Split at ';' outside brackets."""
    statements, current, depth = [], [], 0
    for token in tokens:
        if token.text in "({[":
            depth += 1
        elif token.text in ")}]":
            depth -= 1
        if token.text == ";" and depth == 0:
            statements.append(current)
            current = []
        else:
            current.append(token)
    if current:
        statements.append(current)
    return statements


def _annotation_of(statement: list[Token], where: str) -> Record:
    """The ``annotation(...)`` at depth 0 of a statement, or an empty Record."""
    depth = 0
    for k, token in enumerate(statement):
        if token.text in "({[":
            depth += 1
        elif token.text in ")}]":
            depth -= 1
        elif depth == 0 and token.text == "annotation":
            return _Parser(statement[k + 1:], where).record("annotation")
    return Record("annotation")


def resolve(name: str, within: str) -> str:
    """A class name as written inside ``within`` made absolute (the library writes full names)."""
    if name.startswith(modelica.PACKAGE + ".") or name in PREDEFINED:
        return name
    scope = within.split(".")
    while scope:
        candidate = ".".join(scope + [name])
        try:
            modelica.class_file(candidate)
            return candidate
        except modelica.ModelicaError:
            scope.pop()
    return name


@cache
def read_class(class_name: str) -> ClassSource:
    """Parse the file of ``class_name`` (one class per file)."""
    file = modelica.class_file(class_name)
    text = file.read_text()
    tokens = tokenize(text)
    where = str(file)
    header = re.search(r"^\s*(?:partial\s+)?(model|block|connector|package|class|record|type|function)\s+(\w+)",
                       text, re.MULTILINE)
    if not header:
        raise AnnotationError(f"{where}: no class header")
    kind = header.group(1)
    start = next(k for k, t in enumerate(tokens) if t.position >= header.end())
    end = max((k for k, t in enumerate(tokens) if t.text == "end"), default=len(tokens))
    body = tokens[start:end]
    parent = class_name.rpartition(".")[0]
    if body and body[0].text == "=":          # short class definition: connector RealInput = input Real ...
        return ClassSource(class_name, kind, file, [], [], [], _annotation_of(body, where), [])
    if body and body[0].kind == "string":
        body = body[1:]
    extends, components, connections, equations, annotation = [], [], [], [], Record("annotation")
    section = "public"
    for statement in _statements(body):
        while statement and statement[0].text in SECTIONS:
            word = statement.pop(0).text
            section = "equation" if word in ("equation", "algorithm") else (
                section if word == "initial" else word)
        if not statement:
            continue
        first = statement[0].text
        if first == "annotation":
            annotation = _annotation_of(statement, where)
        elif first == "extends":
            extends.append(resolve(statement[1].text, parent))
        elif section == "equation" and first == "connect":
            a, b = _connect_arguments(statement, where)
            line = _annotation_of(statement, where).get("Line")
            connections.append(Connection(a, b, line, text.count("\n", 0, statement[0].position) + 1))
        elif section == "equation":
            equations.append(text[statement[0].position:statement[-1].position + len(statement[-1].text)])
        else:
            component = _component(statement, parent, where)
            if component is not None:
                components.append(component)
    return ClassSource(class_name, kind, file, extends, components, connections, annotation, equations)


def _connect_arguments(statement: list[Token], where: str) -> tuple[str, str]:
    """The two component references of connect(a, b), subscripts kept (``ports[2]``)."""
    depth, parts, current = 0, [], ""
    for token in statement[1:]:
        if token.text == "(":
            depth += 1
            if depth == 1:
                continue
        elif token.text == ")":
            depth -= 1
            if depth == 0:
                parts.append(current)
                break
        if depth == 1 and token.text == ",":
            parts.append(current)
            current = ""
        elif depth >= 1:
            current += token.text
    if len(parts) != 2:
        raise AnnotationError(f"{where}: cannot read connect arguments")
    return parts[0], parts[1]


def _component(statement: list[Token], parent: str, where: str) -> Component | None:
    tokens = list(statement)
    io = False
    while tokens and tokens[0].text in PREFIXES:
        io |= tokens[0].text in ("input", "output")
        tokens.pop(0)
    if len(tokens) < 2 or tokens[0].kind != "name":
        return None
    type_name = tokens[0].text
    k = 1
    if tokens[k].text == "[":                 # Real[n, n] A
        while tokens[k].text != "]":
            k += 1
        k += 1
    if k >= len(tokens) or tokens[k].kind != "name":
        return None
    name = tokens[k].text
    placement = _annotation_of(tokens, where).get("Placement")
    modifiers, binding = _modification(tokens[k + 1:])
    return Component(resolve(type_name, parent), name, placement, io, modifiers, binding)


def _modification(tokens: list[Token]) -> tuple[dict[str, str], str | None]:
    """The top-level ``name=value`` modifiers of ``(...)`` after a component name, and its binding."""
    modifiers: dict[str, str] = {}
    k = 0
    if tokens and tokens[0].text == "[":
        while tokens[k].text != "]":
            k += 1
        k += 1
    if k < len(tokens) and tokens[k].text == "(":
        depth, key, value, k = 0, None, [], k + 1
        while k < len(tokens):
            token = tokens[k]
            if token.text in "({[":
                depth += 1
            elif token.text in ")}]":
                if depth == 0:
                    break
                depth -= 1
            if depth == 0 and token.text == "," :
                if key:
                    modifiers[key] = "".join(value)
                key, value = None, []
            elif depth == 0 and key is None and token.kind == "name" and tokens[k + 1].text == "=":
                key = token.text
                k += 1
            elif key is not None:
                value.append(token.text)
            k += 1
        if key:
            modifiers[key] = "".join(value)
        k += 1
    binding = None
    if k < len(tokens) and tokens[k].text == "=":
        end = k + 1
        while end < len(tokens) and tokens[end].kind != "string" and tokens[end].text != "annotation":
            end += 1
        binding = "".join(t.text for t in tokens[k + 1:end])
    return modifiers, binding


def class_chain(class_name: str) -> list[ClassSource]:
    """The class and its base classes, bases first (the order their graphics are drawn)."""
    source = read_class(class_name)
    chain: list[ClassSource] = []
    for base in source.extends:
        chain += class_chain(base)
    return chain + [source]


def connectors(class_name: str) -> dict[str, Record]:
    """Name -> Placement of every connector of the class (inherited ones included)."""
    found = {}
    for source in class_chain(class_name):
        for component in source.components:
            if is_connector(component):
                found[component.name] = component.placement
    return found


def is_connector(component: Component) -> bool:
    """A component whose class is a connector (or an input/output of a predefined type)."""
    if component.type_name in PREDEFINED:
        return component.is_connector_prefix
    try:
        return read_class(component.type_name).kind == "connector"
    except (modelica.ModelicaError, AnnotationError):
        return False


def placed_components(class_name: str) -> list[Component]:
    """The components of a class (inherited ones included) that are not connectors."""
    return [c for source in class_chain(class_name) for c in source.components
            if not is_connector(c) and c.type_name not in PREDEFINED and not c.type_name.startswith(
                f"{modelica.PACKAGE}.Units.")]
