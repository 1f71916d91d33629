"""Timings of one nonlinear evaluation per path, side by side (`make bench`).

An evaluation is what the nonlinear optimization does per candidate: the controller redesign, the
2 s closed loop on the 10 kN step and the metrics. Four paths:

* ``fast`` (the default): ``orchestrator.loop.fastloop.run`` (compiled kernel, plant FMU through Model Exchange);
* ``fmu_python``: ``closed_loop.run`` with ``FMUPlant`` (plant FMU through Co-Simulation, Python master);
* ``all_fmu``: ``fmu_loop.FMUClosedLoop`` (plant FMU and controller FMU, Python master between them);
* ``reference``: ``closed_loop.run`` with ``ReferencePlant`` (Python master, numpy SDIRK3).

``evaluations()`` times each on one native thread, as a worker runs it (median, min, max of
several runs, after one warm-up run that builds the kernel and opens the FMU), splits the fast
path's time into design, kernel and the rest, and measures the accuracy of the fast path against the
reference (largest deviation of F_cl, P_usage and E_usage as % of peak, and the metrics side by side).
``master_loop_profile`` splits the FMU-plant path's time; ``fmus_from_clean`` times `make fmus`.
"""

from __future__ import annotations

import os
import platform
import statistics
import time
from dataclasses import asdict
from pathlib import Path
from typing import Callable

import numpy as np
from threadpoolctl import threadpool_info

from orchestrator import ACTUATORS
from orchestrator.loop import closed_loop, fastloop
from orchestrator.control.cascade import design
from orchestrator.loop.fmu_loop import FMUClosedLoop
from orchestrator.fmi.plant import FMUPlant
from orchestrator.control.discrete import CONTROL_RATE, sampled_controllers
from orchestrator.loop.metrics import metrics
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.scenarios import SCENARIOS

SIGNALS = ("F_cl [N]", "P_usage [W]", "E_usage [J]")
"""Signals whose deviation is reported, as % of the reference's peak |value|."""


def _timed(function: Callable[[], object], runs: int) -> tuple[list[float], object]:
    times, result = [], None
    for _ in range(runs):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return times, result


def _record(actuator: str, path: str, times: list[float]) -> dict:
    return {"actuator": actuator, "path": path, "median_s": statistics.median(times), "min_s": min(times),
            "max_s": max(times), "runs": len(times)}


def evaluations(actuators=ACTUATORS, fast_runs: int = 20, reference_runs: int = 3,
                parameter_set_name: str = "initial") -> dict:
    """Time and compare the paths per actuator; returns {'evaluation', 'accuracy', 'profile'} records.

    Paths: ``fast`` (the default), ``fmu_python`` (plant FMU through Co-Simulation, Python master
    and controllers), ``all_fmu`` (plant and controller FMUs) and ``reference`` (Python master,
    reference plant)."""
    scenario = SCENARIOS["step"]
    evaluation, accuracy, profile = [], [], []
    for actuator in actuators:
        p = parameter_set(actuator, parameter_set_name)
        fmu_plant = FMUPlant(actuator)
        fast = lambda: metrics(fastloop.run(actuator, p, scenario))                       # noqa: E731
        reference = lambda: metrics(closed_loop.run(actuator, p, scenario))               # noqa: E731
        fmu_python = lambda: metrics(closed_loop.run(actuator, p, scenario, plant=fmu_plant))  # noqa: E731
        all_fmu_loop = FMUClosedLoop(actuator)
        all_fmu = lambda: metrics(all_fmu_loop.run(p, scenario))                           # noqa: E731
        fast()                                                     # warm-up: kernel build, FMU open
        fast_times, fast_metrics = _timed(fast, fast_runs)
        reference_times, reference_metrics = _timed(reference, reference_runs)
        fmu_python_times, _ = _timed(fmu_python, reference_runs)
        all_fmu_times, _ = _timed(all_fmu, reference_runs)
        records = [_record(actuator, "fast", fast_times), _record(actuator, "fmu_python", fmu_python_times),
                   _record(actuator, "all_fmu", all_fmu_times), _record(actuator, "reference", reference_times)]
        for r in records:
            r["speedup_vs_reference"] = records[-1]["median_s"] / r["median_s"]
        evaluation += records
        accuracy.append(_accuracy(actuator, p, fast_metrics, reference_metrics))
        profile.append(_profile(actuator, p, fast_runs))
    return {"evaluation": evaluation, "accuracy": accuracy, "profile": profile}


