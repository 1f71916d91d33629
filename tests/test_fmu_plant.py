"""The actuator FMUs as closed-loop plants: the 10 kN step of the initial sets against the reference.

Both runs use the same master (closed_loop.run) and the same sampled controllers; only the plant
differs (the FMU's CVODE at rtol 1e-6 against the reference's SDIRK3 at the 50 us step).

The EWB's sets have no clearance (x_0 = 0): the pads touch at t = 0+, and the clearance
approach (control.discrete.ClearanceApproach) hands over to the force loop at the first sample with
F_cl > 0. The reference's force after one sample is 1e-6 N; the FMU's contact relation max(x - x_0, 0)
keeps its value until the next event (here the input change at the next step), so its force is
still 0 there and the hand-over comes one sample (50 us) later. That one sample shifts the whole
speed reference ramp and, where the speed loop comes out of the current limit (t = 0.097 s), moves
I_m and P_usage by 14 % of their peaks for a few samples. (With the reference's first-sample force
reported as 0, the two runs agree within 2.4e-4 of peak in every signal: the plants agree, the
hand-over differs.) So for the EWB the test checks that the hand-over differs by at most one
sample, compares F_cl and E_usage over the whole run and the other signals from HAND_OVER_SETTLED on.
"""

from __future__ import annotations

import functools
import time

import numpy as np
import pytest

from orchestrator import closed_loop
from orchestrator.closed_loop import ClosedLoopRun
from orchestrator.parameters import parameter_set
from orchestrator.fmu_plant import FMUPlant, fmu_path
from orchestrator.fmubuild.build import ACTUATOR_LIBRARY, ACTUATOR_TARGETS, build_fmus
from orchestrator.scenarios import SCENARIOS
from orchestrator.stiff import IntegrationError

from test_closed_loop import initial_step

ACTUATOR_TARGETS_NAMES = [target.name for target in ACTUATOR_TARGETS]
HAND_OVER_SETTLED = 0.15
"""Time [s] after which the EWB's one-sample hand-over difference has died out of I_m and P_usage."""
TOLERANCE = 0.01
"""Largest deviation, as a fraction of the reference's peak (issue 4: 1 %)."""
SIGNALS = {"EMB": ["F_cl", "P_usage", "E_usage", "I_m", "omega_m"],
           "EWB": ["F_cl", "P_usage", "E_usage", "I_m", "omega_m"],
           "EHB": ["F_cl", "P_usage", "E_usage", "P_cyl"]}


@pytest.fixture(scope="module")
def plants(tmp_path_factory):
    """One FMU plant per actuator (reused through fmi2Reset), built where the other FMU tests build."""
    fmus = build_fmus(list(ACTUATOR_TARGETS), ACTUATOR_LIBRARY, tmp_path_factory.getbasetemp() / "fmus")
    plants = {actuator: FMUPlant(actuator, fmus[actuator]) for actuator in ACTUATOR_TARGETS_NAMES}
    yield plants
    for plant in plants.values():
        plant.close()


@functools.cache
def fmu_step(plant: FMUPlant) -> ClosedLoopRun:
    """The initial set's 2 s, 10 kN step with the FMU plant."""
    return closed_loop.run(plant.actuator, parameter_set(plant.actuator, "initial"), SCENARIOS["step"], plant=plant)


def column(run: ClosedLoopRun, signal: str) -> np.ndarray:
    (name,) = [c for c in run.frame.columns if c.split(" [")[0] == signal]
    return run.frame[name].to_numpy()


def pointwise(fmu: np.ndarray, reference: np.ndarray) -> float:
    """max |fmu - reference| / max |reference|."""
    return float(np.max(np.abs(fmu - reference)) / np.max(np.abs(reference)))


@pytest.mark.parametrize("actuator", ["EHB", "EMB"])
def test_fmu_plant_closed_loop_matches_the_reference_within_1_percent(plants, actuator):
    fmu, reference = fmu_step(plants[actuator]), initial_step(actuator)
    for signal in SIGNALS[actuator]:
        deviation = pointwise(column(fmu, signal), column(reference, signal))
        assert deviation < TOLERANCE, f"{actuator} {signal}: {deviation:.2%} of peak"


def test_ewb_fmu_plant_closed_loop_matches_the_reference_up_to_the_contact_hand_over(plants):
    fmu, reference = fmu_step(plants["EWB"]), initial_step("EWB")
    contact = [int(np.argmax(column(run, "F_cl") > 0.0)) for run in (fmu, reference)]
    assert abs(contact[0] - contact[1]) <= 1, contact
    for signal in ("F_cl", "E_usage"):
        deviation = pointwise(column(fmu, signal), column(reference, signal))
        assert deviation < TOLERANCE, f"EWB {signal}: {deviation:.2%} of peak"
    settled = column(reference, "time") >= HAND_OVER_SETTLED
    for signal in SIGNALS["EWB"]:
        deviation = pointwise(column(fmu, signal)[settled], column(reference, signal)[settled])
        assert deviation < TOLERANCE, f"EWB {signal} after {HAND_OVER_SETTLED} s: {deviation:.2%} of peak"


def test_a_do_step_costs_tens_of_microseconds(plants):
    """One communication step (set inputs, fmi2DoStep, read outputs) of the EMB, motor running."""
    emb = plants["EMB"]
    emb.reset(parameter_set("EMB", "initial"))
    steps, h = 2000, 50e-6
    start = time.perf_counter()
    for _ in range(steps):
        emb.set_inputs({"V_in": 2.0})
        emb.do_step(h)
        emb.measurements()
    per_step = (time.perf_counter() - start) / steps
    assert emb.measurements()["omega_m"] > 0.0
    assert per_step < 200e-6, f"{per_step * 1e6:.0f} us per step"


def test_bad_input_names_what_to_do(plants, tmp_path):
    with pytest.raises(FileNotFoundError, match="make fmus"):
        fmu_path("EMB", tmp_path)
    with pytest.raises(ValueError, match="no input"):
        plants["EHB"].set_inputs({"V_in": 1.0})


def test_an_fmu_failure_is_a_closed_loop_failure(tmp_path_factory):
    """An error status of fmi2DoStep reaches the master as the IntegrationError it reports as failed."""
    fmus = build_fmus(list(ACTUATOR_TARGETS), ACTUATOR_LIBRARY, tmp_path_factory.getbasetemp() / "fmus")
    plant = FMUPlant("EMB", fmus["EMB"])
    try:
        plant.reset(parameter_set("EMB", "initial"))
        with pytest.raises(IntegrationError, match="EMB.fmu: fmi2DoStep from t = 0 s failed"):
            plant.do_step(-1e-3)
    finally:
        plant.close()
