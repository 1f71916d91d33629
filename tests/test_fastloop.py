"""The fast closed loop (orchestrator.loop.fastloop) against closed_loop.run with the reference plant.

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

from orchestrator.loop import closed_loop, fastloop
from orchestrator.errors import ClosedLoopFailure
from orchestrator.control import cascade
from orchestrator.control.discrete import CONTROL_RATE
from orchestrator.loop.fastloop import build, kernel
from orchestrator.loop.fastloop import loop as fastloop_loop
from orchestrator.loop.metrics import metrics
from orchestrator.studies.optimization.parallel import worker_pool
from orchestrator.studies.optimize import search_space
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set
from orchestrator.physics.scenarios import SCENARIOS, Scenario

PAPER_CASES = [(actuator, set_name, scenario_name) for actuator in ("EHB", "EMB", "EWB")
               for set_name in PARAMETER_SETS for scenario_name in ("step", "ramp")]
"""Table 1's three sets of every actuator on the step and the ramp."""
RANDOM_POINTS = 10
"""Random points of Table 1's space per actuator (seeded) that the test checks, each on the 2 s step: the
EMB's largest clearances need up to 1.6 s to reach 1 kN, so a shorter run would not see their force build
up. They are the first 10 of the MEASURED_POINTS the tolerances were measured on (the reference loop
is the slow part of ``make test``: 78 cases took 151 s on two idle cores)."""
MEASURED_POINTS = 20
"""Random points per actuator of ``measured_deviations`` (the sweep behind the tolerances)."""
RANDOM_SEED = 17

TOLERANCE_OF_PEAK = {"F_cl": 1.2e-4, "E_usage": 3e-4, "P_usage": 1.5e-2, "P_cyl": 3e-4, "I_m": 4e-3,
                     "omega_m": 4e-4, "V_in": 2e-2, "I_ref": 2e-2, "omega_ref": 7e-6, "u_ctrl": 5e-4,
                     "u_b": 1.5e-6, "u_d": 1e-6}
"""Largest deviation of the fast path from the reference loop per recorded signal, as a fraction of
the reference's peak: about ten times the largest measured over the paper's 18 cases and 60
random points (``measured_deviations`` below, MEASURED_POINTS per actuator). Measured: F_cl 1.2e-5 (EHB random point 4; 6.4e-6 on
the paper's sets), E_usage 2.6e-5, P_usage 1.5e-3, V_in 2.1e-3, I_ref 1.8e-3 (EWB paper_tf, whose
voltage saturates), P_cyl 3.1e-5, I_m 4.1e-4, omega_m 4.0e-5, omega_ref 6.9e-7, u_ctrl 5.1e-5,
u_b 1.4e-7, u_d 9.5e-8. Both paths run the same controllers and the same SDIRK3 at the same step;
what differs is the plant's equations (the FMU's compiled code against numpy), so the figures
depend on the FMUs built, not on the machine."""
METRIC_TOLERANCE = {"E_usage_J": 5e-6, "max_power_W": 8e-3, "overshoot_pct": 1.1e-4, "settling_time_s": 50.001e-6}
"""Relative for E_usage and the peak power, percentage points for the overshoot, seconds for the
settling time. Measured: 4.7e-7 (EMB random point 8), 8.0e-4 (EWB paper_tf step), 1.1e-5 points
(EMB random point 4); the settling times were equal in all 76 cases that ran, and may differ by the
one sample (50 us) where the force crosses the band's edge."""


@pytest.fixture(scope="module")
def fmus(built_fmus) -> dict[str, Path]:
    return built_fmus


def reference_run(actuator: str, params, scenario: Scenario):
    """closed_loop.run with the reference plant, or the text of its ClosedLoopFailure (run in a worker)."""
    return _run_or_failure(lambda: closed_loop.run(actuator, params, scenario))


@pytest.fixture(scope="module")
def reference_runs() -> dict:
    """The reference loop of every case below, computed once in two worker processes (the machine's two
    cores: the reference loop is the slow part of this module). Keys: (actuator, set name or random
    point index, scenario name)."""
    cases = {(a, s, sc): (a, parameter_set(a, s), SCENARIOS[sc]) for a, s, sc in PAPER_CASES}
    cases |= {(a, k, "step"): (a, p, SCENARIOS["step"]) for a in ("EHB", "EMB", "EWB")
              for k, p in enumerate(random_points(a))}
    with worker_pool(2) as pool:
        futures = {key: pool.submit(reference_run, *case) for key, case in cases.items()}
        return {key: future.result() for key, future in futures.items()}


def random_points(actuator: str, count: int = RANDOM_POINTS) -> list[dict[str, float]]:
    """``count`` points of Table 1's space of ``actuator`` (uniform, log-scaled where the search is); the
    first ``n`` of a larger count are the same points."""
    space = search_space(actuator)
    rng = np.random.default_rng(RANDOM_SEED)
    return [space.to_physical(rng.random(space.dimension)) for _ in range(count)]


