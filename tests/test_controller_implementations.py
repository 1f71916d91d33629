"""One behaviour, three implementations: the sampled controllers of closed_loop.py (the definition:
control/discrete.py and control/steps.py's motor_step / ehb_step), the C kernel's (fastloop/c/loop.c,
driven without a plant through bbw_control_sequence) and BrakeByWire.Control's (the controller FMUs
of `make fmus`, with the ForceReference FMU as F_ref), fed the same random measurement sequences.

The sequences are built to pass through every branch: the clearance approach and its hand-over at
1 N of contact force, the friction feed-forward's band (|F_ref - F_cl| < 100 N) and its Stribeck
curve (|omega_m| around omega_s), the current and voltage limits with their anti-windup, the EHB's
dead band and valve range, the step's and the ramp's F_ref. The measurement checks (non-finite
signal, |F_cl| beyond the force limit) must stop the C kernel at the sample where the Python master
stops (frame.measurement_failure, which closed_loop.run and fmu_loop.run apply).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from orchestrator.control.steps import ehb_step, motor_aids, motor_step
from orchestrator.loop.frame import FORCE_LIMIT, measurement_failure
from orchestrator.physics.plant_signals import plant_units
from orchestrator.control.cascade import design
from orchestrator.control.discrete import CONTROL_RATE, sampled_controllers
from orchestrator.fmi.controllers import CONTROLLER_FMUS, CONTROLLER_INPUTS, controller_parameters
from orchestrator.loop.fastloop import kernel
from orchestrator.loop.fastloop.loop import control_sequence
from orchestrator.loop.fmu_loop import ControllerFMU
from orchestrator.fmi.plant import FMUSlave
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.scenarios import SCENARIOS

SAMPLES = 3000
"""Samples per sequence (0.15 s at 20 kHz)."""
AGREEMENT = 1e-12
"""Largest difference of any output, relative to the largest |value| of that output over the sequence
(or to 1 where that is smaller). Measured: at most 1.8e-14 (the EWB's paper_nl omega_ref in C):
rounding, as the three sum the matrix products in different orders."""
UNSTABLE_AGREEMENT = {("EWB", "initial"): 1.5e-11}
"""The EWB's initial set needs an unstable speed controller (control/discrete.py), which amplifies
the rounding differences sample by sample: measured 1.5e-12 (I_ref, Modelica) over the sequence."""
CASES = [("EMB", "initial", "step"), ("EMB", "paper_nl", "ramp"), ("EWB", "paper_nl", "step"),
         ("EWB", "initial", "ramp"), ("EHB", "initial", "step"), ("EHB", "paper_nl", "ramp")]


@pytest.fixture(scope="module")
def fmu_directory(built_fmus):
    """fmus/, as `make fmus` left it (conftest's built_fmus)."""
    return built_fmus["EMB"].parent


def measurement_sequence(actuator: str, scenario, seed: int, samples: int = SAMPLES) -> np.ndarray:
    """Random plant outputs, one row per sample, in the order of plant_units(actuator, 'outputs').

    F_cl: zero for the first twentieth (the pads in the clearance; the approach is active), below the
    1 N contact threshold for the next, then F_ref(t_k) plus a random walk with jumps of several kN
    (the limits and their anti-windup) and stretches within +/-60 N of F_ref (the dead band, the
    friction band). omega_m: mostly around the Stribeck speed, with swings of thousands of rad/s (the
    current limit); I_m: a few A, with jumps of +/-5000 A (the voltage limit). Not a plant's signals:
    a stimulus that drives every branch of the controllers."""
    rng = np.random.default_rng(seed)
    k = np.arange(samples)
    F_ref = np.array([scenario.reference(i / CONTROL_RATE) for i in k])
    blocks = samples // 200 + 1
    jump = 3e3 if actuator != "EHB" else 2e4      # the EHB's slow force loop needs more to reach u_b = 0
    offset = np.cumsum(rng.normal(0.0, 30.0, samples)) + np.repeat(rng.normal(0.0, jump, blocks), 200)[:samples]
    near = (k // 150) % 4 == 1
    offset[near] = rng.uniform(-60.0, 60.0, near.sum())
    force = np.clip(F_ref + offset, -0.9 * FORCE_LIMIT, 0.9 * FORCE_LIMIT)   # inside the measurement checks
    start = samples // 10
    force[:start] = np.where(k[:start] < start // 2, 0.0, rng.uniform(0.0, 0.9, start))
    columns = {"F_cl": force, "P_usage": rng.normal(0.0, 50.0, samples), "E_usage": rng.random(samples).cumsum()}
    if actuator == "EHB":
        columns["P_cyl"] = rng.uniform(0.0, 1e7, samples)
    else:
        columns["I_m"] = rng.normal(0.0, 3.0, samples) + np.where(rng.random(samples) < 0.02,
                                                                  rng.choice([-5e3, 5e3], samples), 0.0)
        columns["omega_m"] = rng.normal(0.0, 0.8, samples) * np.where(rng.random(samples) < 0.2, 4e3, 1.0)
    return np.column_stack([columns[name] for name, _ in plant_units(actuator, "outputs")])


def python_controllers(actuator: str, p, scenario, measured: np.ndarray) -> np.ndarray:
    """closed_loop.run's controllers over ``measured``: rows F_ref, the plant inputs, the internal signals."""
    controllers = sampled_controllers(design(actuator, p), CONTROL_RATE)
    names = [name for name, _ in plant_units(actuator, "outputs")]
    inputs = [name for name, _ in plant_units(actuator, "inputs")]
    if actuator == "EHB":
        step = ehb_step
    else:
        friction, approach = motor_aids(actuator, p)
        step = lambda c, F_ref, y: motor_step(c, F_ref, y, friction, approach)  # noqa: E731
    rows = []
    for k, values in enumerate(measured):
        F_ref = scenario.reference(k / CONTROL_RATE)
        u, internal = step(controllers, F_ref, dict(zip(names, values)))
        rows.append([F_ref, *(u[n] for n in inputs), *internal.values()])
    return np.array(rows)


def modelica_controllers(actuator: str, p, scenario, measured: np.ndarray, fmu_directory) -> np.ndarray:
    """The controller FMU over ``measured``, its F_ref from the ForceReference FMU, sampled as fmu_loop does."""
    h = 1.0 / CONTROL_RATE
    controller = ControllerFMU(actuator, fmu_directory / f"{CONTROLLER_FMUS[actuator]}.fmu")
    reference = FMUSlave(fmu_directory / "ForceReference.fmu", "reference")
    try:
        controller.reset(controller_parameters(actuator, p))
        reference.start({"F_target": scenario.target, "rate": 0.0 if math.isinf(scenario.rate) else scenario.rate})
        F_ref_reference, F_ref_value = reference.vector(["F_ref"])
        names = [name for name, _ in plant_units(actuator, "outputs")]
        picked = [names.index(name) for name in CONTROLLER_INPUTS[actuator]]
        rows = []
        for k, values in enumerate(measured):
            reference.get(F_ref_reference, F_ref_value)
            F_ref = F_ref_value[0]
            rows.append([F_ref, *controller.outputs([F_ref, *values[picked]])])
            controller.do_step(h)
            reference.step(k * h, h)
        return np.array(rows)
    finally:
        controller.close()
        reference.close()


def largest_difference(values: np.ndarray, definition: np.ndarray) -> np.ndarray:
    """Per column: max |values - definition| over max(|definition|, 1)."""
    return np.max(np.abs(values - definition), axis=0) / np.maximum(np.max(np.abs(definition), axis=0), 1.0)


@pytest.mark.parametrize("actuator, set_name, scenario_name", CASES)
def test_python_c_and_modelica_controllers_agree(fmu_directory, actuator, set_name, scenario_name):
    p, scenario = parameter_set(actuator, set_name), SCENARIOS[scenario_name]
    measured = measurement_sequence(actuator, scenario, seed=CASES.index((actuator, set_name, scenario_name)))
    definition = python_controllers(actuator, p, scenario, measured)
    c_signals, status, failing = control_sequence(actuator, p, scenario, measured)
    assert (status, failing) == (kernel.OK, -1)
    modelica = modelica_controllers(actuator, p, scenario, measured, fmu_directory)
    labels = ["F_ref"] + [n for n, _ in plant_units(actuator, "inputs")] + \
        (["u_ctrl"] if actuator == "EHB" else ["omega_ref", "I_ref"])
    bound = UNSTABLE_AGREEMENT.get((actuator, set_name), AGREEMENT)
    for name, difference in zip(labels, largest_difference(c_signals, definition)):
        assert difference <= bound, f"C kernel {name}: {difference:.3g}"
    for name, difference in zip(labels, largest_difference(modelica, definition)):
        assert difference <= bound, f"Modelica {name}: {difference:.3g}"
    # the sequence went through the branches it is meant to
    if actuator == "EHB":
        u_b, u_d = definition[:, 1], definition[:, 2]
        closed = (u_b == 0) & (u_d == 0)
        assert closed.any(), "the dead band must close both valves"
        assert np.any((u_b == 0) & (u_d == 1)) and np.any((u_b > 0) & (u_b < 1)), "the valve range must limit u_b"
    else:
        omega_ref, I_ref, V_in = definition[:, 2], definition[:, 3], definition[:, 1]
        approach = motor_aids(actuator, p)[1]
        assert (omega_ref[1:10] == approach.omega_approach).all() == approach.enabled   # F_ref(0) = 0 on the ramp
        assert np.any(np.abs(I_ref) == 25.0) and np.any(np.abs(V_in) == 42.0), "both limits must engage"


@pytest.mark.parametrize("actuator", ["EHB", "EMB"])
@pytest.mark.parametrize("fault", ["nan", "force"])
def test_the_measurement_checks_stop_at_the_same_sample(actuator, fault):
    p, scenario = parameter_set(actuator, "initial"), SCENARIOS["step"]
    measured = measurement_sequence(actuator, scenario, seed=5, samples=800)
    at = 613
    if fault == "nan":
        measured[at, -1] = math.nan
    else:
        measured[at, 0] = 1.0001 * FORCE_LIMIT
    _, status, failing = control_sequence(actuator, p, scenario, measured)
    assert failing == at
    assert status == (kernel.NONFINITE_MEASUREMENT if fault == "nan" else kernel.FORCE_LIMIT)
    names = [name for name, _ in plant_units(actuator, "outputs")]
    python_stop = next(k for k, values in enumerate(measured)
                       if measurement_failure(actuator, k / CONTROL_RATE, dict(zip(names, values))))
    assert python_stop == at
