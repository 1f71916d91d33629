"""Compile an FMU's staged sources/ for each platform and pack the FMU archive.

Everything is compiled from the sources/ tree the FMU ships (``sources.stage_sources``), with that
tree as the only include directory, so the shipped sources are exactly what was compiled. The
SUNDIALS and libm files are the same for every model: they are compiled once per platform and
digest (of the files, the compiler and its flags) into a static archive in ``LIBRARY_CACHE``
(build/ of the repository, which ``make clean`` removes), which each model's shared library links
ahead of the system's libm; only the fmi2* functions are exported. The FMU is written beside
its destination and renamed into place, so an FMU in fmus/ is always complete.
"""
from __future__ import annotations

import functools
import hashlib
import os
import shutil
import subprocess
import tempfile
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from modelica_compiler.errors import OWN_FAULT, REPORT, BuildError
from modelica_compiler.platforms import GLIBC_SYMBOLS_HEADER, Platform
from modelica_compiler.sources import (
    LIBM_DIR, RUNTIME_SOURCES, SUNDIALS_DIR, SUNDIALS_NOTICES, THIRD_PARTY_SOURCES, model_source_name,
    shared_files)

OPTIMIZATION = ("-O2", "-std=c99")
WARNING_FLAGS = ("-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Werror")
"""For the generated model and the runtime; the vendored SUNDIALS and musl files compile with their own defaults."""
LIBRARY_CACHE = Path(__file__).parents[1] / "build" / "third-party"
ZIP_DATE = (2020, 1, 1, 0, 0, 0)
"""Date of every archive member, so that equal contents give equal FMU bytes."""


def _run(command: list[str], where: str, cwd: Path) -> None:
    result = subprocess.run(command, capture_output=True, text=True, cwd=cwd)
    if result.returncode != 0:
        errors = [line for line in result.stderr.splitlines() if "error" in line][:5] or result.stderr.splitlines()[:5]
        raise BuildError(where, f"{OWN_FAULT}: the C compiler refused the generated code:\n  " + "\n  ".join(errors),
                         REPORT)


@functools.cache
def _compiler_version(compiler: str) -> str:
    return subprocess.run([compiler, "--version"], capture_output=True, text=True).stdout


def _third_party_archive(platform: Platform, sources_dir: Path, cache_dir: Path) -> Path:
    """The static archive of the SUNDIALS and libm files for ``platform``, compiled once per digest."""
    hasher = hashlib.sha256(" ".join((_compiler_version(platform.compiler), *platform.compile_flags,
                                      *OPTIMIZATION)).encode())
    for name in THIRD_PARTY_SOURCES:
        hasher.update(name.encode())
    for path in sorted(p for d in (SUNDIALS_DIR, LIBM_DIR) for p in d.rglob("*") if p.is_file()) + [GLIBC_SYMBOLS_HEADER]:
        hasher.update(path.read_bytes())
    archive = cache_dir / f"third-party-{platform.name}-{hasher.hexdigest()[:16]}.a"
    if archive.is_file():
        return archive
    cache_dir.mkdir(parents=True, exist_ok=True)
    objects_dir = Path(tempfile.mkdtemp(prefix=f".objects-{platform.name}-", dir=cache_dir))
    try:
        def compile_one(name: str) -> Path:
            obj = objects_dir / (name.replace("/", "_").removesuffix(".c") + ".o")
            _run([platform.compiler, "-c", *OPTIMIZATION, *platform.compile_flags, "-I.", "-o", str(obj), name],
                 f"SUNDIALS and libm for {platform.name}", sources_dir)
            return obj
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
            objects = list(pool.map(compile_one, THIRD_PARTY_SOURCES))
        partial = objects_dir / archive.name
        _run([platform.archiver, "rcs", str(partial), *map(str, objects)], f"SUNDIALS and libm for {platform.name}",
             sources_dir)
        os.replace(partial, archive)
    finally:
        shutil.rmtree(objects_dir, ignore_errors=True)
    return archive


