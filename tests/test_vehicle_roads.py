"""Burckhardt's road presets: one definition (orchestrator.physics.roads), the Modelica presets and the
parameter table held to it, the law's peak and locked-wheel values, and bad input."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from orchestrator.library import frontend as modelica
from orchestrator.physics.parameters import parameters
from orchestrator.physics import roads

MODELICA_NAMES = {"dry_asphalt": "dryAsphalt", "wet_asphalt": "wetAsphalt", "snow": "snow", "ice": "ice"}
PRESET = re.compile(r"constant\s+BrakeByWire\.Vehicle\.Roads\.Burckhardt\s+(\w+)\s*=\s*"
                    r"BrakeByWire\.Vehicle\.Roads\.Burckhardt\(c1=([^,]+),\s*c2=([^,]+),\s*c3=([^)]+)\)")


def test_modelica_presets_are_the_python_rows():
    text = (modelica.MODELICA_ROOT / "BrakeByWire/Vehicle/Roads/package.mo").read_text()
    presets = {m[0]: tuple(float(v) for v in m[1:]) for m in PRESET.findall(text)}
    assert presets == {MODELICA_NAMES[name]: (r.c1, r.c2, r.c3) for name, r in roads.ROADS.items()}


def test_tyre_and_parameter_table_default_to_dry_asphalt():
    dry = roads.road("dry_asphalt")
    table = parameters("Vehicle")
    assert (table["c1"].value, table["c2"].value, table["c3"].value) == (dry.c1, dry.c2, dry.c3)
    flat = modelica.load("BrakeByWire.Vehicle.BurckhardtTyre").parameters
    assert (flat["c1"].value, flat["c2"].value, flat["c3"].value) == (dry.c1, dry.c2, dry.c3)


@pytest.mark.parametrize("name", sorted(roads.ROADS))
def test_peak_is_the_maximum_of_the_law(name):
    s = np.linspace(0.0, 1.0, 200001)
    curve = roads.mu(name, s)
    s_peak, mu_peak = roads.peak(name)
    assert mu_peak == pytest.approx(curve.max(), rel=1e-9)
    if roads.ROADS[name].c3 > 0:
        assert s_peak == pytest.approx(s[curve.argmax()], abs=1e-5)
    # Odd in the slip: the same force the other way when the tyre drives.
    assert roads.mu(name, -0.1) == -roads.mu(name, 0.1)


def test_known_values():
    # Dry asphalt: peak near s = 0.17 (mu 1.17), locked wheel mu = c1 (1 - e^-c2) - c3 = 0.7601.
    s_peak, mu_peak = roads.peak("dry_asphalt")
    assert s_peak == pytest.approx(math.log(1.2801 * 23.99 / 0.52) / 23.99, rel=1e-12)
    assert (round(s_peak, 3), round(mu_peak, 3)) == (0.17, 1.17)
    assert roads.mu_locked("dry_asphalt") == pytest.approx(1.2801 - 0.52, rel=1e-9)
    # Friction falls from dry to wet to snow to ice, at the peak and locked.
    order = ["dry_asphalt", "wet_asphalt", "snow", "ice"]
    assert [roads.peak(n)[1] for n in order] == sorted((roads.peak(n)[1] for n in order), reverse=True)
    assert [roads.mu_locked(n) for n in order] == sorted((roads.mu_locked(n) for n in order), reverse=True)


def test_bad_input():
    with pytest.raises(ValueError, match=r"unknown road 'gravel': choose one of dry_asphalt, wet_asphalt, snow, ice"):
        roads.road("gravel")
    with pytest.raises(ValueError, match="unknown road"):
        roads.mu("Dry asphalt", 0.1)
    with pytest.raises(ValueError, match="slip must be finite"):
        roads.mu("snow", [0.1, math.nan])
