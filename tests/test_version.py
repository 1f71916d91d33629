"""One version everywhere: pyproject.toml, the FMUs' modelDescription.xml, the Modelica library
(``version`` and ``versionDate``), CITATION.cff and the newest entry of CHANGELOG.md."""

from __future__ import annotations

import re
import tomllib
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

from orchestrator.fmi.build import MAKE_FMUS_TARGETS, PRODUCER
from orchestrator.paths import FMU_DIRECTORY

REPOSITORY = Path(__file__).resolve().parent.parent
VERSION = tomllib.loads((REPOSITORY / "pyproject.toml").read_text())["project"]["version"]
PACKAGE_MO = (REPOSITORY / "modelica" / "BrakeByWire" / "package.mo").read_text()


def newest_changelog_entry() -> tuple[str, str]:
    """(version, date) of CHANGELOG.md's first '## [X.Y.Z] - YYYY-MM-DD' heading."""
    match = re.search(r"^## \[(\d+\.\d+\.\d+)\] - (\d{4}-\d\d-\d\d)$", (REPOSITORY / "CHANGELOG.md").read_text(), re.M)
    assert match, "CHANGELOG.md has no '## [X.Y.Z] - YYYY-MM-DD' entry"
    return match.group(1), match.group(2)


def modelica_annotation(name: str) -> str:
    match = re.search(rf'\b{name}="([^"]*)"', PACKAGE_MO)
    assert match, f"modelica/BrakeByWire/package.mo has no {name} annotation"
    return match.group(1)


def citation_field(name: str) -> str:
    match = re.search(rf'^{name}: "([^"]*)"$', (REPOSITORY / "CITATION.cff").read_text(), re.M)
    assert match, f"CITATION.cff has no {name}"
    return match.group(1)


def test_the_version_is_a_release_number():
    assert re.fullmatch(r"\d+\.\d+\.\d+", VERSION), VERSION


def test_the_fmus_producer_carries_pyprojects_version():
    assert PRODUCER.version == VERSION


def test_the_modelica_library_carries_the_version_and_the_changelogs_date():
    version, date = newest_changelog_entry()
    assert (modelica_annotation("version"), modelica_annotation("versionDate")) == (VERSION, date)
    assert version == VERSION


def test_citation_cites_this_version():
    assert (citation_field("version"), citation_field("date-released")) == (VERSION, newest_changelog_entry()[1])


@pytest.mark.parametrize("target", MAKE_FMUS_TARGETS, ids=lambda t: t.name)
def test_every_built_fmu_carries_the_version(target):
    # make test builds the FMUs first (the Makefile's test target depends on fmus).
    fmu = FMU_DIRECTORY / f"{target.name}.fmu"
    assert fmu.is_file(), f"{fmu} is missing: run make fmus"
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    assert root.get("version") == VERSION, f"{fmu.name} says {root.get('version')}: make fmus rebuilds it"