def _runtime_objects(platform: Platform, sources_dir: Path, cache_dir: Path) -> list[Path]:
    """The runtime's objects for ``platform``, compiled once per digest (of the compiler, its flags and
    every shared file of sources/: the runtime includes only those, never the model's C)."""
    hasher = hashlib.sha256(" ".join((_compiler_version(platform.compiler), *platform.compile_flags,
                                      *OPTIMIZATION, *WARNING_FLAGS)).encode())
    for name, path in sorted(shared_files().items()):
        hasher.update(name.encode() + path.read_bytes())
    hasher.update(GLIBC_SYMBOLS_HEADER.read_bytes())
    directory = cache_dir / f"runtime-{platform.name}-{hasher.hexdigest()[:16]}"
    objects = [directory / name.replace(".c", ".o") for name in RUNTIME_SOURCES]
    if all(o.is_file() for o in objects):
        return objects
    cache_dir.mkdir(parents=True, exist_ok=True)
    partial = Path(tempfile.mkdtemp(prefix=f".runtime-{platform.name}-", dir=cache_dir))
    try:
        for name in RUNTIME_SOURCES:
            # compiled in sources/ under the name it has there, exactly as a one-step build compiles it
            _run([platform.compiler, "-c", *OPTIMIZATION, *platform.compile_flags, *WARNING_FLAGS, "-I.",
                  "-o", str(partial / name.replace(".c", ".o")), name], f"the FMU runtime for {platform.name}",
                 sources_dir)
        try:
            os.replace(partial, directory)
        except OSError:
            pass          # another build cached the same objects meanwhile: theirs are equal
    finally:
        shutil.rmtree(partial, ignore_errors=True)
    return objects


def compile_binary(platform: Platform, sources_dir: Path, model_identifier: str, output: Path, where: str) -> None:
    """Compile the model of ``sources_dir`` for ``platform`` and link it with the runtime's objects (cached)
    into ``output``."""
    archive = _third_party_archive(platform, sources_dir, LIBRARY_CACHE)
    runtime = _runtime_objects(platform, sources_dir, LIBRARY_CACHE)
    _run([platform.compiler, "-shared", *OPTIMIZATION, *platform.compile_flags, *WARNING_FLAGS, "-I.",
          "-o", str(output), model_source_name(model_identifier), *map(str, runtime), str(archive),
          *platform.link_flags], where, sources_dir)


def write_fmu(destination: Path, model_description: bytes, binaries: dict[str, Path], sources_dir: Path,
              documentation: str) -> None:
    """Pack the FMU (modelDescription.xml, binaries/<platform>/..., sources/, documentation/) and move
    it to ``destination`` in one rename. ``binaries`` maps FMI platform names to shared libraries."""
    destination.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{destination.stem}-", suffix=".fmu.part", dir=destination.parent)
    os.close(handle)

    def add(archive: zipfile.ZipFile, name: str, data: bytes) -> None:
        member = zipfile.ZipInfo(name, ZIP_DATE)
        member.compress_type = zipfile.ZIP_DEFLATED
        member.external_attr = 0o644 << 16
        archive.writestr(member, data)

    try:
        with zipfile.ZipFile(temporary, "w") as archive:
            add(archive, "modelDescription.xml", model_description)
            for platform_name, library in binaries.items():
                add(archive, f"binaries/{platform_name}/{library.name}", library.read_bytes())
            for path in sorted(p for p in sources_dir.rglob("*") if p.is_file()):
                add(archive, f"sources/{path.relative_to(sources_dir).as_posix()}", path.read_bytes())
            add(archive, "documentation/index.html", documentation.encode())
            for name in SUNDIALS_NOTICES:
                add(archive, f"documentation/licenses/SUNDIALS-{name}.txt", (SUNDIALS_DIR / name).read_bytes())
            add(archive, "documentation/licenses/musl-COPYRIGHT.txt", (LIBM_DIR / "COPYRIGHT").read_bytes())
        os.chmod(temporary, 0o644)
        os.replace(temporary, destination)
    finally:
        if os.path.exists(temporary):
            os.unlink(temporary)
