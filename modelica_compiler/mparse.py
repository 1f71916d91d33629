"""A parser for the parts of Modelica that rumoca's DAE stage does not pass through: function
declarations and the statements of algorithm sections (function bodies and models' algorithm
sections).

rumoca 0.10.2 flattens models with functions and algorithms, but its DAE stage (which
``Session.load`` always runs) refuses function bodies with ``while`` loops on Reals, ``break``,
nested ``return``, and model algorithms that assign a variable twice. The back end therefore
hands rumoca a copy of the library in which those bodies are shielded (shield.py) and parses the
original text here. The abstract syntax is plain tuples:

expressions: ('num', value, is_integer), ('str', text), ('bool', value), ('name', dotted, subscripts),
('call', dotted, positional, named), ('bin', op, lhs, rhs), ('un', op, operand),
('if', [(condition, value), ...], otherwise), ('range', start, step or None, stop), ('array', elements),
('end',); every node is followed by its offset in the text (the last tuple entry).
statements: ('assign', target, value, pos), ('multi', [targets or None], call, pos), ('call', call, pos),
('if', [(condition, body), ...], else_body, pos), ('for', index, range, body, pos), ('while', condition, body, pos),
('break', pos), ('return', pos).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from modelica_compiler.errors import BuildError

_TOKEN = re.compile(r"""
    (?P<space>\s+|\ufeff|//[^\n]*|/\*.*?\*/)
  | (?P<number>(?:\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?))
  | (?P<string>"(?:[^"\\]|\\.)*")
  | (?P<ident>[A-Za-z_]\w*|'(?:[^'\\]|\\.)+')
  | (?P<op>:=|==|<>|<=|>=|\.\+|\.-|\.\*|\./|\.\^|[-+*/^<>=(),;:\[\]{}.])
