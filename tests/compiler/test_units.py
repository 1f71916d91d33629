"""Modelica unit strings to the SI base units of modelDescription.xml's UnitDefinitions."""
from __future__ import annotations

import math
import re

import pytest

from modelica_compiler.errors import BuildError
from modelica_compiler.units import base_unit


@pytest.mark.parametrize("text, factor, exponents", [
    ("N", 1.0, {"kg": 1, "m": 1, "s": -2}),
    ("N.m/s2", 1.0, {"kg": 1, "m": 2, "s": -4}),
    ("N.m.s/rad", 1.0, {"kg": 1, "m": 2, "s": -1, "rad": -1}),
    ("kg.m2", 1.0, {"kg": 1, "m": 2}),
    ("m3/s", 1.0, {"m": 3, "s": -1}),
    ("(m/s)/s", 1.0, {"m": 1, "s": -2}),
    ("1/s", 1.0, {"s": -1}),
    ("1", 1.0, {}),
    ("Ohm", 1.0, {"kg": 1, "m": 2, "s": -3, "A": -2}),
    ("mm", 1e-3, {"m": 1}),
    ("kW", 1e3, {"kg": 1, "m": 2, "s": -3}),
    ("MPa", 1e6, {"kg": 1, "m": -1, "s": -2}),
    ("deg", math.pi / 180, {"rad": 1}),
])
def test_units_become_si_base_units(text, factor, exponents):
    unit = base_unit(text)
    assert unit.factor == pytest.approx(factor) and unit.exponents == exponents


@pytest.mark.parametrize("text", ["N m", "m/s/s", "furlong", "m^2", "(m"])
def test_invalid_units_are_refused_by_name(text):
    with pytest.raises(BuildError, match=re.escape(f"unit '{text}'")):
        base_unit(text)
