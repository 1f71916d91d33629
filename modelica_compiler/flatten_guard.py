"""Refuse the modifications, redeclarations and lookups that the front end (rumoca 0.10.2) flattens wrongly.

Each pattern below was found by the ModelicaCompliance suite: rumoca builds the model, and the
model's own asserts show the flat values are wrong. A wrong model that validates is the worst
outcome, so the build stops, before rumoca runs, with the class, file:line, the construct and
the section of the specification. The patterns are recognized on the text of the classes the
build uses (closure.py); they over-approximate, so some correct models are refused too:

- a modification on a constraining clause, ``constrainedby A(x = 2)`` (MLS 7.3.2): rumoca drops it;
- a component redeclaration with a modification or binding, ``redeclare Real x = 4`` (MLS 7.3):
  rumoca keeps the original binding;
- a short class definition whose modifier reads a name the base class also declares,
  ``model B = A(y = x)`` with an ``x`` in A (MLS 4.5.1: the modifier is looked up where B is
  defined): rumoca looks it up in A;
- a global name ``.P.C`` whose first part a local lookup finds elsewhere (MLS 5.3.3): rumoca looks
  it up locally;
- a modification of a class in an extends clause, ``extends A(B(x = 4))`` (MLS 7.2): rumoca drops it;
- an inner component whose class has outer elements (nested inner/outer, MLS 5.4): rumoca resolves
  the nested outer elements to the wrong inner;
- a short package definition with a modification, ``package M2 = M1(y = 200)`` (MLS 4.5.1): rumoca
  drops it where the package is used through a redeclaration.
"""
from __future__ import annotations

from modelica_compiler import mparse
from modelica_compiler.errors import BuildError
from modelica_compiler.shield import ClassText, Library

FRONT_END = "rumoca 0.10.2, the front end, flattens this wrongly (the model would build with wrong values)"
REMEDY = "write the values where the components are declared, or build with COMPILER=omc"
_COMPONENT_PREFIXES = {"replaceable", "final", "parameter", "constant", "discrete", "input", "output", "flow",
                       "stream", "inner", "outer"}
_CLASS_KINDS = {"package", "model", "block", "class", "connector", "record", "type", "function", "operator"}


def check(library: Library, used: list[ClassText]) -> None:
    """Raise BuildError at the first construct of ``used`` that rumoca 0.10.2 flattens wrongly."""
    for cls in used:
        tokens = mparse.tokenize(cls.text, cls.start, cls.end)
        for i, token in enumerate(tokens):
            problem = _problem(library, cls, tokens, i)
            if problem is not None:
                refused = BuildError(f"{cls.name}, {mparse.where(cls.path, cls.text, token.pos)}",
                                     f"{problem}: {FRONT_END}", REMEDY)
                refused.front_end = True
                raise refused


def _problem(library: Library, cls: ClassText, tokens: list[mparse.Token], i: int) -> str | None:
    token = tokens[i]
    following = tokens[i + 1] if i + 1 < len(tokens) else token
    if token.text == "constrainedby":
        j = _after_name(tokens, i + 1)
        if tokens[j].text == "(":
            return "a modification on a constraining clause (MLS 7.3.2)"
    if token.text == "redeclare":
        j = i + 1
        while tokens[j].text in _COMPONENT_PREFIXES:
            j += 1
        if tokens[j].text not in _CLASS_KINDS and tokens[j].kind == "ident":
            j = _after_name(tokens, j)
            j = _after_subscripts(tokens, j)
            if tokens[j].kind == "ident":
                j = _after_subscripts(tokens, j + 1)
                if tokens[j].text in ("=", "("):
                    return "a component redeclaration with a modification or binding (MLS 7.3)"
    if token.text in _CLASS_KINDS and following.kind == "ident" and i + 2 < len(tokens) \
            and tokens[i + 2].text == "=" and (i == 0 or tokens[i - 1].text != "end"):
        return _short_class_problem(library, cls, tokens, i + 3)
    if token.text == "." and following.kind == "ident" and (i == 0 or tokens[i - 1].kind not in ("ident",)
                                                            and tokens[i - 1].text not in ("]", ")")):
        local = library.lookup(following.text, cls.name)
        top = library.load(following.text)
        if local is not None and top is not None and local.name != top.name:
            return (f"the global name '.{following.text}...' (MLS 5.3.3), which a local lookup finds as "
                    f"{local.name}")
    if token.text == "extends" and following.kind == "ident":
        return _extends_problem(library, cls, tokens, i + 1)
    if token.text == "inner" and following.kind == "ident":
        j = i + 1
        while tokens[j].text in _COMPONENT_PREFIXES:
            j += 1
        name, _ = _dotted(tokens, j)
        inner_class = _resolve(library, name, cls.name)
        if inner_class is not None and any(t.text == "outer" for t in
                                           mparse.tokenize(inner_class.text, inner_class.start, inner_class.end)):
            return (f"an inner component of class {inner_class.name}, which has outer elements itself "
                    "(nested inner/outer, MLS 5.4)")
    return None


