"""An FMU file checked before use, and unpacked only for as long as an instance needs it.

``check_fmu`` refuses, before any long work, an FMU that is missing, damaged (not a zip, a member
whose CRC fails, no readable modelDescription.xml) or foreign (another model's name, or a GUID
other than the one ``make fmus`` recorded in ``<fmu dir>/.build/<name>.json``), naming the file and
saying that ``make fmus`` rebuilds it. ``Unpacked`` is a private temporary copy of the archive's
contents that ``remove()`` (idempotent) deletes, so an instance leaves nothing behind.
"""

from __future__ import annotations

import shutil
import tempfile
import zipfile
from pathlib import Path

from fmpy import extract
from fmpy.model_description import ModelDescription

from modelica_compiler.archive import build_stamp_guid, inspect_fmu

ACTUATOR_PACKAGE = "BrakeByWire.Actuators"
"""Modelica package of the actuator classes: the actuator FMUs' modelName is ACTUATOR_PACKAGE.<actuator>."""
TEMPORARY_PREFIX = "bbw-fmu-"
"""Prefix of the temporary directories ``Unpacked`` creates (tests count them)."""


class FMUFileError(ValueError):
    """An FMU file that cannot be used as it is; the message names it and says how to rebuild it."""


def _rebuild(path: Path, problem: str) -> FMUFileError:
    return FMUFileError(f"{path}: {problem}; `make fmus` rebuilds it")


_CHECKED: dict[tuple, ModelDescription] = {}
"""Descriptions of FMU files found intact, by (path, mtime, size, build GUID): a file is read and
CRC-checked once per version, not at every instance."""


def check_fmu(path: Path | str, model_name: str | None = None) -> ModelDescription:
    """The model description of the intact FMU ``path`` of model ``model_name`` (any when None).

    FileNotFoundError or FMUFileError (a ValueError) naming the file and `make fmus` otherwise."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path} does not exist: run `make fmus` to build the FMUs")
    stamp_guid = build_stamp_guid(path)
    stat = path.stat()
    version = (str(path.resolve()), stat.st_mtime_ns, stat.st_size, stamp_guid)
    description = _CHECKED.get(version)
    if description is None:
        problem, description = inspect_fmu(path, stamp_guid)
        if problem is not None:
            raise _rebuild(path, f"the FMU is damaged: {problem}")
        _CHECKED[version] = description
    if model_name is not None and description.modelName != model_name:
        raise _rebuild(path, f"the FMU is of model {description.modelName}, not {model_name}")
    return description


def actuator_model(actuator: str) -> str:
    """The modelName of ``actuator``'s FMU."""
    return f"{ACTUATOR_PACKAGE}.{actuator}"


class Unpacked:
    """The contents of an FMU archive in a fresh temporary directory, until ``remove()``."""

    def __init__(self, path: Path | str):
        self.directory: str | None = tempfile.mkdtemp(prefix=TEMPORARY_PREFIX)
        try:
            extract(str(path), unzipdir=self.directory)
        except BaseException:
            self.remove()
            raise

    def remove(self) -> None:
        """Delete the directory (again: nothing to do)."""
        if self.directory is not None:
            shutil.rmtree(self.directory, ignore_errors=True)
            self.directory = None
