"""Where a run writes, checked before the run starts: a clear error now instead of a lost result later."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def _writable_directory(directory: Path, what: str) -> None:
    """``directory`` exists (created if missing) and this process may create files in it; ValueError otherwise."""
    for parent in (directory, *directory.parents):
        if parent.exists():
            if not parent.is_dir():
                raise ValueError(f"{what} {directory}: {parent} is a file, not a directory; choose another path")
            break
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise ValueError(f"{what} {directory} cannot be created ({err.strerror}); choose another path") from None
    try:        # a real write: permissions, a read-only file system, root's rights all count
        with tempfile.TemporaryFile(dir=directory):
            pass
    except OSError as err:
        raise ValueError(f"{what} {directory} is not writable ({err.strerror}); choose another path") from None


def check_output_file(path: Path | str) -> Path:
    """``path`` can be written as a file: not a directory, its directory (created if missing) writable."""
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"--output {path} is a directory; give a file name such as {path / 'run.csv'}")
    if path.exists():
        try:
            with path.open("a"):
                pass
        except OSError as err:
            raise ValueError(f"--output {path} exists and is not writable ({err.strerror}); "
                             f"choose another path") from None
    _writable_directory(path.parent if str(path.parent) else Path("."), "--output directory")
    return path


def check_output_directory(directory: Path | str) -> Path:
    """``directory`` exists or can be created, and is writable."""
    directory = Path(directory)
    _writable_directory(directory, "--output")
    return directory
