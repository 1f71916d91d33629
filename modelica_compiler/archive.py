"""An FMU archive checked whole: every member's CRC, a modelDescription.xml that reads, the GUID its
build recorded (``<fmu dir>/.build/<name>.json``, written by :mod:`modelica_compiler.build`)."""
from __future__ import annotations

import json
import zipfile
from pathlib import Path

from fmpy import read_model_description
from fmpy.model_description import ModelDescription


def build_stamp_guid(path: Path) -> str | None:
    """The GUID ``make fmus`` recorded for ``path`` (``<dir>/.build/<stem>.json``), None without a stamp."""
    try:
        return json.loads((path.parent / ".build" / f"{path.stem}.json").read_text()).get("guid")
    except (OSError, ValueError, AttributeError):
        return None


def integrity_problem(path: Path, expected_guid: str | None = None) -> str | None:
    """Why the archive ``path`` is damaged (None when every member's CRC holds and its
    modelDescription.xml reads, with ``expected_guid`` when given)."""
    return inspect_fmu(path, expected_guid)[0]


def inspect_fmu(path: Path, expected_guid: str | None) -> tuple[str | None, ModelDescription | None]:
    """(why the archive is damaged or None, its model description when it reads)."""
    try:
        with zipfile.ZipFile(path) as archive:
            bad = archive.testzip()
    except (OSError, zipfile.BadZipFile, EOFError, ValueError) as err:
        return f"not a readable zip archive ({type(err).__name__}: {err})", None
    if bad is not None:
        return f"member {bad} fails its CRC check", None
    try:
        description = read_model_description(str(path), validate=False)
    except Exception as err:  # noqa: BLE001 - FMPy raises many kinds for a bad description
        return f"modelDescription.xml does not read ({type(err).__name__}: {err})", None
    if expected_guid is not None and description.guid != expected_guid:
        return f"its GUID {description.guid} is not the {expected_guid} of its build", description
    return None, description
