"""Parameter checks of the Modelica library (assert, as the MSL's Resistor, Limiter and StateSpace):
a bad value fails at initialization with a message naming the parameter, in the FMUs of the
embedded back end and in rumoca's simulator; the Table 1 bounds they check are orchestrator.physics.parameters'."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import rumoca
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from orchestrator.library import frontend as modelica
from orchestrator.physics.parameters import BOUND_SLACK, parameter_set, parameters

ACTUATORS = ("EHB", "EMB", "EWB")


@pytest.fixture(scope="module")
def actuator_fmus(built_fmus) -> dict[str, Path]:
    return built_fmus


def initialize(fmu: Path, values: dict[str, float], capsys) -> tuple[bool, str]:
    """(initialization succeeded, what the FMU logged) for ``values`` set before initialization.

    FMPy's default logger prints the FMU's messages (their printf arguments formatted by its native
    proxy); capsys collects them.
    """
    description = read_model_description(str(fmu))
    references = {v.name: v.valueReference for v in description.modelVariables}
    slave = FMU2Slave(guid=description.guid, unzipDirectory=extract(str(fmu)),
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName="check")
    slave.instantiate()
    capsys.readouterr()
    try:
        slave.setupExperiment(startTime=0.0)
        slave.setReal([references[n] for n in values], [float(v) for v in values.values()])
        slave.enterInitializationMode()
        try:
            slave.exitInitializationMode()
        except FMICallException:
            return False, capsys.readouterr().out
        slave.terminate()
        return True, capsys.readouterr().out
    finally:
        slave.freeInstance()


@pytest.mark.parametrize("actuator", ACTUATORS)
def test_every_table1_parameter_out_of_bounds_fails_initialization_naming_it(actuator_fmus, actuator, capsys):
    for p in parameters(actuator).values():
        if not p.optimized:
            continue
        for bad in (p.lower * (1 - 1e-6), p.upper * (1 + 1e-6)):
            ok, logged = initialize(actuator_fmus[actuator], {p.name: bad}, capsys)
            assert not ok, f"{actuator}.{p.name} = {bad:g} initialized"
            assert f"{actuator}: {p.name} (" in logged and "Table 1's bounds" in logged, logged


@pytest.mark.parametrize("actuator", ACTUATORS)
def test_table1_sets_and_the_corners_of_the_box_initialize(actuator_fmus, actuator, capsys):
    for name in ("initial", "paper_tf", "paper_nl"):
        assert initialize(actuator_fmus[actuator], parameter_set(actuator, name), capsys)[0], name
    # The optimizer's log-scaled box reaches its corners up to rounding: the slack of check_values.
    table = [p for p in parameters(actuator).values() if p.optimized]
    for corner in ({p.name: p.lower * (1 - BOUND_SLACK / 2) for p in table},
                   {p.name: p.upper * (1 + BOUND_SLACK / 2) for p in table}):
        ok, logged = initialize(actuator_fmus[actuator], corner, capsys)
        assert ok, logged


@pytest.mark.parametrize("actuator, name, bad", [("EHB", "P_in", -1e6), ("EHB", "rho", 0.0), ("EMB", "sigma_0", -1.0),
                                                 ("EMB", "x_0", -1e-4), ("EWB", "K_ax", -1.0), ("EWB", "omega_s", 0.0)])
def test_a_non_physical_value_fails_initialization_naming_it(actuator_fmus, actuator, name, bad, capsys):
    ok, logged = initialize(actuator_fmus[actuator], {name: bad}, capsys)
    assert not ok
    assert f"{actuator}: {name} (" in logged, logged


def test_modelica_bounds_are_those_of_orchestrator_parameters():
    """The asserted Table 1 bounds, read from the Modelica source, equal parameters.py's."""
    check = re.compile(r"assert\((\w+) >= ([\d.e+-/]+)\*\(1 - boundSlack\) and \1 <= ([\d.e+-/]+)\*\(1 \+ boundSlack\)")
    slack = re.compile(r"constant Real boundSlack = ([\d.e+-]+)")
    for actuator in ACTUATORS:
        text = modelica.class_file(f"BrakeByWire.Actuators.{actuator}").read_text()
        asserted = {name: (eval(lo), eval(hi)) for name, lo, hi in check.findall(text)}  # literals and 6/266
        expected = {p.name: (p.lower, p.upper) for p in parameters(actuator).values() if p.optimized}
        assert asserted.keys() == expected.keys(), actuator
        for name, (lo, hi) in expected.items():
            assert asserted[name] == pytest.approx((lo, hi), rel=1e-15), f"{actuator}.{name}"
        assert float(slack.search(text).group(1)) == BOUND_SLACK


def test_rumoca_stops_a_bad_parameter_at_initialization(tmp_path):
    package = tmp_path / "BadParameter"
    package.mkdir()
    (package / "package.mo").write_text(
        'package BadParameter\n  model EMBWithTooLargeInductance\n'
        '    extends BrakeByWire.Examples.EMBVoltageSteps(emb(L_m = 0.1));\n  end EMBWithTooLargeInductance;\nend BadParameter;\n')
    session = rumoca.Session(roots=[str(modelica.MODELICA_ROOT), str(tmp_path)])
    model = session.load(str(package / "package.mo"), model="BadParameter.EMBWithTooLargeInductance")
    with pytest.raises(rumoca.SimulationError, match=r"EMB: L_m \(motor inductance\) must lie within Table 1's bounds"):
        model.simulate((0.0, 0.01), config=rumoca.SimConfig(solver="bdf", dt=1e-3))
