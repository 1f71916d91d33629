"""Evaluate many points in parallel: in-process, worker processes, or a Dask cluster.

Every back end runs :func:`evaluate_point` on the workers, which never raises: a failing
evaluation (exception, NaN cost) comes back as a failed result with its reason. Only a worker
that dies outright (segfault, killed) is handled here: the process back end replaces the pool
and retries the evaluation once on its own, the Dask back end lets the scheduler retry it once;
after that it is logged as failed and the run goes on.

One evaluation uses one core. numpy and scipy load OpenBLAS, which by default starts a thread per
core; the controller design's small matrix products then keep both cores of this machine busy
(measured: 1.99 s of CPU per second of wall time, one process alone) for at most a few percent
more speed, and two such workers fight over the cores. So every back end caps OpenBLAS (and any OpenMP runtime) at
one thread (``threads_per_worker``): in-process while a run lasts, in a worker process for its
lifetime. Parallelism comes from the workers, one per core.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import time
import traceback
import warnings
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

from threadpoolctl import threadpool_limits

Objective = Callable[[Mapping[str, float]], Mapping[str, Any]]
"""params -> {'cost': float, 'terms': {...}, 'metrics': {...}}; may raise."""


@dataclass
class PointResult:
    """What a worker sends back for one point."""

    cost: float
    status: str
    reason: str
    terms: dict
    metrics: dict
    wall_s: float
    attempts: int = 1
    warnings: list[str] = field(default_factory=list)
    """Distinct warnings the evaluation raised (numpy, scipy), kept with it instead of on the console."""


def _warning_text(caught: warnings.WarningMessage) -> str:
    return f"{caught.category.__name__}: {caught.message} (at {Path(caught.filename).name}:{caught.lineno})"


def evaluate_point(objective: Objective, params: Mapping[str, float]) -> PointResult:
    """Run the objective once, turning every failure into a result with a reason, and every
    warning into a line of the result."""
    start = time.perf_counter()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            out = objective(params)
            cost = float(out["cost"])
            if not math.isfinite(cost):
                raise ValueError(f"cost is {cost}")
            result = PointResult(cost, "ok", "", dict(out.get("terms", {})), dict(out.get("metrics", {})),
                                 time.perf_counter() - start)
        except Exception as err:  # noqa: BLE001 - every failure of one evaluation is data, not a crash
            reason = f"{type(err).__name__}: {err}".strip()
            tail = traceback.extract_tb(err.__traceback__)[-1:]
            if tail:
                reason += f" (at {tail[0].filename.rsplit('/', 1)[-1]}:{tail[0].lineno})"
            result = PointResult(math.nan, "failed", reason, {}, {}, time.perf_counter() - start)
    result.warnings = list(dict.fromkeys(_warning_text(w) for w in caught))
    return result


def _died(reason: str, attempts: int) -> PointResult:
    return PointResult(math.nan, "failed", reason, {}, {}, 0.0, attempts)


_THREAD_LIMIT = None
"""This process's lasting cap on its native thread pools (kept alive so the cap stays)."""


NATIVE_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
"""Read by OpenBLAS, OpenMP runtimes and MKL when they are loaded."""


def limit_native_threads(threads: int | None = 1) -> None:
    """Cap the OpenBLAS/OpenMP thread pools of this process at ``threads`` for the rest of its life
    (worker processes call it once at start; ``None`` leaves the pools as they are). Pools already
    loaded are capped through threadpoolctl; libraries loaded later read the environment."""
    global _THREAD_LIMIT
    if threads is None or _THREAD_LIMIT is not None:
        return
    for variable in NATIVE_THREAD_VARIABLES:
        os.environ[variable] = str(threads)
    _THREAD_LIMIT = threadpool_limits(limits=threads)


def worker_pool(workers: int, threads_per_worker: int | None = 1) -> ProcessPoolExecutor:
    """``workers`` worker processes, spawned (so each starts clean) with their native thread pools
    capped at ``threads_per_worker`` (``None``: as the libraries start them)."""
    return ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"),
                               initializer=limit_native_threads, initargs=(threads_per_worker,))


def evaluate_point_on_dask(objective: Objective, params: Mapping[str, float]) -> PointResult:
    """:func:`evaluate_point` on a Dask worker, whose pools are capped at one thread on first use
    (Dask's nanny sets OPENBLAS_NUM_THREADS=1 by default; this holds for workers started otherwise)."""
    limit_native_threads(1)
    return evaluate_point(objective, params)


