"""The parameter table: Table 1's sets are inside Table 1's bounds, and bad input is named."""

from __future__ import annotations

import math

import pytest

from orchestrator import ACTUATORS
from orchestrator.physics.parameters import PARAMETER_SETS, check_values, parameter_set, parameters


@pytest.mark.parametrize("actuator", ACTUATORS)
@pytest.mark.parametrize("name", PARAMETER_SETS)
def test_every_table1_set_is_inside_the_bounds(actuator, name):
    values = parameter_set(actuator, name)
    assert check_values(actuator, values) == values


def test_sets_differ_only_in_table1_parameters():
    for actuator in ACTUATORS:
        table = parameters(actuator)
        for name in ("paper_tf", "paper_nl"):
            changed = {k for k, v in parameter_set(actuator, name).items() if v != table[k].value}
            assert changed and changed <= {k for k, p in table.items() if p.optimized}


def test_every_parameter_has_unit_origin_and_description():
    for model in ("EHB", "EMB", "EWB", "Vehicle"):
        for p in parameters(model).values():
            assert p.unit and p.origin and p.description and math.isfinite(p.value), p.name


def test_ewb_wedge_angle_is_in_radians():
    assert parameter_set("EWB", "initial")["alpha"] == pytest.approx(math.radians(10))
    assert parameter_set("EWB", "paper_nl")["alpha"] == pytest.approx(math.radians(24))


def test_bad_input_names_what_is_wrong():
    with pytest.raises(ValueError, match=r"EMB.K_t = 1 N.m/A is outside Table 1's bounds \[0.05, 0.52\]"):
        check_values("EMB", {"K_t": 1.0})
    with pytest.raises(ValueError, match="EMB has no parameter.*K_x"):
        check_values("EMB", {"K_x": 1.0})
    with pytest.raises(ValueError, match="not a finite number"):
        check_values("EHB", {"P_in": float("nan")})
    with pytest.raises(ValueError, match="unknown actuator 'ABS'"):
        parameter_set("ABS")
    with pytest.raises(ValueError, match="unknown parameter set 'best'"):
        parameter_set("EMB", "best")
