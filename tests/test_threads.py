"""The fast loop and the plants from several threads (a default Dask worker runs a task per core)."""

from __future__ import annotations

import threading

import pytest

from fmpy.fmi1 import FMICallException

from orchestrator.loop import fastloop
from orchestrator.errors import IntegrationError
from orchestrator.fmi.plant import FMUPlant
from orchestrator.studies.optimization.log import EvaluationLog
from orchestrator.studies.optimization.search import Problem, SearchSettings, optimize
from orchestrator.studies.optimize import search_space
from orchestrator.studies.objectives import identity, objective
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.scenarios import scenario


def _in_threads(work, n: int = 2) -> list:
    results, errors = [None] * n, []

    def target(i):
        try:
            results[i] = work(i)
        except Exception as err:  # noqa: BLE001 - reported below
            errors.append(err)

    threads = [threading.Thread(target=target, args=(i,)) for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    return results


def test_the_fast_loop_from_two_threads_gives_the_serial_frames():
    """Before one kernel instance per thread, the second thread's runs failed with 'plant FMU
    failed ... must not be called in the current state' or returned another run's rows."""
    sets = [parameter_set("EMB", "initial"), parameter_set("EMB", "paper_nl")]
    step = scenario("step")
    serial = [fastloop.run("EMB", p, step).frame for p in sets]
    frames = _in_threads(lambda i: [fastloop.run("EMB", sets[(i + k) % 2], step).frame for k in range(4)])
    for i, runs in enumerate(frames):
        for k, frame in enumerate(runs):
            assert frame.equals(serial[(i + k) % 2]), f"thread {i}, run {k} differs from the serial run"


def test_a_plant_per_thread_and_a_shared_plant_never_crash():
    params = parameter_set("EHB", "initial")

    def steps(plant):
        plant.reset(params)
        for _ in range(200):
            plant.set_inputs({"u_b": 0.5, "u_d": 0.0})
            plant.do_step(1e-4)
        return plant.measurements()

    with FMUPlant("EHB") as plant:
        alone = steps(plant)
    own = _in_threads(lambda i: steps(FMUPlant("EHB")))
    assert own == [alone, alone]
    def interleaved(plant):
        """Two threads resetting and stepping one plant get nonsense in time (an FMU error status
        is a fair answer), but never a crash: its lock keeps them out of the instance at once."""
        try:
            return steps(plant)
        except (IntegrationError, FMICallException):
            return None

    with FMUPlant("EHB") as shared:
        _in_threads(lambda i: [interleaved(shared) for _ in range(3)])


def test_a_dask_worker_with_two_threads_gives_the_tables_of_the_local_pool(tmp_path):
    from distributed import LocalCluster

    cost = objective("nonlinear", "EMB")
    problem = Problem("EMB/nonlinear", search_space("EMB"), cost, identity(cost))
    settings = SearchSettings(seed=1, maxiter=1, popsize=2, polish_evaluations=0)
    local = optimize(problem, tmp_path / "local.jsonl", settings, workers=2, progress=False)
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        dask = optimize(problem, tmp_path / "dask.jsonl", settings, scheduler=cluster.scheduler_address,
                        progress=False)
    assert dask.params == local.params and dask.cost == local.cost
    table = lambda name: {r.key: (r.status, r.cost, r.reason) for r in EvaluationLog(tmp_path / name)}  # noqa: E731
    assert table("dask.jsonl") == table("local.jsonl")
    assert all(status != "error" for status, _, _ in table("dask.jsonl").values())
