"""Where the package finds what lives beside it in a checkout: the Modelica library (``modelica/``),
the FMUs `make fmus` writes (``fmus/``) and the fast path's compiled kernel (``build/``).

Run from the checkout (``pip install -e .``, `make venv`), they are the checkout's. An installed copy
(``pip install .``) has no checkout beside it; the setting BRAKEBYWIRE_HOME (an environment
variable) names the checkout, or a directory holding ``modelica/`` and ``fmus/``; without it the
current directory is taken. BRAKEBYWIRE_MODELICA, BRAKEBYWIRE_FMUS and BRAKEBYWIRE_BUILD set one
directory each. The values are read once, when the package is imported. `make fmus` itself runs from
the checkout (it reads the project's pyproject.toml).
"""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_DIRECTORY = Path(__file__).resolve().parent
"""orchestrator/ itself."""
_BESIDE = PACKAGE_DIRECTORY.parent
CHECKOUT = _BESIDE if (_BESIDE / "modelica" / "BrakeByWire").is_dir() else None
"""The checkout this package runs from, or None for an installed copy."""


def _directory(variable: str, name: str) -> Path:
    if os.environ.get(variable):
        return Path(os.environ[variable]).expanduser().resolve()
    home = os.environ.get("BRAKEBYWIRE_HOME")
    if home:
        return Path(home).expanduser().resolve() / name
    return (CHECKOUT or Path.cwd()) / name


MODELICA_DIRECTORY = _directory("BRAKEBYWIRE_MODELICA", "modelica")
"""The directory holding the BrakeByWire package (``BrakeByWire/package.mo``)."""
FMU_DIRECTORY = _directory("BRAKEBYWIRE_FMUS", "fmus")
"""Where `make fmus` writes the FMUs and the closed loops look for them."""
BUILD_DIRECTORY = _directory("BRAKEBYWIRE_BUILD", "build")
"""Where the fast path's kernel is compiled."""
WHERE = ("set BRAKEBYWIRE_HOME to the checkout (or BRAKEBYWIRE_MODELICA / BRAKEBYWIRE_FMUS) when the "
         "package is installed rather than run from the checkout")
"""What an error about a missing directory says to do."""


def missing(path: Path) -> str:
    """The message for an FMU that is not where it should be: build it, or say where the checkout is."""
    advice = "run `make fmus` to build the FMUs"
    if CHECKOUT is None and not os.environ.get("BRAKEBYWIRE_HOME") and not os.environ.get("BRAKEBYWIRE_FMUS"):
        advice += f"; {WHERE}"
    return f"{path} does not exist: {advice}"
