"""The classes one build uses: the class asked for and, transitively, every class its text names.

Building one class must read and check only what it uses (its own file, the classes it extends,
instantiates or calls, the functions and constants they reach), so that a construct anywhere else in
the library never stops it. The library is indexed lazily by Modelica's storage convention (MLS 13.4:
a package is a directory with ``package.mo`` or a file ``Name.mo``, nested classes live in their
parent's file), and each name is resolved by Modelica's lookup from the innermost enclosing class
outwards (MLS 5.3). The resolution over-approximates on purpose: a name that is not a class (a
component, a built-in) is skipped, a component path such as ``Icons.TestCase`` resolves to the
deepest class it reaches, and every enclosing package of a used class is used too.
"""
from __future__ import annotations

from pathlib import Path

from modelica_compiler import mparse
from modelica_compiler.shield import ClassText, Library


def used_classes(library: Library, class_name: str) -> list[ClassText]:
    """The classes ``class_name`` uses (itself and its enclosing packages included), in the order found.

    Raises BuildError when a file that must be read does not tokenize.
    """
    used: dict[str, ClassText] = {}
    queue = [class_name]
    while queue:
        name = queue.pop()
        if name in used:
            continue
        cls = library.load(name)
        if cls is None:
            continue
        used[name] = cls
        parent = name.rpartition(".")[0]
        if parent:
            queue.append(parent)
        queue += _names_used(library, cls)
    return list(used.values())


def _names_used(library: Library, cls: ClassText) -> list[str]:
    """The classes the text of ``cls`` names, outside its nested classes, resolved from their scope."""
    nested = sorted((c for c in library.classes_in(cls.path) if cls.start < c.start and c.end <= cls.end),
                    key=lambda c: c.start)
    tokens = mparse.tokenize(cls.text, cls.start, cls.end)
    found = []
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if token.kind != "ident":
            i += 1
            continue
        global_lookup = False
        if i > 0 and tokens[i - 1].text == ".":
            before = tokens[i - 2] if i > 1 else None
            if before is not None and (before.kind == "ident" or before.text in ("]", ")")):
                i += 1          # a member of a component (x[1].y, f(u).y): not a class name
                continue
            global_lookup = True   # .A.B: looked up from the top (MLS 5.3.3)
        parts = [token.text]
        j = i + 1
        while j + 1 < len(tokens) and tokens[j].text == "." and tokens[j + 1].kind == "ident":
            parts.append(tokens[j + 1].text)
            j += 2
        if not any(c.start <= token.pos < c.end for c in nested):
            # a nested class's own references are read only if that class is used
            resolved = _resolve(library, parts, "" if global_lookup else cls.name)
            if resolved is not None:
                found.append(resolved)
        i = j
    return found


def _resolve(library: Library, parts: list[str], scope: str) -> str | None:
    """The deepest class that ``parts`` (a dotted name) reaches from ``scope``, or None."""
    found = library.lookup(parts[0], scope)
    if found is None:
        return None
    name = found.name
    for part in parts[1:]:
        if library.load(f"{name}.{part}") is None:
            break
        name = f"{name}.{part}"
    return name
