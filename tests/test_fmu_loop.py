"""The all-FMU closed loop (plant FMU + controller FMU) and its SSP export run in libcosim.

Reference: closed_loop.run with the FMU plant and the Python controllers (FMUPlant). Both runs use
the same plant FMU; only the controllers differ (Python blocks against BrakeByWire.Control compiled
to an FMU), so F_cl, P_usage, E_usage and the measured signals over the full 2 s, 10 kN step of each
initial set agree to rounding: measured at most 8.4e-7 of peak (EHB P_cyl; EHB F_cl 1.6e-7, EWB I_m
5.0e-8, EMB 7.2e-10), as the FMU sums the padded matrix products in another order than numpy and the
EWB's unstable speed controller and the EHB's valve switching amplify it. TOLERANCE is ten times that.

SSP: the exported archive (BrakeByWire.Control.ForceReference as the F_ref source) validates against
the SSP 1.0 schemas and runs in libcosim over SSP_HORIZON (FMPy's own fmpy.ssp.simulate_ssp is no
alternative: it applies only a parameter set passed to it, not the SSD's ParameterBindings).
libcosim's fixed-step algorithm is Jacobi (outputs are exchanged after all FMUs stepped), so the
controller's feed-through sees the measurements one sample late (orchestrator/fmi/ssp.py); the clamp
force and the energy then differ from the all-FMU loop by what that sample costs, which depends on
the actuator. Measured over 2 s (F_cl / E_usage as fractions of peak): EHB step 9.6e-4 / 5.7e-4,
EHB ramp 1.3e-4 / 1.3e-4, EMB step 4.0e-7 / 6.8e-7, EMB ramp 3.9e-7 / 9.2e-7, EWB step 2.9e-6 /
1.8e-5, EWB ramp 7.7e-7 / 2.4e-6; SSP_TOLERANCE is about ten times the largest per actuator.
Switching instants move by that sample, though: the EHB's valves at the dead band's edge and the
EWB's hand-over at first contact, which moves the instantaneous power P_usage (EHB 93-97 % of peak
at those samples, EWB 5 %) there; so F_cl and E_usage are compared, not P_usage.
"""
from __future__ import annotations

import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd, read_ssv

from orchestrator.loop import closed_loop, fmu_loop
from orchestrator.fmi import ssp
from orchestrator.fmi.controllers import CONTROLLER_FMUS
from orchestrator.fmi.plant import FMUPlant
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.scenarios import SCENARIOS, Scenario

TOLERANCE = 1e-5
"""Largest deviation of the all-FMU loop from the FMU plant with Python controllers, as a fraction of
the reference's peak (measured at most 8.4e-7, see above)."""
SSP_TOLERANCE = ssp.JACOBI_TOLERANCE
"""Largest deviation of libcosim's run from the all-FMU loop, F_cl and E_usage (measured above; held in
orchestrator/fmi/ssp.py, where `make closed-loops` applies it to every archive of `make ssp`)."""
SIGNALS = {"EMB": ["F_cl", "P_usage", "E_usage", "I_m", "omega_m", "V_in"],
           "EWB": ["F_cl", "P_usage", "E_usage", "I_m", "omega_m", "V_in"],
           "EHB": ["F_cl", "P_usage", "E_usage", "P_cyl", "u_b", "u_d"]}
SSP_HORIZON = SCENARIOS["step"].duration
"""Seconds run in libcosim: the whole scenario (1-3 s of wall time each)."""


@pytest.fixture(scope="module")
def fmu_directory(built_fmus):
    """fmus/, as `make fmus` left it (conftest's built_fmus)."""
    return built_fmus["EMB"].parent


@pytest.fixture(scope="module")
def all_fmu_runs(fmu_directory):
    return {actuator: fmu_loop.run(actuator, parameter_set(actuator, "initial"), SCENARIOS["step"],
                                   fmu_directory=fmu_directory).frame for actuator in ("EHB", "EMB", "EWB")}


def column(frame, signal: str) -> np.ndarray:
    (name,) = [c for c in frame.columns if c.split(" [")[0] == signal]
    return frame[name].to_numpy()


