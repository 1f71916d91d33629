"""Plant objects are safe to misuse: close twice, use after close, 1,000 open/close cycles, a
foreign or damaged FMU; temporary files are removed by every path that unpacks an FMU."""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import pytest

from orchestrator.loop import fmu_loop
from orchestrator.loop.closed_loop import run
from orchestrator.fmi.archive import TEMPORARY_PREFIX, FMUFileError, check_fmu
from orchestrator.fmi.plant import FMU_DIRECTORY, FMUPlant
from modelica_compiler.harness import cosimulate
from orchestrator.fmi.linearize import OperatingPoint, linearize
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.scenarios import Scenario, scenario


@pytest.fixture(autouse=True)
def private_temporary_directory(tmp_path, monkeypatch):
    """Temporary files of these tests in a directory of their own (other processes share /tmp)."""
    directory = tmp_path / "tmp"
    directory.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(directory))
    return directory


def _leftovers() -> dict[str, int]:
    """Temporary files and directories, open file descriptors and mapped FMU libraries of this process."""
    maps = Path("/proc/self/maps").read_text().splitlines()
    return {"temporary": len(os.listdir(tempfile.gettempdir())), "descriptors": len(os.listdir("/proc/self/fd")),
            "mapped libraries": sum(TEMPORARY_PREFIX in line for line in maps)}


def test_close_twice_and_use_after_close_raise_no_crash():
    plant = FMUPlant("EMB")
    plant.reset(parameter_set("EMB", "initial"))
    plant.close()
    plant.close()           # was a segmentation fault (FMPy had unloaded the library)
    for use in (lambda: plant.reset(parameter_set("EMB", "initial")), lambda: plant.do_step(1e-4),
                plant.measurements, lambda: plant.set_inputs({"V_in": 1.0})):
        with pytest.raises(RuntimeError, match="EMB.fmu instance is closed"):
            use()
    with pytest.raises(RuntimeError, match="closed"):
        run("EMB", parameter_set("EMB", "initial"), scenario("step"), plant=plant)


def test_a_thousand_open_close_cycles_leave_nothing_behind():
    FMUPlant("EHB").close()         # first use loads what stays loaded (FMPy, ctypes types)
    before = _leftovers()
    for _ in range(1000):
        plant = FMUPlant("EHB")
        plant.close()
    assert _leftovers() == before   # measured: 38 ms per cycle, nothing left


def test_every_path_that_unpacks_an_fmu_removes_it():
    before = _leftovers()
    fmu_loop.run("EHB", parameter_set("EHB", "initial"), Scenario("short step", duration=0.01))
    cosimulate(FMU_DIRECTORY / "EHB.fmu", lambda t: {"u_b": 0.0, "u_d": 0.0}, 0.01)
    linearize(FMU_DIRECTORY / "EHB.fmu", {}, OperatingPoint({}, {"u_b": 0.0, "u_d": 0.0}), ["F_cl"])
    assert _leftovers() == before


def test_a_foreign_fmu_is_refused_before_it_runs(tmp_path):
    foreign = tmp_path / "EMB.fmu"
    shutil.copy(FMU_DIRECTORY / "EWB.fmu", foreign)
    with pytest.raises(FMUFileError, match=r"EMB.fmu: the FMU is of model BrakeByWire.Actuators.EWB, not "
                                           r"BrakeByWire.Actuators.EMB; `make fmus` rebuilds it"):
        FMUPlant("EMB", fmu=foreign)        # ran the EWB with EMB parameters: 6.33 J without a word
    from orchestrator.loop import fastloop
    with pytest.raises(FMUFileError, match="not BrakeByWire.Actuators.EMB"):
        fastloop.run("EMB", parameter_set("EMB", "initial"), scenario("step"), fmu=foreign)
