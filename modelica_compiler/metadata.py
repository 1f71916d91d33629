"""What modelDescription.xml says about who made an FMU, under which license, and when.

The version is the project's (pyproject.toml). ``generationDateAndTime`` is the time the FMU was
packed (UTC), or SOURCE_DATE_EPOCH when that is set (reproducible builds); the XML carries a
placeholder until then, so that an FMU whose generated code did not change is not rewritten.
"""
from __future__ import annotations

import os
import time
import tomllib
from pathlib import Path

PYPROJECT = Path(__file__).parents[1] / "pyproject.toml"
AUTHOR = "BrakeByWire contributors"
COPYRIGHT = ("Copyright (c) BrakeByWire contributors; CVODE (SUNDIALS 7.1.1): Copyright (c) 2002-2024, "
             "Lawrence Livermore National Security and Southern Methodist University; math functions of musl: "
             "Copyright (c) 2005-2020 Rich Felker, et al.")
SUNDIALS_LICENSE = "BSD-3-Clause"
GENERATION_TIME_PLACEHOLDER = "1970-01-01T00:00:00Z"


def project_version() -> str:
    """The project's version from pyproject.toml."""
    return tomllib.loads(PYPROJECT.read_text())["project"]["version"]


def project_license() -> str:
    """The project's license (pyproject.toml) and CVODE's, as modelDescription's ``license``."""
    own = tomllib.loads(PYPROJECT.read_text())["project"]["license"]["text"]
    return (f"{own} (model and FMI runtime); the CVODE subset of SUNDIALS in sources/sundials and in the "
            f"binaries: {SUNDIALS_LICENSE} (documentation/licenses/SUNDIALS-LICENSE.txt); musl's pow, exp, log, "
            f"sin, cos and tan in sources/libm and in the binaries: MIT (documentation/licenses/musl-COPYRIGHT.txt)")


def attributes() -> dict[str, str]:
    """The fmiModelDescription attributes of this module, the generation time still a placeholder."""
    return {"author": AUTHOR, "version": project_version(), "copyright": COPYRIGHT, "license": project_license(),
            "generationDateAndTime": GENERATION_TIME_PLACEHOLDER}


def generation_time() -> str:
    """Now, or SOURCE_DATE_EPOCH, as an xs:dateTime in UTC."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    seconds = int(epoch) if epoch and epoch.isdigit() else int(time.time())
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(seconds))


def stamp_generation_time(model_description: bytes, when: str) -> bytes:
    """modelDescription.xml with the generation time placeholder replaced by ``when``."""
    placeholder = f'generationDateAndTime="{GENERATION_TIME_PLACEHOLDER}"'.encode()
    if model_description.count(placeholder) != 1:
        raise ValueError("modelDescription.xml carries no generation time placeholder")
    return model_description.replace(placeholder, f'generationDateAndTime="{when}"'.encode())
