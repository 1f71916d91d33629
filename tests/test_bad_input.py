"""Any input, from the command line or the Python API: a result, a clear error (ValueError naming the
parameter), a DesignError (physical values whose controllers cannot be designed) or a
ClosedLoopFailure, within a time limit; never a traceback, a hang or a number computed from nonsense."""

from __future__ import annotations

import collections
import math
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from orchestrator import ACTUATORS
from orchestrator.studies.simulate import simulate
from orchestrator.errors import ClosedLoopFailure
from orchestrator.loop.master import WALL_BUDGET
from orchestrator.control.youla import DesignError
from orchestrator.physics.parameters import parameters

REPOSITORY = Path(__file__).resolve().parents[1]
TIME_LIMIT = WALL_BUDGET + 60.0
"""Seconds one simulation may take in these tests: the loops' own budget, and start-up."""
OUTCOMES: collections.Counter = collections.Counter()
"""What the examples gave, by interface and outcome (printed at the end: pytest -s)."""


def _value(p):
    """A value for parameter ``p``: plausible (inside Table 1's bounds, or within a decade of the
    default), on the edge (zero, negative) or nonsense (NaN, infinities, huge, tiny)."""
    plausible = (st.floats(p.lower, p.upper) if p.optimized
                 else st.floats(-1.0, 1.0).map(lambda e: p.value * 10 ** e if p.value else e))
    nonsense = st.one_of(st.sampled_from([0.0, -p.value, -1.0, math.nan, math.inf, -math.inf]),
                         st.floats(allow_nan=True, allow_infinity=True))
    return st.one_of(plausible, plausible, plausible, plausible, plausible, nonsense)


@st.composite
def cases(draw):
    actuator = draw(st.sampled_from(ACTUATORS))
    table = list(parameters(actuator).values())
    chosen = draw(st.lists(st.sampled_from(table), min_size=1, max_size=3, unique_by=lambda p: p.name))
    overrides = {p.name: draw(_value(p)) for p in chosen}
    if draw(st.sampled_from([False] * 9 + [True])):     # an unknown name one time in ten
        overrides[draw(st.sampled_from(["bogus", "k_t", "Kt", ""]))] = 1.0
    return actuator, overrides


def _names_a_parameter(message: str, overrides: dict) -> bool:
    return any(f".{name} " in message or f" {name}" in message for name in overrides)


@settings(max_examples=80, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(case=cases(), plant=st.sampled_from(["fast", "fast", "fast", "fmu", "reference"]))
def test_python_api_gives_a_result_a_clear_error_or_a_closed_loop_failure(case, plant):
    actuator, overrides = case
    started = time.monotonic()
    try:
        result = simulate(actuator, overrides=overrides, plant=plant)
    except DesignError:                 # physical values whose controllers cannot be designed
        OUTCOMES["api: DesignError"] += 1
    except ValueError as err:
        assert _names_a_parameter(str(err), overrides), err
        assert "allowed" in str(err) or "bounds" in str(err) or "no parameter" in str(err), err
        OUTCOMES["api: clear error"] += 1
    except ClosedLoopFailure:
        OUTCOMES["api: ClosedLoopFailure"] += 1
    else:
        assert not any(math.isnan(v) for v in result.values()), result
        assert all(math.isfinite(v) for k, v in result.items() if k != "settling_time_s"), result  # inf: never settles
        OUTCOMES["api: result"] += 1
    assert time.monotonic() - started < TIME_LIMIT


def test_the_examples_gave_results_and_clear_errors():
    """The property above passes on any mix of outcomes, even none but errors: the examples
    (derandomized, so always the same 80) must have reached both a result and a clear error, or the
    test would hold nothing about either branch."""
    if not any(key.startswith("api: ") for key in OUTCOMES):
        pytest.skip("runs after test_python_api_gives_a_result_a_clear_error_or_a_closed_loop_failure")
    assert OUTCOMES["api: result"] >= 10 and OUTCOMES["api: clear error"] >= 5, dict(OUTCOMES)


# Six examples: each is a fresh interpreter (about 3 s); the command line only wraps the API above,
# whose 80 examples explore the values, so these check the exit codes and messages of the wrapping.
@settings(max_examples=6, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(case=cases())
def test_command_line_gives_a_result_a_clear_error_or_a_closed_loop_failure(case):
    actuator, overrides = case
    command = [sys.executable, "-m", "orchestrator", "simulate", "--actuator", actuator,
               *(f"--param={name}={value!r}" for name, value in overrides.items())]
    done = subprocess.run(command, capture_output=True, text=True, cwd=REPOSITORY, timeout=TIME_LIMIT)
    assert "Traceback" not in done.stderr, done.stderr
    last = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else ""     # after any numpy warnings
    if done.returncode == 0:
        assert "E_usage_J" in done.stdout and "plant: fast" in done.stdout
        OUTCOMES["cli: result"] += 1
    elif done.returncode == 2:
        assert last.startswith("error: ") and _names_a_parameter(last, overrides), done.stderr
        OUTCOMES["cli: clear error"] += 1
    else:
        assert done.returncode == 1 and last.startswith("failed: "), (done.returncode, done.stderr)
        OUTCOMES["cli: failed (design or closed loop)"] += 1


@pytest.fixture(scope="module", autouse=True)
def _report_outcomes():
    yield
    print(f"\nproperty-based outcomes: {dict(sorted(OUTCOMES.items()))}")
