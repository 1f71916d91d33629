"""The embedded back end's discrete support: sample clocks, pre(), arrays, Boolean variables.

tests/models/fmu_discrete/FmuDiscrete.Sampled is a sampled state space x(k+1) = A x(k) + B u(k)
at Ts = 0.1 s with y = C x, an integrator der(z) = y (so the ticks interrupt a continuous state)
and a Boolean latch. Run through Co-Simulation and Model Exchange it must reproduce the
difference equation exactly at the ticks start + k*Ts, and its modelDescription.xml must pass
fmpy's validation. The controller FMUs (BrakeByWire.Control) must build and validate too.
"""
from __future__ import annotations

from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from fmu_builds import build_test_library
from orchestrator.fmi.build import CONTROLLER_TARGETS, Target, build_all

LIBRARY = Path(__file__).parent / "models" / "fmu_discrete" / "FmuDiscrete"
TS, STOP = 0.1, 1.0
A, B, C = np.array([[0.5, 0.1], [0.0, 0.8]]), np.array([1.0, 0.5]), np.array([1.0, 1.0])


@pytest.fixture(scope="module")
def sampled() -> Path:
    fmus = build_test_library([Target("Sampled", "FmuDiscrete.Sampled")], LIBRARY)
    return fmus["Sampled"]


@pytest.fixture(scope="module")
def controllers(built_fmus) -> dict[str, Path]:
    return {t.name: built_fmus[t.name] for t in CONTROLLER_TARGETS}


def expected(times: np.ndarray, u: float) -> tuple[np.ndarray, np.ndarray]:
    """y(t) and z(t) of the difference equation held between the ticks k*TS (right-continuous)."""
    x, ys = np.zeros(2), []
    for _ in range(int(round(STOP / TS)) + 1):
        ys.append(C @ x)
        x = A @ x + B * u
    ticks = np.floor(times / TS + 1e-9).astype(int)
    y = np.array(ys)[ticks]
    z = np.array([sum(ys[j] * TS for j in range(k)) + ys[k] * (t - k * TS) for t, k in zip(times, ticks)])
    return y, z


@pytest.mark.parametrize("fmi_type, step", [("CoSimulation", 0.01), ("CoSimulation", 0.25), ("ModelExchange", 0.01)])
def test_sampled_state_space_follows_its_difference_equation(sampled, fmi_type, step):
    """Communication steps of 0.01 s meet every tick; steps of 0.25 s hold two or three ticks each."""
    u = 1.0
    inputs = np.array([(0.0, u), (STOP, u)], dtype=[("time", float), ("u", float)])
    result = fmpy.simulate_fmu(str(sampled), fmi_type=fmi_type, input=inputs, stop_time=STOP, output_interval=step,
                               relative_tolerance=1e-8, output=["y", "z", "high", "latched", "x[1]", "x[2]"])
    # Model Exchange records both sides of each tick; keep the last row per time (the value after it).
    times = result["time"]
    last = np.append(np.diff(times) > 0, True)
    result = result[last]
    y, z = expected(result["time"], u)
    assert np.max(np.abs(result["y"] - y)) < 1e-12
    assert np.max(np.abs(result["z"] - z)) < 1e-6 * np.max(np.abs(z))
    assert np.array_equal(result["high"], result["y"] > 1.0)
    first_high = int(np.argmax(result["high"]))
    assert result["latched"][first_high] and not result["latched"][:first_high].any()


def test_discrete_variables_are_described_legally(sampled):
    assert validate_fmu(str(sampled)) == []
    variables = {v.name: v for v in read_model_description(str(sampled)).modelVariables}
    x1, high, a12 = variables["x[1]"], variables["high"], variables["A[1,2]"]
    assert (x1.causality, x1.variability, x1.initial, x1.type) == ("local", "discrete", "exact", "Real")
    assert (high.causality, high.variability, high.type) == ("output", "discrete", "Boolean")
    assert (a12.causality, a12.variability, float(a12.start)) == ("parameter", "fixed", 0.1)


def test_controller_fmus_build_and_validate(controllers):
    for name, fmu in controllers.items():
        assert validate_fmu(str(fmu)) == [], name
        description = read_model_description(str(fmu))
        assert description.numberOfContinuousStates == 0, name
        names = {v.name for v in description.modelVariables}
        if name != "ForceReference":
            assert {"A_force[1,1]", "A_force[4,4]", "B_force[4]", "C_force[1]", "force.x[4]", "Ts"} <= names, name
    motor = {v.name: v for v in read_model_description(str(controllers["EMBController"])).modelVariables}
    assert {"A_speed[12,12]", "A_force[14,14]", "A_current[2,2]", "approach.touched_before"} <= set(motor)
    assert motor["compensate_friction"].type == "Boolean"


def test_array_sizes_are_constants_not_tunable_parameters(controllers):
    """The controllers' orders (n_force, n_speed, n_current) fix their matrices' sizes when the FMU is
    built: setting one afterwards would change nothing, so they are constants, and FMI tools refuse to
    set them; the matrices they size stay tunable."""
    for name, orders in (("EHBController", ("n_force",)), ("EMBController", ("n_current", "n_speed", "n_force")), ("EWBController", ("n_current", "n_speed", "n_force"))):
        variables = {v.name: v for v in read_model_description(str(controllers[name])).modelVariables}
        for order in orders:
            assert (variables[order].causality, variables[order].variability) == ("local", "constant"), (name, order)
        assert (variables["A_force[1,1]"].causality, variables["A_force[1,1]"].variability) == ("parameter", "fixed")


@pytest.mark.parametrize("model, text", [
    ("ReadsCurrent", ["FmuDiscrete.ReadsCurrent", "package.mo:", "the update of 'x' reads u at the event",
                      "through pre()"]),
    ("StateEventWhen", ["FmuDiscrete.StateEventWhen", "package.mo:", "sample() combined with other conditions"]),
])
def test_unsupported_when_equations_are_refused_naming_the_equation(tmp_path, model, text):
    (outcome,) = build_all([Target(model, f"FmuDiscrete.{model}")], LIBRARY, tmp_path, "embedded")
    assert outcome.status == "failed"
    for fragment in text:
        assert fragment in outcome.detail, outcome.detail
