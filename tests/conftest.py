"""Shared fixtures: one rumoca run and one reference run per example, reused by several tests."""

from __future__ import annotations

import functools

import numpy as np
import pandas as pd

from orchestrator.library import frontend as modelica
from orchestrator.physics import reference
from orchestrator.physics.examples import EXAMPLES


@functools.cache
def rumoca_run(example: str) -> pd.DataFrame:
    """rumoca's BDF simulation of an example, with event instants reduced to their right limit."""
    ex = EXAMPLES[example]
    frame = modelica.simulate(ex.model, ex.stop_time, dt=1e-4)
    frame["time"] = np.round(frame["time"].to_numpy(), 9)
    return frame.drop_duplicates("time", keep="last").reset_index(drop=True)


@functools.cache
def reference_run(example: str) -> pd.DataFrame:
    ex = EXAMPLES[example]
    return reference.simulate(ex.actuator, ex.inputs, ex.stop_time, dt_out=1e-4, breakpoints=ex.inputs.breakpoints)
