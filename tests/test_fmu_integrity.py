"""A damaged or foreign FMU: `make fmus` rebuilds it, and every loader refuses it before any long
work, naming the file and `make fmus`."""

from __future__ import annotations

import shutil
import time

import pytest

from orchestrator.studies import optimize
from orchestrator.fmi.archive import FMUFileError, check_fmu
from orchestrator.fmi.plant import FMU_DIRECTORY
from orchestrator.fmi.build import ACTUATOR_LIBRARY, ACTUATOR_TARGETS, build_target

DAMAGES = ["truncated", "flipped byte", "foreign under the right name"]
EMB = next(t for t in ACTUATOR_TARGETS if t.name == "EMB")


def _damage(path, how: str) -> None:
    data = path.read_bytes()
    if how == "truncated":
        data = data[: len(data) // 2]
    elif how == "flipped byte":
        data = bytearray(data)
        data[len(data) // 3] ^= 0xFF
        data = bytes(data)
    else:
        data = (FMU_DIRECTORY / "EWB.fmu").read_bytes()
    path.write_bytes(data)


@pytest.fixture
def fmus(built_fmus, tmp_path):
    """A copy of fmus/EMB.fmu with its build stamp (as `make fmus` left them)."""
    directory = tmp_path / "fmus"
    (directory / ".build").mkdir(parents=True)
    shutil.copy(FMU_DIRECTORY / "EMB.fmu", directory / "EMB.fmu")
    shutil.copy(FMU_DIRECTORY / ".build" / "EMB.json", directory / ".build" / "EMB.json")
    return directory


@pytest.mark.parametrize("damage", DAMAGES)
def test_a_damaged_fmu_is_named_with_make_fmus(fmus, damage):
    _damage(fmus / "EMB.fmu", damage)
    with pytest.raises(FMUFileError, match=r"fmus/EMB.fmu: the FMU is .*; `make fmus` rebuilds it"):
        check_fmu(fmus / "EMB.fmu", "BrakeByWire.Actuators.EMB")


@pytest.mark.parametrize("damage", DAMAGES)
def test_make_fmus_rebuilds_a_damaged_fmu(fmus, damage):
    assert build_target(EMB, ACTUATOR_LIBRARY, fmus, "embedded").status == "up to date"
    _damage(fmus / "EMB.fmu", damage)       # was "up to date", and make optimize then failed
    outcome = build_target(EMB, ACTUATOR_LIBRARY, fmus, "embedded")
    assert outcome.status == "built" and "the file was damaged" in outcome.detail
    assert check_fmu(fmus / "EMB.fmu", "BrakeByWire.Actuators.EMB").guid == \
        check_fmu(FMU_DIRECTORY / "EMB.fmu").guid
    assert build_target(EMB, ACTUATOR_LIBRARY, fmus, "embedded").status == "up to date"


def test_make_optimize_refuses_a_damaged_fmu_before_any_search(fmus, tmp_path, monkeypatch):
    _damage(fmus / "EMB.fmu", "truncated")
    monkeypatch.setattr(optimize, "fmu_path", lambda actuator: fmus / f"{actuator}.fmu")
    started = time.perf_counter()
    with pytest.raises(FMUFileError, match="EMB.fmu: the FMU is damaged: not a readable zip"):
        optimize.optimize(tmp_path / "results", quick=True, workers=1, actuators=("EMB",),
                                   progress=False)
    assert time.perf_counter() - started < 5
    assert not (tmp_path / "results" / "optimization_quick").exists()