def _run_or_failure(function):
    """The run, or the text of its ClosedLoopFailure."""
    try:
        return function()
    except ClosedLoopFailure as failure:
        return str(failure)


def _failure_kind(text) -> str | None:
    """'<actuator> closed loop diverged at t = <t> s: <reason>' without the values after the reason
    (the fast path and the reference differ in their last digits there); None for a run that did not fail."""
    if not isinstance(text, str):
        return None
    match = re.match(r".*? at t = [\d.]+ s: [A-Za-z_ ]+", text)
    return match.group(0) if match else text


def compare(actuator: str, params, scenario: Scenario, fmu: Path, reference=None) -> dict[str, float] | tuple:
    """The fast path against closed_loop.run with the reference plant: each recorded signal's largest
    deviation as a fraction of the reference's peak, and the metrics' deviations (relative for
    E_usage_J and max_power_W, points for overshoot_pct, seconds for settling_time_s); or, when
    either fails, the two failure texts."""
    reference = reference or reference_run(actuator, params, scenario)
    fast = _run_or_failure(lambda: fastloop.run(actuator, params, scenario, fmu=fmu))
    if isinstance(reference, str) or isinstance(fast, str):
        return fast, reference
    assert list(fast.frame.columns) == list(reference.frame.columns)
    assert np.array_equal(fast.frame["time [s]"], reference.frame["time [s]"])
    assert np.array_equal(fast.frame["F_ref [N]"], reference.frame["F_ref [N]"])
    out = {}
    for column in list(reference.frame.columns)[2:]:
        f, r = fast.frame[column].to_numpy(), reference.frame[column].to_numpy()
        out[column.split(" [")[0]] = float(np.max(np.abs(f - r)) / np.max(np.abs(r))) if np.any(r) else \
            float(np.max(np.abs(f)))
    m, mr = metrics(fast), metrics(reference)
    out["E_usage_J"] = abs(m.E_usage_J / mr.E_usage_J - 1)
    out["max_power_W"] = abs(m.max_power_W / mr.max_power_W - 1)
    out["overshoot_pct"] = abs(m.overshoot_pct - mr.overshoot_pct)
    out["settling_time_s"] = (0.0 if m.settling_time_s == mr.settling_time_s else
                              abs(m.settling_time_s - mr.settling_time_s))   # inf when only one settles
    return out


BEFORE_FAILURE = 20
"""Samples (1 ms at 20 kHz) before a failure the runs are compared up to: the failure's time is printed
to 0.1 ms, so the sample it names is known to +-2 samples."""
FAILURE_VALUE_TOLERANCE = 1e-3
"""Relative deviation of the numbers a failure message reports (printed to 4 significant digits, or
in full: measured 2.5e-13 on EWB random point 8's omega_ref)."""


def _failure_numbers(text: str) -> list[float]:
    """The numbers after the reason in a failure text (``nan`` included), in order."""
    return [float(v) for v in re.findall(r"(?<![\w.])(?:nan|-?\d+\.?\d*(?:e[-+]?\d+)?)(?![\w.])",
                                          text[len(_failure_kind(text)):])]


def _failure_time(text: str) -> float:
    return float(re.search(r" at t = ([\d.]+) s", text).group(1))


def assert_same_failure(actuator: str, params, scenario: Scenario, fmu: Path, fast: str, reference: str) -> None:
    """Both paths failed: the same way at the same sample, with the same offending values (within
    FAILURE_VALUE_TOLERANCE), and the runs up to BEFORE_FAILURE samples before it within the tolerances."""
    assert _failure_kind(fast) == _failure_kind(reference), (fast, reference)
    fast_values, reference_values = _failure_numbers(fast), _failure_numbers(reference)
    assert len(fast_values) == len(reference_values), (fast, reference)
    for f, r in zip(fast_values, reference_values):
        same = (math.isnan(f) and math.isnan(r)) or math.isclose(f, r, rel_tol=FAILURE_VALUE_TOLERANCE)
        assert same, (fast, reference)
    samples = round(_failure_time(reference) * CONTROL_RATE) - BEFORE_FAILURE
    assert samples > 0, reference
    before = replace(scenario, duration=samples / CONTROL_RATE)
    found = compare(actuator, params, before, fmu)
    assert isinstance(found, dict), f"the run up to {before.duration} s failed: {found}"
    assert_within_tolerances(found)


def assert_within_tolerances(found: dict[str, float]) -> None:
    for name, value in found.items():
        bound = TOLERANCE_OF_PEAK[name] if name in TOLERANCE_OF_PEAK else METRIC_TOLERANCE[name]
        assert value <= bound, f"{name}: {value:.3g} (bound {bound:g})"


def assert_fast_path_matches(actuator: str, params, scenario: Scenario, fmu: Path, reference=None) -> None:
    """``compare`` within the tolerances; a case the reference fails must fail the same way at the same
    sample (``assert_same_failure``)."""
    found = compare(actuator, params, scenario, fmu, reference)
    if isinstance(found, tuple):
        fast, reference_failure = found
        assert isinstance(fast, str) and isinstance(reference_failure, str), \
            f"only one path failed: {fast if isinstance(fast, str) else reference_failure}"
        assert_same_failure(actuator, params, scenario, fmu, fast, reference_failure)
        return
    assert_within_tolerances(found)


