"""Directional derivatives of the embedded back end's FMUs (fmi2GetDirectionalDerivative, from the
symbolic Jacobian) against central differences, and in orchestrator.fmi.linearize."""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from fmu_builds import build_test_library
from orchestrator.fmi.build import Target
from orchestrator.fmi.linearize import OperatingPoint, linearize
from orchestrator.physics.parameters import parameter_set

from test_fmu_linearization import F_0, MOTOR_OUTPUTS, OMEGA_0, contact_point

TEST_LIBRARY = Path(__file__).parent / "models" / "fmu_tests" / "FmuTests"


@pytest.fixture(scope="module")
def fmus(built_fmus) -> dict[str, Path]:
    loop = build_test_library([Target("NonlinearLoop", "FmuTests.NonlinearLoop")], TEST_LIBRARY)
    return {**built_fmus, **loop}


def _points(actuator: str) -> tuple[dict[str, float], OperatingPoint, list[str]]:
    if actuator == "EHB":
        p = parameter_set("EHB", "initial")
        x = p["x_0"] + F_0 / p["K_cal"]
        return p, OperatingPoint({"caliper.x": x, "fluid.q": 1e-7}, {"u_b": 0.2, "u_d": 0.1}), ["F_cl", "P_cyl"]
    p = parameter_set(actuator, "initial")
    return p, contact_point(actuator, p, z_0=1e-5), MOTOR_OUTPUTS


def _relative(a: np.ndarray, b: np.ndarray) -> float:
    """Largest entry difference relative to the largest entry of its row."""
    scale = np.maximum(np.max(np.abs(b), axis=1, keepdims=True), 1e-300)
    return float(np.max(np.abs(a - b) / scale))


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_directional_derivatives_match_central_differences(fmus, actuator):
    p, point, outputs = _points(actuator)
    exact = linearize(fmus[actuator], p, point, outputs, directional=True)
    differences = linearize(fmus[actuator], p, point, outputs, directional=False)
    # measured: EHB 5.6e-11, EMB 4.9e-10, EWB 4.9e-10 (the differences' truncation and rounding)
    for name in "ABCD":
        assert _relative(getattr(exact, name), getattr(differences, name)) < 5e-9, name


def test_directional_derivatives_through_an_algebraic_loop(fmus):
    # a + b^3 = u + s, b = a/2 + 0.1 sin(a): the loop's tangent solves the loop Jacobian
    point = OperatingPoint({"s": 0.5}, {"u": 1.0})
    exact = linearize(fmus["NonlinearLoop"], {}, point, ["a", "b"], directional=True)
    differences = linearize(fmus["NonlinearLoop"], {}, point, ["a", "b"], directional=False)
    # measured: 1.5e-10
    assert _relative(np.hstack([exact.C, exact.D]), np.hstack([differences.C, differences.D])) < 1.5e-9
    assert np.abs(exact.C).max() > 0.1
