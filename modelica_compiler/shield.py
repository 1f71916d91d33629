"""Hand rumoca a copy of the library in which function bodies and models' algorithm sections are
shielded, and keep their original text for functions.py and algorithms.py.

rumoca's DAE stage, which ``Session.load`` always runs, refuses many valid bodies (``while`` on
Reals, ``break``, nested ``return``, a variable assigned twice in a model's algorithm). In the
copy every function keeps its declarations (rumoca still checks calls, fills in default
arguments and flattens the equations that call it) but its body becomes
``external "C" bbw_shielded_<k>()``; every algorithm section of a model becomes a local external
function ``bbw_algorithm_<k>`` with the section's assigned variables as outputs and the equation
``(v1, v2, ...) = bbw_algorithm_<k>()``. Line numbers are kept, so rumoca's positions stay right.
Only the files of the classes the build uses are copied (closure.py).
"""
from __future__ import annotations

import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from modelica_compiler import mparse
from modelica_compiler.errors import BuildError

_CLASS_KINDS = {"package", "model", "block", "class", "connector", "record", "type", "function", "operator"}
_PREFIXES = {"encapsulated", "partial", "pure", "impure", "final", "replaceable", "redeclare", "expandable",
             "operator", "inner", "outer"}


@dataclass
class ClassText:
    """A class of the library: qualified name, kind, file, text and extent in it."""

    name: str
    kind: str
    path: str          # as shown in messages (relative to the directory above the library root)
    text: str
    start: int         # offset of its first prefix or keyword
    end: int           # offset after 'end Name;' (short classes: after ';')
    short_base: str | None = None   # type X = Real(...): 'Real'


@dataclass
class AlgorithmText:
    """An algorithm section of a model class, with the variables it assigns (in order)."""

    class_name: str
    path: str
    text: str
    start: int
    end: int
    statements: list[tuple]
    targets: list[str]


@dataclass
class Library:
    """The library's classes by qualified name, and what the shielding replaced."""

    root: Path | None = None      # the library root (the directory holding the top-level packages)
    classes: dict[str, ClassText] = field(default_factory=dict)
    shielded: dict[str, str] = field(default_factory=dict)           # bbw_shielded_<k> -> function name
    algorithms: dict[str, AlgorithmText] = field(default_factory=dict)  # bbw_algorithm_<k> -> section
    scanned: set[Path] = field(default_factory=set)                   # files read so far
    files: dict[str, Path | None] = field(default_factory=dict)       # qualified name -> its file
    used_files: list[Path] = field(default_factory=list)              # the files the build reads

    def load(self, qualified: str) -> ClassText | None:
        """The class of that qualified name, reading the file that stores it if not read yet."""
        if qualified not in self.classes and self.root is not None:
            if qualified not in self.files:
                self.files[qualified] = stored_in(self.root, qualified)
            path = self.files[qualified]
            if path is not None and path not in self.scanned:
                self.scanned.add(path)
                scan_classes(path.read_text(), str(path.relative_to(self.root.parent)), self)
        return self.classes.get(qualified)

    def classes_in(self, path: str) -> list[ClassText]:
        """The classes read from one file (as shown in messages)."""
        return [c for c in self.classes.values() if c.path == path]

    def lookup(self, name: str, scope: str) -> ClassText | None:
        """Modelica's lookup of ``name`` from inside class ``scope``: the innermost enclosing class first."""
        parts = scope.split(".") if scope else []
        for k in range(len(parts), -1, -1):
            found = self.load(".".join(parts[:k] + [name]))
            if found is not None:
                return found
        return None


def stored_in(root: Path, qualified: str) -> Path | None:
    """The file that stores class ``qualified`` under ``root`` (MLS 13.4: a package is a directory
    with package.mo or a file Name.mo; a nested class is in its parent's file), or None."""
    directory, current = root, None
    for part in qualified.split("."):
        if (directory / part / "package.mo").is_file():
            directory = directory / part
            current = directory / "package.mo"
        elif (directory / f"{part}.mo").is_file():
            return directory / f"{part}.mo"
        else:
            return current
    return current