class SerialBackend:
    """Evaluate in this process, one point at a time, with its native thread pools capped at
    ``threads_per_worker`` while a run lasts (``None``: as they are)."""

    name = "serial"
    workers = 1

    def __init__(self, threads_per_worker: int | None = 1):
        self.threads_per_worker = threads_per_worker

    def run(self, objective: Objective, jobs: Iterable[tuple[Any, Mapping[str, float]]]):
        with threadpool_limits(limits=self.threads_per_worker):
            for tag, params in jobs:
                yield tag, evaluate_point(objective, params)

    def close(self) -> None:
        pass


class ProcessBackend:
    """A pool of worker processes on this machine (spawned, so each starts clean), each with its
    native thread pools capped at ``threads_per_worker`` (``None``: as the libraries start them)."""

    name = "processes"

    def __init__(self, workers: int, threads_per_worker: int | None = 1):
        if workers < 1:
            raise ValueError(f"workers must be at least 1, got {workers}")
        self.workers = workers
        self.threads_per_worker = threads_per_worker
        self._pool: ProcessPoolExecutor | None = None

    def _get_pool(self) -> ProcessPoolExecutor:
        if self._pool is None:
            self._pool = worker_pool(self.workers, self.threads_per_worker)
        return self._pool

    def _reset_pool(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
        self._pool = None

    def run(self, objective: Objective, jobs: Iterable[tuple[Any, Mapping[str, float]]]):
        pending = {}
        orphans = []
        for tag, params in jobs:
            pending[self._get_pool().submit(evaluate_point, objective, params)] = (tag, params)
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            broken = False
            for future in done:
                tag, params = pending.pop(future)
                try:
                    yield tag, future.result()
                except BrokenProcessPool:
                    broken = True
                    orphans.append((tag, params))
            if broken:
                # Every evaluation in flight is lost with the pool; which one killed it is unknown.
                orphans += list(pending.values())
                pending.clear()
                self._reset_pool()
        for tag, params in orphans:
            yield tag, self._retry_alone(objective, params)

    def _retry_alone(self, objective: Objective, params: Mapping[str, float]) -> PointResult:
        """Second attempt in a fresh single-worker pool, so one bad point cannot take others down."""
        with worker_pool(1, self.threads_per_worker) as pool:
            try:
                result = pool.submit(evaluate_point, objective, params).result()
            except BrokenProcessPool:
                return _died("worker process died twice while evaluating this point", attempts=2)
        result.attempts = 2
        return result

    def close(self) -> None:
        self._reset_pool()


class DaskBackend:
    """Workers of a Dask distributed cluster, given its scheduler address (tcp://host:port)."""

    name = "dask"

    def __init__(self, address: str):
        from distributed import Client

        try:
            self._client = Client(address, timeout="10s")
        except OSError as err:
            raise ConnectionError(f"cannot reach the Dask scheduler at {address!r}: {err}. "
                                  "Start one with `dask scheduler` and `dask worker <address>`, "
                                  "or leave the address out to use local worker processes.") from None
        self.workers = max(1, sum(self._client.nthreads().values()))

    def run(self, objective: Objective, jobs: Iterable[tuple[Any, Mapping[str, float]]]):
        from distributed import as_completed

        futures = {}
        for tag, params in jobs:
            # pure=False: two identical points are still two evaluations; retries=1: a worker
            # that dies mid-evaluation gets its task re-run once elsewhere.
            future = self._client.submit(evaluate_point_on_dask, objective, dict(params), pure=False, retries=1)
            futures[future] = tag
        for future in as_completed(futures):
            tag = futures[future]
            try:
                yield tag, future.result()
            except Exception as err:  # noqa: BLE001 - KilledWorker and scheduler errors
                yield tag, _died(f"Dask could not evaluate this point: {type(err).__name__}: {err}", 2)

    def close(self) -> None:
        self._client.close()


def make_backend(workers: int = 1, scheduler: str | None = None):
    """Serial for one worker, a process pool for more, Dask when a scheduler address is given."""
    if scheduler:
        return DaskBackend(scheduler)
    return SerialBackend() if workers == 1 else ProcessBackend(workers)


@contextmanager
def backend_in_use(backend=None, workers: int = 1, scheduler: str | None = None):
    """``backend`` as given, left open for its owner; or a new one from :func:`make_backend`,
    closed on leaving."""
    if backend is not None:
        yield backend
        return
    backend = make_backend(workers, scheduler)
    try:
        yield backend
    finally:
        backend.close()
