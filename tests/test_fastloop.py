"""The fast closed loop (orchestrator.fastloop) against closed_loop.run with the reference plant.

The kernel runs the plant FMUs built for this test session (as `make fmus` builds them, into
pytest's session directory, shared with the other FMU tests). No timing here: the speed is
measured by `python -m orchestrator.bench`.
"""

from __future__ import annotations

import functools
import math
import os
import re
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from orchestrator import closed_loop, fastloop
from orchestrator.closed_loop import ClosedLoopFailure
from orchestrator.control import cascade
from orchestrator.fastloop import build
from orchestrator.fastloop import loop as fastloop_loop
from orchestrator.fmubuild.build import ACTUATOR_LIBRARY, ACTUATOR_TARGETS, build_fmus
from orchestrator.metrics import metrics
from orchestrator.parameters import parameter_set
from orchestrator.scenarios import SCENARIOS, Scenario

CASES = [("EHB", "initial", "step"), ("EMB", "initial", "step"), ("EWB", "initial", "step"),
         ("EWB", "paper_tf", "ramp")]
"""The initial sets on the step, and the EWB's TF-based set (saturating its voltage) on the ramp."""
TOLERANCE_OF_PEAK = 0.01


@pytest.fixture(scope="module")
def fmus(tmp_path_factory) -> dict[str, Path]:
    return build_fmus(list(ACTUATOR_TARGETS), ACTUATOR_LIBRARY, tmp_path_factory.getbasetemp() / "fmus")


@functools.cache
def reference_run(actuator: str, parameter_set_name: str, scenario_name: str):
    return closed_loop.run(actuator, parameter_set(actuator, parameter_set_name), SCENARIOS[scenario_name])


@pytest.mark.parametrize("actuator, parameter_set_name, scenario_name", CASES)
def test_fast_path_matches_the_reference_loop(fmus, actuator, parameter_set_name, scenario_name):
    reference = reference_run(actuator, parameter_set_name, scenario_name)
    fast = fastloop.run(actuator, parameter_set(actuator, parameter_set_name), SCENARIOS[scenario_name],
                        fmu=fmus[actuator])
    assert list(fast.frame.columns) == list(reference.frame.columns)
    assert np.array_equal(fast.frame["time [s]"], reference.frame["time [s]"])
    for name in ("F_cl [N]", "P_usage [W]", "E_usage [J]"):
        f, r = fast.frame[name].to_numpy(), reference.frame[name].to_numpy()
        assert np.max(np.abs(f - r)) <= TOLERANCE_OF_PEAK * np.max(np.abs(r)), name
    m, mr = metrics(fast), metrics(reference)
    assert m.E_usage_J == pytest.approx(mr.E_usage_J, rel=0.01)
    assert m.max_power_W == pytest.approx(mr.max_power_W, rel=0.01)
    assert abs(m.overshoot_pct - mr.overshoot_pct) <= 0.1        # percentage points
    assert math.isfinite(mr.settling_time_s)
    assert abs(m.settling_time_s - mr.settling_time_s) <= max(50e-6, 0.01 * mr.settling_time_s)


def _sign_flipped(design, loops):
    """The same cascade with the controllers of the given loops negated: positive feedback."""
    new = list(design.loops)
    for i in loops:
        new[i] = replace(new[i], controller=replace(new[i].controller, gain=-new[i].controller.gain))
    return replace(design, loops=tuple(new))


def _failure_of(function) -> str:
    with pytest.raises(ClosedLoopFailure) as failure:
        function()
    return str(failure.value)


def test_a_diverging_design_fails_cleanly_like_the_reference(fmus):
    """EMB: the pads run into the caliper at full voltage; EWB: the controller states overflow to NaN.
    The fast path fails at the same sample and for the same reason as the reference loop."""
    cases = (("EMB", "paper_nl", r"EMB closed loop diverged at t = (\d\.\d+) s: F_cl = .* beyond"),
             ("EWB", "initial", r"EWB closed loop diverged at t = (\d\.\d+) s: controller signals not finite"))
    for actuator, set_name, pattern in cases:
        p = parameter_set(actuator, set_name)
        flipped = _sign_flipped(cascade.design(actuator, p), (0, 1))
        fast = _failure_of(lambda: fastloop.run(actuator, p, SCENARIOS["step"], controller_design=flipped,
                                                fmu=fmus[actuator]))
        reference = _failure_of(lambda: closed_loop.run(actuator, p, SCENARIOS["step"], controller_design=flipped))
        fast_time, reference_time = (re.match(pattern, text) for text in (fast, reference))
        assert fast_time and reference_time, (fast, reference)
        assert fast_time.group(1) == reference_time.group(1), (fast, reference)
    # the instance is reusable after a failure
    p = parameter_set("EWB", "initial")
    assert metrics(fastloop.run("EWB", p, SCENARIOS["step"], fmu=fmus["EWB"])).settling_time_s < 2.0


def _rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_no_memory_growth_and_no_files_over_many_runs(fmus):
    """300 short runs after a warm-up: RSS grows by allocator noise only (a run's recorded rows
    alone are 72 kB, so keeping them would add 21 MB), one FMU instance serves them all, and no
    file is left under build/fastloop or in the temporary directory."""
    p = parameter_set("EMB", "initial")
    short = Scenario("short", duration=0.05)
    design = cascade.design("EMB", p)      # python-control's redesign is not under test here
    run = functools.partial(fastloop.run, "EMB", p, short, controller_design=design, fmu=fmus["EMB"])
    for _ in range(100):
        run()
    files = sorted(build.BUILD_DIR.rglob("*"))
    instances = dict(fastloop_loop._PLANTS)
    before = _rss_bytes()
    for _ in range(300):
        run()
    assert _rss_bytes() - before < 1 << 20
    assert fastloop_loop._PLANTS == instances
    assert sorted(build.BUILD_DIR.rglob("*")) == files
    assert not list(Path(tempfile.gettempdir()).glob("bbw-fastloop-*"))    # the FMU binaries' copies


def test_missing_fmu_and_bad_input_fail_fast(tmp_path):
    with pytest.raises(FileNotFoundError, match="make fmus"):
        fastloop.run("EMB", {}, SCENARIOS["step"], fmu=tmp_path / "EMB.fmu")
    with pytest.raises(ValueError, match="unknown actuator"):
        fastloop.run("ABS", {}, SCENARIOS["step"])
    with pytest.raises(ValueError, match="outside Table 1's bounds"):
        fastloop.run("EMB", {"R_m": 10.0}, SCENARIOS["step"])


def test_kernel_builds_warning_free(tmp_path):
    """gcc -Wall -Wextra -Wpedantic -Wshadow -Werror: any warning fails the build."""
    library = build.kernel_library(tmp_path)
    assert library.is_file() and library.parent == tmp_path
    assert build.kernel_library(tmp_path) == library          # built once per source version
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".part")]
