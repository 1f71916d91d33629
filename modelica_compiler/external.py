"""External "C" functions whose C source comes with the package (MLS 12.9).

``annotation(Include = "#include \\"file.c\\"", IncludeDirectory = "modelica://Pkg/Resources/Include",
Library = "name", LibraryDirectory = "modelica://Pkg/Resources/Library")``: the included files are
read from the include directory (by default ``Resources/Include`` of the top-level package) and each
library is the C source ``<library directory>/<name>.c`` (by default ``Resources/Library``). FMUs
carry sources, not binaries, so both are written into the model's C file, where they are compiled
for every platform with the same warnings as the generated code; a prebuilt library without its
C source is refused. Scalar Real, Integer and Boolean arguments follow MLS 12.9.1: inputs by value
(Integer and Boolean as int), outputs other than the returned one by pointer.
"""
from __future__ import annotations

import re
from pathlib import Path

from modelica_compiler.errors import BuildError

_SYSTEM_LIBRARIES = {"m"}     # libm: linked anyway


def _annotation_string(annotation: str, key: str) -> str | None:
    match = re.search(rf'\b{key}\s*=\s*"((?:[^"\\]|\\.)*)"', annotation)
    return match.group(1).encode().decode("unicode_escape") if match else None


def _annotation_strings(annotation: str, key: str) -> list[str]:
    """Library = "a" or Library = {"a", "b"}."""
    match = re.search(rf"\b{key}\s*=\s*(\{{[^}}]*\}}|\"[^\"]*\")", annotation)
    return re.findall(r"\"([^\"]*)\"", match.group(1)) if match else []


def _directory(uri: str, library_root: Path, at: str) -> Path:
    """modelica://Pkg/Sub/dir -> the directory of the package Pkg (in the library) joined with Sub/dir."""
    match = re.fullmatch(r"modelica://([\w.]+)/?(.*)", uri)
    if not match:
        raise BuildError(at, f"directory '{uri}' is not a modelica:// URI",
                         "write it as modelica://Package/Resources/...")
    package = library_root.joinpath(*match.group(1).split("."))
    if not package.is_dir():
        raise BuildError(at, f"'{uri}' names package {match.group(1)}, which is not a directory of the library",
                         "point the URI into the package's own Resources")
    return package / match.group(2)


def prepare_external(definition, cls, library_root: Path, at: str) -> list[tuple[str, str]]:
    """(key, C code) the external function needs: its include lines and library sources (a file shared
    by several functions has one key, so it is written once)."""
    external = definition.external
    if external["language"] not in ("C", "builtin"):
        raise BuildError(at, f"external \"{external['language']}\" functions are not supported",
                         "write the function in C (external \"C\")")
    annotation = external["annotation"]
    top = cls.name.split(".")[0]
    include_dir = _directory(_annotation_string(annotation, "IncludeDirectory") or
                             f"modelica://{top}/Resources/Include", library_root, at)
    library_dir = _directory(_annotation_string(annotation, "LibraryDirectory") or
                             f"modelica://{top}/Resources/Library", library_root, at)
    parts: list[tuple[str, str]] = []
    include = _annotation_string(annotation, "Include")
    if include:
        for line in include.splitlines():
            quoted = re.fullmatch(r"\s*#\s*include\s+\"([^\"]+)\"\s*", line)
            if quoted:
                path = include_dir / quoted.group(1)
                if not path.is_file():
                    raise BuildError(at, f"the included file {quoted.group(1)} is not in {include_dir}",
                                     "put it into the package's Resources/Include (or set IncludeDirectory)")
                parts.append((str(path), f"/* {quoted.group(1)}, from the package's resources */\n{path.read_text()}"))
            elif line.strip():
                parts.append((line.strip(), line.strip()))
    for name in _annotation_strings(annotation, "Library"):
        if name in _SYSTEM_LIBRARIES:
            continue
        source = library_dir / f"{name}.c"
        if not source.is_file():
            raise BuildError(at, f"library '{name}' has no C source {source}",
                             f"put the library's C source at {source} (an FMU carries sources for every platform, "
                             "not prebuilt binaries)")
        parts.append((str(source), f"/* library {name}: {source.name}, from the package's resources */\n"
                      f"{source.read_text()}"))
    return parts


def external_c(definition) -> list[str]:
    """The body of the C function that calls the external function."""
    external = definition.external
    if any(x.dims for x in definition.locals):
        raise BuildError(definition.origin, f"external function {definition.name} with array inputs or outputs",
                         "pass scalars to external C functions, or build with COMPILER=omc")
    names = {x.name: x for x in definition.locals}
    call = external["call"]
    if call is None:     # default: y = name(inputs...)
        if len(definition.outputs) != 1:
            raise BuildError(definition.origin, f"external function {definition.name} with several outputs and no "
                             "explicit call", "write the call, e.g. external \"C\" f(x, y1, y2)")
        returned, c_name, args = definition.outputs[0].name, definition.name.split(".")[-1], \
            [("name", x.name, [], 0) for x in definition.inputs]
    else:
        returned, c_name, args = call
    lines = [f"    double {x.symbol} = 0.0;" for x in definition.outputs + definition.protected]
    temporaries, c_args = [], []
    for arg in args:
        if arg[0] != "name" or arg[2] or arg[1] not in names:
            raise BuildError(definition.origin, f"an argument of external {c_name} is not an input or output "
                             "of the function", "pass the function's scalar inputs and outputs")
        local = names[arg[1]]
        if local.role == "input":
            c_args.append(str(local.symbol) if local.value_type == "Real" else f"(int){local.symbol}")
        elif local.value_type == "Real":
            c_args.append(f"&{local.symbol}")
        else:
            temporaries.append(local)
            c_args.append(f"&t_{local.symbol}")
    lines += [f"    int t_{x.symbol} = 0;" for x in temporaries]
    result = ""
    if returned is not None:
        if returned not in names or names[returned].role != "output":
            raise BuildError(definition.origin, f"external {c_name} returns into '{returned}', which is not an "
                             "output", "return into an output of the function")
        result = f"{names[returned].symbol} = "
    lines.append(f"    {result}{c_name}({', '.join(c_args)});")
    lines += [f"    {x.symbol} = (double)t_{x.symbol};" for x in temporaries]
    lines += [f"    *out_{k} = {x.symbol};" for k, x in enumerate(definition.outputs)]
    lines += ["    (void)m;"] + [f"    (void){x.symbol};" for x in definition.inputs]
    lines.append("    return 0;")
    return lines
