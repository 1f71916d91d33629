"""The optimizer's throughput: evaluations per second of its back ends, side by side (`make bench`)."""

from __future__ import annotations

import os
import statistics
import time
from contextlib import ExitStack

import numpy as np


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

    from orchestrator.studies.objectives import objective
    from orchestrator.studies.optimization.parallel import (
        NATIVE_THREAD_VARIABLES, DaskBackend, ProcessBackend, SerialBackend)
    from orchestrator.studies.optimize import search_space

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
