"""rumoca's simulation of each Examples model against the numpy reference model."""

from __future__ import annotations

import numpy as np
import pytest

from orchestrator.examples import EXAMPLES
from orchestrator.reference import equations

from conftest import reference_run, rumoca_run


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
def test_rumoca_matches_reference_within_1pct_of_peak(example):
    ex, model, ref = EXAMPLES[example], rumoca_run(example), reference_run(example)
    assert ref["F_cl [N]"].max() > 1e3, "the example must drive the actuator into contact"
    for name, _ in equations(ex.actuator).outputs:
        ours, theirs = model[f"{ex.instance}.{name}"].to_numpy(), ref[column(ref, name)].to_numpy()
        deviation = np.max(np.abs(ours - theirs)) / np.max(np.abs(theirs))
        assert deviation < 0.01, f"{example} {name}: largest deviation {deviation:.3%} of the peak"
