"""Compile the generated model with the shared runtime and pack the FMU archive.

The shared library links SUNDIALS CVODE statically (Debian's libsundials-dev ships PIC static
archives), so the FMU needs nothing but libc and libm at run time; only the fmi2* functions are
exported. The archive is written beside its destination and renamed into place, so an FMU in
fmus/ is always complete.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

import fmpy

from .errors import BuildError

RUNTIME_DIR = Path(__file__).parent / "runtime"
RUNTIME_SOURCES = ("fmi2_runtime.c", "cosim_cvode.c", "loop_solver.c", "samples.c")
FMI_HEADERS_DIR = Path(fmpy.__file__).parent / "c-code"
PLATFORM = "linux64"
WARNING_FLAGS = ("-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Werror")
SUNDIALS_LIBRARIES = ("sundials_cvode", "sundials_sunlinsoldense", "sundials_sunmatrixdense",
                      "sundials_nvecserial", "sundials_generic")
SUNDIALS_HEADER = Path("/usr/include/cvode/cvode.h")


def compile_shared_library(model_c: Path, output: Path, where: str) -> None:
    """gcc model_c + runtime into ``output`` (.so); BuildError with the compiler's words on failure."""
    if shutil.which("gcc") is None:
        raise BuildError(where, "gcc is not installed", "install gcc (Debian package gcc)")
    if not SUNDIALS_HEADER.exists():
        raise BuildError(where, "SUNDIALS CVODE headers are missing",
                         "run `make fmus` (it installs Debian's libsundials-dev) or apt-get install libsundials-dev")
    command = ["gcc", "-shared", "-fPIC", "-O2", "-std=c99", "-fvisibility=hidden", *WARNING_FLAGS,
               f"-I{RUNTIME_DIR}", f"-I{FMI_HEADERS_DIR}", "-o", str(output), str(model_c),
               *(str(RUNTIME_DIR / name) for name in RUNTIME_SOURCES),
               "-Wl,--exclude-libs,ALL", "-Wl,-Bstatic", *(f"-l{lib}" for lib in SUNDIALS_LIBRARIES),
               "-Wl,-Bdynamic", "-lm"]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise BuildError(where, f"the C compiler failed:\n{result.stderr.strip()}",
                         "this is a back-end bug unless the model uses an unsupported construct; report it")


def write_fmu(destination: Path, model_identifier: str, model_description: bytes, shared_library: Path) -> None:
    """Pack the FMU and move it to ``destination`` in one rename."""
    destination.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{destination.stem}-", suffix=".fmu.part", dir=destination.parent)
    os.close(handle)
    try:
        with zipfile.ZipFile(temporary, "w", zipfile.ZIP_DEFLATED) as archive:
            archive.writestr("modelDescription.xml", model_description)
            archive.write(shared_library, f"binaries/{PLATFORM}/{model_identifier}.so")
        os.chmod(temporary, 0o644)
        os.replace(temporary, destination)
    finally:
        if os.path.exists(temporary):
            os.unlink(temporary)

