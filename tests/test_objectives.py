"""The cost functions of Eqs 24 and 26."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from scipy.integrate import trapezoid

from orchestrator import ACTUATORS
from orchestrator.objectives import (NonlinearWeights, TFWeights, band_pass, h2_norm, magnitude_bandwidth,
                                     objective, tf_terms)
from orchestrator.parameters import parameter_set


@pytest.mark.parametrize("actuator", ACTUATORS)
def test_tf_cost_is_normalized_at_the_initial_set(actuator):
    cost = objective("tf", actuator)
    at_initial = cost(parameter_set(actuator, "initial"))
    assert at_initial["cost"] == pytest.approx(3.0)
    assert at_initial["terms"] == pytest.approx({"youla_h2": 1, "inverse_dc_gain": 1, "inverse_bandwidth": 1})
    weighted = objective("tf", actuator, TFWeights(2.0, 0.0, 0.5))(parameter_set(actuator, "paper_nl"))
    terms = weighted["terms"]
    assert weighted["cost"] == pytest.approx(2 * terms["youla_h2"] + 0.5 * terms["inverse_bandwidth"])


def test_h2_norm_equals_the_frequency_domain_integral():
    p = parameter_set("EMB", "paper_tf")
    terms, quantities = tf_terms("EMB", p)
    # ||G||_2^2 = (1/pi) * integral_0^inf |G(jw)|^2 dw, here on a fine logarithmic grid.
    from orchestrator.control.cascade import design

    cascade = design("EMB", p)
    youla = cascade.loops[0].Y * cascade.loops[1].Y * cascade.loops[2].Y
    w = np.logspace(-8, 8, 400_001)
    W = band_pass(quantities["bandwidth_rad_s"])
    response = youla(1j * w) * W(1j * w)
    integral = np.sqrt(trapezoid(np.abs(response) ** 2, w) / np.pi)
    assert terms["youla_h2"] == pytest.approx(integral, rel=1e-3)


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


def test_nonlinear_cost_of_the_ehb_is_normalized_at_the_initial_set():
    cost = objective("nonlinear", "EHB", NonlinearWeights(1, 1, 1, 5))
    result = cost(parameter_set("EHB", "initial"))
    # The EHB's initial step has no overshoot: that term is normalized by the 1 % floor and is zero.
    assert result["metrics"]["overshoot_pct"] == 0.0 and cost.normalization["overshoot"] == 1.0
    assert result["cost"] == pytest.approx(3.0)
    assert result["metrics"]["settling_time_s"] < 2.0
