"""The actuator states' nominals: of physical size, in the modelDescription, and what they buy an importer.

An importer that scales its absolute tolerance by the nominals (FMPy's Model Exchange does) left the
small states almost unchecked while every nominal was 1: at FMPy's default tolerance the EMB's
paper_nl run stalled at t = 1.2 s after 60 s of wall time with I_m off by 124 % of its peak, and the
EMB's paper_tf set was 11 % off. With the nominals of modelica/BrakeByWire every Table 1 set stays
within the 0.5 % of peak this test enforces.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from fmpy import simulate_fmu

from orchestrator.physics import reference
from orchestrator.physics.examples import EXAMPLES
from modelica_compiler.harness import deviations
from orchestrator.physics.parameters import PARAMETER_SETS, check_values, parameter_set

EXAMPLE_OF = {ex.actuator: ex for ex in EXAMPLES.values()}
# Measured worst deviations / peak (FMPy 0.3.32 ME, CVode at its default tolerance, 1 ms output):
# EHB 0.003 %, 0.007 %, 0.009 %; EMB 0.012 %, 0.099 %, 0.197 %; EWB 0.001 %, 0.009 %, 0.001 %
# (initial, paper_tf, paper_nl). The bound is the claim, 2.5 times the worst measured.
TOLERANCE_OF_PEAK = 0.005


@pytest.fixture(scope="module")
def actuator_fmus(built_fmus) -> dict[str, Path]:
    return built_fmus


def _input_table(actuator: str, stop_time: float) -> np.ndarray:
    """FMPy input table of the actuator's example steps: each jump as two rows at the same time."""
    inputs = EXAMPLE_OF[actuator].inputs
    rows = []
    for t in sorted({0.0, stop_time, *inputs.breakpoints}):
        rows.append((t, *(inputs(t - 1e-12) if t > 0 else inputs(0.0)).values()))
        rows.append((t, *inputs(t).values()))
    return np.array(rows, dtype=[("time", float)] + [(n, float) for n in inputs(0.0)])


def _states(fmu: Path) -> dict[str, float | None]:
    """State name -> nominal (None where the modelDescription gives none)."""
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    variables = list(root.find("ModelVariables"))
    names = {}
    for variable in variables:
        derivative = variable.find("Real").get("derivative") if variable.find("Real") is not None else None
        if derivative is not None:
            state = variables[int(derivative) - 1]
            nominal = state.find("Real").get("nominal")
            names[state.get("name")] = float(nominal) if nominal is not None else None
    return names


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_every_state_has_a_nominal_below_one(actuator_fmus, actuator):
    nominals = _states(actuator_fmus[actuator])
    assert nominals and all(v is not None for v in nominals.values()), nominals
    # E_usage [J] is the one state of size 10; the others are small physical quantities
    assert all(v < 1 for name, v in nominals.items() if name != "E_usage"), nominals


@pytest.mark.parametrize("parameter_set_name", PARAMETER_SETS)
@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_model_exchange_at_the_default_tolerance_matches_the_reference(actuator_fmus, actuator,
                                                                        parameter_set_name):
    values = check_values(actuator, parameter_set(actuator, parameter_set_name))
    example = EXAMPLE_OF[actuator]
    signals = [name for name, _ in reference.equations(actuator).outputs]
    result = simulate_fmu(str(actuator_fmus[actuator]), fmi_type="ModelExchange", stop_time=2.0,
                          output_interval=1e-3, input=_input_table(actuator, 2.0), output=signals,
                          start_values=values, timeout=120)
    assert result["time"][-1] == pytest.approx(2.0), "the run stopped early (timeout)"
    run = pd.DataFrame({"time": result["time"], **{s: result[s] for s in signals}})
    expected = reference.simulate(actuator, example.inputs, 2.0, params=values, dt_out=1e-3,
                                  breakpoints=example.inputs.breakpoints)
    for deviation in deviations(run, expected, signals):
        assert deviation.fraction_of_peak < TOLERANCE_OF_PEAK, deviation
