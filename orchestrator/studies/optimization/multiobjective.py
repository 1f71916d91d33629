"""Seeded multi-objective search (pymoo's NSGA-II or NSGA-III), evaluated on the back ends, resumable from its log.

The search runs in pymoo's ask-and-tell mode: pymoo proposes a generation of points of the unit
cube, :class:`~.search.Evaluator` answers them from the log or on the back end (processes or Dask,
every finished evaluation logged as in the single-objective search), and the answers are told back.
pymoo 0.6 draws every random number from one generator seeded in ``setup``, so the points it asks
for depend only on the seed, the initial population and the answers, never on the back end or
the order evaluations finished in. Resuming therefore replays the search: logged points are
answered from the log and only new ones are evaluated, and an interrupted run ends on the same
front as an uninterrupted one.

Objectives are read from each evaluation's metrics (``MOProblem.objectives``), all minimized.
Constraints: the evaluation succeeded, and every metric of ``MOProblem.limits`` is at most its
limit. A failed evaluation (no finite score) gets objectives of INFEASIBLE_COST and a violation of
1 on every constraint, so pymoo's constraint domination ranks it behind every feasible point.
The hypervolume of the feasible non-dominated set of every point evaluated so far is recorded
after each generation, with respect to ``MOProblem.reference`` (in the objectives' units).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
from scipy.stats import qmc
from tqdm.auto import tqdm

from orchestrator.studies.optimization.log import INFEASIBLE_COST, Evaluation, EvaluationLog, folder_lock
from orchestrator.studies.optimization.parallel import Objective, backend_in_use
from orchestrator.studies.optimization.search import Evaluator
from orchestrator.studies.optimization.space import ParameterSpace

ALGORITHMS = {"nsga2": "NSGA-II", "nsga3": "NSGA-III"}
"""pymoo's NSGA-II (crowding distance) and NSGA-III (Das-Dennis reference directions, as many as
fit the population), each with pymoo's defaults for real variables (SBX crossover eta 15 (NSGA-III:
30), polynomial mutation eta 20) and duplicate elimination."""


@dataclass(frozen=True)
class MOSettings:
    """Budget and seed of one multi-objective search: ``pop_size`` * (``generations`` + 1)
    evaluations at most (duplicates are asked once)."""

    seed: int = 1
    pop_size: int = 40
    generations: int = 30
    """Generations after the initial population."""
    algorithm: str = "nsga2"
    """A key of ALGORITHMS."""


@dataclass(frozen=True)
class MOProblem:
    """Minimize the metrics ``objectives`` of ``objective(params)`` over ``space``.

    ``limits``: metric name -> largest feasible value. ``reference``: the hypervolume's reference
    point, one value per objective in its units. ``identity``: what else decides a point's score
    (objective, weights, fingerprint), JSON-serializable, for the log's header."""

    name: str
    space: ParameterSpace
    objective: Objective
    objectives: tuple[str, ...]
    reference: tuple[float, ...]
    limits: Mapping[str, float] = field(default_factory=dict)
    identity: Mapping = field(default_factory=dict)

    def __post_init__(self):
        if len(self.reference) != len(self.objectives):
            raise ValueError(f"{self.name}: the reference point has {len(self.reference)} values for "
                             f"{len(self.objectives)} objectives {self.objectives}")
        if len(self.objectives) < 2:
            raise ValueError(f"{self.name}: a multi-objective search needs two objectives or more")


@dataclass
class MOResult:
    """The front found and what it took."""

    problem: str
    front: list[Evaluation]
    """Every feasible evaluation no other evaluated point dominates, in the order they were asked."""
    history: list[dict]
    """Per generation (0: the initial population): evaluations so far, front size, hypervolume."""
    reference: tuple[float, ...]
    evaluations: int
    """Points the search asked for (logged ones included)."""
    new_evaluations: int
    """Points evaluated in this run (not answered from the log)."""
    failed: int
    infeasible: int
    """Successful evaluations beyond a limit."""
    wall_s: float
    settings: dict = field(default_factory=dict)


