"""The sources/ folder of an FMU: everything needed to compile its binary on another platform.

Layout (paths relative to sources/, which is the one include directory a build needs, as FMI 2.0
importers such as FMPy assume):

* ``<modelIdentifier>.c``: the generated model;
* the shared runtime of ``runtime/`` (the FMI 2.0 functions, the CVODE driver, the loop solver,
  the sample clocks) and the FMI 2.0 headers;
* the CVODE subset of SUNDIALS 7.1.1 (``sundials/README.md``): its public headers in ``cvode/``,
  ``nvector/``, ``sundials/``, ``sunlinsol/``, ``sunmatrix/``, ``sunnonlinsol/``, its sources and
  private headers in ``sundials/src/``, its LICENSE and NOTICE in ``sundials/``;
* musl's pow, exp, log, sin, cos and tan in ``libm/`` (``libm/README.md``), so that every platform
  computes them alike;
* ``CMakeLists.txt``, which builds the shared library into ``binaries/<platform>``.

``<SourceFiles>`` of modelDescription.xml lists the .c files, the model's first.
"""
from __future__ import annotations

from pathlib import Path

import fmpy

PACKAGE_DIR = Path(__file__).parent
RUNTIME_DIR = PACKAGE_DIR / "runtime"
SUNDIALS_DIR = PACKAGE_DIR / "sundials"
"""The vendored CVODE subset: include/ (public headers), src/ (sources, private headers), LICENSE, NOTICE."""
FMI_HEADERS_DIR = Path(fmpy.__file__).parent / "c-code"
FMI_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")
RUNTIME_SOURCES = ("fmi2_runtime.c", "cosim_cvode.c", "loop_solver.c", "samples.c", "events.c", "fmu_state.c")
SUNDIALS_SOURCE_PREFIX = "sundials/src/"
SUNDIALS_SOURCES = tuple(SUNDIALS_SOURCE_PREFIX + p.name for p in sorted((SUNDIALS_DIR / "src").glob("*.c")))
"""The SUNDIALS .c files, as paths in sources/ (compiled once per platform into an archive)."""
SUNDIALS_NOTICES = ("LICENSE", "NOTICE")
LIBM_DIR = PACKAGE_DIR / "libm"
"""musl's pow, exp, log, sin, cos, tan with the helpers they need; COPYRIGHT (MIT)."""
LIBM_SOURCES = tuple(f"libm/{p.name}" for p in sorted(LIBM_DIR.glob("*.c")))
THIRD_PARTY_SOURCES = SUNDIALS_SOURCES + LIBM_SOURCES
"""The .c files that are the same for every model (compiled once per platform into an archive)."""


def model_source_name(model_identifier: str) -> str:
    return f"{model_identifier}.c"


def source_files(model_identifier: str) -> list[str]:
    """The files of ``<SourceFiles>``: every .c file of sources/ (paths relative to it)."""
    return [model_source_name(model_identifier), *RUNTIME_SOURCES, *THIRD_PARTY_SOURCES]


def shared_files() -> dict[str, Path]:
    """Path in sources/ -> file in this repository, for everything but the model and CMakeLists.txt."""
    files = {p.name: p for p in sorted(RUNTIME_DIR.iterdir()) if p.suffix in (".c", ".h")}
    files.update({name: FMI_HEADERS_DIR / name for name in FMI_HEADERS})
    for path in sorted((SUNDIALS_DIR / "include").rglob("*.h")):
        files[path.relative_to(SUNDIALS_DIR / "include").as_posix()] = path
    for path in sorted((SUNDIALS_DIR / "src").iterdir()):
        files[SUNDIALS_SOURCE_PREFIX + path.name] = path
    for name in (*SUNDIALS_NOTICES, "README.md"):
        files[f"sundials/{name}"] = SUNDIALS_DIR / name
    for path in sorted(LIBM_DIR.iterdir()):
        files[f"libm/{path.name}"] = path
    return files


def cmake_lists(model_identifier: str) -> str:
    """CMakeLists.txt of sources/: the shared library, installed into binaries/<FMI 2.0 platform> beside sources/."""
    listed = "\n".join(f"  {name}" for name in source_files(model_identifier))
    return f"""\
# Builds the FMU's binary from these sources: the model, BrakeByWire's FMI 2.0 runtime, CVODE
# (SUNDIALS 7.1.1, BSD-3-Clause: sundials/LICENSE) and musl's pow, exp, log, sin, cos and tan
# (MIT: libm/COPYRIGHT). Any C99 compiler; for example
#   cmake -S sources -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build --config Release
#   cmake --install build --config Release   # into binaries/<platform> beside sources/
cmake_minimum_required(VERSION 3.15)
project({model_identifier} C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
# A self-contained DLL on Windows: the C runtime linked in with MSVC, libgcc with MinGW.
set(CMAKE_MSVC_RUNTIME_LIBRARY "MultiThreaded$<$<CONFIG:Debug>:Debug>")

add_library({model_identifier} SHARED
{listed}
)
target_include_directories({model_identifier} PRIVATE ${{CMAKE_CURRENT_SOURCE_DIR}})
set_target_properties({model_identifier} PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden)
if(MSVC)
  target_compile_definitions({model_identifier} PRIVATE _CRT_SECURE_NO_WARNINGS)
elseif(MINGW)
  target_link_options({model_identifier} PRIVATE -static -static-libgcc)
endif()
if(UNIX)
  target_link_libraries({model_identifier} PRIVATE m)
endif()

# FMI 2.0 platform folder of this machine.
if(WIN32)
  set(FMI_PLATFORM win)
elseif(APPLE)
  set(FMI_PLATFORM darwin)
else()
  set(FMI_PLATFORM linux)
endif()
if(CMAKE_SIZEOF_VOID_P EQUAL 8)
  string(APPEND FMI_PLATFORM 64)
else()
  string(APPEND FMI_PLATFORM 32)
endif()
# The unpacked FMU: the folder that holds sources/.
get_filename_component(FMU_ROOT "${{CMAKE_CURRENT_SOURCE_DIR}}" DIRECTORY)
install(TARGETS {model_identifier}
  LIBRARY DESTINATION ${{FMU_ROOT}}/binaries/${{FMI_PLATFORM}}
  RUNTIME DESTINATION ${{FMU_ROOT}}/binaries/${{FMI_PLATFORM}})
"""


def stage_sources(directory: Path, model_identifier: str, model_c: str) -> None:
    """Write the complete sources/ tree into ``directory``."""
    directory.mkdir(parents=True, exist_ok=True)
    for name, path in shared_files().items():
        target = directory / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(path.read_bytes())
    (directory / model_source_name(model_identifier)).write_text(model_c)
    (directory / "CMakeLists.txt").write_text(cmake_lists(model_identifier))
