"""The platforms the embedded back end compiles FMU binaries for, and their toolchains.

``linux64`` is compiled with the machine's gcc, ``win64`` cross-compiled with Debian's mingw-w64
(``x86_64-w64-mingw32-gcc``, win32 thread model) and linked statically, so the DLL imports nothing
but Windows' own KERNEL32.dll and msvcrt.dll. ``make fmus PLATFORMS=linux64,win64`` chooses.
"""
from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

from modelica_compiler.errors import BuildError

GLIBC_SYMBOLS_HEADER = Path(__file__).parent / "glibc_symbols.h"


@dataclass(frozen=True)
class Platform:
    """One FMI 2.0 platform: where its binary goes in the FMU and how it is compiled."""

    name: str
    """FMI 2.0 platform folder under binaries/ (linux64, win64)."""
    compiler: str
    """C compiler executable."""
    archiver: str
    """``ar`` of the same toolchain (for the SUNDIALS archive)."""
    extension: str
    """Shared library suffix (.so, .dll)."""
    debian_package: str
    """Debian package that provides ``compiler``."""
    compile_flags: tuple[str, ...]
    """Flags of every compilation (objects and the shared library)."""
    link_flags: tuple[str, ...]
    """Flags after the inputs of the shared library's link."""


LINUX64 = Platform(
    "linux64", "gcc", "ar", ".so", "gcc",
    ("-fPIC", "-fvisibility=hidden", "-include", str(GLIBC_SYMBOLS_HEADER)),
    ("-s", "-Wl,--no-undefined", "-Wl,--exclude-libs,ALL", "-lm"))
WIN64 = Platform(
    "win64", "x86_64-w64-mingw32-gcc", "x86_64-w64-mingw32-ar", ".dll", "gcc-mingw-w64-x86-64-win32",
    (), ("-s", "-static", "-static-libgcc"))
PLATFORMS = {p.name: p for p in (LINUX64, WIN64)}
DEFAULT_PLATFORMS = (LINUX64, WIN64)
"""What ``make fmus`` builds when PLATFORMS is not given."""


def parse_platforms(text: str) -> tuple[Platform, ...]:
    """Platforms of a comma-separated list such as 'linux64,win64'; BuildError naming an unknown one."""
    names = [n.strip() for n in text.split(",") if n.strip()]
    if not names:
        raise BuildError("PLATFORMS", "no platform given", f"use a comma-separated list of {', '.join(PLATFORMS)}")
    unknown = [n for n in names if n not in PLATFORMS]
    if unknown:
        raise BuildError("PLATFORMS", f"unknown platform {', '.join(repr(n) for n in unknown)}",
                         f"use a comma-separated list of {', '.join(PLATFORMS)} (FMI 2.0 platform names)")
    return tuple(PLATFORMS[n] for n in dict.fromkeys(names))


def check_toolchains(platforms: tuple[Platform, ...]) -> None:
    """BuildError naming the Debian package to install when a platform's compiler or archiver is missing."""
    for platform in platforms:
        for tool in (platform.compiler, platform.archiver):
            if shutil.which(tool) is None:
                others = ",".join(p.name for p in platforms if p is not platform)
                raise BuildError(f"platform {platform.name}", f"{tool} is not installed",
                                 f"install Debian's {platform.debian_package} (`make fmus` does it when run as "
                                 f"root: apt-get install {platform.debian_package})"
                                 + (f", or build without {platform.name}: PLATFORMS={others}" if others else ""))