def non_dominated(F: np.ndarray) -> np.ndarray:
    """Mask of the rows of ``F`` (points x objectives, minimized) that no other row dominates (no
    worse in every objective and better in one); equal rows are all kept."""
    F = np.asarray(F, dtype=float)
    keep = np.ones(len(F), dtype=bool)
    for i, f in enumerate(F):
        keep[i] = not np.any(np.all(F <= f, axis=1) & np.any(F < f, axis=1))
    return keep


def hypervolume(F: np.ndarray, reference: Sequence[float]) -> float:
    """Volume dominated by the rows of ``F`` and bounded by ``reference`` (points not strictly
    better than the reference in every objective add nothing)."""
    from moocore import hypervolume as _hypervolume

    F = np.asarray(F, dtype=float).reshape(-1, len(reference))
    inside = F[np.all(F < np.asarray(reference), axis=1)]
    return float(_hypervolume(inside, ref=np.asarray(reference, dtype=float))) if len(inside) else 0.0


def initial_population(space: ParameterSpace, seeded: Mapping[str, Mapping[str, float]], pop_size: int,
                       seed: int) -> np.ndarray:
    """``pop_size`` points of the unit cube: the parameter sets of ``seeded`` (each once, clipped to
    the bounds), then a seeded Latin hypercube for the rest."""
    rows: list[np.ndarray] = []
    for values in seeded.values():
        u = space.to_unit(values)
        if not any(np.array_equal(u, r) for r in rows):
            rows.append(u)
    if len(rows) > pop_size:
        raise ValueError(f"{len(rows)} seeded parameter sets do not fit a population of {pop_size}")
    rest = pop_size - len(rows)
    if rest:
        rows += list(qmc.LatinHypercube(d=space.dimension, seed=seed).random(rest))
    return np.array(rows, dtype=float)


def log_header(problem: MOProblem, settings: MOSettings, seeded: Mapping[str, Mapping[str, float]]) -> dict:
    """What a multi-objective search's log must say it holds to be resumed by this search."""
    import pymoo

    space = problem.space
    return {"problem": problem.name, "algorithm": f"{ALGORITHMS[settings.algorithm]} (pymoo {pymoo.__version__})",
            "settings": asdict(settings),
            "space": {"names": list(space.names), "lower": list(space.lower), "upper": list(space.upper)},
            "objectives": list(problem.objectives), "reference": list(problem.reference),
            "limits": dict(problem.limits),
            "seeded": {name: {n: float(v[n]) for n in space.names} for name, v in seeded.items()},
            **{k: v for k, v in problem.identity.items()
               if k not in ("problem", "algorithm", "settings", "space", "objectives", "reference", "limits",
                            "seeded")}}


def objective_values(problem: MOProblem, record: Evaluation) -> tuple[np.ndarray, np.ndarray]:
    """(objectives, constraint values g <= 0 feasible) of one evaluation, as told to pymoo."""
    if not record.ok:
        return (np.full(len(problem.objectives), INFEASIBLE_COST), np.ones(1 + len(problem.limits)))
    F = np.array([record.metrics[name] for name in problem.objectives], dtype=float)
    G = np.array([0.0] + [record.metrics[name] - limit for name, limit in problem.limits.items()])
    return F, G


def search(problem: MOProblem, log_path: Path | str, settings: MOSettings = MOSettings(), *,
           seeded: Mapping[str, Mapping[str, float]] | None = None, workers: int = 1,
           scheduler: str | None = None, backend=None, progress: bool = True) -> MOResult:
    """The non-dominated set of ``problem`` by ``settings.algorithm``, from a fresh start or resuming ``log_path``.

    ``seeded``: named parameter sets placed in the initial population (the rest is a seeded Latin
    hypercube). ``workers``, ``scheduler`` and ``backend`` as in :func:`~.search.optimize`; the
    same seed and settings give the same front whatever the back end."""
    began = time.perf_counter()
    log_path = Path(log_path)
    seeded = dict(seeded or {})
    if settings.algorithm not in ALGORITHMS:
        raise ValueError(f"{problem.name}: unknown algorithm {settings.algorithm!r}; choose one of {list(ALGORITHMS)}")
    if settings.pop_size < 4 or settings.generations < 0:
        raise ValueError(f"{problem.name}: a population of at least 4 and generations >= 0 are needed, "
                         f"got pop_size={settings.pop_size}, generations={settings.generations}")
    with folder_lock(log_path.parent, f".{log_path.name}.lock"):
        log = EvaluationLog(log_path, log_header(problem, settings, seeded))
        with backend_in_use(backend, workers, scheduler) as backend:
            return _search(problem, log, settings, seeded, backend, progress, began)


