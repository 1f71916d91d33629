"""Shared fixtures: the FMUs of `make fmus`, built once; one rumoca run and one reference run per
example, reused by several tests."""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from fmu_builds import build_once
from orchestrator.fmi.build import ACTUATOR_LIBRARY, DEFAULT_TARGETS
from orchestrator.library import frontend as modelica
from orchestrator.paths import FMU_DIRECTORY
from orchestrator.physics import reference
from orchestrator.physics.examples import EXAMPLES

pytest_plugins = ["ci_skips"]     # with CI=true a skip is a failure, unless it is OpenModelica's absence


@pytest.fixture(scope="session")
def built_fmus() -> dict[str, Path]:
    """Name -> path of every FMU `make fmus` writes, in fmus/ (what the product itself runs).

    `make test` runs `make fmus` first, so this only checks the build stamps; a bare `pytest` builds
    what is missing or stale, as `make fmus` would. Once per pytest process (per xdist worker), under
    the lock of :func:`fmu_builds.build_once`.
    """
    return build_once(list(DEFAULT_TARGETS), ACTUATOR_LIBRARY, FMU_DIRECTORY)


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
