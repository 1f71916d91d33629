"""Evaluate many points in parallel: in-process, worker processes, or a Dask cluster.

Every back end runs :func:`evaluate_point` on the workers, which never raises: a failing
evaluation comes back as a result with its reason, of one of two kinds. A failure of the design
(an exception of the objective such as a divergence or a design error, a NaN cost) has status
'failed' and is the point's answer. A failure of the machinery (``is_machinery_failure``: an FMU
call refused, a lost file, memory; a worker lost; a scheduler gone) has status 'error': it is
retried, up to ``MACHINERY_ATTEMPTS`` in all, and never becomes the point's score. A worker process
that dies outright takes every evaluation in flight with it: the pool is replaced and each of them
is retried alone in a fresh worker; a point that kills a fresh worker of its own each time is a
failure of that point ('failed'). Dask tasks whose worker or scheduler fails are resubmitted.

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
import threading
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

from orchestrator.errors import MachineryFailure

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


MACHINERY_ATTEMPTS = 3
"""Attempts at a point whose evaluation the machinery failed, before the run stops for it."""


def is_machinery_failure(err: BaseException) -> bool:
    """True for an exception that says nothing about the design evaluated: the machinery's own
    (MachineryFailure, a refused FMI call, OSError, MemoryError, a missing or damaged FMU)."""
    from fmpy.fmi1 import FMICallException

    from orchestrator.fmi.archive import FMUFileError

    return isinstance(err, (MachineryFailure, FMICallException, OSError, MemoryError, FMUFileError))


def evaluate_point(objective: Objective, params: Mapping[str, float]) -> PointResult:
    """Run the objective once, turning every failure into a result with a reason (status 'failed'
    for the design's, 'error' for the machinery's), and every warning into a line of the result."""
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
            status = "error" if is_machinery_failure(err) else "failed"
            result = PointResult(math.nan, status, reason, {}, {}, time.perf_counter() - start)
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


PARENT_POLL = 0.5
"""Seconds between a worker's checks that its parent process is still alive."""


def _watch_parent(parent: int) -> None:
    """Exit this process as soon as ``parent`` is no longer its parent (it died: SIGKILL, a crash),
    instead of finishing an evaluation nobody will read, 185 MB held for minutes."""
    while os.getppid() == parent:
        time.sleep(PARENT_POLL)
    os._exit(70)


def _start_worker(threads: int | None, parent: int) -> None:
    limit_native_threads(threads)
    threading.Thread(target=_watch_parent, args=(parent,), name="parent-watchdog", daemon=True).start()


def worker_pool(workers: int, threads_per_worker: int | None = 1) -> ProcessPoolExecutor:
    """``workers`` worker processes, spawned (so each starts clean) with their native thread pools
    capped at ``threads_per_worker`` (``None``: as the libraries start them); each exits within
    PARENT_POLL seconds of its parent's death."""
    return ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"),
                               initializer=_start_worker, initargs=(threads_per_worker, os.getpid()))


def evaluate_points_on_dask(objective: Objective, points: list[Mapping[str, float]]) -> list[PointResult]:
    """:func:`evaluate_point` of each of ``points`` on a Dask worker, whose pools are capped at one
    thread on first use (Dask's nanny sets OPENBLAS_NUM_THREADS=1 by default; this holds for workers
    started otherwise)."""
    limit_native_threads(1)
    return [evaluate_point(objective, params) for params in points]


TASKS_PER_WORKER = 4
"""A batch goes to Dask as about this many tasks per worker, each evaluating a slice of its points.
The scheduler, which runs beside the workers on the same cores, spends its CPU per task (27 ms per
one-point task, measured by `make bench`'s this_process_cpu_s_per_eval, against 0.6 ms for a process
pool): slices spread that over several evaluations, and four per worker still balance the
evaluations' unequal times."""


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
                for attempt in range(1, MACHINERY_ATTEMPTS + 1):
                    result = evaluate_point(objective, params)
                    if result.status != "error":
                        break
                result.attempts = attempt
                yield tag, result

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
            pending[self._get_pool().submit(evaluate_point, objective, params)] = (tag, params, 1)
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            broken = False
            for future in done:
                tag, params, attempt = pending.pop(future)
                try:
                    result = future.result()
                except BrokenProcessPool:
                    broken = True
                    orphans.append((tag, params))
                    continue
                if result.status == "error" and attempt < MACHINERY_ATTEMPTS:
                    if broken:
                        orphans.append((tag, params))
                    else:
                        pending[self._get_pool().submit(evaluate_point, objective, params)] = (tag, params,
                                                                                               attempt + 1)
                    continue
                result.attempts = attempt
                yield tag, result
            if broken:
                # Every evaluation in flight is lost with the pool; which one killed it is unknown.
                orphans += [(tag, params) for tag, params, _ in pending.values()]
                pending.clear()
                self._reset_pool()
        for tag, params in orphans:
            yield tag, self._retry_alone(objective, params)

    def _retry_alone(self, objective: Objective, params: Mapping[str, float]) -> PointResult:
        """Later attempts in a fresh single-worker pool each, so one bad point cannot take others
        down; a point that kills its own fresh worker every time has failed (its design crashes)."""
        for attempt in range(2, MACHINERY_ATTEMPTS + 1):
            with worker_pool(1, self.threads_per_worker) as pool:
                try:
                    result = pool.submit(evaluate_point, objective, params).result()
                except BrokenProcessPool:
                    continue
            if result.status != "error" or attempt == MACHINERY_ATTEMPTS:
                result.attempts = attempt
                return result
        return _died(f"the worker process evaluating this point alone died on each of {MACHINERY_ATTEMPTS - 1} "
                     f"attempts", attempts=MACHINERY_ATTEMPTS)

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

        jobs = [(tag, dict(params)) for tag, params in jobs]
        futures = {}
        submit = lambda chunk: self._client.submit(  # noqa: E731 - pure=False: two identical points
            evaluate_points_on_dask, objective, [params for _, params, _ in chunk], pure=False)  # are two evaluations
        size = max(1, math.ceil(len(jobs) / (TASKS_PER_WORKER * self.workers)))
        for start in range(0, len(jobs), size):
            chunk = [(tag, params, 1) for tag, params in jobs[start:start + size]]
            futures[submit(chunk)] = chunk
        completed = as_completed(futures)
        for future in completed:
            chunk = futures.pop(future)
            try:
                results = future.result()
            except Exception as err:  # noqa: BLE001 - KilledWorker, lost scheduler: the machinery's
                results = [PointResult(math.nan, "error", f"Dask could not evaluate this point: "
                                       f"{type(err).__name__}: {err}", {}, {}, 0.0) for _ in chunk]
            for (tag, params, attempt), result in zip(chunk, results):
                if result.status == "error" and attempt < MACHINERY_ATTEMPTS:
                    retry = [(tag, params, attempt + 1)]     # alone: its slice's other points are done
                    retry_future = submit(retry)
                    futures[retry_future] = retry
                    completed.add(retry_future)
                    continue
                result.attempts = attempt
                yield tag, result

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