def _search(problem, log, settings, seeded, backend, progress, began) -> MOResult:
    from pymoo.core.evaluator import Evaluator as PymooEvaluator
    from pymoo.core.problem import Problem as PymooProblem
    from pymoo.problems.static import StaticProblem

    d = problem.space.dimension
    box = PymooProblem(n_var=d, n_obj=len(problem.objectives), n_ieq_constr=1 + len(problem.limits),
                       xl=np.zeros(d), xu=np.ones(d))
    algorithm = _algorithm(settings, len(problem.objectives),
                           initial_population(problem.space, seeded, settings.pop_size, settings.seed))
    algorithm.setup(box, termination=("n_gen", settings.generations + 1), seed=settings.seed, verbose=False)
    total = settings.pop_size * (settings.generations + 1)
    history, front, reference = [], np.empty((0, len(problem.objectives))), tuple(problem.reference)
    front_records: list[Evaluation] = []
    with tqdm(total=total, desc=problem.name, unit="eval", disable=not progress, leave=False) as bar:
        evaluator = Evaluator(problem, log, backend, bar)
        while algorithm.has_next():
            population = algorithm.ask()
            records = evaluator.evaluate(list(population.get("X")))
            F, G = (np.array(v) for v in zip(*(objective_values(problem, r) for r in records)))
            PymooEvaluator().eval(StaticProblem(box, F=F, G=G), population)
            algorithm.tell(infills=population)
            feasible = [(r, f) for r, f, g in zip(records, F, G) if np.all(g <= 0)]
            candidates = front_records + [r for r, _ in feasible]
            values = np.vstack([front] + [f[None, :] for _, f in feasible]) if feasible else front
            unique = _first_of_each_key(candidates)
            keep = non_dominated(values[unique]) if len(unique) else np.zeros(0, dtype=bool)
            front_records = [candidates[i] for i, k in zip(unique, keep) if k]
            front = values[unique][keep]
            history.append({"generation": len(history), "evaluations": len(evaluator.asked),
                            "front_size": len(front_records), "hypervolume": hypervolume(front, reference)})
    asked = [r for r in evaluator.asked.values() if r is not None]
    infeasible = sum(r.ok and not np.all(objective_values(problem, r)[1] <= 0) for r in asked)
    return MOResult(problem.name, front_records, history, reference, len(asked), evaluator.new,
                    sum(not r.ok for r in asked), infeasible, time.perf_counter() - began, asdict(settings))


def _algorithm(settings: MOSettings, n_obj: int, sampling: np.ndarray):
    if settings.algorithm == "nsga2":
        from pymoo.algorithms.moo.nsga2 import NSGA2

        return NSGA2(pop_size=settings.pop_size, sampling=sampling, eliminate_duplicates=True)
    from math import comb

    from pymoo.algorithms.moo.nsga3 import NSGA3
    from pymoo.util.ref_dirs import get_reference_directions

    partitions = max(p for p in range(1, settings.pop_size + 1) if comb(p + n_obj - 1, n_obj - 1) <= settings.pop_size)
    directions = get_reference_directions("das-dennis", n_obj, n_partitions=partitions)
    return NSGA3(directions, pop_size=settings.pop_size, sampling=sampling, eliminate_duplicates=True)


def _first_of_each_key(records: Sequence[Evaluation]) -> list[int]:
    """Indices of the first record of each point (a point asked again is one design)."""
    seen, out = set(), []
    for i, r in enumerate(records):
        if r.key not in seen:
            seen.add(r.key)
            out.append(i)
    return out