def deviation(values: np.ndarray, reference: np.ndarray) -> float:
    return float(np.max(np.abs(values - reference)) / np.max(np.abs(reference)))


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_all_fmu_loop_matches_the_fmu_plant_with_python_controllers(fmu_directory, all_fmu_runs, actuator):
    plant = FMUPlant(actuator, fmu_directory / f"{actuator}.fmu")
    try:
        reference = closed_loop.run(actuator, parameter_set(actuator, "initial"), SCENARIOS["step"],
                                    plant=plant).frame
    finally:
        plant.close()
    frame = all_fmu_runs[actuator]
    assert list(frame.columns) == closed_loop.frame_columns(actuator) == list(reference.columns)
    assert len(frame) == len(reference) == 40001
    for signal in SIGNALS[actuator]:
        value = deviation(column(frame, signal), column(reference, signal))
        assert value < TOLERANCE, f"{actuator} {signal}: {value:.3g} of peak"
    assert abs(column(frame, "F_cl")[-1] - 10e3) < 0.02 * 10e3, "the step settles within 2 %"


@pytest.mark.parametrize("actuator, scenario", [("EHB", "step"), ("EMB", "step"), ("EWB", "step"), ("EMB", "ramp")])
def test_ssp_export_runs_in_libcosim_like_the_all_fmu_loop(fmu_directory, all_fmu_runs, actuator, scenario,
                                                           tmp_path):
    archive = ssp.export_ssp(actuator, parameter_set(actuator, "initial"), SCENARIOS[scenario],
                             tmp_path / f"{actuator}.ssp", fmu_directory=fmu_directory)
    read_ssd(str(archive), validate=True)          # against the SSP 1.0 schemas FMPy ships
    with zipfile.ZipFile(archive) as contents:
        names = set(contents.namelist())
        structure = ET.fromstring(contents.read("SystemStructure.ssd"))
        contents.extractall(tmp_path / "unpacked")
    for component in (ssp.PLANT, ssp.CONTROLLER, ssp.REFERENCE):
        read_ssv(str(tmp_path / "unpacked" / "resources" / f"{component}.ssv"), validate=True)
    controller = CONTROLLER_FMUS[actuator]
    assert {"SystemStructure.ssd", f"resources/{actuator}.fmu", f"resources/{controller}.fmu",
            "resources/ForceReference.fmu", "resources/plant.ssv", "resources/controller.ssv",
            "resources/reference.ssv"} <= names
    wired = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in structure.iter(f"{{{ssp.SSD}}}Connection")}
    assert wired == set(ssp.connections(actuator))
    frame = ssp.run_libcosim(archive, actuator, SSP_HORIZON)
    n = len(frame)
    assert n == int(round(SSP_HORIZON * 20e3)) + 1
    if scenario == "step":
        all_fmu = all_fmu_runs[actuator]
    else:
        ramp = Scenario("ramp", rate=SCENARIOS["ramp"].rate, duration=SSP_HORIZON)
        all_fmu = fmu_loop.run(actuator, parameter_set(actuator, "initial"), ramp, fmu_directory=fmu_directory).frame
    for signal in ("F_cl", "E_usage"):
        value = deviation(column(frame, signal), column(all_fmu, signal)[:n])
        assert value < SSP_TOLERANCE[actuator], f"{actuator} {scenario} {signal} in libcosim: {value:.3g} of peak"
    assert abs(column(frame, "F_cl")[-1] - 10e3) < 0.02 * 10e3, "the step settles within 2 % in libcosim too"


def test_bad_input_says_what_to_do(tmp_path):
    with pytest.raises(FileNotFoundError, match="make fmus"):
        fmu_loop.run("EMB", parameter_set("EMB", "initial"), SCENARIOS["step"], fmu_directory=tmp_path)
    with pytest.raises(ValueError, match="unknown actuator"):
        fmu_loop.run("XYZ", {}, SCENARIOS["step"])
    with pytest.raises(FileNotFoundError, match="make fmus"):
        ssp.export_ssp("EMB", parameter_set("EMB", "initial"), SCENARIOS["ramp"], tmp_path / "x.ssp",
                       fmu_directory=tmp_path)


def test_one_pair_of_instances_serves_several_runs(fmu_directory):
    """fmi2Reset puts the controller's discrete states and sample clocks back: a repeated run is identical."""
    loop = fmu_loop.FMUClosedLoop("EMB", fmu_directory)
    short = Scenario("step", duration=0.25)
    try:
        first = loop.run(parameter_set("EMB", "initial"), short).frame
        other = loop.run(parameter_set("EMB", "paper_tf"), short).frame
        again = loop.run(parameter_set("EMB", "initial"), short).frame
    finally:
        loop.close()
    assert first.equals(again)
    assert not np.allclose(column(first, "F_cl"), column(other, "F_cl"))
