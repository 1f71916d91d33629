"""Who produces an FMU: what its modelDescription.xml and documentation say beyond the model.

The compiler knows no project. A project that builds its library's FMUs passes a ``Producer``: the
author, version, copyright and license of ``fmiModelDescription``, the namespace its GUIDs are
derived in, the project's own sections of ``documentation/index.html`` and the files besides the
Modelica sources whose change must rebuild the FMUs (those the sections read, say).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

Sections = Callable[[str, "set[str]"], "list[tuple[str, str]]"]
"""(model name, parameter names) -> [(heading, HTML), ...]: a project's sections of index.html."""


def no_sections(model_name: str, parameter_names: set[str]) -> list[tuple[str, str]]:
    """The default: the page has the compiler's sections only."""
    return []


@dataclass(frozen=True)
class Producer:
    """What a build says of who made the FMU.

    Attributes
    ----------
    name : str
        Namespace of the GUIDs (a GUID is a UUID5 of ``name`` and the generated code's digest).
    author, version, copyright, license : str
        The ``fmiModelDescription`` attributes of the model (the license and copyright of the
        runtime and CVODE the compiler links in are appended to them).
    sections : Sections
        The project's own sections of ``documentation/index.html``, placed after the parameters.
    checks : tuple of str
        HTML items of the page's "What this FMU was checked with" list (no list when empty).
    inputs : tuple of Path
        Files besides the Modelica sources whose change rebuilds the FMUs.
    """

    name: str = "modelica_compiler"
    author: str = "unknown"
    version: str = "0.0.0"
    copyright: str = ""
    license: str = "unspecified"
    sections: Sections = no_sections
    checks: tuple[str, ...] = ()
    inputs: tuple[Path, ...] = field(default=())


DEFAULT_PRODUCER = Producer()
"""A build that names no producer."""
