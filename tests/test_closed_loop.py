"""Closed loops with the reference plant: settling, recorded signals, failures, bad input."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from orchestrator.loop import closed_loop
from orchestrator.errors import ClosedLoopFailure
from orchestrator.loop.closed_loop import run
from orchestrator.loop.plants import ReferencePlant
from orchestrator.control import cascade
from orchestrator.physics.parameters import parameter_set
from orchestrator.loop.metrics import metrics
from orchestrator.physics.scenarios import SCENARIOS, scenario


@functools.cache
def initial_step(actuator: str):
    return run(actuator, parameter_set(actuator, "initial"), SCENARIOS["step"])


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_initial_step_settles_within_2_percent_inside_2_s(actuator):
    m = metrics(initial_step(actuator))
    assert m.settling_time_s < 2.0, m
    F = initial_step(actuator).frame["F_cl [N]"].to_numpy()
    assert abs(F[-1] - 10e3) < 200


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_recorded_signals_have_units_and_respect_the_limits(actuator):
    f = initial_step(actuator).frame
    assert all("[" in c and c.endswith("]") for c in f.columns)
    assert np.allclose(np.diff(f["time [s]"]), 50e-6)
    if actuator == "EHB":
        u_b, u_d = f["u_b [1]"].to_numpy(), f["u_d [1]"].to_numpy()
        assert np.all((u_b >= 0) & (u_b <= 1) & (u_d >= 0) & (u_d <= 1))
        closed = np.abs(f["F_ref [N]"] - f["F_cl [N]"]) < 100
        assert np.all(u_b[closed] == 0) and np.all(u_d[closed] == 0)       # Fig. 5
        assert np.allclose((u_b + u_d)[~closed], 1.0)
    else:
        assert np.max(np.abs(f["V_in [V]"])) <= 42.0
        assert np.max(np.abs(f["I_ref [A]"])) <= 25.0


TRAPEZOID_AGREEMENT = 1e-3
"""E_usage (the plant's own integral of P_usage) against the trapezoid rule over the recorded 50 us
samples, relative. Measured 8.4e-5 for the EMB (EHB 2.9e-5, EWB 1.0e-5): the trapezoid's own error on
that grid; the bound is about ten times."""


def test_energy_metrics_follow_the_recorded_power():
    result = initial_step("EMB")
    f = result.frame
    m = metrics(result)
    t, P = f["time [s]"].to_numpy(), f["P_usage [W]"].to_numpy()
    assert math.isclose(m.E_usage_J, np.trapezoid(P, t), rel_tol=TRAPEZOID_AGREEMENT)
    assert m.E_drawn_J >= m.E_usage_J - 1e-9
    # the peak from the motor's terminals (V_in I_m), not the P_usage column metrics.py reads
    V, I = f["V_in [V]"].to_numpy(), f["I_m [A]"].to_numpy()
    assert m.max_power_W == pytest.approx(np.max(V * I), rel=1e-12)


def test_current_saturation_engages_with_anti_windup():
    """A tighter current limit must clip I_ref; the loop still settles thanks to the anti-windup."""
    p = parameter_set("EMB", "initial")
    design = cascade.design("EMB", p)
    original = closed_loop.sampled_controllers

    def limited(d, rate):
        ctrls = original(d, rate)
        ctrls[1].lower, ctrls[1].upper = -6.0, 6.0
        return ctrls

    closed_loop.sampled_controllers = limited
    try:
        r = run("EMB", p, SCENARIOS["step"], controller_design=design)
    finally:
        closed_loop.sampled_controllers = original
    assert np.max(np.abs(r.frame["I_ref [A]"])) == pytest.approx(6.0)
    assert metrics(r).settling_time_s < 2.0


def test_divergence_is_reported_as_failure():
    """Current and speed controllers of the right design with their signs reversed: the motor runs the
    pads into the caliper at full voltage, far beyond any clamp force the brake is built for."""
    p = parameter_set("EMB", "paper_nl")
    with pytest.raises(ClosedLoopFailure, match="diverged at t = .* F_cl = .* beyond"):
        run("EMB", p, SCENARIOS["step"], controller_design=_sign_flipped(cascade.design("EMB", p), (0, 1)))


def test_non_finite_plant_output_is_reported_as_failure():
    class BreaksAt:
        """The reference plant, except that its force turns NaN after 0.1 s."""

        def __init__(self):
            self.inner, self.actuator, self.t = ReferencePlant("EHB"), "EHB", 0.0

        def reset(self, params):
            self.inner.reset(params)
            self.t = 0.0

        def set_inputs(self, values):
            self.inner.set_inputs(values)

        def do_step(self, h):
            self.inner.do_step(h)
            self.t += h

        def measurements(self):
            y = self.inner.measurements()
            return y | {"F_cl": math.nan} if self.t > 0.1 else y

    with pytest.raises(ClosedLoopFailure, match="non-finite.*F_cl"):
        run("EHB", parameter_set("EHB", "initial"), SCENARIOS["step"], plant=BreaksAt())


def _sign_flipped(design, loops):
    """The same cascade with the controllers of the given loops negated: positive feedback."""
    from dataclasses import replace
    new = list(design.loops)
    for i in loops:
        new[i] = replace(new[i], controller=replace(new[i].controller, gain=-new[i].controller.gain))
    return replace(design, loops=tuple(new))


def test_bad_input_fails_fast():
    with pytest.raises(ValueError, match="unknown actuator"):
        run("ABS", {}, SCENARIOS["step"])
    with pytest.raises(ValueError, match="outside Table 1's bounds"):
        run("EMB", {"R_m": 10.0}, SCENARIOS["step"])
    with pytest.raises(ValueError, match="unknown scenario"):
        scenario("sine")
    with pytest.raises(ValueError, match="has no input"):
        ReferencePlant("EMB").set_inputs({"u_b": 1.0})
