"""The stops of `make vehicle` and how one is computed: what the study's log holds, and its fingerprint.

Two studies, each a list of ``Case`` (actuator, parameter set, stop):

- ``abs_cases``: per actuator (Table 1's nonlinear-optimized set of the paper, ``TABLE_SET``) and
  road, full braking from 100 km/h (the driver asks for the most the road allows, reached in
  0.2 s: ``stop.full_braking``) without and with the slip loop. The stopping table.
- ``ranking_cases``: every parameter set (Table 1's three, and ours from ``results/table1.csv``
  when `make optimize` has written it) in two stops: the issue's stop (0.8 g in 0.2 s from 100 km/h
  on dry asphalt, ABS off: ``STANDARD_STOP``) and full braking on wet asphalt with ABS.

``simulate`` runs one case (in a worker process) and keeps its thinned frame; ``case_record`` is
what the log keeps of it. Everything that decides a record is imported from here, so
``fingerprint`` (the sources this module reaches in the import graph, and the corner FMUs) says
when a kept record was computed by other code.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Mapping

import pandas as pd

from orchestrator import ACTUATORS
from orchestrator.loop.fast_stop import run_stop as run_fast_stop
from orchestrator.loop.stop import StopRun, run_stop
from orchestrator.loop.stop_metrics import StopMetrics, ideal_stop
from orchestrator.physics import roads
from orchestrator.loop.plants import CornerPlant
from orchestrator.physics.parameters import PARAMETER_SETS, check_values, parameter_set
from orchestrator.physics.stop import DEMAND_G, Stop, full_braking, road_limit
from orchestrator.studies.fingerprint import fingerprint as scoring_fingerprint

TABLE_SET = "paper_nl"
"""The parameter set of the stopping table and figures: the paper's nonlinear-optimized designs."""
STANDARD_STOP = Stop(road="dry_asphalt", demand=DEMAND_G * 9.81)
"""The issue's stop: 0.8 g reached in 0.2 s from 100 km/h, dry asphalt, ABS off."""
RANKING_ABS_STOP = full_braking("wet_asphalt", slip_control=True)
"""The ranking's second stop: full braking on wet asphalt with ABS."""
FRAME_EVERY = 20
"""Every 20th control sample (1 kHz) of a stop's frame is kept for the figures."""
OURS_TABLE = "table1.csv"
"""Where `make optimize` writes Table 1 with our optimized sets (columns ours_tf, ours_nl)."""


@dataclass(frozen=True)
class Case:
    """One stop to simulate."""

    study: str
    """'abs' (the stopping table) or 'ranking'."""
    actuator: str
    set_name: str
    params: Mapping[str, float]
    stop: Stop

    @property
    def key(self) -> str:
        """A readable name of the stop simulated: actuator, set, road, ABS, demand, speed (the same stop
        in both studies is simulated once)."""
        s = self.stop
        return f"{self.actuator}-{self.set_name}-{s.road}-abs{int(s.slip_control)}-{s.demand:.4f}-{s.v_start:.3f}"


def abs_cases(actuators=ACTUATORS, road_names=tuple(roads.ROADS), set_name: str = TABLE_SET) -> list[Case]:
    """Full braking on every road, ABS off and on, for each actuator's ``set_name`` set."""
    return [Case("abs", a, set_name, parameter_set(a, set_name), full_braking(r, slip_control=on))
            for a in actuators for r in road_names for on in (False, True)]


def our_sets(results: Path) -> dict[str, dict[str, dict[str, float]]]:
    """Our optimized sets per actuator ({'ours_tf': {...}, 'ours_nl': {...}}) from `make optimize`'s
    ``results/table1.csv``; empty when it has not run."""
    path = Path(results) / OURS_TABLE
    if not path.is_file():
        return {}
    table = pd.read_csv(path)
    sets: dict[str, dict[str, dict[str, float]]] = {}
    for actuator, group in table.groupby("actuator", sort=False):
        for name in ("ours_tf", "ours_nl"):
            values = dict(zip(group["parameter"], group[name].astype(float)))
            sets.setdefault(str(actuator), {})[name] = check_values(str(actuator), values)
    return sets


def ranking_cases(results: Path, actuators=ACTUATORS) -> list[Case]:
    """Every parameter set (Table 1's and ours where available) in STANDARD_STOP and RANKING_ABS_STOP."""
    ours = our_sets(results)
    cases = []
    for a in actuators:
        sets = {name: parameter_set(a, name) for name in PARAMETER_SETS} | ours.get(a, {})
        for name, values in sets.items():
            cases += [Case("ranking", a, name, values, stop) for stop in (STANDARD_STOP, RANKING_ABS_STOP)]
    return cases


Runner = Callable[[str, Mapping[str, float], Stop], StopRun]


def fast_runner(actuator: str, params: Mapping[str, float], stop: Stop) -> StopRun:
    """The compiled loop over the corner FMU (``loop.fast_stop.run_stop``)."""
    return run_fast_stop(actuator, params, stop)


def reference_runner(actuator: str, params: Mapping[str, float], stop: Stop) -> StopRun:
    """The Python loop over the corner reference (``loop.stop.run_stop`` with ``CornerPlant``)."""
    return run_stop(actuator, params, stop, lambda a, vp: CornerPlant(a, vp))


def case_record(case: Case, metrics: StopMetrics, wall: float) -> dict:
    """What the study keeps of a stop: the case, its metrics, the ideal stop's and the wall time [s]."""
    s = case.stop
    t_ideal, x_ideal = ideal_stop(s.v_start, s.demand, s.rise_time)
    return {"key": case.key, "study": case.study, "actuator": case.actuator, "parameter_set": case.set_name,
            "road": s.road, "abs": s.slip_control, "v_start_m_s": s.v_start, "demand_m_s2": s.demand,
            "road_limit_m_s2": road_limit(s.road), **metrics.as_dict(),
            "ideal_time": t_ideal, "ideal_distance": x_ideal, "wall_s": wall}


def frame_path(frames: Path, case: Case) -> Path:
    """Where the thinned frame of ``case`` is kept in the folder ``frames``."""
    return Path(frames) / f"{case.key}.csv"


def simulate(runner: Runner, case: Case, frames: Path) -> tuple[StopMetrics, float]:
    """Run ``case`` (in a worker process) and keep its thinned frame; (metrics, wall time [s])."""
    t0 = time.perf_counter()
    run = runner(case.actuator, case.params, case.stop)
    wall = time.perf_counter() - t0
    partial = Path(frames) / f".{case.key}.csv.part"
    run.frame.iloc[::FRAME_EVERY].to_csv(partial, index=False)
    partial.replace(frame_path(frames, case))
    return run.metrics, wall


def fingerprint(fmu_directory: Path) -> str:
    """A digest of what computes a stop: the sources this module imports, transitively (the stop, the
    slip loop, the loops and their kernel, the corner reference, the metrics, the parameters), and
    the corner FMUs in ``fmu_directory`` (not the study's tables and figures, which are redrawn from
    the kept records on every run)."""
    return scoring_fingerprint((__name__,), [Path(fmu_directory) / f"{a}Corner.fmu" for a in ACTUATORS])
