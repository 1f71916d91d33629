"""The viscous energy bound, checked against our closed loops (they must respect it)."""

from __future__ import annotations

import pytest

from orchestrator.physics.bounds import minimum_viscous_energy, motor_angle_for_force
from orchestrator.physics.paper import paper_energy
from orchestrator.physics.parameters import parameter_set


def test_ewb_initial_needs_86_rad_and_33_J_at_least():
    p = parameter_set("EWB", "initial")
    assert motor_angle_for_force("EWB", p, 10e3) == pytest.approx(86.4, rel=2e-3)
    bound = minimum_viscous_energy("EWB", p, 10e3, 2.0)
    assert bound == pytest.approx(33.6, rel=3e-3)
    # The paper's EWB-initial ramp energy (Table 3) is below what D_m alone must dissipate.
    assert paper_energy("ramp", "EWB", "initial") < bound


def test_our_closed_loop_energies_respect_the_bound():
    from orchestrator.loop.closed_loop import run
    from orchestrator.loop.metrics import metrics
    from orchestrator.physics.scenarios import scenario

    p = parameter_set("EMB", "paper_tf")
    m = metrics(run("EMB", p, scenario("step")))
    assert m.E_usage_J > minimum_viscous_energy("EMB", p, 10e3, 2.0)


def test_the_bound_is_only_defined_for_motor_actuators():
    with pytest.raises(ValueError, match="EHB"):
        motor_angle_for_force("EHB", parameter_set("EHB", "initial"), 10e3)