def _accuracy(actuator, p, fast_metrics, reference_metrics) -> dict:
    scenario = SCENARIOS["step"]
    f = fastloop.run(actuator, p, scenario).frame
    r = closed_loop.run(actuator, p, scenario).frame
    deviation = {f"{name.split(' ')[0]}_dev_pct_of_peak":
                 float(np.max(np.abs(f[name].to_numpy() - r[name].to_numpy())) / np.max(np.abs(r[name].to_numpy())) * 100)
                 for name in SIGNALS}
    return {"actuator": actuator, **deviation,
            **{f"fast_{k}": v for k, v in asdict(fast_metrics).items()},
            **{f"reference_{k}": v for k, v in asdict(reference_metrics).items()}}


def _profile(actuator, p, runs: int) -> dict:
    """Where the fast path's time goes: design and discretization, the C kernel, the rest
    (problem packing, DataFrame, metrics), medians over ``runs``."""
    scenario = SCENARIOS["step"]
    design_times, kernel_times, total_times, work = [], [], [], None
    for _ in range(runs):
        start = time.perf_counter()
        sampled_controllers(design(actuator, p))
        design_times.append(time.perf_counter() - start)
        start = time.perf_counter()
        result, work = fastloop.simulate(actuator, p, scenario)
        metrics(result)
        total_times.append(time.perf_counter() - start)
        kernel_times.append(work.kernel_s)
    design_s, kernel_s = statistics.median(design_times), statistics.median(kernel_times)
    samples = round(scenario.duration * CONTROL_RATE)
    return {"actuator": actuator, "design_s": design_s, "kernel_s": kernel_s,
            "rest_s": statistics.median(total_times) - design_s - kernel_s, "rhs_evaluations": work.rhs_evaluations,
            "jacobian_evaluations": work.jacobian_evaluations, "state_events": work.state_events,
            "samples": samples, "rhs_evaluations_per_sample": work.rhs_evaluations / samples,
            "kernel_us_per_rhs": kernel_s / work.rhs_evaluations * 1e6,
            "kernel_us_per_sample": kernel_s / samples * 1e6}


def fmus_from_clean() -> dict:
    """Wall time [s] of building the three actuator FMUs from nothing (what `make fmus` does from clean)."""
    import tempfile

    from orchestrator.fmi.build import ACTUATOR_LIBRARY, ACTUATOR_TARGETS, build_fmus

    with tempfile.TemporaryDirectory() as directory:
        start = time.perf_counter()
        build_fmus(list(ACTUATOR_TARGETS), ACTUATOR_LIBRARY, Path(directory))
        return {"targets": len(ACTUATOR_TARGETS), "wall_s": time.perf_counter() - start}


class _TimedPlant:
    """A plant wrapper that adds up the wall time spent inside the FMU calls of the master loop."""

    def __init__(self, plant):
        self.plant, self.actuator, self.fmu_s = plant, plant.actuator, 0.0

    def _timed(self, method, *args):
        start = time.perf_counter()
        result = method(*args)
        self.fmu_s += time.perf_counter() - start
        return result

    def reset(self, params):
        return self._timed(self.plant.reset, params)

    def set_inputs(self, values):
        return self._timed(self.plant.set_inputs, values)

    def do_step(self, h):
        return self._timed(self.plant.do_step, h)

    def measurements(self):
        return self._timed(self.plant.measurements)


def master_loop_profile(actuators=ACTUATORS) -> list[dict]:
    """FMU-plant path (Python master and controllers): time inside the FMU calls versus the rest."""
    records = []
    for actuator in actuators:
        plant = _TimedPlant(FMUPlant(actuator))
        start = time.perf_counter()
        closed_loop.run(actuator, parameter_set(actuator, "initial"), SCENARIOS["step"], plant=plant)
        total = time.perf_counter() - start
        records.append({"actuator": actuator, "total_s": total, "in_fmu_s": plant.fmu_s,
                        "in_python_s": total - plant.fmu_s, "fmu_share": plant.fmu_s / total})
    return records


def machine() -> dict:
    """Cores, Python, the versions the numbers depend on and the native thread pools loaded."""
    import control
    import distributed
    import fmpy
    import scipy
    import threadpoolctl
    pools = [{"api": pool["internal_api"], "library": Path(pool["filepath"]).name, "version": pool.get("version"),
              "default_threads": pool["num_threads"]} for pool in threadpool_info()]
    return {"cores": os.cpu_count(), "python": platform.python_version(), "numpy": np.__version__,
            "scipy": scipy.__version__, "control": control.__version__, "fmpy": fmpy.__version__,
            "distributed": distributed.__version__, "threadpoolctl": threadpoolctl.__version__,
            "native_thread_pools": pools, "platform": platform.platform()}
