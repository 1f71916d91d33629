"""The FMUs of the embedded back end in the importers: FMPy (validate, ME with CVODE, CS) and libcosim.

The actuator FMUs and the small test models of tests/models/fmu_tests are built once per test
session (into pytest's session directory, incrementally), as `make fmus` builds them.
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from orchestrator.physics import reference
from orchestrator.physics.examples import EXAMPLES
from fmu_builds import build_test_library
from orchestrator.fmi.build import Target
from modelica_compiler.harness import cosimulate, deviations
from orchestrator.physics.parameters import PARAMETER_SETS, check_values, parameter_set, parameters
from orchestrator.physics.signals import StepInputs

TEST_LIBRARY = Path(__file__).parent / "models" / "fmu_tests" / "FmuTests"
TEST_TARGETS = (Target("MassSpringDamper", "FmuTests.MassSpringDamper"),
                Target("NonlinearLoop", "FmuTests.NonlinearLoop"),
                Target("Derived", "FmuTests.Derived"),
                Target("InitialEquation", "FmuTests.InitialEquation"),
                Target("Saturation", "FmuTests.Saturation"))
EXAMPLE_OF = {ex.actuator: ex for ex in EXAMPLES.values()}
TOLERANCE_OF_PEAK = {"F_cl": 4e-5, "E_usage": 4e-5, "P_cyl": 1.5e-5, "P_usage": 2.5e-3, "I_m": 2.5e-3,
                     "omega_m": 4.5e-3}
"""Largest deviation from the reference model per signal, as a fraction of the reference's peak: ten
times the largest measured over Model Exchange (CVODE rtol 1e-8), Co-Simulation (every parameter set,
step and ramp, 1 ms and 0.1/10 ms communication steps). Measured: F_cl 3.8e-6, E_usage 3.4e-6,
P_cyl 1.4e-6, P_usage 2.2e-4, I_m 2.2e-4, omega_m 4.3e-4 (the largest three all EMB paper_nl, where the
motor sticks and slips). CVODE scales its absolute tolerances by the state nominals: a change of
nominals (modelica_compiler) moves these figures; re-measure with the tests' own comparisons."""


@pytest.fixture(scope="module")
def actuator_fmus(built_fmus) -> dict[str, Path]:
    """The three actuators' FMUs of the session's build (not its controllers, corners and others)."""
    return {name: built_fmus[name] for name in ("EHB", "EMB", "EWB")}


@pytest.fixture(scope="module")
def test_fmus() -> dict[str, Path]:
    return build_test_library(list(TEST_TARGETS), TEST_LIBRARY)


def _description(fmu: Path) -> ET.Element:
    with zipfile.ZipFile(fmu) as archive:
        return ET.fromstring(archive.read("modelDescription.xml"))


# ------------------------------------------------------------------------------------------ validity

def test_fmpy_validate_finds_no_problem(actuator_fmus, test_fmus):
    for name, fmu in {**actuator_fmus, **test_fmus}.items():
        assert validate_fmu(str(fmu)) == [], name


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_model_description_is_complete(actuator_fmus, actuator):
    root = _description(actuator_fmus[actuator])
    assert root.find("ModelExchange") is not None and root.find("CoSimulation") is not None
    variables = root.findall("ModelVariables/ScalarVariable")
    by_name = {v.get("name"): v for v in variables}
    units = {u.get("name") for u in root.findall("UnitDefinitions/Unit")}
    for v in variables:
        real = v.find("Real")
        if real is not None and real.get("unit"):
            assert real.get("unit") in units, v.get("name")
    derivatives = [v for v in variables if v.get("name").startswith("der(")]
    assert derivatives
    for v in derivatives:
        state = variables[int(v.find("Real").get("derivative")) - 1]
        assert v.get("name") == f"der({state.get('name')})"
    listed = [variables[int(u.get("index")) - 1].get("name")
              for u in root.findall("ModelStructure/Derivatives/Unknown")]
    assert listed == [v.get("name") for v in derivatives]
    outputs = {variables[int(u.get("index")) - 1].get("name") for u in root.findall("ModelStructure/Outputs/Unknown")}
    expected = {"F_cl", "P_usage", "E_usage"} | ({"P_cyl"} if actuator == "EHB" else {"I_m", "omega_m"})
    assert outputs == expected
    initial = [int(u.get("index")) for u in root.findall("ModelStructure/InitialUnknowns/Unknown")]
    assert initial == sorted(initial)
    for v in derivatives + [by_name[name] for name in expected]:
        assert (variables.index(v) + 1 in initial) == (v.get("initial") != "exact"), v.get("name")
    for name in (["u_b", "u_d"] if actuator == "EHB" else ["V_in"]):
        assert by_name[name].get("causality") == "input"
    for name, spec in parameters(actuator).items():
        variable, real = by_name[name], by_name[name].find("Real")
        assert variable.get("causality") == "parameter" and variable.get("variability") == "fixed", name
        assert variable.get("description"), name
        assert float(real.get("start")) == pytest.approx(spec.value), name
        if spec.optimized:      # min/max: the physical domain; Table 1's bounds are the optimizer's box
            assert float(real.get("min")) == spec.domain.lower, name
            if math.isinf(spec.domain.upper):
                assert real.get("max") is None, name
            else:
                assert float(real.get("max")) == pytest.approx(spec.domain.upper), name


