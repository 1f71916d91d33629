"""Benchmark of one nonlinear evaluation per actuator: the fast closed loop vs the reference loop.

An evaluation is what the nonlinear optimization (issue 5) does per candidate: the controller
redesign, the 2 s closed loop on the 10 kN step and the metrics. Four paths:

* ``fast`` (the default): ``orchestrator.fastloop.run`` (compiled kernel, plant FMU through Model Exchange);
* ``fmu_python``: ``closed_loop.run`` with ``FMUPlant`` (plant FMU through Co-Simulation, Python master);
* ``all_fmu``: ``fmu_loop.FMUClosedLoop`` (plant FMU and controller FMU, Python master between them);
* ``reference``: ``closed_loop.run`` with ``ReferencePlant`` (Python master, numpy SDIRK3).

``evaluations()`` times each on one native thread, as a worker runs it (median, min, max of
several runs, after one warm-up run that builds the kernel and opens the FMU), splits the fast
path's time into design, kernel and the rest, and measures the accuracy of the fast path against the reference (largest deviation of
F_cl, P_usage and E_usage as % of peak, and the metrics side by side). It also measures the
optimizer's throughput (evaluations per second with 1 and 2 worker processes, with OpenBLAS capped
at one thread per worker and not, and with a two-worker Dask cluster on loopback) and `make fmus`
from clean; ``soak()`` runs many evaluations in one process and samples its memory. Run it with
``python -m orchestrator.bench`` (``--json results/bench.json`` to write the records); `make bench`
does that, and `make soak` runs the 10,000-evaluation soak into results/soak.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from contextlib import ExitStack
from dataclasses import asdict, astuple
from pathlib import Path
from typing import Callable

import numpy as np
from threadpoolctl import threadpool_info, threadpool_limits

from . import ACTUATORS, closed_loop, fastloop
from .control.cascade import design
from .fmu_loop import FMUClosedLoop
from .fmu_plant import FMUPlant
from .control.discrete import sampled_controllers
from .metrics import metrics
from .parameters import parameter_set
from .scenarios import SCENARIOS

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
    return {"actuator": actuator, "design_s": design_s, "kernel_s": kernel_s,
            "rest_s": statistics.median(total_times) - design_s - kernel_s, "rhs_evaluations": work.rhs_evaluations,
            "jacobian_evaluations": work.jacobian_evaluations, "state_events": work.state_events,
            "kernel_us_per_rhs": kernel_s / work.rhs_evaluations * 1e6}


THROUGHPUT_ROUNDS = 6
"""Timed rounds of the one-thread process back ends (half as many for the comparisons and Dask)."""
BESIDE_DASK = "processes, Dask rounds"
"""The 1-process pool's record in the rounds it shares with the Dask cluster."""


def _alternate(cost, backends: list[tuple[str, int | None, object]], batches) -> list[dict]:
    """Run every batch on each of ``backends`` in turn (already warm) and record each one's rates."""
    out = [{"rates": [], "times": [], "cpu_s": 0.0, "evaluations": 0} for _ in backends]
    for batch in batches:
        for record, (_, _, backend) in zip(out, backends):
            began, cpu_began = time.perf_counter(), time.process_time()
            results = [result for _, result in backend.run(cost, batch)]
            record["rates"].append(len(results) / (time.perf_counter() - began))
            record["cpu_s"] += time.process_time() - cpu_began
            record["times"] += [r.wall_s for r in results]
            record["evaluations"] += len(results)
    return [{"workers": backend.workers, "backend": label, "threads_per_worker": threads,
             "evals_per_s": statistics.median(r["rates"]), "evals_per_s_min": min(r["rates"]),
             "evals_per_s_max": max(r["rates"]), "rounds": len(batches), "round_rates": r["rates"],
             "eval_median_s": statistics.median(r["times"]),
             "this_process_cpu_s_per_eval": r["cpu_s"] / r["evaluations"]}
            for r, (label, threads, backend) in zip(out, backends)]