@pytest.mark.parametrize("actuator, parameter_set_name, scenario_name", PAPER_CASES)
def test_fast_path_matches_the_reference_loop_on_the_paper_sets(fmus, reference_runs, actuator, parameter_set_name,
                                                                 scenario_name):
    assert_fast_path_matches(actuator, parameter_set(actuator, parameter_set_name), SCENARIOS[scenario_name],
                             fmus[actuator], reference_runs[actuator, parameter_set_name, scenario_name])


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_fast_path_matches_the_reference_loop_at_random_points(fmus, reference_runs, actuator):
    for k, params in enumerate(random_points(actuator)):
        try:
            assert_fast_path_matches(actuator, params, SCENARIOS["step"], fmus[actuator],
                                     reference_runs[actuator, k, "step"])
        except AssertionError as err:
            raise AssertionError(f"{actuator} random point {k} {params}: {err}") from None


def test_newton_from_the_last_step_saves_evaluations_not_accuracy(fmus, monkeypatch):
    """The motors' Newton starts from the last step's stages (loop.NEWTON_START): on the EMB's initial set
    it takes 184,994 right-hand-side evaluations for the 2 s step where stiff.py's start takes 285,437
    (measured; 0.648 times), and the two runs agree to a tenth of the reference tolerances, since Newton converges to
    the same tolerance from either start (measured: at most 2.6e-9 of peak, I_m; F_cl 3.9e-11)."""
    p, scenario = parameter_set("EMB", "initial"), SCENARIOS["step"]
    ours, ours_work = fastloop.simulate("EMB", p, scenario, fmu=fmus["EMB"])
    monkeypatch.setitem(fastloop_loop.NEWTON_START, "EMB", (kernel.START_RHS, 0))
    theirs, theirs_work = fastloop.simulate("EMB", p, scenario, fmu=fmus["EMB"])
    assert ours_work.rhs_evaluations < 0.75 * theirs_work.rhs_evaluations, (ours_work, theirs_work)
    for column in list(theirs.frame.columns)[2:]:
        f, r = ours.frame[column].to_numpy(), theirs.frame[column].to_numpy()
        assert np.max(np.abs(f - r)) <= 0.1 * TOLERANCE_OF_PEAK[column.split(" [")[0]] * np.max(np.abs(r)), column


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


def test_no_memory_growth_and_no_files_over_many_runs(fmus, tmp_path, monkeypatch):
    """300 short runs after a warm-up: RSS grows by allocator noise only (a run's recorded rows
    alone are 72 kB, so keeping them would add 21 MB), one FMU instance serves them all, and no
    file is left under build/fastloop or in the temporary directory (a private one: other test
    processes share /tmp)."""
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    p = parameter_set("EMB", "initial")
    short = Scenario("short", duration=0.05)
    design = cascade.design("EMB", p)      # python-control's redesign is not under test here
    run = functools.partial(fastloop.run, "EMB", p, short, controller_design=design, fmu=fmus["EMB"])
    for _ in range(100):
        run()
    files = sorted(build.BUILD_DIR.rglob("*"))
    instances = fastloop_loop.open_plants()
    before = _rss_bytes()
    for _ in range(300):
        run()
    assert _rss_bytes() - before < 1 << 20
    assert fastloop_loop.open_plants() == instances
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


def measured_deviations() -> dict[str, tuple[float, str]]:
    """The largest of each figure ``compare`` gives over every case of the tests above, and where:
    the figures behind TOLERANCE_OF_PEAK and METRIC_TOLERANCE (`.venv/bin/python tests/test_fastloop.py`,
    after `make fmus`; about five minutes)."""
    fmu = {actuator: Path("fmus") / f"{actuator}.fmu" for actuator in ("EHB", "EMB", "EWB")}
    cases = [(f"{a} {s} {sc}", a, parameter_set(a, s), SCENARIOS[sc]) for a, s, sc in PAPER_CASES]
    cases += [(f"{a} random {k}", a, p, SCENARIOS["step"]) for a in ("EHB", "EMB", "EWB")
              for k, p in enumerate(random_points(a, MEASURED_POINTS))]
    largest: dict[str, tuple[float, str]] = {}
    for label, actuator, params, scenario in cases:
        found = compare(actuator, params, scenario, fmu[actuator])
        if isinstance(found, tuple):
            same = _failure_kind(found[0]) == _failure_kind(found[1])
            print(f"{label}: both fail: {found[1]}" if same else f"{label}: DIFFERENT FAILURES {found}")
            continue
        for name, value in found.items():
            if value >= largest.get(name, (-1.0, ""))[0]:
                largest[name] = (value, label)
    return largest


if __name__ == "__main__":
    for name, (value, label) in measured_deviations().items():
        print(f"{name:16s} {value:.2g}  ({label})")
