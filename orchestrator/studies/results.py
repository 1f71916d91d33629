"""Closed-loop cases (actuator x parameter set x scenario), their metrics table and figures.

A case is one closed-loop run on the fast path (``fastloop.run``, the compiled master over the
plant FMU, which agrees with ``closed_loop.run`` on the reference plant; tests/test_fastloop.py). ``run_cases`` runs many in worker processes;
``metrics_table`` turns the runs into the table of Tables 2-3 with the paper's energies beside ours;
``write_closed_loop_results`` writes ``closed_loop.csv`` and Figures 8-13.
"""

from __future__ import annotations

import dataclasses
from itertools import product
from pathlib import Path

import pandas as pd

from orchestrator import ACTUATORS
from orchestrator.loop import fastloop
from orchestrator.errors import ClosedLoopFailure
from orchestrator.loop.metrics import metrics
from orchestrator.studies.closed_loop_case import Case, CaseResult
from orchestrator.studies.figures import write_closed_loop_figures
from orchestrator.studies.optimization.parallel import worker_pool
from orchestrator.physics.paper import paper_energy
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set
from orchestrator.physics.scenarios import SCENARIOS


def table1_cases(actuators=ACTUATORS, sets=PARAMETER_SETS, scenarios=tuple(SCENARIOS)) -> list[Case]:
    """The paper's cases: every actuator with Table 1's sets, step and ramp."""
    return [Case(a, s, sc, parameter_set(a, s)) for a, s, sc in product(actuators, sets, scenarios)]


def run_case(case: Case) -> CaseResult:
    try:
        return CaseResult(case, fastloop.run(case.actuator, case.params, SCENARIOS[case.scenario]))
    except ClosedLoopFailure as failure:
        return CaseResult(case, None, str(failure))


def run_cases(cases: list[Case], workers: int = 2) -> list[CaseResult]:
    """Run ``cases`` in ``workers`` processes (1: in this process), in order, each worker on one
    native thread (see :mod:`orchestrator.studies.optimization.parallel`)."""
    if workers == 1:
        return [run_case(c) for c in cases]
    with worker_pool(workers) as pool:
        return list(pool.map(run_case, cases))


def metrics_table(results: list[CaseResult]) -> pd.DataFrame:
    """One row per case: the metrics (or the failure) and the paper's energy where it gives one."""
    rows = []
    for r in results:
        row = {"actuator": r.case.actuator, "parameter_set": r.case.set_name, "scenario": r.case.scenario}
        if r.run is None:
            row["status"] = f"failed: {r.failure}"
        else:
            row.update(dataclasses.asdict(metrics(r.run)), status="ok")
        row["paper_E_usage_J"] = paper_energy(r.case.scenario, r.case.actuator, r.case.set_name)
        rows.append(row)
    columns = ["actuator", "parameter_set", "scenario", "E_usage_J", "max_power_W", "settling_time_s",
               "overshoot_pct", "paper_E_usage_J", "E_drawn_J", "status"]
    return pd.DataFrame(rows).reindex(columns=columns)


def write_closed_loop_results(directory: Path | str = "results", cases: list[Case] | None = None,
                              workers: int = 2, table_name: str = "closed_loop.csv") -> pd.DataFrame:
    """Run ``cases`` (default: Table 1's), write the table and Figures 8-13 into ``directory``."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    results = run_cases(cases or table1_cases(), workers)
    table = metrics_table(results)
    tmp = directory / (table_name + ".tmp")
    table.to_csv(tmp, index=False)
    tmp.replace(directory / table_name)
    write_closed_loop_figures(results, directory)
    return table
