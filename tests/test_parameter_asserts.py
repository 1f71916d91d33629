"""Parameter checks of the Modelica library (assert, as the MSL's Resistor, Limiter and StateSpace):
a bad value fails at initialization with a message naming the parameter, in the FMUs of the
embedded back end and in rumoca's simulator. They check the physical ranges of
orchestrator.physics.parameters (its Domain per parameter); Table 1's bounds are the optimizer's
search box, and a value outside them initializes."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
import rumoca
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from orchestrator.library import frontend as modelica
from orchestrator.physics.parameters import parameter_set, parameters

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
def test_every_table1_parameter_outside_its_domain_fails_initialization_naming_it(actuator_fmus, actuator, capsys):
    for p in parameters(actuator).values():
        if not p.optimized:
            continue
        for bad in (p.domain.lower, -p.value) + ((p.domain.upper,) if math.isfinite(p.domain.upper) else ()):
            ok, logged = initialize(actuator_fmus[actuator], {p.name: bad}, capsys)
            assert not ok, f"{actuator}.{p.name} = {bad:g} initialized"
            # The actuator's own check, or for alpha the Wedge element's, which comes first.
            assert re.search(rf"\b{p.name}\b", logged), logged


@pytest.mark.parametrize("actuator", ACTUATORS)
def test_table1_sets_and_values_beyond_table1s_box_initialize(actuator_fmus, actuator, capsys):
    for name in ("initial", "paper_tf", "paper_nl"):
        assert initialize(actuator_fmus[actuator], parameter_set(actuator, name), capsys)[0], name
    # Table 1's bounds are the optimizer's box, not the model's: a decade beyond either end is physical
    # (the wedge angle stays inside (0, pi/2)).
    table = [p for p in parameters(actuator).values() if p.optimized]
    for beyond in ({p.name: p.lower / 10 for p in table},
                   {p.name: min(p.upper * 10, (p.upper + p.domain.upper) / 2) for p in table}):
        ok, logged = initialize(actuator_fmus[actuator], beyond, capsys)
        assert ok, logged


@pytest.mark.parametrize("actuator, name, bad", [("EHB", "P_in", -1e6), ("EHB", "rho", 0.0), ("EMB", "sigma_0", -1.0),
                                                 ("EMB", "x_0", -1e-4), ("EWB", "K_ax", -1.0), ("EWB", "omega_s", 0.0)])
def test_a_non_physical_value_fails_initialization_naming_it(actuator_fmus, actuator, name, bad, capsys):
    ok, logged = initialize(actuator_fmus[actuator], {name: bad}, capsys)
    assert not ok
    assert f"{actuator}: {name} (" in logged, logged


def test_modelica_checks_are_the_physical_domains_of_orchestrator_parameters():
    """Every Table 1 parameter's assert, read from the Modelica source, is parameters.py's Domain."""
    check = re.compile(r"assert\((\w+) > 0(?: and \1 < ([\d.e+-]+))?,")
    for actuator in ACTUATORS:
        text = modelica.class_file(f"BrakeByWire.Actuators.{actuator}").read_text()
        asserted = {name: float(upper) if upper else math.inf for name, upper in check.findall(text)}
        for p in parameters(actuator).values():
            if p.optimized:
                assert p.domain.lower == 0 and p.domain.lower_open and p.domain.upper_open, p.name
                assert asserted.get(p.name) == p.domain.upper, f"{actuator}.{p.name}"
        assert "Table 1's bounds [" not in text, actuator


def test_rumoca_stops_a_bad_parameter_at_initialization(tmp_path):
    package = tmp_path / "BadParameter"
    package.mkdir()
    (package / "package.mo").write_text(
        'package BadParameter\n  model EMBWithNegativeInductance\n'
        '    extends BrakeByWire.Examples.EMBVoltageSteps(emb(L_m = -0.1));\n  end EMBWithNegativeInductance;\nend BadParameter;\n')
    session = rumoca.Session(roots=[str(modelica.MODELICA_ROOT), str(tmp_path)])
    model = session.load(str(package / "package.mo"), model="BadParameter.EMBWithNegativeInductance")
    with pytest.raises(rumoca.SimulationError, match=r"EMB: L_m \(motor inductance\) must be positive"):
        model.simulate((0.0, 0.01), config=rumoca.SimConfig(solver="bdf", dt=1e-3))
