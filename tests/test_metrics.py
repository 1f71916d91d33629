"""Metrics and scenarios on hand-made signals whose answers are known."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from orchestrator.loop.closed_loop import ClosedLoopRun
from orchestrator.loop.metrics import metrics
from orchestrator.physics.scenarios import SCENARIOS, scenario


def _run(F, V, I, P=None, E=None):
    t = np.arange(len(F)) * 0.1
    P = np.asarray(V) * np.asarray(I) if P is None else P
    frame = pd.DataFrame({"time [s]": t, "F_cl [N]": F, "V_in [V]": V, "I_m [A]": I, "P_usage [W]": P,
                          "E_usage [J]": np.zeros(len(F)) if E is None else E})
    return ClosedLoopRun("EMB", SCENARIOS["step"], frame)


def test_settling_overshoot_and_power():
    F = [0, 5e3, 10.5e3, 10.3e3, 10.1e3, 9.9e3, 10e3]
    m = metrics(_run(F, [1] * 7, [2] * 7))
    assert m.settling_time_s == pytest.approx(0.4)      # 10.3 kN at 0.3 s is the last sample outside
    assert m.overshoot_pct == pytest.approx(5.0)
    assert m.max_power_W == pytest.approx(2.0)


def test_never_settled_is_infinite_and_no_overshoot_is_zero():
    m = metrics(_run([0, 2e3, 4e3, 9e3], [1] * 4, [1] * 4))
    assert math.isinf(m.settling_time_s) and m.overshoot_pct == 0.0


def test_regenerated_energy_is_not_credited_in_E_drawn():
    # 1 V over 0.1 s at 2 A, then -1 V at 2 A (returned to the supply), then nothing.
    m = metrics(_run([1e4] * 4, [1, -1, 0, 0], [2, 2, 2, 2]))
    assert m.E_drawn_J == pytest.approx(0.2)


def test_scenarios():
    assert scenario("step").reference(0.0) == 10e3
    ramp = scenario("ramp")
    assert ramp.reference(0.25) == pytest.approx(2.5e3) and ramp.reference(1.5) == 10e3
    assert ramp.duration == scenario("step").duration == 2.0


def test_E_drawn_holds_the_voltage_and_averages_the_current_over_each_sample():
    # V held over each 0.1 s sample, I continuous: 2 V (1 A + 0 A)/2 + 2 V (0 A + 3 A)/2 = 0.4 J
    m = metrics(_run([1e4] * 3, [2, 2, 0], [1, 0, 3]))
    assert m.E_drawn_J == pytest.approx(0.4, rel=1e-12)


def test_energies_are_the_final_values_of_the_plant_integral_and_EHB_draws_what_it_uses():
    run = _run([1e4] * 3, [0, 0, 0], [0, 0, 0], P=[0.0, 10.0, 20.0], E=[0.0, 1.0, 3.0])
    assert metrics(run).E_usage_J == 3.0
    ehb = ClosedLoopRun("EHB", run.scenario, run.frame)
    assert metrics(ehb).E_drawn_J == 3.0         # valve losses are never negative: E_drawn is E_usage


def test_settling_band_edge_is_inside_and_always_inside_settles_at_zero():
    assert metrics(_run([0, 9.8e3, 1e4], [0] * 3, [0] * 3)).settling_time_s == pytest.approx(0.1)
    assert metrics(_run([1e4] * 3, [0] * 3, [0] * 3)).settling_time_s == 0.0
