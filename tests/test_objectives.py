"""The cost functions of Eqs 24 and 26."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from scipy.integrate import trapezoid
from scipy.optimize import brentq

from orchestrator import ACTUATORS
from orchestrator.loop import fastloop
from orchestrator.control.cascade import design
from orchestrator.studies.objectives import (
    NonlinearWeights, TFWeights, band_pass, force_plant_tf, h2_norm, magnitude_bandwidth, objective, tf_terms)
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.scenarios import SCENARIOS


def youla_h2_by_integral(actuator: str, p) -> float:
    """||Y_sys W_Y||_2 from the frequency-domain integral (1/pi) int_0^inf |G(jw)|^2 dw on a fine
    logarithmic grid, W_Y written out (Fig. 7): independent of the Gramian in objectives.h2_norm."""
    cascade = design(actuator, p)
    youla = cascade.loops[0].Y
    for loop in cascade.loops[1:]:
        youla = youla * loop.Y
    bandwidth = bandwidth_by_bisection(force_plant_tf(actuator, p))
    w = np.logspace(-8, 8, 400_001)
    s, w_low, w_high = 1j * w, 0.1 * bandwidth, 1e4 * bandwidth
    response = youla(s) * (s / w_low) / (s / w_low + 1) / (s / w_high + 1)
    return float(np.sqrt(trapezoid(np.abs(response) ** 2, w) / np.pi))


def bandwidth_by_bisection(G) -> float:
    """The first frequency [rad/s] where |G(jw)| falls 3 dB below |G(0)|, by root finding on |G|."""
    dc = abs(complex(G(0j)))
    gap = lambda w: abs(complex(G(1j * w))) - dc * 10 ** (-3 / 20)  # noqa: E731
    w = np.logspace(-6, 8, 1401)
    k = int(np.argmax([gap(x) < 0 for x in w]))
    return brentq(gap, w[k - 1], w[k], xtol=1e-14, rtol=1e-13)


def independent_tf_terms(actuator: str, p) -> dict[str, float]:
    G = force_plant_tf(actuator, p)
    return {"youla_h2": youla_h2_by_integral(actuator, p), "inverse_dc_gain": 1 / abs(complex(G(0j))),
            "inverse_bandwidth": 1 / bandwidth_by_bisection(G)}


TF_TERM_AGREEMENT = 2e-6
"""Relative agreement of Eq 24's terms with the independently computed ones. Measured at the paper's
nonlinear sets: the H2 norm 1.3e-7 (EHB; the integral on its grid), the bandwidth 4e-11, the DC gain
exactly."""


@pytest.mark.parametrize("actuator", ACTUATORS)
def test_tf_cost_is_the_weighted_sum_of_independently_computed_terms(actuator):
    """At the paper's nonlinear set, with unequal weights: each term over its value at the initial set,
    both computed here without objectives.tf_terms (a wrong, swapped or unnormalized term fails)."""
    weights = TFWeights(2.0, 0.5, 1.5)
    result = objective("tf", actuator, weights)(parameter_set(actuator, "paper_nl"))
    at_initial = independent_tf_terms(actuator, parameter_set(actuator, "initial"))
    here = independent_tf_terms(actuator, parameter_set(actuator, "paper_nl"))
    expected = {k: here[k] / at_initial[k] for k in here}
    assert result["terms"] == pytest.approx(expected, rel=TF_TERM_AGREEMENT)
    assert result["cost"] == pytest.approx(sum(getattr(weights, k) * v for k, v in expected.items()),
                                           rel=TF_TERM_AGREEMENT)
    assert not result["cost"] == pytest.approx(sum(getattr(weights, k) for k in expected), rel=1e-3), \
        "the paper's set must cost something else than the initial set"


def test_h2_norm_refuses_what_has_no_finite_norm():
    with pytest.raises(ValueError, match="feed-through"):
        h2_norm(ct.ss(ct.tf([1, 1], [1, 2])))
    with pytest.raises(ValueError, match="unstable"):
        h2_norm(ct.ss(ct.tf([1], [1, -2])))


def test_bandwidth_uses_the_magnitude_for_a_negative_gain_plant():
    plant = ct.ss(ct.tf([-5.0], [1 / 3.0, 1]))
    # |G(jw)| = |G(0)| 10^(-3/20) at w = 3 sqrt(10^0.3 - 1) for a first-order lag with corner 3 rad/s.
    assert magnitude_bandwidth(plant) == pytest.approx(3.0 * np.sqrt(10**0.3 - 1), rel=1e-6)


def test_unknown_objective_is_named():
    with pytest.raises(ValueError, match="unknown objective 'h3'"):
        objective("h3", "EMB")


def independent_nonlinear_terms(run) -> dict[str, float]:
    """Eq 26's raw terms from a run's recorded frame, computed here (not by orchestrator.loop.metrics)."""
    f = run.frame
    t, F, P = f["time [s]"].to_numpy(), f["F_cl [N]"].to_numpy(), f["P_usage [W]"].to_numpy()
    target = run.scenario.target
    outside = np.flatnonzero(np.abs(F - target) > 0.02 * target)
    settling = 0.0 if outside.size == 0 else (np.inf if outside[-1] == len(t) - 1 else t[outside[-1] + 1])
    return {"energy": float(f["E_usage [J]"].iloc[-1]), "max_power": float(P.max()), "settling_time": settling,
            "overshoot": max(0.0, (F.max() - target) / target * 100)}


@pytest.mark.parametrize("actuator", ACTUATORS)
def test_nonlinear_cost_is_the_weighted_sum_of_independently_computed_terms(actuator):
    """Eq 26 at the paper's nonlinear set with unequal weights: each term from the recorded run over its
    value at the initial set (or the floor), computed here; the EHB's initial step has no overshoot, so
    that term is normalized by the 1 % floor."""
    weights = NonlinearWeights(1.0, 2.0, 3.0, 4.0)
    cost = objective("nonlinear", actuator, weights)
    result = cost(parameter_set(actuator, "paper_nl"))
    runs = {name: fastloop.run(actuator, parameter_set(actuator, name), SCENARIOS["step"])
            for name in ("initial", "paper_nl")}
    at_initial, here = (independent_nonlinear_terms(runs[name]) for name in ("initial", "paper_nl"))
    floor = {"overshoot": 1.0, "settling_time": 0.01}
    expected = {k: here[k] / max(at_initial[k], floor.get(k, 0.0)) for k in here}
    assert result["terms"] == pytest.approx(expected, rel=1e-12)
    assert result["cost"] == pytest.approx(sum(getattr(weights, k) * v for k, v in expected.items()), rel=1e-12)
    if actuator == "EHB":
        assert at_initial["overshoot"] == 0.0 and cost.normalization["overshoot"] == 1.0
    assert at_initial["settling_time"] < 2.0 and here["settling_time"] < 2.0
