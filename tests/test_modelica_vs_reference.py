"""rumoca's simulation of each Examples model against the numpy reference model."""

from __future__ import annotations

import numpy as np
import pytest

from orchestrator.physics.examples import EXAMPLES
from orchestrator.physics.reference import equations

from conftest import reference_run, rumoca_run

TOLERANCE_OF_PEAK = 3e-6
"""Largest deviation of any output as a fraction of the reference's peak. Measured (rumoca 0.10.2 BDF
at rtol 1e-8 against scipy's Radau, both pinned): at most 2.8e-7 (EMB omega_m; EHB E_usage 2.7e-7,
every other output below 1.7e-7); a different solver version may move it, the bound is ten times."""


def column(frame, name):
    return next(c for c in frame.columns if c.split(" [")[0] == name)


@pytest.mark.parametrize("example", sorted(EXAMPLES))
def test_examples_drive_the_same_inputs(example):
    ex, model, ref = EXAMPLES[example], rumoca_run(example), reference_run(example)
    np.testing.assert_allclose(model["time"], ref["time [s]"], atol=1e-9)
    for name, _ in equations(ex.actuator).inputs:
        expected = np.array([ex.inputs(t)[name] for t in model["time"]])
        np.testing.assert_allclose(model[f"{ex.instance}.{name}"], expected, atol=1e-12, err_msg=name)


@pytest.mark.parametrize("example", sorted(EXAMPLES))
def test_rumoca_matches_reference_within_3e_6_of_peak(example):
    ex, model, ref = EXAMPLES[example], rumoca_run(example), reference_run(example)
    assert ref["F_cl [N]"].max() > 1e3, "the example must drive the actuator into contact"
    for name, _ in equations(ex.actuator).outputs:
        ours, theirs = model[f"{ex.instance}.{name}"].to_numpy(), ref[column(ref, name)].to_numpy()
        deviation = np.max(np.abs(ours - theirs)) / np.max(np.abs(theirs))
        assert deviation < TOLERANCE_OF_PEAK, f"{example} {name}: largest deviation {deviation:.3g} of the peak"
