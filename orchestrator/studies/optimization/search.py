"""Seeded global search (differential evolution) with a local polish, resumable from its log.

Determinism: differential evolution runs with ``updating='deferred'`` and a fixed seed, so the
points it asks for depend only on the seed and on the costs it gets back, never on how many
workers computed them or in which order they finished. Resuming replays the search: every point
already in the log is answered from it, so an interrupted and a complete run end identically and
nothing logged is evaluated twice.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
from scipy.optimize import differential_evolution, minimize
from tqdm.auto import tqdm

from orchestrator.errors import MachineryFailure
from orchestrator.studies.optimization.log import INFEASIBLE_COST, Evaluation, EvaluationLog, folder_lock, point_key
from orchestrator.studies.optimization.parallel import (
    MACHINERY_ATTEMPTS, Objective, backend_in_use)
from orchestrator.studies.optimization.space import ParameterSpace


@dataclass(frozen=True)
class Problem:
    """What to minimize: ``objective(params)`` over ``space``; ``name`` identifies it in the log.

    ``identity``: what else decides a point's score (objective, weights, a fingerprint of the code
    and FMUs), JSON-serializable; it goes into the log's header, so a log is resumed only by the
    same problem."""

    name: str
    space: ParameterSpace
    objective: Objective
    identity: Mapping = field(default_factory=dict)


@dataclass(frozen=True)
class SearchSettings:
    """Budget and seed of one search. Evaluations are about popsize*d*(maxiter+1) + polish_evaluations."""

    seed: int = 1
    maxiter: int = 30
    popsize: int = 8
    tol: float = 1e-3
    polish_evaluations: int = 40


@dataclass
class SearchResult:
    """The best point found and what it took."""

    problem: str
    params: dict[str, float]
    cost: float
    best: Evaluation
    evaluations: int
    """Points the search asked for (logged ones included)."""
    new_evaluations: int
    """Points evaluated in this run (not answered from the log)."""
    failed: int
    wall_s: float
    settings: dict = field(default_factory=dict)
    warned: int = 0
    """Evaluations that raised warnings (each record in the log lists them)."""


class Evaluator:
    """Answers the search's points from the log or by evaluating them on the back end."""

    def __init__(self, problem: Problem, log: EvaluationLog, backend, progress: tqdm | None = None):
        self.problem, self.log, self.backend, self.progress = problem, log, backend, progress
        self.asked: dict[str, Evaluation] = {}
        self.new = 0

    def evaluate(self, points: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluations of ``points`` (unit-cube coordinates), in the same order."""
        keys = [point_key(self.problem.name, u) for u in points]
        jobs, seen = [], set()
        for key, u in zip(keys, points):
            if self.log.get(key) is None and key not in seen:
                seen.add(key)
                jobs.append((key, self.problem.space.to_physical(u)))
        by_key = {key: u for key, u in zip(keys, points)}
        machinery = []
        for key, result in self.backend.run(self.problem.objective, jobs):
            u = by_key[key]
            record = Evaluation(
                problem=self.problem.name, key=key, u=[float(v) for v in u],
                params=self.problem.space.to_physical(u),
                cost=result.cost if result.status == "ok" else INFEASIBLE_COST,
                status=result.status, reason=result.reason, terms=result.terms,
                metrics=result.metrics, wall_s=result.wall_s, attempts=result.attempts,
                warnings=result.warnings)
            self.log.append(record)
            if record.status == "error":
                machinery.append(record.reason)
                continue
            self.new += 1
            self._tick(record)
        if machinery:
            raise MachineryFailure(
                f"{self.problem.name}: the machinery failed {len(machinery)} evaluation(s), {MACHINERY_ATTEMPTS} "
                f"attempts each (e.g. {machinery[0]}); nothing was stored as their score and every finished "
                f"evaluation is logged in {self.log.path}: run again to resume")
        out = []
        for key in keys:
            record = self.log.get(key)
            if key not in self.asked:
                self.asked[key] = record
                if key not in seen:
                    self._tick(record)
            out.append(record)
        return out

    def _tick(self, record: Evaluation) -> None:
        if self.progress is not None:
            self.progress.update(1)
            best = min((r.cost for r in self.asked.values() if r is not None and r.ok), default=record.cost)
            self.progress.set_postfix(best=f"{min(best, record.cost):.4g}", refresh=False)

    def __call__(self, func, iterable) -> list[float]:
        """Map-like interface for scipy's differential_evolution (its ``workers`` argument)."""
        return [r.cost for r in self.evaluate([np.asarray(u, dtype=float) for u in iterable])]

    def single(self, u: np.ndarray) -> float:
        return self.evaluate([np.clip(np.asarray(u, dtype=float), 0.0, 1.0)])[0].cost


def optimize(problem: Problem, log_path: Path | str, settings: SearchSettings = SearchSettings(), *,
             start: Mapping[str, float] | None = None, workers: int = 1, scheduler: str | None = None,
             backend=None, progress: bool = True) -> SearchResult:
    """Minimize ``problem`` from a fresh start or resuming ``log_path``.

    ``start`` (parameter values) joins the initial population, so the search never ends worse
    than it. ``workers`` > 1 evaluates in that many local processes; ``scheduler`` (a Dask address)
    uses a Dask cluster instead; ``backend`` (from :func:`~.parallel.make_backend`) reuses one the caller owns
    and closes, so a sequence of searches starts its worker processes once. The same seed and
    settings give the same result whatever the back end.
    """
    began = time.perf_counter()
    log_path = Path(log_path)
    with folder_lock(log_path.parent, f".{log_path.name}.lock"):
        return _optimize(problem, log_path, settings, start, workers, scheduler, backend, progress, began)


def log_header(problem: Problem, settings: SearchSettings, start: Mapping[str, float] | None) -> dict:
    """What a search's log must say it holds to be resumed by this search."""
    space = problem.space
    return {"problem": problem.name, "settings": asdict(settings),
            "space": {"names": list(space.names), "lower": list(space.lower), "upper": list(space.upper)},
            "start": None if start is None else {n: float(start[n]) for n in space.names},
            **{k: v for k, v in problem.identity.items() if k not in ("problem", "settings", "space", "start")}}


def _optimize(problem, log_path, settings, start, workers, scheduler, backend, progress, began) -> SearchResult:
    log = EvaluationLog(log_path, log_header(problem, settings, start))
    d = problem.space.dimension
    total = settings.popsize * d * (settings.maxiter + 1) + settings.polish_evaluations
    bar = tqdm(total=total, desc=problem.name, unit="eval", disable=not progress, leave=False)
    with backend_in_use(backend, workers, scheduler) as backend, bar:
        evaluator = Evaluator(problem, log, backend, bar)
        de = differential_evolution(
            evaluator.single, bounds=[(0.0, 1.0)] * d, seed=settings.seed, maxiter=settings.maxiter,
            popsize=settings.popsize, tol=settings.tol, updating="deferred", workers=evaluator,
            polish=False, init="latinhypercube",
            x0=None if start is None else problem.space.to_unit(start))
        if settings.polish_evaluations > 0:
            minimize(evaluator.single, de.x, method="Powell", bounds=[(0.0, 1.0)] * d,
                     options={"maxfev": settings.polish_evaluations, "xtol": 1e-4, "ftol": 1e-6})
    asked = [r for r in evaluator.asked.values() if r is not None]
    ok = [r for r in asked if r.ok]
    if not ok:
        reasons = sorted({r.reason for r in asked})[:3]
        raise RuntimeError(f"{problem.name}: every one of {len(asked)} evaluations failed, e.g. {reasons}")
    best = min(ok, key=lambda r: (r.cost, r.key))
    return SearchResult(problem.name, dict(best.params), best.cost, best, len(asked), evaluator.new,
                        sum(not r.ok for r in asked), time.perf_counter() - began, asdict(settings),
                        warned=sum(bool(r.warnings) for r in asked))
