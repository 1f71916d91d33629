"""Compile the closed-loop kernel (``c/*.c``, with the FMU runtime's ``dense_lu.h``) with gcc into
``build/fastloop/`` on first use.

The library's name carries a hash of the sources and the compiler command, so an edited source
is rebuilt on the next run and a stale library is never loaded; it is written beside its final
name and renamed into place, so concurrent worker processes never load a half-written file, and
the libraries of older sources are then removed (a process that loaded one keeps its mapping).
``make clean`` removes ``build/``.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import fmpy

from modelica_compiler import RUNTIME_DIR
from orchestrator.paths import BUILD_DIRECTORY

SOURCE_DIR = Path(__file__).resolve().parent / "c"
SOURCES = ("fmu_me.c", "sdirk.c", "loop.c")
HEADERS = ("kernel.h", "fmu_me.h", "sdirk.h")
SHARED = ("dense_lu.h",)
"""Taken from the FMU runtime (RUNTIME_DIR), so the kernel and the FMUs share one LU routine."""
BUILD_DIR = BUILD_DIRECTORY / "fastloop"
"""Where the kernel is built (git-ignored)."""
FMI_HEADERS_DIR = Path(fmpy.__file__).parent / "c-code"
"""The FMI 2.0 headers FMPy ships (fmi2FunctionTypes.h)."""
FLAGS = ("-shared", "-fPIC", "-O2", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Werror")


class KernelBuildError(RuntimeError):
    """gcc is missing or refused the kernel sources; the message has the compiler's words."""


def include_flags() -> list[str]:
    """gcc's -I options for the kernel's sources: the FMI 2.0 headers and the FMU runtime (dense_lu.h)."""
    return [f"-I{FMI_HEADERS_DIR}", f"-I{RUNTIME_DIR}"]


def command(output: Path) -> list[str]:
    """The gcc command that builds the kernel into ``output``."""
    return ["gcc", *FLAGS, *include_flags(), "-o", str(output),
            *(str(SOURCE_DIR / name) for name in SOURCES), "-ldl", "-lm"]


def kernel_library(build_dir: Path = BUILD_DIR) -> Path:
    """Path of the compiled kernel, building it if this version of the sources has none yet."""
    digest = hashlib.sha256(" ".join(command(Path("out"))).encode())
    for path in (*(SOURCE_DIR / name for name in (*SOURCES, *HEADERS)), *(RUNTIME_DIR / name for name in SHARED)):
        digest.update(path.read_bytes())
    library = Path(build_dir) / f"libbbwloop-{digest.hexdigest()[:16]}.so"
    if library.is_file():
        return library
    if shutil.which("gcc") is None:
        raise KernelBuildError("gcc is not installed: install it (Debian package gcc) to build the closed-loop kernel")
    library.parent.mkdir(parents=True, exist_ok=True)
    handle, partial = tempfile.mkstemp(prefix=".libbbwloop-", suffix=".so.part", dir=library.parent)
    os.close(handle)
    try:
        result = subprocess.run(command(Path(partial)), capture_output=True, text=True)
        if result.returncode != 0:
            raise KernelBuildError(f"gcc failed to build the closed-loop kernel:\n{result.stderr.strip()}")
        os.replace(partial, library)
    finally:
        if os.path.exists(partial):
            os.unlink(partial)
    for old in library.parent.glob("libbbwloop-*.so"):
        if old != library:
            old.unlink(missing_ok=True)
    return library