""", re.X | re.S)

KEYWORDS = {"algorithm", "and", "annotation", "break", "else", "elseif", "elsewhen", "end", "equation",
            "external", "false", "for", "function", "if", "in", "input", "loop", "not", "or", "output",
            "protected", "public", "return", "then", "true", "when", "while", "parameter", "constant",
            "final", "initial", "pure", "impure"}


@dataclass
class Token:
    kind: str        # 'number', 'string', 'ident', 'keyword', 'op', 'eof'
    text: str
    pos: int         # offset in the source text


def tokenize(text: str, start: int = 0, end: int | None = None) -> list[Token]:
    """Tokens of text[start:end] (offsets into text)."""
    end = len(text) if end is None else end
    tokens, pos = [], start
    while pos < end:
        match = _TOKEN.match(text, pos)
        if not match or match.end() > end:
            raise SyntaxError(pos, f"unexpected character {text[pos]!r}")
        kind = match.lastgroup
        if kind != "space":
            value = match.group()
            if kind == "ident" and value in KEYWORDS:
                kind = "keyword"
            tokens.append(Token(kind, value, pos))
        pos = match.end()
    tokens.append(Token("eof", "", end))
    return tokens


class SyntaxError(Exception):  # noqa: A001 (a parse error at an offset; turned into BuildError by callers)
    def __init__(self, pos: int, message: str) -> None:
        super().__init__(message)
        self.pos = pos
        self.message = message


@dataclass
class Declaration:
    """One component of a function: input, output or protected."""

    name: str
    role: str                  # 'input', 'output' or 'protected'
    type_name: str             # as written (Real, Integer, Boolean, or a type alias)
    dims: list                 # expressions or ':' per dimension
    default: tuple | None      # binding expression
    pos: int


@dataclass
class FunctionText:
    """A parsed function declaration."""

    name: str
    declarations: list[Declaration]
    body: list[tuple]                     # statements of the algorithm section(s)
    derivative: tuple | None = None       # ('derivative', function name, {option: [names] or value}), from annotation
    external: dict | None = None          # {'language':..., 'call': (outputs, name, args) or None, 'annotation': text}
    pos: int = 0
    has_algorithm: bool = False
    extends: list[str] = field(default_factory=list)


class Parser:
    """Recursive descent over a token list."""

    def __init__(self, text: str, start: int = 0, end: int | None = None) -> None:
        self.text = text
        self.tokens = tokenize(text, start, end)
        self.i = 0

    # -- helpers --
    @property
    def tok(self) -> Token:
        return self.tokens[self.i]

    def peek(self, k: int = 1) -> Token:
        return self.tokens[min(self.i + k, len(self.tokens) - 1)]

    def at(self, *texts: str) -> bool:
        return self.tok.kind in ("op", "keyword") and self.tok.text in texts

    def take(self, *texts: str) -> Token:
        if not self.at(*texts):
            raise SyntaxError(self.tok.pos, f"expected {' or '.join(texts)}, found {self.tok.text or 'the end'!r}")
        token = self.tok
        self.i += 1
        return token

    def accept(self, *texts: str) -> bool:
        if self.at(*texts):
            self.i += 1
            return True
        return False

    def ident(self) -> str:
        if self.tok.kind != "ident":
            raise SyntaxError(self.tok.pos, f"expected a name, found {self.tok.text or 'the end'!r}")
        self.i += 1
        return self.tokens[self.i - 1].text

    def dotted(self) -> str:
        parts = [self.ident()]
        while self.at(".") and self.peek().kind == "ident":
            self.i += 1
            parts.append(self.ident())
        return ".".join(parts)

    def skip_parenthesized(self) -> tuple[int, int]:
        """Skip a balanced ( ... ); returns its text span."""
        start = self.take("(").pos
        depth = 1
        while depth:
            if self.tok.kind == "eof":
                raise SyntaxError(start, "unbalanced parenthesis")
            if self.at("("):
                depth += 1
            elif self.at(")"):
                depth -= 1
            self.i += 1
        return start, self.tokens[self.i - 1].pos + 1

    # -- expressions --
    def expression(self) -> tuple:
        pos = self.tok.pos
        if self.accept("if"):
            branches = [(self.expression(), self._then_expression())]
            while self.accept("elseif"):
                branches.append((self.expression(), self._then_expression()))
            self.take("else")
            return ("if", branches, self.expression(), pos)
        first = self.logical()
        if self.accept(":"):
            second = self.logical()
            if self.accept(":"):
                return ("range", first, second, self.logical(), pos)
            return ("range", first, None, second, pos)
        return first

    def _then_expression(self) -> tuple:
        self.take("then")
        return self.expression()

    def logical(self) -> tuple:
        node = self.logical_term()
        while self.at("or"):
            pos = self.take("or").pos
            node = ("bin", "or", node, self.logical_term(), pos)
        return node

    def logical_term(self) -> tuple:
        node = self.logical_factor()
        while self.at("and"):
            pos = self.take("and").pos
            node = ("bin", "and", node, self.logical_factor(), pos)
        return node

    def logical_factor(self) -> tuple:
        if self.at("not"):
            pos = self.take("not").pos
            return ("un", "not", self.relation(), pos)
        return self.relation()

    def relation(self) -> tuple:
        node = self.arithmetic()
        if self.at("<", "<=", ">", ">=", "==", "<>"):
            token = self.take("<", "<=", ">", ">=", "==", "<>")
            node = ("bin", token.text, node, self.arithmetic(), token.pos)
        return node

    def arithmetic(self) -> tuple:
        if self.at("+", "-", ".+", ".-"):
            token = self.take("+", "-", ".+", ".-")
            node = ("un", token.text.lstrip("."), self.term(), token.pos)
        else:
            node = self.term()
        while self.at("+", "-", ".+", ".-"):
            token = self.take("+", "-", ".+", ".-")
            node = ("bin", token.text, node, self.term(), token.pos)
        return node

    def term(self) -> tuple:
        node = self.factor()
        while self.at("*", "/", ".*", "./"):
            token = self.take("*", "/", ".*", "./")
            node = ("bin", token.text, node, self.factor(), token.pos)
        return node

    def factor(self) -> tuple:
        node = self.primary()
        if self.at("^", ".^"):
            token = self.take("^", ".^")
            node = ("bin", token.text, node, self.primary(), token.pos)
        return node

    def primary(self) -> tuple:
        token = self.tok
        if token.kind == "number":
            self.i += 1
            is_integer = re.fullmatch(r"\d+", token.text) is not None
            return ("num", int(token.text) if is_integer else float(token.text), is_integer, token.pos)
        if token.kind == "string":
            self.i += 1
            text = token.text[1:-1]
            while self.tok.kind == "string":       # adjacent literals are not Modelica, but "a" + "b" is
                text += self.tok.text[1:-1]
                self.i += 1
            return ("str", text.encode().decode("unicode_escape"), token.pos)
        if self.accept("true", "false"):
            return ("bool", token.text == "true", token.pos)
        if self.accept("end"):
            return ("end", token.pos)
        if self.at("("):
            self.take("(")
            elements = [self.expression() if not self.at(",", ")") else None]
            while self.accept(","):
                elements.append(self.expression() if not self.at(",", ")") else None)
            self.take(")")
            return elements[0] if len(elements) == 1 else ("tuple", elements, token.pos)
        if self.at("{"):
            self.take("{")
            elements = [] if self.at("}") else [self.expression()]
            while self.accept(","):
                elements.append(self.expression())
            if self.at("for"):
                raise SyntaxError(self.tok.pos, "array comprehensions are not supported in functions")
            self.take("}")
            return ("array", elements, token.pos)
        if self.at("["):
            raise SyntaxError(token.pos, "matrix constructors [...] are not supported in function bodies")
        if token.kind == "ident" or self.at("der", "initial"):
            name = self.dotted() if token.kind == "ident" else self.take("der", "initial").text
            if self.at("("):
                positional, named = self.arguments()
                return ("call", name, positional, named, token.pos)
            subscripts = self.subscripts() if self.at("[") else []
            return ("name", name, subscripts, token.pos)
        raise SyntaxError(token.pos, f"unexpected {token.text or 'end of text'!r} in an expression")

    def subscripts(self) -> list:
        self.take("[")
        items = [self._subscript()]
        while self.accept(","):
            items.append(self._subscript())
        self.take("]")
        return items

    def _subscript(self) -> tuple:
        if self.at(":"):
            pos = self.take(":").pos
            return ("colon", pos)
        return self.expression()

    def arguments(self) -> tuple[list, dict]:
        self.take("(")
        positional, named = [], {}
        while not self.at(")"):
            if self.tok.kind == "ident" and self.peek().text == "=" and self.peek().kind == "op":
                name = self.ident()
                self.take("=")
                named[name] = self.expression()
            else:
                if named:
                    raise SyntaxError(self.tok.pos, "a positional argument after a named one")
                positional.append(self.expression())
            if not self.accept(","):
                break
        self.take(")")
        return positional, named

    # -- statements --
    def statements(self, *until: str) -> list[tuple]:
        body = []
        while not self.at(*until) and self.tok.kind != "eof":
            body.append(self.statement())
        return body

    def statement(self) -> tuple:
        token = self.tok
        pos = token.pos
        if self.accept("break"):
            node = ("break", pos)
        elif self.accept("return"):
            node = ("return", pos)
        elif self.accept("if"):
            branches = [(self.expression(), self._then_body())]
            otherwise = []
            while True:
                if self.accept("elseif"):
                    branches.append((self.expression(), self._then_body()))
                elif self.accept("else"):
                    otherwise = self.statements("end")
                else:
                    break
            self.take("end")
            self.take("if")
            node = ("if", branches, otherwise, pos)
        elif self.accept("for"):
            index = self.ident()
            if self.at(","):
                raise SyntaxError(self.tok.pos, "for-loops over several indices are not supported; nest them")
            self.take("in")
            iteration = self.expression()
            self.take("loop")
            body = self.statements("end")
            self.take("end")
            self.take("for")
            node = ("for", index, iteration, body, pos)
        elif self.accept("while"):
            condition = self.expression()
            self.take("loop")
            body = self.statements("end")
            self.take("end")
            self.take("while")
            node = ("while", condition, body, pos)
        elif self.at("when"):
            raise SyntaxError(pos, "when-statements are not supported in algorithms by the embedded back end")
        elif self.at("("):
            targets = self.primary()
            if targets[0] != "tuple":
                targets = ("tuple", [targets], pos)
            self.take(":=")
            call = self.primary()
            if call[0] != "call":
                raise SyntaxError(call[-1], "a list of outputs (a, b) := ... takes a function call")
            node = ("multi", targets[1], call, pos)
        else:
            target = self.primary()
            if target[0] == "call":
                node = ("call", target, pos)
            elif target[0] == "name":
                self.take(":=")
                node = ("assign", target, self.expression(), pos)
            else:
                raise SyntaxError(pos, "expected a statement")
        self._comment()
        self.take(";")
        return node

    def _then_body(self) -> list[tuple]:
        self.take("then")
        return self.statements("elseif", "else", "end")

    def _comment(self) -> None:
        while self.tok.kind == "string":
            self.i += 1
        if self.at("annotation"):
            self.i += 1
            self.skip_parenthesized()


_CLASS_HEAD = re.compile(r"(?<![\w.])(?:(?:encapsulated|partial|pure|impure|final|replaceable|redeclare|operator)\s+)*"
                         r"(package|model|block|class|connector|record|type|function)\s+(\w+)\b")


def parse_function(text: str, start: int, end: int) -> FunctionText:
    """Parse the function declared in text[start:end] (from its keywords to 'end Name;')."""
    parser = Parser(text, start, end)
    while parser.at("encapsulated", "partial", "pure", "impure", "final", "replaceable", "redeclare"):
        parser.i += 1
    parser.take("function")
    function = FunctionText(name=parser.ident(), declarations=[], body=[], pos=start)
    while parser.tok.kind == "string":
        parser.i += 1
    role = "public"
    while not (parser.at("end") and parser.peek().text == function.name):
        token = parser.tok
        if token.kind == "eof":
            raise SyntaxError(start, f"no 'end {function.name};'")
        if parser.accept("protected"):
            role = "protected"
        elif parser.accept("public"):
            role = "public"
        elif parser.accept("algorithm"):
            function.has_algorithm = True
            function.body += parser.statements("end", "annotation", "external", "algorithm", "protected",
                                               "public")
        elif parser.at("annotation"):
            parser.i += 1
            span = parser.skip_parenthesized()
            parser.accept(";")
            function.derivative = function.derivative or _derivative_annotation(text[span[0]:span[1]], span[0])
            if function.external is not None:
                function.external["annotation"] += text[span[0]:span[1]]
        elif parser.accept("external"):
            function.external = _external_clause(parser, text)
        elif parser.accept("extends"):
            function.extends.append(parser.dotted())
            if parser.at("("):
                parser.skip_parenthesized()
            parser._comment()
            parser.take(";")
        elif parser.at("function", "record", "type", "model", "block", "package", "class", "connector",
                       "encapsulated", "partial"):
            raise SyntaxError(token.pos, "class definitions inside a function are not supported")
        elif parser.at("equation", "initial"):
            raise SyntaxError(token.pos, "a function cannot have equations")
        else:
            function.declarations += _declarations(parser, role)
    return function


def _declarations(parser: Parser, role: str) -> list[Declaration]:
    """One component clause: [prefixes] Type[dims] name[dims] [modification] [= default] "..." {, ...};"""
    prefixes = []
    while parser.at("input", "output", "parameter", "constant", "final", "discrete", "flow", "stream",
                    "replaceable", "redeclare", "inner", "outer"):
        prefixes.append(parser.take(parser.tok.text).text)
    pos = parser.tok.pos
    type_name = parser.dotted()
    type_dims = parser.subscripts() if parser.at("[") else []
    role = "input" if "input" in prefixes else "output" if "output" in prefixes else \
        ("protected" if role == "protected" or not prefixes or prefixes == ["constant"] or prefixes == ["parameter"]
         else role)
    if role == "public":
        raise SyntaxError(pos, "a public component of a function must be an input or an output")
    declarations = []
    while True:
        name_pos = parser.tok.pos
        name = parser.ident()
        dims = type_dims + (parser.subscripts() if parser.at("[") else [])
        if parser.at("("):
            parser.skip_parenthesized()
        default = None
        if parser.accept("=") or parser.accept(":="):
            default = parser.expression()
        while parser.tok.kind == "string":
            parser.i += 1
        if parser.at("annotation"):
            parser.i += 1
            parser.skip_parenthesized()
        declarations.append(Declaration(name, role, type_name, dims, default, name_pos or pos))
        if not parser.accept(","):
            break
    parser.take(";")
    return declarations


def _derivative_annotation(annotation: str, offset: int) -> tuple | None:
    """('derivative', name, options) from annotation(... derivative(order=1, noDerivative=x)=df ...)."""
    match = re.search(r"\bderivative\s*(\(([^)]*)\))?\s*=\s*([\w.]+)", annotation)
    if not match:
        return None
    options: dict[str, list[str] | int] = {}
    for key, value in re.findall(r"(\w+)\s*=\s*([\w.]+)", match.group(2) or ""):
        if key == "order":
            options["order"] = int(value)
        else:
            options.setdefault(key, []).append(value)
    return ("derivative", match.group(3), options, offset + match.start())


def _external_clause(parser: Parser, text: str) -> dict:
    """external "C" [output =] name(args) [annotation(...)];"""
    language = "C"
    if parser.tok.kind == "string":
        language = parser.tok.text[1:-1]
        parser.i += 1
    call = None
    if parser.tok.kind == "ident":
        output = None
        name = parser.dotted()
        if parser.accept("="):
            output, name = name, parser.dotted()
        args, _ = parser.arguments()
        call = (output, name, args)
    annotation = ""
    if parser.at("annotation"):
        parser.i += 1
        span = parser.skip_parenthesized()
        annotation = text[span[0]:span[1]]
    parser.take(";")
    return {"language": language, "call": call, "annotation": annotation}


def parse_statements(text: str, start: int, end: int) -> list[tuple]:
    """The statements of text[start:end] (an algorithm section's body)."""
    parser = Parser(text, start, end)
    body = parser.statements()
    if parser.tok.kind != "eof":
        raise SyntaxError(parser.tok.pos, f"unexpected {parser.tok.text!r}")
    return body


def line_of(text: str, pos: int) -> int:
    """1-based line number of offset pos."""
    return text.count("\n", 0, pos) + 1


def where(path: str, text: str, pos: int) -> str:
    """'path:line: source line' for messages."""
    line = line_of(text, pos)
    return f"{path}:{line}: {text.splitlines()[line - 1].strip() if text else ''}"


def syntax_error(where_class: str, path: str, text: str, error: SyntaxError) -> BuildError:
    """A BuildError for a parse error of a function or an algorithm."""
    return BuildError(f"{where_class}, {where(path, text, error.pos)}", error.message,
                      "rewrite the statement with :=, if, for, while, break, return and function calls, "
                      "or build with COMPILER=omc")