def scan_classes(text: str, path: str, library: Library) -> None:
    """Record the classes of one file (nested ones included) in library.classes."""
    try:
        tokens = mparse.tokenize(text)
    except mparse.SyntaxError as error:
        raise BuildError(mparse.where(path, text, error.pos), error.message, "fix the Modelica source") from None
    within = ""
    stack: list[tuple[str, str, int]] = []
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if token.text == "within" and i + 1 < len(tokens):
            j = i + 1
            parts = []
            while tokens[j].text != ";":
                parts.append(tokens[j].text)
                j += 1
            within = "".join(parts)
            i = j
        elif token.text == "end" and tokens[i + 1].kind == "ident":
            if stack and tokens[i + 1].text == stack[-1][0] and tokens[i + 2].text == ";":
                name, kind, start = stack.pop()
                qualified = ".".join(([within] if within else []) + [s[0] for s in stack] + [name])
                library.classes[qualified] = ClassText(qualified, kind, path, text, start, tokens[i + 2].pos + 1)
            i += 2
        elif token.text in _CLASS_KINDS and (i == 0 or tokens[i - 1].text not in ("end", "(", ",", "=")) and \
                tokens[i + 1].kind == "ident" and not (token.text == "operator" and tokens[i + 1].text in _CLASS_KINDS):
            start_index = i
            while start_index > 0 and tokens[start_index - 1].text in _PREFIXES:
                start_index -= 1
            kind, name = token.text, tokens[i + 1].text
            if name == "extends" and tokens[i + 2].kind == "ident":   # model extends A ... end A; (MLS 7.3.1)
                i += 1
                name = tokens[i + 1].text
            if tokens[i + 2].text == "=":      # short class definition: type X = Real(...);
                j = i + 3
                depth = 0
                # ends at its ';', or, as a redeclaration in a modifier (A a(redeclare type E = F, ...)),
                # at the ',' or ')' that ends the modifier's argument: that one is not a class of the file
                while tokens[j].kind != "eof" and not (depth == 0 and tokens[j].text in (";", ",", ")")):
                    depth += tokens[j].kind == "op" and tokens[j].text in ("(", "[", "{")
                    depth -= tokens[j].kind == "op" and tokens[j].text in (")", "]", "}")
                    j += 1
                if tokens[j].text == ";":
                    qualified = ".".join(([within] if within else []) + [s[0] for s in stack] + [name])
                    library.classes[qualified] = ClassText(qualified, kind, path, text, tokens[start_index].pos,
                                                           tokens[j].pos + 1, short_base=tokens[i + 3].text)
                else:
                    j -= 1
                i = j
            else:
                stack.append((name, kind, tokens[start_index].pos))
                i += 1
        i += 1


def _function_shield(cls: ClassText, k: int) -> tuple[int, int, str, bool]:
    """(start, end, replacement, needs 'pure') for a function's body: everything after its declarations."""
    parser = mparse.Parser(cls.text, cls.start, cls.end)
    head = parser.tok.pos
    while parser.at("encapsulated", "partial", "pure", "impure", "final", "replaceable", "redeclare"):
        parser.i += 1
    prefixed = any(t.text in ("pure", "impure") for t in parser.tokens[:parser.i])
    parser.take("function")
    name = parser.ident()
    body_start = None
    while not (parser.at("end") and parser.peek().text == name):
        if parser.tok.kind == "eof":
            raise BuildError(mparse.where(cls.path, cls.text, head), f"no 'end {name};'", "fix the Modelica source")
        if body_start is None and parser.at("algorithm", "external", "annotation", "equation"):
            body_start = parser.tok.pos
        parser.i += 1
    body_end = parser.tok.pos
    if body_start is None:
        body_start = body_end
    outputs = [d.name for d in mparse.parse_function(cls.text, cls.start, cls.end).declarations if d.role == "output"]
    call = f"bbw_shielded_{k}({', '.join(outputs[1:])})"
    return body_start, body_end, f'external "C" {outputs[0] + " = " if outputs else ""}{call};', not prefixed


def _algorithm_sections(cls: ClassText, library: Library) -> list[tuple[int, int, str]]:
    """(start, end, replacement) for each algorithm section of a model, block or class."""
    parser = mparse.Parser(cls.text, cls.start, cls.end)
    replacements = []
    depth = 0
    while parser.tok.kind != "eof":
        token = parser.tok
        if token.text in _CLASS_KINDS and parser.peek().kind == "ident" and \
                parser.tokens[max(parser.i - 1, 0)].text != "end":
            depth += parser.peek(2).text != "="
        elif token.text == "end" and parser.peek().kind == "ident":
            depth -= 1
        if depth == 1 and parser.at("algorithm") and parser.tokens[max(parser.i - 1, 0)].text != "initial":
            start = token.pos
            parser.i += 1
            try:
                statements = parser.statements("equation", "algorithm", "initial", "public", "protected",
                                               "annotation", "end", "external")
            except mparse.SyntaxError as error:
                raise mparse.syntax_error(cls.name, cls.path, cls.text, error) from None
            end = parser.tok.pos
            try:
                targets = list(dict.fromkeys(_assigned(statements)))
            except mparse.SyntaxError as error:
                raise BuildError(f"{cls.name}, {mparse.where(cls.path, cls.text, error.pos)}", error.message,
                                 "assign the whole array (x := {...}), compute the elements in a function, "
                                 "or build with COMPILER=omc") from None
            if not targets and statements and all(st[0] == "call" and st[1][1] == "assert" for st in statements):
                # only asserts: the same statements read as assert equations (checked at every evaluation)
                replacements.append((start, start + len("algorithm"), "equation"))
                continue
            if not targets:
                raise BuildError(f"{cls.name}, {mparse.where(cls.path, cls.text, start)}",
                                 "an algorithm section that assigns no variable", "remove it")
            k = len(library.algorithms) + 1
            name = f"bbw_algorithm_{k}"
            library.algorithms[name] = AlgorithmText(cls.name, cls.path, cls.text, start, end, statements, targets)
            outputs = " ".join(f"output Real o{j};" for j in range(1, len(targets) + 1))
            others = ", ".join(f"o{j}" for j in range(2, len(targets) + 1))
            replacement = (f"public pure function {name} {outputs} external \"C\" o1 = {name}({others}); "
                           f"end {name}; equation ({', '.join(targets)}) = {name}();")
            replacements.append((start, end, replacement))
            continue
        parser.i += 1
    return replacements


