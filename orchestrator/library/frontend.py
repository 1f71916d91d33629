"""The Modelica package through rumoca: locate classes, flatten them, simulate them, report errors.

rumoca (pinned in pyproject.toml) is the Modelica front end that installs from the registries.
Its compile errors name the class but not the line; :class:`ModelicaError` adds the file and
line of the offending text so a user can go straight to it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import rumoca

from orchestrator.paths import MODELICA_DIRECTORY

MODELICA_ROOT = MODELICA_DIRECTORY
PACKAGE = "BrakeByWire"


class ModelicaError(Exception):
    """A Modelica class failed to parse or compile; names the class, the file and the line."""

    def __init__(self, class_name: str, message: str, file: Path | None = None, line: int | None = None):
        self.class_name, self.message, self.file, self.line = class_name, message, file, line
        where = f"{file}:{line}" if file and line else (str(file) if file else "unknown location")
        super().__init__(f"{class_name} ({where}): {message}")


def class_file(class_name: str, root: Path = MODELICA_ROOT) -> Path:
    """The file that holds ``class_name`` in the one-class-per-file layout."""
    parts = class_name.split(".")
    path = root.joinpath(*parts)
    if path.is_dir():
        return path / "package.mo"
    if path.with_suffix(".mo").is_file():
        return path.with_suffix(".mo")
    raise ModelicaError(class_name, f"no such class: neither {path}/package.mo nor {path}.mo exists")


def list_classes(root: Path = MODELICA_ROOT, package: str = PACKAGE) -> list[str]:
    """Every class of ``package``, in package.order order (packages before their members)."""
    names = [package]
    folder = root / package.replace(".", "/")
    order = folder / "package.order"
    for entry in order.read_text().split():
        child = f"{package}.{entry}"
        if (folder / entry).is_dir():
            names += list_classes(root, child)
        else:
            names.append(child)
    return names


def _locate(class_name: str, message: str, root: Path) -> tuple[Path | None, int | None]:
    """Best-effort file and line for a compile error message of rumoca."""
    try:
        file = class_file(class_name, root)
    except ModelicaError:
        return None, None
    text = file.read_text().splitlines()
    quoted = re.findall(r"'([^']+)'", message)
    for name in quoted:
        token = name.split(".")[-1]
        pattern = re.compile(rf"(?<![\w.]){re.escape(name if '.' in name else token)}(?!\w)")
        # The declaration or use in an equation, skipping the `within`/class header lines.
        for number, line in enumerate(text, start=1):
            if pattern.search(line) and not line.lstrip().startswith(("within", "//")):
                return file, number
    return file, None


def load(class_name: str, root: Path = MODELICA_ROOT) -> rumoca.Model:
    """Parse and flatten ``class_name``; raises :class:`ModelicaError` with file and line on failure."""
    file = class_file(class_name, root)
    # Syntax errors carry a position; check the class's own file first.
    _raise_on_syntax_error(class_name, file)
    # A fresh session per model: a rumoca 0.10.2 session that loads a second class of the same
    # package reports "Duplicate class ... with non-identical definition".
    session = rumoca.Session(roots=[str(root)])
    try:
        return session.load(str(root / PACKAGE / "package.mo"), model=class_name)
    except rumoca.RumocaError as err:
        message = str(err).splitlines()[0]
        for other in sorted((root / PACKAGE).rglob("*.mo")):
            _raise_on_syntax_error(class_name, other)
        located_file, line = _locate(class_name, message, root)
        raise ModelicaError(class_name, message, located_file, line) from None


def _raise_on_syntax_error(class_name: str, file: Path) -> None:
    for d in rumoca.validate(str(file)):
        if d.level == "error":
            # The diagnostic's own line field is 1 for parse errors; the rendered snippet
            # carries the real position as [file:line:column].
            position = re.search(r"\[[^\]]*:(\d+):(\d+)\]", d.message)
            line = int(position.group(1)) if position else d.line
            raise ModelicaError(class_name, _first_line(d.message), file, line) from None


def _first_line(text: str) -> str:
    lines = [ln.strip(" ×│╭╰─·") for ln in text.splitlines()]
    return next((ln for ln in lines if ln and not ln.startswith("EP")), text.strip())


@dataclass(frozen=True)
class Structure:
    """Structural facts of a flattened model."""

    n_states: int
    n_equations: int
    n_unknowns: int
    balanced: bool
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]


def structure(class_name: str, root: Path = MODELICA_ROOT) -> Structure:
    """Balance and state count of ``class_name``."""
    model = load(class_name, root)
    info = model.structure()
    return Structure(info.n_states, info.n_equations, info.n_unknowns, info.is_balanced,
                     tuple(model.states.names), tuple(model.inputs.names), tuple(model.outputs.names))


def simulate(class_name: str, stop_time: float, *, dt: float = 1e-4, rtol: float = 1e-8,
             atol: float = 1e-10, root: Path = MODELICA_ROOT) -> pd.DataFrame:
    """Simulate ``class_name`` with rumoca's own BDF solver; one column per variable, time in 'time'."""
    model = load(class_name, root)
    config = rumoca.SimConfig(solver="bdf", rtol=rtol, atol=atol, dt=dt)
    result = model.simulate((0.0, stop_time), config=config)
    frame = pd.DataFrame({name: np.asarray(result[name], dtype=float) for name in result.names})
    frame.insert(0, "time", np.asarray(result.time, dtype=float))
    return frame
