"""The repository stands on its own: no tracked file points at a file outside it.

A clone has nothing beside it, so a path that leaves the repository (``../``), an absolute path of
the machine it was written on, or the read-only reference folder the project was started from is a
dead link for every other reader. Links inside the repository (relative paths, ``modelica://``
URIs) and citations (a DOI) are fine.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parent.parent

OUTSIDE = (
    (re.compile(r"(?<![\w.])\.\./"), "a relative path that leaves the repository"),
    (re.compile(r"\bshared/(reference|paper|tools)\b"), "the project's reference folder, which a clone does not have"),
    (re.compile(r"(?<![\w.:])/(work|home|tmp|root|Users)/"), "an absolute path of one machine"),
    (re.compile(r"\bpaper-errata\.md\b"), "the reference folder's errata file (docs/paper-readings.md here)"),
)


def tracked_text_files() -> list[Path]:
    names = subprocess.run(["git", "ls-files", "-z"], cwd=REPOSITORY, check=True, capture_output=True).stdout
    files = [REPOSITORY / name for name in names.decode().split("\0") if name]
    # This file quotes the references it catches.
    return [f for f in files if f.is_file() and b"\0" not in f.read_bytes()[:4096] and f != Path(__file__).resolve()]


def outside_references(text: str) -> list[tuple[int, str, str]]:
    """(line number, line, why) of every reference to a file outside the repository."""
    found = []
    for number, line in enumerate(text.splitlines(), start=1):
        for pattern, why in OUTSIDE:
            if pattern.search(line):
                found.append((number, line.strip(), why))
    return found


def test_the_check_finds_outside_references():
    # What the repository held before docs/ existed; each line must be caught.
    for line in ("see shared/reference/parameters.md", "`../shared/tools/fmuCheck.linux64`",
                 "the corrected A11 of paper-errata.md", "open /work/main/README.md"):
        assert outside_references(line), line
    for line in ("see docs/parameters.md", "modelica://BrakeByWire/Resources/Images/EHB.svg",
                 "https://doi.org/10.3390/en15020634", "a shared library", "docs/toolchain.md"):
        assert not outside_references(line), line


@pytest.mark.parametrize("path", tracked_text_files(), ids=lambda p: str(p.relative_to(REPOSITORY)))
def test_no_file_points_outside_the_repository(path):
    found = outside_references(path.read_text(errors="replace"))
    assert not found, "\n".join(f"{path.relative_to(REPOSITORY)}:{n}: {why}: {line}" for n, line, why in found)


def test_docs_links_resolve():
    """Every relative Markdown link of README.md and docs/ names a file of the repository."""
    link = re.compile(r"\]\(([^)#\s]+)\)")
    for page in [REPOSITORY / "README.md", *sorted((REPOSITORY / "docs").rglob("*.md"))]:
        for target in link.findall(page.read_text()):
            if re.match(r"[a-z]+:", target):
                continue
            assert (page.parent / target).exists(), f"{page.relative_to(REPOSITORY)} links to missing {target}"
