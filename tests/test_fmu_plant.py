"""The actuator FMUs as closed-loop plants: the 10 kN step of the initial sets against the reference.

Both runs use the same master (closed_loop.run) and the same sampled controllers; only the plant
differs (the FMU's CVODE at rtol 1e-6 against the reference's SDIRK3 at the 50 us step).

The EWB's sets have no clearance (x_0 = 0), so its contact force is tiny for the first samples;
the clearance approach hands over at F_cl > CONTACT_FORCE (1 N), not at F_cl > 0, because the FMU
samples max(x - x_0, 0) at events and a zero threshold made the two plants hand over one sample
apart (14 % of the peak current for a few samples). With it, every signal is compared over the
whole run for all three actuators.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

from orchestrator.loop import closed_loop
from orchestrator.loop.closed_loop import ClosedLoopRun
from orchestrator.physics.parameters import parameter_set
from orchestrator.fmi.plant import FMUPlant, fmu_path
from orchestrator.fmi.build import ACTUATOR_TARGETS
from orchestrator.physics.scenarios import SCENARIOS
from orchestrator.errors import IntegrationError

from test_closed_loop import initial_step

ACTUATOR_TARGETS_NAMES = [target.name for target in ACTUATOR_TARGETS]
TOLERANCE = {"F_cl": 4e-4, "P_usage": 2e-3, "E_usage": 6e-5, "P_cyl": 2e-3, "I_m": 3.5e-3, "omega_m": 3e-4}
"""Largest deviation per signal, as a fraction of the reference's peak: ten times the largest measured
over the three initial steps. Measured: F_cl 3.6e-5 (EHB), P_usage 2.1e-4 (EWB), E_usage 5.7e-6 (EMB),
P_cyl 1.8e-4, I_m 3.3e-4 (EWB), omega_m 3.0e-5 (EMB). The FMU's CVODE scales its absolute tolerances
by the state nominals: a change of nominals moves these figures."""
SIGNALS = {"EMB": ["F_cl", "P_usage", "E_usage", "I_m", "omega_m"],
           "EWB": ["F_cl", "P_usage", "E_usage", "I_m", "omega_m"],
           "EHB": ["F_cl", "P_usage", "E_usage", "P_cyl"]}


@pytest.fixture(scope="module")
def plants(built_fmus):
    """One FMU plant per actuator (reused through fmi2Reset), on the FMUs of `make fmus`."""
    plants = {actuator: FMUPlant(actuator, built_fmus[actuator]) for actuator in ACTUATOR_TARGETS_NAMES}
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


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_fmu_plant_closed_loop_matches_the_reference(plants, actuator):
    fmu, reference = fmu_step(plants[actuator]), initial_step(actuator)
    for signal in SIGNALS[actuator]:
        deviation = pointwise(column(fmu, signal), column(reference, signal))
        assert deviation < TOLERANCE[signal], f"{actuator} {signal}: {deviation:.3g} of peak"


def test_bad_input_names_what_to_do(plants, tmp_path):
    with pytest.raises(FileNotFoundError, match="make fmus"):
        fmu_path("EMB", tmp_path)
    with pytest.raises(ValueError, match="no input"):
        plants["EHB"].set_inputs({"V_in": 1.0})


def test_an_fmu_failure_is_a_closed_loop_failure(built_fmus):
    """An error status of fmi2DoStep reaches the master as the IntegrationError it reports as failed."""
    plant = FMUPlant("EMB", built_fmus["EMB"])
    try:
        plant.reset(parameter_set("EMB", "initial"))
        with pytest.raises(IntegrationError, match="EMB.fmu: fmi2DoStep from t = 0 s failed"):
            plant.do_step(-1e-3)
    finally:
        plant.close()