def _assigned(statements: list[tuple]) -> list[str]:
    """The variables an algorithm assigns, in order of first assignment."""
    names = []
    for statement in statements:
        kind = statement[0]
        if kind == "assign":
            target = statement[1]
            if target[2]:
                raise mparse.SyntaxError(target[-1], "assignments to array elements in algorithm sections are not "
                                         "supported by the embedded back end")
            names.append(target[1])
        elif kind == "multi":
            for target in statement[1]:
                if target is not None:
                    names.append(target[1])
        elif kind == "if":
            for _, body in statement[1]:
                names += _assigned(body)
            names += _assigned(statement[2])
        elif kind in ("for", "while"):
            names += _assigned(statement[-2])
    return names


def _apply(text: str, replacements: list[tuple[int, int, str]]) -> str:
    """Replace the ranges, keeping the number of lines of each (so rumoca's line numbers stay right)."""
    out, last = [], 0
    for start, end, replacement in sorted(replacements):
        out.append(text[last:start])
        out.append(replacement + "\n" * text.count("\n", start, end))
        last = end
    out.append(text[last:])
    return "".join(out)


def shield_library(library_root: Path, model_file: Path,
                   class_name: str) -> tuple[Path, Path, Library, tempfile.TemporaryDirectory]:
    """(root, model file, library, temporary directory) to hand rumoca: a copy of the files that
    ``class_name`` uses (closure.py), with the function bodies and algorithm sections of the classes
    it uses shielded. Nothing else of the library is read, so nothing else can stop the build.
    """
    from modelica_compiler import flatten_guard
    from modelica_compiler.closure import used_classes

    root = library_root.resolve()
    library = Library(root=root)
    used = used_classes(library, class_name)
    if not used or used[0].name != class_name:
        raise BuildError(class_name, f"no such class in the library {root}",
                         "check the class name (qualified, e.g. Library.Examples.Model) and the library directory")
    flatten_guard.check(library, used)
    library.used_files = sorted({root.parent / cls.path for cls in used})
    replacements: dict[str, list[tuple[int, int, str]]] = {}
    functions = sorted((c for c in used if c.kind == "function" and c.short_base is None),
                       key=lambda c: (c.path, c.start))
    for k, cls in enumerate(functions, start=1):
        try:
            start, end, replacement, needs_pure = _function_shield(cls, k)
        except mparse.SyntaxError:
            continue      # left to rumoca as written (translating a call of it reports the error)
        library.shielded[f"bbw_shielded_{k}"] = cls.name
        edits = replacements.setdefault(cls.path, [])
        edits.append((start, end, replacement))
        if needs_pure:
            keyword = cls.text.index("function", cls.start)
            edits.append((keyword, keyword + len("function"), "pure function"))
    for cls in sorted(used, key=lambda c: (c.path, c.start)):
        if cls.kind in ("model", "block", "class") and cls.short_base is None and \
                re.search(r"\balgorithm\b", cls.text[cls.start:cls.end]):
            replacements.setdefault(cls.path, []).extend(_algorithm_sections(cls, library))
    directory = tempfile.TemporaryDirectory(prefix="bbw-shield-")
    copy = Path(directory.name) / root.name
    for shown in sorted({cls.path for cls in used}):
        target = Path(directory.name) / shown
        target.parent.mkdir(parents=True, exist_ok=True)
        text = next(cls.text for cls in used if cls.path == shown)
        target.write_text(_apply(text, replacements[shown]) if shown in replacements else text)
    return copy, copy / model_file.resolve().relative_to(root), library, directory
