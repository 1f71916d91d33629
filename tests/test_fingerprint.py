"""The fingerprint of what scores a point comes from the import graph: every module a computation
loads is in it, an edit of such a module changes it, an edit of a module that scores nothing does not."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from orchestrator.fmi.plant import FMU_DIRECTORY
from orchestrator.studies import objectives
from orchestrator.studies.fingerprint import ROOT, fingerprint, scoring_files, scoring_modules
from orchestrator.studies.vehicle import cases

VEHICLE = (cases.__name__,)
OBJECTIVES = objectives.SCORING_ENTRIES
KERNEL_FEEDERS = ("orchestrator/physics/stiff.py", "orchestrator/loop/frame.py", "orchestrator/physics/reference.py",
                  "orchestrator/loop/fastloop/loop.py", "orchestrator/loop/fastloop/c/loop.c",
                  "orchestrator/loop/fastloop/c/kernel.h", "orchestrator/control/slip.py")

# Run in a fresh interpreter: what a computation loads (function-local imports included) is what it uses.
LOADED = """
import json, sys
{run}
print(json.dumps(sorted(m for m in sys.modules if m == "orchestrator" or m.startswith("orchestrator."))))
"""
SHORT_STOP = """
from orchestrator.physics.stop import Stop
from orchestrator.studies.vehicle.cases import fast_runner, reference_runner
from orchestrator.physics.parameters import parameter_set
for runner in (fast_runner, reference_runner):
    runner("EMB", parameter_set("EMB", "paper_nl"), Stop(v_start=1.0, slip_control=True))
"""
BOTH_OBJECTIVES = """
from orchestrator.studies.objectives import objective
from orchestrator.physics.parameters import parameter_set
for kind in ("tf", "nonlinear"):
    objective(kind, "EMB")(parameter_set("EMB", "paper_nl"))
"""


def loaded_by(run: str) -> set[str]:
    out = subprocess.run([sys.executable, "-c", LOADED.format(run=run)], capture_output=True, text=True,
                         cwd=ROOT, check=True, timeout=300)
    return set(json.loads(out.stdout.splitlines()[-1]))


def names(entries) -> set[str]:
    return {str(p.relative_to(ROOT)) for p in scoring_files(entries)}


def test_every_module_that_feeds_the_vehicle_kernel_is_fingerprinted():
    assert set(KERNEL_FEEDERS) <= names(VEHICLE)


@pytest.mark.parametrize("entries, run", [(VEHICLE, SHORT_STOP), (OBJECTIVES, BOTH_OBJECTIVES)],
                         ids=["vehicle stop", "objectives"])
def test_every_module_a_computation_loads_is_fingerprinted(entries, run):
    missing = loaded_by(run) - scoring_modules(entries)
    assert not missing, f"loaded to compute, yet not in the fingerprint: {sorted(missing)}"


def test_modules_that_only_report_are_not_fingerprinted():
    for entries in (VEHICLE, OBJECTIVES):
        assert not {"orchestrator/studies/report.py", "orchestrator/studies/figures.py",
                    "orchestrator/studies/vehicle/study.py", "orchestrator/studies/vehicle/figures.py",
                    "orchestrator/bench/__init__.py"} & names(entries)


def edited(monkeypatch, relative: str) -> None:
    """Make ``relative`` (a path under the repository) read with one byte more."""
    target = ROOT / relative
    read = Path.read_bytes
    monkeypatch.setattr(Path, "read_bytes", lambda self: read(self) + (b"#" if self == target else b""))


FMUS = [FMU_DIRECTORY / "EMB.fmu"]


@pytest.mark.parametrize("entries", [VEHICLE, OBJECTIVES], ids=["vehicle", "objectives"])
@pytest.mark.parametrize("relative, counts", [
    ("orchestrator/physics/stiff.py", True), ("orchestrator/loop/frame.py", True),
    ("orchestrator/loop/fastloop/c/sdirk.c", True), ("modelica_compiler/runtime/dense_lu.h", True),
    ("orchestrator/studies/report.py", False), ("orchestrator/studies/pareto.py", False),
    ("orchestrator/fmi/ssp.py", False)])
def test_an_edit_changes_the_fingerprint_only_where_it_scores(monkeypatch, entries, relative, counts):
    before = fingerprint(entries, FMUS)
    edited(monkeypatch, relative)
    assert (fingerprint(entries, FMUS) != before) is counts


def test_an_fmu_counts_for_the_nonlinear_objective_only(monkeypatch):
    before = {kind: objectives.fingerprint(kind, "EMB") for kind in ("tf", "nonlinear")}
    edited(monkeypatch, str((FMU_DIRECTORY / "EMB.fmu").relative_to(ROOT)))
    assert objectives.fingerprint("tf", "EMB") == before["tf"]
    assert objectives.fingerprint("nonlinear", "EMB") != before["nonlinear"]


def test_a_corner_fmu_counts_for_the_vehicle_stops(monkeypatch):
    before = cases.fingerprint(FMU_DIRECTORY)
    edited(monkeypatch, str((FMU_DIRECTORY / "EWBCorner.fmu").relative_to(ROOT)))
    assert cases.fingerprint(FMU_DIRECTORY) != before
