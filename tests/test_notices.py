"""The licence texts THIRD_PARTY_NOTICES.md carries are those of the code it covers, character for
character, and every licence file an FMU ships is among them."""

from __future__ import annotations

import re
import zipfile
from pathlib import Path

import pytest

from modelica_compiler.sources import FMI_HEADERS, FMI_HEADERS_DIR, LIBM_DIR, SUNDIALS_DIR
from orchestrator.paths import FMU_DIRECTORY

REPOSITORY = Path(__file__).resolve().parent.parent
NOTICES = (REPOSITORY / "THIRD_PARTY_NOTICES.md").read_text()


def carried_texts() -> list[str]:
    """The fenced ```text blocks of THIRD_PARTY_NOTICES.md."""
    return re.findall(r"^```text\n(.*?)\n```$", NOTICES, re.S | re.M)


@pytest.mark.parametrize("licence", [SUNDIALS_DIR / "LICENSE", SUNDIALS_DIR / "NOTICE", LIBM_DIR / "COPYRIGHT"],
                         ids=lambda p: f"{p.parent.name}/{p.name}")
def test_each_vendored_licence_is_carried_whole(licence):
    assert licence.read_text().rstrip("\n") in carried_texts()


@pytest.mark.parametrize("header", FMI_HEADERS)
def test_the_fmi_headers_licence_is_the_one_carried(header):
    fmi_text, = [t for t in carried_texts() if "Modelica Association Project" in t]
    comment = (FMI_HEADERS_DIR / header).read_text()
    flattened = " ".join(comment.split())
    # The header carries it inside a C comment, indented; compare word for word.
    assert " ".join(fmi_text.split()[fmi_text.split().index("Redistribution"):]) in flattened


def test_every_licence_file_an_fmu_ships_is_carried():
    fmu = FMU_DIRECTORY / "EMB.fmu"
    assert fmu.is_file(), f"{fmu} is missing: run make fmus"
    with zipfile.ZipFile(fmu) as archive:
        shipped = [n for n in archive.namelist() if n.startswith("documentation/licenses/")]
        assert shipped
        for name in shipped:
            assert archive.read(name).decode().rstrip("\n") in carried_texts(), name