def test_default_experiment_comes_from_the_annotation(test_fmus):
    experiment = _description(test_fmus["MassSpringDamper"]).find("DefaultExperiment")
    assert {k: float(v) for k, v in experiment.attrib.items()} == {
        "startTime": 0.0, "stopTime": 2.0, "tolerance": 1e-6, "stepSize": 0.001}


# ------------------------------------------------------------------------------------------ running

def _contact_inputs(actuator: str) -> StepInputs:
    """Inputs that push the actuator into contact within the first half second."""
    return EXAMPLE_OF[actuator].inputs


def _input_table(inputs: StepInputs, stop_time: float) -> np.ndarray:
    """FMPy input table for step inputs: each jump as two rows at the same time."""
    times = sorted({0.0, stop_time, *inputs.breakpoints})
    rows = []
    for t in times:
        before = inputs(t - 1e-12) if t > 0 else inputs(0.0)
        rows.append((t, *before.values()))
        rows.append((t, *inputs(t).values()))
    names = list(inputs(0.0))
    return np.array(rows, dtype=[("time", float)] + [(n, float) for n in names])


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
@pytest.mark.parametrize("interface", ["ModelExchange", "CoSimulation"])
def test_fmpy_runs_two_seconds_into_contact(actuator_fmus, actuator, interface):
    inputs = _contact_inputs(actuator)
    result = simulate_fmu(str(actuator_fmus[actuator]), fmi_type=interface, stop_time=2.0, output_interval=1e-3,
                          solver="CVode", input=_input_table(inputs, 2.0), output=["F_cl", "P_usage", "E_usage"])
    assert result["time"][-1] == pytest.approx(2.0)
    assert np.all(np.isfinite(result["F_cl"]))
    assert result["F_cl"].max() > 1e3, "the input must drive the actuator into contact"


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_model_exchange_matches_the_reference(actuator_fmus, actuator):
    example = EXAMPLE_OF[actuator]
    signals = [name for name, _ in reference.equations(actuator).outputs]
    result = simulate_fmu(str(actuator_fmus[actuator]), fmi_type="ModelExchange", stop_time=2.0,
                          output_interval=1e-3, solver="CVode", relative_tolerance=1e-8,
                          input=_input_table(example.inputs, 2.0), output=signals)
    run = {"time": result["time"], **{s: result[s] for s in signals}}
    expected = reference.simulate(actuator, example.inputs, 2.0, dt_out=1e-3, breakpoints=example.inputs.breakpoints)
    for deviation in deviations(pd.DataFrame(run), expected, signals):
        assert deviation.fraction_of_peak < TOLERANCE_OF_PEAK[deviation.signal], deviation


