"""What modelDescription.xml says about who made an FMU, under which license, and when.

Author, version and the model's license and copyright are the ``Producer``'s; the license and copyright
of what the compiler links into every FMU (its runtime, CVODE, musl's math) are appended. ``generationDateAndTime`` is the time the FMU was
packed (UTC), or SOURCE_DATE_EPOCH when that is set (reproducible builds); the XML carries a
placeholder until then, so that an FMU whose generated code did not change is not rewritten.
"""
from __future__ import annotations

import os
import time

from modelica_compiler.producer import Producer

LINKED_COPYRIGHT = ("CVODE (SUNDIALS 7.1.1): Copyright (c) 2002-2024, "
                    "Lawrence Livermore National Security and Southern Methodist University; math functions of musl: "
                    "Copyright (c) 2005-2020 Rich Felker, et al.")
"""The copyright of what every FMU links in besides the model."""
SUNDIALS_LICENSE = "BSD-3-Clause"
GENERATION_TIME_PLACEHOLDER = "1970-01-01T00:00:00Z"


def license_text(producer: Producer) -> str:
    """The producer's license and CVODE's and musl's, as modelDescription's ``license``."""
    return (f"{producer.license} (model and FMI runtime); the CVODE subset of SUNDIALS in sources/sundials and in the "
            f"binaries: {SUNDIALS_LICENSE} (documentation/licenses/SUNDIALS-LICENSE.txt); musl's pow, exp, log, "
            f"sin, cos and tan in sources/libm and in the binaries: MIT (documentation/licenses/musl-COPYRIGHT.txt)")


def attributes(producer: Producer) -> dict[str, str]:
    """The fmiModelDescription attributes of ``producer``, the generation time still a placeholder."""
    copyright = "; ".join(part for part in (producer.copyright, LINKED_COPYRIGHT) if part)
    return {"author": producer.author, "version": producer.version, "copyright": copyright,
            "license": license_text(producer), "generationDateAndTime": GENERATION_TIME_PLACEHOLDER}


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
