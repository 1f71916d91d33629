"""FMU builds the tests share: each built once, however many test modules and pytest-xdist workers
use it, into a directory of its own where later runs find it up to date."""

from __future__ import annotations

import fcntl
import os
from pathlib import Path

from orchestrator.fmi.build import Target, build_fmus
from orchestrator.paths import BUILD_DIRECTORY

TEST_FMU_DIRECTORY = BUILD_DIRECTORY / "test-fmus"
"""Where the test libraries' FMUs go (build/ is the checkout's scratch directory, ignored by git)."""


def build_once(targets: list[Target], library: Path, directory: Path) -> dict[str, Path]:
    """:func:`build_fmus` under an exclusive lock on ``directory``.

    Session and module scopes are per process, so two pytest-xdist workers wanting the same FMUs
    would each build them; with the lock the second waits for the first and finds its build stamps
    up to date (the check reads the sources' digests: 0.6 s measured for the nine FMUs of `make fmus`).
    """
    directory.mkdir(parents=True, exist_ok=True)
    descriptor = os.open(directory, os.O_RDONLY)
    try:
        fcntl.flock(descriptor, fcntl.LOCK_EX)
        return build_fmus(targets, library, directory)
    finally:
        os.close(descriptor)     # releases the lock


def build_test_library(targets: list[Target], library: Path) -> dict[str, Path]:
    """A test library's FMUs, in build/test-fmus/<library>."""
    return build_once(targets, library, TEST_FMU_DIRECTORY / library.name)
