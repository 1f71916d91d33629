"""`make optimize`: both optimizations for every actuator, then the step and ramp for every set.

For each actuator: the TF-based search (Eq 24) from Table 1's initial set, then the nonlinear
search (Eq 26) started from the TF-based result, both over Table 1's parameters and bounds, then
the four-objective search (NSGA-II on Eq 26's terms, ``orchestrator.studies.pareto``) whose initial
population holds Table 1's three sets and the two results.
Every evaluation is logged under ``results/optimization/`` as it finishes; running again with the
same seed resumes from those logs and ends with the same tables.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from orchestrator import ACTUATORS
from orchestrator.studies.objectives import NonlinearWeights, TFWeights, identity, objective
from orchestrator.fmi.archive import actuator_model, check_fmu
from orchestrator.fmi.plant import fmu_path
from orchestrator.studies.optimization import multiobjective
from orchestrator.studies.optimization.log import folder_lock
from orchestrator.studies.optimization.multiobjective import MOResult, MOSettings
from orchestrator.studies.optimization.parallel import backend_in_use
from orchestrator.studies.outputs import check_output_directory
from orchestrator.studies.optimization import search
from orchestrator.studies.optimization.search import Problem, SearchResult, SearchSettings
from orchestrator.studies.optimization.space import ParameterSpace
from orchestrator.physics.parameters import check_values, parameter_set
from orchestrator.studies.pareto import pareto_problem, seeded_sets
from orchestrator.studies.report import write_report
from orchestrator.studies.search_space import search_space


@dataclass(frozen=True)
class Budget:
    """Search settings of the two single-objective optimizations and of the multi-objective search."""

    tf: SearchSettings
    nonlinear: SearchSettings
    pareto: MOSettings


# The full budget keeps `make optimize` within 10 min on two cores: 8 min 18 s measured idle (issue 16),
# of which the four-objective searches took 69-99 s per actuator. Their hypervolume grows 0.02-0.2 %
# over the last quarter of the 30 generations; 40 generations (13 min) added under 0.2 % more.
FULL = Budget(tf=SearchSettings(seed=1, maxiter=20, popsize=6, polish_evaluations=40),
              nonlinear=SearchSettings(seed=1, maxiter=14, popsize=5, polish_evaluations=40),
              pareto=MOSettings(seed=1, pop_size=48, generations=30))
QUICK = Budget(tf=SearchSettings(seed=1, maxiter=3, popsize=3, polish_evaluations=6),
               nonlinear=SearchSettings(seed=1, maxiter=0, popsize=2, polish_evaluations=0),
               pareto=MOSettings(seed=1, pop_size=10, generations=3))


@dataclass
class ActuatorOptimum:
    """What the two searches found for one actuator."""

    actuator: str
    tf: SearchResult
    nonlinear: SearchResult
    pareto: MOResult
    """The four-objective front (Eq 26's terms), the paper's sets and ours in its initial population."""

    def parameter_sets(self) -> dict[str, dict[str, float]]:
        """Complete parameter sets 'ours_tf' and 'ours_nl'."""
        return {"ours_tf": check_values(self.actuator, self.tf.params),
                "ours_nl": check_values(self.actuator, self.nonlinear.params)}


def optimize_actuator(actuator: str, log_dir: Path, budget: Budget = FULL, *, workers: int = 2,
                      scheduler: str | None = None, tf_weights: TFWeights = TFWeights(),
                      nonlinear_weights: NonlinearWeights = NonlinearWeights(),
                      progress: bool = True, backend=None) -> ActuatorOptimum:
    """TF-based search from the initial set, then the nonlinear search from its result, then the
    four-objective search seeded with Table 1's sets and both results; all on ``backend`` if given, else on one made from ``workers`` and ``scheduler``."""
    with backend_in_use(backend, workers, scheduler) as backend:
        space = search_space(actuator)
        initial = {n: parameter_set(actuator, "initial")[n] for n in space.names}
        tf_problem = _problem(f"{actuator}/tf", space, objective("tf", actuator, tf_weights))
        tf = search.optimize(tf_problem, log_dir / f"{actuator}_tf.jsonl", budget.tf, start=initial,
                             backend=backend, progress=progress)
        nl_problem = _problem(f"{actuator}/nonlinear", space, objective("nonlinear", actuator, nonlinear_weights))
        nonlinear = search.optimize(nl_problem, log_dir / f"{actuator}_nonlinear.jsonl", budget.nonlinear,
                                    start=tf.params, backend=backend, progress=progress)
        ours = {"ours_tf": tf.params, "ours_nl": nonlinear.params}
        front = multiobjective.search(pareto_problem(actuator, space, nl_problem.objective),
                                      pareto_log(log_dir, actuator), budget.pareto,
                                      seeded=seeded_sets(actuator, ours, space), backend=backend, progress=progress)
    return ActuatorOptimum(actuator, tf, nonlinear, front)


def _problem(name: str, space: ParameterSpace, cost) -> Problem:
    return Problem(name, space, cost, identity(cost))


def pareto_log(log_dir: Path, actuator: str) -> Path:
    return log_dir / f"{actuator}_pareto.jsonl"


def optimize(out_dir: Path | str = "results", *, quick: bool = False, workers: int = 2,
             scheduler: str | None = None, seed: int | None = None,
             actuators=ACTUATORS, progress: bool = True) -> dict:
    """Everything `make optimize` does: both optimizations per actuator, the four-objective fronts,
    Tables 1-3, the figures and ``report.md``.

    Parameters
    ----------
    out_dir : Path or str
        The results folder; the logs go to ``optimization/`` in it (``optimization_quick/`` with
        ``quick``), and an interrupted run started again resumes from them.
    quick : bool
        Small budgets (what the tests run, about half a minute on two workers).
    workers : int
        Local worker processes (ignored with ``scheduler``).
    scheduler : str, optional
        A Dask scheduler's address (``tcp://host:port``) to send the evaluations to.
    seed : int, optional
        The searches' seed (default: the budget's).
    actuators : tuple of str
        Which of 'EHB', 'EMB', 'EWB' to optimize.
    progress : bool
        Progress bars on standard error.

    Returns
    -------
    dict
        The summary, also written to ``optimization/summary.json``: per actuator the sets found and
        their costs, and the wall times [s] (``total_wall_s``).
    """
    out_dir = Path(out_dir)
    check_output_directory(out_dir)
    for actuator in actuators:      # a damaged or foreign FMU is refused now, not after a search
        check_fmu(fmu_path(actuator), actuator_model(actuator))
    budget = QUICK if quick else FULL
    if seed is not None:
        budget = Budget(*(type(s)(**{**asdict(s), "seed": seed}) for s in (budget.tf, budget.nonlinear, budget.pareto)))
    log_dir = out_dir / ("optimization_quick" if quick else "optimization")
    with folder_lock(out_dir):
        log_dir.mkdir(parents=True, exist_ok=True)
        start = time.perf_counter()
        with backend_in_use(None, workers, scheduler) as backend:  # one pool for every search: workers start once
            optima = [optimize_actuator(a, log_dir, budget, progress=progress, backend=backend) for a in actuators]
        search_s = time.perf_counter() - start
        summary = write_report(out_dir, optima, log_dir, workers=workers)
        summary.update(search_wall_s=search_s, total_wall_s=time.perf_counter() - start, quick=quick,
                       workers=workers, budget=asdict(budget))
        (log_dir / "summary.json").write_text(json.dumps(summary, indent=2, default=str))
    return summary
