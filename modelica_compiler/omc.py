"""The OpenModelica back end: a .mos script that calls buildModelFMU, run by omc.

Used when omc is on PATH or under $OPENMODELICA_HOME/bin. The script asks for FMI 2.0 with
Model Exchange and Co-Simulation ("me_cs"), CVODE inside the co-simulation part
(--fmiFlags=s:cvode) and the statically linked runtime (platforms={"static"}).
"""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from modelica_compiler.errors import BuildError


def find_omc() -> Path | None:
    """omc from $OPENMODELICA_HOME/bin, else from PATH; None when OpenModelica is not installed."""
    home = os.environ.get("OPENMODELICA_HOME")
    if home:
        candidate = Path(home) / "bin" / "omc"
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return candidate
    found = shutil.which("omc")
    return Path(found) if found else None


def _modelica_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def build_script(package_file: Path, class_name: str, file_name_prefix: str) -> str:
    """The .mos script that builds ``class_name`` into ``file_name_prefix``.fmu in the current directory."""
    return "\n".join([
        f"loadFile({_modelica_string(str(package_file.resolve()))}); getErrorString();",
        'setCommandLineOptions("--fmiFlags=s:cvode"); getErrorString();',
        f'buildModelFMU({class_name}, version="2.0", fmuType="me_cs", '
        f'fileNamePrefix={_modelica_string(file_name_prefix)}, platforms={{"static"}}); getErrorString();',
        "",
    ])


def build_with_omc(omc: Path, package_file: Path, class_name: str, destination: Path) -> None:
    """Run omc on the generated script in a scratch directory and move the FMU into place."""
    prefix = destination.stem
    with tempfile.TemporaryDirectory(prefix=f"modelica-compiler-omc-{prefix}-") as work:
        script = Path(work) / f"build_{prefix}.mos"
        script.write_text(build_script(package_file, class_name, prefix))
        result = subprocess.run([str(omc), script.name], cwd=work, capture_output=True, text=True)
        produced = Path(work) / f"{prefix}.fmu"
        if result.returncode != 0 or not produced.is_file():
            raise BuildError(class_name, f"OpenModelica's buildModelFMU failed:\n{result.stdout.strip()}\n"
                             f"{result.stderr.strip()}".rstrip(),
                             "fix the Modelica error reported above, or build with COMPILER=embedded")
        destination.parent.mkdir(parents=True, exist_ok=True)
        partial = destination.with_name(f".{prefix}.fmu.part")
        shutil.copyfile(produced, partial)
        os.replace(partial, destination)