def _short_class_problem(library: Library, cls: ClassText, tokens: list[mparse.Token], j: int) -> str | None:
    """model B = A(y = x): a name in the modifier's values that A declares too."""
    base_name, end = _dotted(tokens, j)
    if tokens[end].text != "(" or base_name in ("Real", "Integer", "Boolean", "String"):
        return None
    if tokens[j - 3].text == "package":
        return "a short package definition with a modification, package P = Q(c = ...) (MLS 4.5.1)"
    base = library.lookup(base_name.split(".")[0], cls.name)
    if base is None:
        return None
    for part in base_name.split(".")[1:]:
        base = library.load(f"{base.name}.{part}") or base
    declared = {t.text for t in mparse.tokenize(base.text, base.start, base.end) if t.kind == "ident"}
    for k, _ in _inside_parentheses(tokens, end):
        if tokens[k].text == "=" and tokens[k + 1].kind == "ident":
            value = tokens[k + 1].text
            if value in declared and value != base_name.split(".")[-1]:
                return (f"a short class definition whose modifier reads '{value}', which {base.name} also "
                        "declares (MLS 4.5.1: it is looked up where the short class is defined)")
    return None


def _extends_problem(library: Library, cls: ClassText, tokens: list[mparse.Token], j: int) -> str | None:
    """extends A(B(x = 4)) with B a class of A."""
    base_name, end = _dotted(tokens, j)
    if tokens[end].text != "(":
        return None
    base = _resolve(library, base_name, cls.name)
    if base is None:
        return None
    for k, depth in _inside_parentheses(tokens, end):
        if depth == 1 and tokens[k].kind == "ident" and tokens[k - 1].text in ("(", ",") \
                and tokens[k + 1].text == "(" and library.load(f"{base.name}.{tokens[k].text}") is not None:
            return f"a modification of the class {tokens[k].text} in an extends clause (MLS 7.2)"
    return None


def _resolve(library: Library, name: str, scope: str) -> ClassText | None:
    """The class a dotted name denotes, looked up from ``scope``; None where any part is not found."""
    found = library.lookup(name.split(".")[0], scope)
    for part in name.split(".")[1:]:
        found = library.load(f"{found.name}.{part}") if found is not None else None
    return found


def _inside_parentheses(tokens: list[mparse.Token], start: int):
    """(index, depth) of the tokens from the '(' at ``start`` up to, not including, its matching ')';
    the '(' at ``start`` itself has depth 1. Nothing when ``start`` is not a '('."""
    depth = 0
    for k in range(start, len(tokens)):
        depth += tokens[k].text == "("
        depth -= tokens[k].text == ")"
        if depth == 0:
            return
        yield k, depth


def _dotted(tokens: list[mparse.Token], j: int) -> tuple[str, int]:
    parts = [tokens[j].text]
    j += 1
    while tokens[j].text == "." and tokens[j + 1].kind == "ident":
        parts.append(tokens[j + 1].text)
        j += 2
    return ".".join(parts), j


def _after_name(tokens: list[mparse.Token], j: int) -> int:
    if tokens[j].text == ".":
        j += 1
    return _dotted(tokens, j)[1] if tokens[j].kind == "ident" else j


def _after_subscripts(tokens: list[mparse.Token], j: int) -> int:
    if tokens[j].text != "[":
        return j
    depth = 0
    while j < len(tokens):
        depth += tokens[j].text == "["
        depth -= tokens[j].text == "]"
        j += 1
        if depth == 0:
            break
    return j