def test_libcosim_loads_and_steps_every_actuator(actuator_fmus):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    constant = {"EHB": {"u_b": 0.2, "u_d": 0.0}, "EMB": {"V_in": 2.0}, "EWB": {"V_in": 2.0}}
    for actuator, fmu in actuator_fmus.items():
        execution = CosimExecution.from_step_size(step_size=1_000_000)  # 1 ms in ns
        index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name=actuator.lower()))
        assert index >= 0, f"libcosim refused {fmu.name}"
        references = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
        for name, value in constant[actuator].items():
            execution.real_initial_value(index, references[name], value)
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer)
        assert execution.simulate_until(target_time=2_000_000_000), f"libcosim failed to run {actuator}"
        assert execution.status().current_time == 2_000_000_000
        force, = observer.last_real_values(index, [references["F_cl"]])
        held = constant[actuator]
        ours = cosimulate(fmu, lambda _, values=held: values, 2.0, outputs=["F_cl"])["F_cl"].iloc[-1]
        assert force > 1e3, f"{actuator} not in contact under libcosim"
        assert force == pytest.approx(ours, rel=1e-6), actuator  # same integrator, same tolerance


# ------------------------------------------------------------------------------------------ reference

def _staircase_ramp(start: float, stop: float, top: float, hold: float = 0.01):
    """A ramp from 0 at ``start`` to ``top`` at ``stop`` [s], held over steps of ``hold`` [s]
    (the reference model keeps inputs constant between breakpoints, so both see the same signal)."""
    def value(t: float) -> float:
        sampled = math.floor(t / hold + 1e-9) * hold
        return top * min(max((sampled - start) / (stop - start), 0.0), 1.0)
    return value


_VALVE_RAMP = _staircase_ramp(0.05, 0.55, 0.3)    # build valve opening [1]
_VOLTAGE_RAMP = _staircase_ramp(0.05, 1.05, 3.0)  # motor voltage [V]
RAMPS = {
    "EHB": lambda t: {"u_b": _VALVE_RAMP(t), "u_d": 0.0},
    "EMB": lambda t: {"V_in": _VOLTAGE_RAMP(t)},
    "EWB": lambda t: {"V_in": _VOLTAGE_RAMP(t)},
}
RAMP_BREAKPOINTS = [round(0.01 * k, 10) for k in range(1, 200)]


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
@pytest.mark.parametrize("parameter_set_name", PARAMETER_SETS)
@pytest.mark.parametrize("signal", ["step", "ramp"])
def test_cosimulation_matches_the_reference(actuator_fmus, actuator, parameter_set_name, signal):
    values = check_values(actuator, parameter_set(actuator, parameter_set_name))
    if signal == "step":
        inputs, breakpoints = EXAMPLE_OF[actuator].inputs, EXAMPLE_OF[actuator].inputs.breakpoints
    else:
        inputs, breakpoints = RAMPS[actuator], RAMP_BREAKPOINTS
    signals = [name for name, _ in reference.equations(actuator).outputs]
    expected = reference.simulate(actuator, inputs, 2.0, params=values, dt_out=1e-3, breakpoints=breakpoints)
    assert expected["F_cl [N]"].max() > 1e3, "the input must drive the actuator into contact"
    run = cosimulate(actuator_fmus[actuator], inputs, 2.0, step=1e-3, parameters=values, outputs=signals)
    for deviation in deviations(run, expected, signals):
        assert deviation.fraction_of_peak < TOLERANCE_OF_PEAK[deviation.signal], deviation


# ------------------------------------------------------------------------------------------ small models

def test_events_of_the_stop_agree_between_model_exchange_and_co_simulation(test_fmus):
    fmu = test_fmus["MassSpringDamper"]
    force = np.array([(0.0, 10.0), (2.0, 10.0)], dtype=[("time", float), ("F", float)])
    me = simulate_fmu(str(fmu), fmi_type="ModelExchange", stop_time=2.0, output_interval=1e-3, input=force,
                      relative_tolerance=1e-8, output=["x", "F_stop", "x_plus"])
    cs = cosimulate(fmu, lambda _: {"F": 10.0}, 2.0, outputs=["x", "F_stop", "x_plus"])
    assert me["x"].max() > 0.0101, "the mass must hit the stop at x_stop = 0.01"
    for result in (me, {name: cs[name].to_numpy() for name in cs.columns}):
        in_contact = result["x"] > 0.01 + 1e-9
        assert np.allclose(result["F_stop"][in_contact], 1e4 * (result["x"][in_contact] - 0.01), rtol=1e-9)
        assert np.all(result["F_stop"][result["x"] < 0.01 - 1e-9] == 0.0)
        # At an event the importer also records the left limit, up to the hysteresis band (runtime/model.h).
        np.testing.assert_allclose(result["x_plus"], np.maximum(result["x"], 0.0), rtol=0, atol=1e-9)
    assert np.max(np.abs(np.interp(cs["time"], me["time"], me["x"]) - cs["x"])) < 1e-4 * 0.0141


