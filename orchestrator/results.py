"""The closed-loop table: 3 actuators x Table 1's 3 sets x (step, ramp), with the paper's energies."""

from __future__ import annotations

import dataclasses
from concurrent.futures import ProcessPoolExecutor
from itertools import product

import pandas as pd

from . import ACTUATORS
from .closed_loop import ClosedLoopFailure, run
from .metrics import metrics
from .paper import paper_energy
from .parameters import PARAMETER_SETS, parameter_set
from .scenarios import SCENARIOS


def closed_loop_row(actuator: str, set_name: str, scenario: str) -> dict:
    """One row of the table; a diverged run has status 'failed: <reason>' and no numbers."""
    row = {"actuator": actuator, "parameter_set": set_name, "scenario": scenario}
    try:
        m = metrics(run(actuator, parameter_set(actuator, set_name), SCENARIOS[scenario]))
    except ClosedLoopFailure as failure:
        row["status"] = f"failed: {failure}"
    else:
        row.update(dataclasses.asdict(m), status="ok")
    row["paper_E_usage_J"] = paper_energy(scenario, actuator, set_name)
    return row


def closed_loop_table(workers: int = 2) -> pd.DataFrame:
    """All 18 runs (in ``workers`` processes)."""
    cases = list(product(ACTUATORS, PARAMETER_SETS, SCENARIOS))
    with ProcessPoolExecutor(workers) as pool:
        rows = list(pool.map(closed_loop_row, *zip(*cases)))
    return pd.DataFrame(rows)


def write_closed_loop_csv(path: str = "results/closed_loop.csv", workers: int = 2) -> pd.DataFrame:
    """Run the 18 cases and write them to ``path`` (columns as the issue lists, plus E_drawn_J and status)."""
    from pathlib import Path

    table = closed_loop_table(workers)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(path, index=False)
    return table
