"""The Python SDIRK3 (orchestrator.physics.stiff, the reference plant of closed_loop.run) and the
kernel's (orchestrator/loop/fastloop/c/sdirk.c, fastloop.run) give up on a failing step at one limit,
stiff.MAX_SPLITS halvings, and say so with the same ClosedLoopFailure.

A Newton tolerance of zero makes every step fail (no correction is below zero), so both integrators
halve the first step until the limit: a few hundred right-hand-side evaluations, not a stiff crawl.
The kernel reads the limit and the tolerance from stiff at each run (loop.py puts them in its
problem structure), so patching stiff alone moves both integrators.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from orchestrator import ACTUATORS
from orchestrator.fmi.plant import FMU_DIRECTORY
from orchestrator.errors import ClosedLoopFailure
from orchestrator.loop import closed_loop, fastloop, plants
from orchestrator.physics import stiff
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.scenarios import SCENARIOS
from orchestrator.control.discrete import CONTROL_RATE


@pytest.fixture(scope="module")
def actuator_fmus():
    missing = [a for a in ACTUATORS if not (FMU_DIRECTORY / f"{a}.fmu").is_file()]
    if missing:
        pytest.fail(f"actuator FMUs {missing} missing: run `make fmus`")


@pytest.mark.parametrize("max_splits", [stiff.MAX_SPLITS, 3])
@pytest.mark.parametrize("actuator", ACTUATORS)
def test_a_step_that_cannot_converge_fails_alike_in_both_integrators(actuator_fmus, monkeypatch, actuator,
                                                                     max_splits):
    monkeypatch.setattr(stiff, "MAX_SPLITS", max_splits)
    monkeypatch.setattr(stiff, "TOLERANCE", 0.0)        # what the kernel gets
    plant = plants.ReferencePlant(actuator)
    plant.integrator.tol = 0.0                          # the reference plant's integrator, built already
    p, scenario = parameter_set(actuator), SCENARIOS["step"]
    with pytest.raises(ClosedLoopFailure) as python:
        closed_loop.run(actuator, p, scenario, plant=plant)
    with pytest.raises(ClosedLoopFailure) as kernel:
        fastloop.run(actuator, p, scenario)
    smallest = 1.0 / CONTROL_RATE / 2**max_splits
    assert str(python.value) == (f"{actuator} plant integration failed at t = 0.0000 s: implicit stages do not "
                                 f"converge (step {smallest:.3g} s, split {max_splits} times)")
    assert str(kernel.value) == str(python.value)


def test_the_readme_quotes_the_limit():
    """The README's list of closed-loop failures quotes MAX_SPLITS: a change of it changes that sentence too."""
    readme = (Path(__file__).parents[1] / "README.md").read_text()
    assert f"still fails after {stiff.MAX_SPLITS} halvings (`MAX_SPLITS`" in " ".join(readme.split())