def test_algebraic_loop_is_solved_at_every_point(test_fmus):
    run = cosimulate(test_fmus["NonlinearLoop"], lambda t: {"u": 1.0 + t}, 2.0, step=1e-2,
                     outputs=["a", "b", "s", "u"])
    a, b, s, u = (run[name].to_numpy() for name in ("a", "b", "s", "u"))
    np.testing.assert_allclose(a + b**3, u + s, atol=1e-10)
    np.testing.assert_allclose(b, 0.5 * a + 0.1 * np.sin(a), atol=1e-10)


def test_calculated_parameters_and_start_values_follow_the_parameters(test_fmus):
    run = cosimulate(test_fmus["Derived"], lambda _: {"u": 1.0}, 1.0, parameters={"tau": 0.2, "gain": 3.0},
                     outputs=["y", "rate", "y0"])
    assert run["rate"].iloc[0] == pytest.approx(5.0) and run["y0"].iloc[0] == pytest.approx(1.5)
    expected = 3.0 + (1.5 - 3.0) * np.exp(-run["time"].to_numpy() / 0.2)
    np.testing.assert_allclose(run["y"], expected, rtol=1e-5)


def test_an_initial_equation_on_parameters_sets_the_start_value(test_fmus):
    run = cosimulate(test_fmus["InitialEquation"], lambda _: {}, 1.0, parameters={"x0": 1.0}, outputs=["x"])
    np.testing.assert_allclose(run["x"], 3.0 * np.exp(-run["time"].to_numpy()), rtol=1e-5)


def test_relations_follow_inputs_set_between_steps_even_without_states(test_fmus):
    run = cosimulate(test_fmus["Saturation"], lambda t: {"u": 2.0 * t}, 1.0, step=0.1, outputs=["u", "y"])
    np.testing.assert_allclose(run["y"], np.minimum(run["u"], 1.0), rtol=0, atol=1e-12)


def test_the_fmu_refuses_what_the_standard_forbids(test_fmus):
    from fmpy import extract, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave

    fmu = test_fmus["Derived"]
    description = read_model_description(str(fmu))
    references = {v.name: v.valueReference for v in description.modelVariables}
    directory = extract(str(fmu))
    wrong_guid = FMU2Slave(guid="{not-this-fmu}", unzipDirectory=directory, modelIdentifier="Derived",
                           instanceName="wrong")
    with pytest.raises(Exception, match="instantiate"):
        wrong_guid.instantiate()
    slave = FMU2Slave(guid=description.guid, unzipDirectory=directory, modelIdentifier="Derived", instanceName="ok")
    slave.instantiate()
    try:
        with pytest.raises(FMICallException):
            slave.setReal([references["rate"]], [1.0])  # a calculated parameter
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        with pytest.raises(FMICallException):
            slave.setReal([references["tau"]], [1.0])  # a fixed parameter after initialization
        slave.setReal([references["u"]], [2.0])  # inputs stay settable
        slave.doStep(0.0, 0.1)
    finally:
        slave.freeInstance()


@pytest.mark.parametrize("step", [1e-4, 1e-2])
def test_cosimulation_accuracy_does_not_depend_on_the_communication_step(actuator_fmus, step):
    example = EXAMPLE_OF["EHB"]
    signals = [name for name, _ in reference.equations("EHB").outputs]
    expected = reference.simulate("EHB", example.inputs, 1.2, dt_out=1e-2, breakpoints=example.inputs.breakpoints)
    run = cosimulate(actuator_fmus["EHB"], example.inputs, 1.2, step=step, outputs=signals)
    for deviation in deviations(run, expected, signals):
        assert deviation.fraction_of_peak < TOLERANCE_OF_PEAK[deviation.signal], deviation