def throughput(actuator: str = "EMB", evaluations_per_batch: int = 32, rounds: int = THROUGHPUT_ROUNDS,
               seed: int = 0) -> dict[str, list[dict]]:
    """Nonlinear-objective evaluations per second of the optimizer's back ends, side by side.

    ``throughput``: 1 and 2 worker processes and a two-worker Dask cluster on loopback, as the
    optimizer runs them (one native thread per worker, ``threads_per_worker=1``).
    ``throughput_comparisons``: in this process, and 1 and 2 worker processes with OpenBLAS left at
    a thread per core (``threads_per_worker=None``, what they did before the cap).

    Back ends are started and warmed up first (worker start-up, FMU open and kernel load are not
    counted). The speed of this machine drifts by tens of percent within seconds, so rates taken
    apart would not compare: the back ends being compared take turns on the same batch of random
    points in each round, ratios are taken within a round, and medians are reported. Three groups
    run one after the other, so no idle cluster or pool of one group runs beside another: the
    one-thread processes (with the 1-process pool kept for the Dask group), the uncapped processes,
    and Dask with the 1-process pool.

    Per record: median, min and max of the rounds' rates; ``eval_median_s``, the median wall time of
    one evaluation inside its worker (a worker slowed by the others shows there); and
    ``this_process_cpu_s_per_eval``, what the submitting process (and a LocalCluster's scheduler,
    which runs in it) spent per evaluation, taken from the cores the workers compute on."""
    from distributed import LocalCluster

    from .objectives import objective
    from .optimization.parallel import NATIVE_THREAD_VARIABLES, DaskBackend, ProcessBackend, SerialBackend
    from .optimize import search_space

    space = search_space(actuator)
    cost = objective("nonlinear", actuator)
    rng = np.random.default_rng(seed)
    warm_up, *batches = [[(i, space.to_physical(u)) for i, u in enumerate(rng.random((evaluations_per_batch,
                                                                                        space.dimension)))]
                         for _ in range(rounds + 1)]
    fewer = batches[:max(1, rounds // 2)]

    with ExitStack() as stack:
        def started(label: str, threads: int | None, backend) -> tuple[str, int | None, object]:
            stack.callback(backend.close)
            list(backend.run(cost, warm_up))
            return label, threads, backend

        one = started("processes", 1, ProcessBackend(1))
        two = started("processes", 1, ProcessBackend(2))
        capped = _alternate(cost, [one, two, started("in-process", 1, SerialBackend())], batches)
        two[2].close()
        saved = {v: os.environ.pop(v) for v in NATIVE_THREAD_VARIABLES if v in os.environ}
        try:  # spawned with the variables a Dask cluster leaves in the environment cleared
            uncapped_backends = [started("processes", None, ProcessBackend(n, threads_per_worker=None))
                                 for n in (1, 2)]
        finally:
            os.environ.update(saved)
        uncapped = _alternate(cost, uncapped_backends, fewer)
        for _, _, backend in uncapped_backends:
            backend.close()
        cluster = stack.enter_context(LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                                   host="127.0.0.1", dashboard_address=None))
        one_beside_dask, dask = _alternate(cost, [one, started("dask", 1, DaskBackend(cluster.scheduler_address))],
                                           fewer)
    one_beside_dask["backend"] = BESIDE_DASK
    return {"throughput": [capped[0], capped[1], dask],
            "throughput_comparisons": [capped[2], *uncapped, one_beside_dask]}


def throughput_scaling(measured: dict[str, list[dict]]) -> dict:
    """Throughput of 2 workers over 1 worker process: the median, min and max over the rounds of the
    ratio taken within each round (Dask against the 1-process pool of its own rounds), with and
    without the one-thread cap."""
    records = measured["throughput"] + measured["throughput_comparisons"]

    def rates(workers, backend, threads):
        return np.array(next(r["round_rates"] for r in records
                             if (r["workers"], r["backend"], r["threads_per_worker"]) == (workers, backend, threads)))

    ratios = {"processes_2_over_1": rates(2, "processes", 1) / rates(1, "processes", 1),
              "dask_2_over_1_process": rates(2, "dask", 1) / rates(1, BESIDE_DASK, 1),
              "uncapped_processes_2_over_1": rates(2, "processes", None) / rates(1, "processes", None)}
    out = {}
    for name, r in ratios.items():
        out.update({name: float(np.median(r)), f"{name}_min": float(r.min()), f"{name}_max": float(r.max())})
    return out


SOAK_SAMPLES = 20
"""Memory is sampled this many times, evenly, over a soak."""


def soak(actuator: str = "EHB", evaluations: int = 10_000, seed: int = 0, progress: bool = True) -> dict:
    """``evaluations`` consecutive nonlinear-objective evaluations in this one process, at random
    points of the search space, as a worker runs them (one native thread).

    Memory (:mod:`orchestrator.memory`: resident size, malloc heap in use, live Python objects) is
    sampled SOAK_SAMPLES times. Growth is judged over the second half, after warm-up (caches,
    the kernel build, allocator arenas) has settled: a leak grows linearly through it, allocator
    noise does not. Also reported: FMU instances held by the fast path and temporary directories
    of FMU binaries left behind by the soak."""
    import tempfile

    from tqdm.auto import tqdm

    from .fastloop import loop as fastloop_loop
    from .memory import MemorySample, sample
    from .objectives import objective
    from .optimization.parallel import evaluate_point
    from .optimize import search_space

    space = search_space(actuator)
    cost = objective("nonlinear", actuator)
    rng = np.random.default_rng(seed)
    temporary = lambda: len(list(Path(tempfile.gettempdir()).glob("bbw-fastloop-*")))  # noqa: E731
    every = max(1, evaluations // SOAK_SAMPLES)
    # Preallocated, so that keeping the samples adds no Python objects to what is counted.
    table = np.zeros((evaluations // every + 1, 4), dtype=np.int64)
    taken, failed, start = 0, 0, time.perf_counter()
    temporary_before, instances_before = temporary(), len(fastloop_loop._PLANTS)
    with threadpool_limits(limits=1), tqdm(total=evaluations, desc=f"soak {actuator}", unit="eval",
                                           disable=not progress) as bar:
        for k in range(1, evaluations + 1):
            failed += evaluate_point(cost, space.to_physical(rng.random(space.dimension))).status != "ok"
            bar.update(1)
            if k % every == 0 or k == evaluations:
                table[taken] = astuple(sample(k))
                taken += 1
    samples = [MemorySample(*(int(v) for v in row)) for row in table[:taken]]
    half = [s for s in samples if s.after >= evaluations / 2]
    first, last = half[0], half[-1]
    done = last.after - first.after
    return {"actuator": actuator, "evaluations": evaluations, "failed": failed,
            "samples": [asdict(s) for s in samples],
            "second_half_evaluations": done,
            "second_half_resident_growth_B": last.resident_B - first.resident_B,
            "second_half_heap_growth_B": last.heap_in_use_B - first.heap_in_use_B,
            "second_half_python_object_growth": last.python_objects - first.python_objects,
            "second_half_heap_growth_B_per_eval": (last.heap_in_use_B - first.heap_in_use_B) / max(done, 1),
            "fmu_instances": len(fastloop_loop._PLANTS),
            "fmu_instances_opened": len(fastloop_loop._PLANTS) - instances_before,
            "leftover_temporary_dirs": temporary() - temporary_before,
            "wall_s": time.perf_counter() - start}


def fmus_from_clean() -> dict:
    """Wall time [s] of building the three actuator FMUs from nothing (what `make fmus` does from clean)."""
    import tempfile

    from .fmubuild.build import ACTUATOR_LIBRARY, ACTUATOR_TARGETS, build_fmus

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


def table(results: dict) -> str:
    """The records side by side as readable text."""
    lines = [f"{'actuator':8} {'path':10} {'median s':>9} {'min s':>8} {'max s':>8} {'runs':>5} {'x ref':>7}"]
    for r in results["evaluation"]:
        lines.append(f"{r['actuator']:8} {r['path']:10} {r['median_s']:9.4f} {r['min_s']:8.4f} {r['max_s']:8.4f} "
                     f"{r['runs']:5d} {r['speedup_vs_reference']:7.1f}")
    if "master_loop_profile" in results:
        lines.append("")
        lines.append(f"{'actuator':8} {'FMU-plant loop s':>16} {'in FMU s':>9} {'in Python s':>11} {'FMU share':>9}")
        for q in results["master_loop_profile"]:
            lines.append(f"{q['actuator']:8} {q['total_s']:16.3f} {q['in_fmu_s']:9.3f} {q['in_python_s']:11.3f} "
                         f"{q['fmu_share']:9.2f}")
    if "throughput" in results:
        lines.append("")
        lines.append(f"{'workers':>7} {'backend':22} {'threads':>7} {'evals/s':>8} {'min':>6} {'max':>6} "
                     f"{'rounds':>6} {'s per eval in worker':>20} {'master CPU s/eval':>17}")
        for r in results["throughput"] + results.get("throughput_comparisons", []):
            threads = "all" if r["threads_per_worker"] is None else str(r["threads_per_worker"])
            lines.append(f"{r['workers']:7d} {r['backend']:22} {threads:>7} {r['evals_per_s']:8.2f} "
                         f"{r['evals_per_s_min']:6.2f} {r['evals_per_s_max']:6.2f} {r['rounds']:6d} "
                         f"{r['eval_median_s']:20.4f} {r['this_process_cpu_s_per_eval']:17.4f}")
        if "throughput_scaling" in results:
            q = results["throughput_scaling"]
            lines.append("2 workers over 1 process, median (min-max) of the rounds: " + "; ".join(
                f"{label} {q[key]:.2f} ({q[key + '_min']:.2f}-{q[key + '_max']:.2f})"
                for label, key in (("processes", "processes_2_over_1"), ("dask", "dask_2_over_1_process"),
                                   ("processes without the one-thread cap", "uncapped_processes_2_over_1"))))
    if "fmus_from_clean" in results:
        lines.append(f"\nmake fmus from clean: {results['fmus_from_clean']['wall_s']:.2f} s "
                     f"for {results['fmus_from_clean']['targets']} FMUs")
    lines.append("")
    lines.append(f"{'actuator':8} {'F_cl dev %':>10} {'P dev %':>9} {'E dev %':>9}   "
                 f"{'E_usage J fast/ref':>22} {'max P W fast/ref':>20} {'T_s s fast/ref':>17} {'OS % fast/ref':>15}")
    for a in results["accuracy"]:
        lines.append(f"{a['actuator']:8} {a['F_cl_dev_pct_of_peak']:10.2e} {a['P_usage_dev_pct_of_peak']:9.2e} "
                     f"{a['E_usage_dev_pct_of_peak']:9.2e}   "
                     f"{a['fast_E_usage_J']:10.4f}/{a['reference_E_usage_J']:<11.4f} "
                     f"{a['fast_max_power_W']:9.3f}/{a['reference_max_power_W']:<10.3f} "
                     f"{a['fast_settling_time_s']:8.5f}/{a['reference_settling_time_s']:<8.5f} "
                     f"{a['fast_overshoot_pct']:7.4f}/{a['reference_overshoot_pct']:<7.4f}")
    lines.append("")
    lines.append(f"{'actuator':8} {'design s':>9} {'kernel s':>9} {'rest s':>8} {'RHS evals':>10} {'Jacobians':>10} "
                 f"{'events':>7} {'us/RHS':>7}")
    for q in results["profile"]:
        lines.append(f"{q['actuator']:8} {q['design_s']:9.4f} {q['kernel_s']:9.4f} {q['rest_s']:8.4f} "
                     f"{q['rhs_evaluations']:10d} {q['jacobian_evaluations']:10d} {q['state_events']:7d} "
                     f"{q['kernel_us_per_rhs']:7.3f}")
    return "\n".join(lines)


def soak_in_worker(**settings) -> dict:
    """:func:`soak` in a worker process started as the optimizer's process back end starts them
    (spawned, native threads capped at one)."""
    from .optimization.parallel import worker_pool

    with worker_pool(1) as pool:
        return pool.submit(soak, **settings).result()


def soak_table(result: dict) -> str:
    """The soak's memory samples and verdict as readable text."""
    lines = [f"soak: {result['evaluations']} evaluations of {result['actuator']} in one worker process, "
             f"{result['failed']} failed, {result['wall_s']:.0f} s",
             f"{'after':>7} {'resident MB':>12} {'heap in use MB':>15} {'Python objects':>15}"]
    for s in result["samples"]:
        lines.append(f"{s['after']:7d} {s['resident_B'] / 2**20:12.2f} {s['heap_in_use_B'] / 2**20:15.3f} "
                     f"{s['python_objects']:15d}")
    lines.append(f"second half ({result['second_half_evaluations']} evaluations): resident "
                 f"{result['second_half_resident_growth_B'] / 2**10:+.0f} KiB, heap "
                 f"{result['second_half_heap_growth_B'] / 2**10:+.1f} KiB "
                 f"({result['second_half_heap_growth_B_per_eval']:+.2f} B per evaluation), Python objects "
                 f"{result['second_half_python_object_growth']:+d}; FMU instances opened {result['fmu_instances_opened']}, "
                 f"temporary directories left {result['leftover_temporary_dirs']}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> dict:
    """Print the benchmark table and return the records (and write them as JSON with --json)."""
    parser = argparse.ArgumentParser(prog="python -m orchestrator.bench", description=__doc__.split("\n")[0])
    parser.add_argument("--fast-runs", type=int, default=20)
    parser.add_argument("--reference-runs", type=int, default=3)
    parser.add_argument("--actuators", nargs="+", default=list(ACTUATORS), choices=ACTUATORS)
    parser.add_argument("--json", type=Path, help="write the records (and the machine) to this file")
    parser.add_argument("--soak", type=int, default=0, metavar="N",
                        help="also run N consecutive evaluations in one process and report memory")
    parser.add_argument("--soak-only", action="store_true", help="run only the soak (with --soak N)")
    args = parser.parse_args(argv)
    if args.soak_only and not args.soak:
        parser.error("--soak-only needs --soak N (N evaluations, e.g. --soak 10000)")
    results = {}
    if not args.soak_only:
        with threadpool_limits(limits=1):  # one evaluation on one core, as a worker runs it
            results = evaluations(args.actuators, args.fast_runs, args.reference_runs)
            results["master_loop_profile"] = master_loop_profile(args.actuators)
        results.update(throughput())
        results["throughput_scaling"] = throughput_scaling(results)
        results["fmus_from_clean"] = fmus_from_clean()
    if args.soak:
        results["soak"] = soak_in_worker(evaluations=args.soak)
    results["machine"] = machine()
    if not args.soak_only:
        print(table(results))
    if args.soak:
        print(soak_table(results["soak"]))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return results


if __name__ == "__main__":
    main()
