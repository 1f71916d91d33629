"""`make vehicle`: every actuator stopping the one-wheel vehicle, with and without ABS, on every road.

Two studies, each a list of ``Case`` (actuator, parameter set, stop):

- ``abs_cases``: per actuator (Table 1's nonlinear-optimized set of the paper, ``TABLE_SET``) and
  road, full braking from 100 km/h (the driver asks for the most the road allows, reached in
  0.2 s: ``stop.full_braking``) without and with the slip loop. The stopping table.
- ``ranking_cases``: every parameter set (Table 1's three, and ours from ``results/table1.csv``
  when `make optimize` has written it) in two stops: the issue's stop (0.8 g in 0.2 s from 100 km/h
  on dry asphalt, ABS off: ``STANDARD_STOP``) and full braking on wet asphalt with ABS. Beside each,
  the actuator-level energy of the paper's test (10 kN step, 2 s, ``fastloop.run``), so the two
  rankings can be compared (``ranking``).

Each case's metrics and its frame (thinned to ``FRAME_EVERY`` samples) are kept under
``results/vehicle/`` as they finish (``cases.jsonl`` and ``frames/``), keyed by the case and a
fingerprint of the code and FMUs that computed it: an interrupted run resumes where it stopped, and
a changed model or controller is computed afresh. Then ``results/vehicle.csv`` (every stop),
``results/vehicle_ranking.csv``, ``results/vehicle.md`` and the figures ``results/vehicle_<road>.png``.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Callable, Mapping

import pandas as pd

from orchestrator import ACTUATORS
from orchestrator.physics.parameters import PARAMETER_SETS, check_values, parameter_set
from orchestrator.physics import roads
from orchestrator.loop.stop import StopRun
from orchestrator.loop.stop_metrics import StopMetrics, ideal_stop
from orchestrator.physics.stop import DEMAND_G, Stop, full_braking, road_limit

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


def fingerprint(fmu_directory: Path) -> str:
    """A digest of what computes a stop: the vehicle's stop, slip loop, loops, metrics and corner
    reference, the control and kernel sources, the parameters and the corner FMUs (not the study's
    tables and figures, which are redrawn from the kept records on every run)."""
    root = Path(__file__).resolve().parent.parent
    digest = hashlib.sha256()
    computing = [root / "vehicle" / f"{name}.py" for name in ("stop", "abs", "loop", "fast", "metrics", "reference", "roads")]
    sources = sorted([*computing, *root.glob("control/*.py"), *root.glob("fastloop/*.py"),
                      *root.glob("fastloop/c/*"), root / "parameters.py", root / "closed_loop.py"])
    for path in sources:
        digest.update(path.read_bytes())
    for a in ACTUATORS:
        fmu = Path(fmu_directory) / f"{a}Corner.fmu"
        digest.update(fmu.read_bytes() if fmu.is_file() else b"none")
    return digest.hexdigest()[:16]


Runner = Callable[[str, Mapping[str, float], Stop], StopRun]


def fast_runner(actuator: str, params: Mapping[str, float], stop: Stop) -> StopRun:
    """The compiled loop over the corner FMU (``vehicle.fast.run_stop``)."""
    from orchestrator.loop.fast_stop import run_stop
    return run_stop(actuator, params, stop)


def reference_runner(actuator: str, params: Mapping[str, float], stop: Stop) -> StopRun:
    """The Python loop over the corner reference (``vehicle.loop.run_stop`` with ``CornerPlant``)."""
    from orchestrator.loop.stop import run_stop
    from orchestrator.loop.plants import CornerPlant
    return run_stop(actuator, params, stop, lambda a, vp: CornerPlant(a, vp))


def _record(case: Case, metrics: StopMetrics, wall: float, print_key: str) -> dict:
    s = case.stop
    t_ideal, x_ideal = ideal_stop(s.v_start, s.demand, s.rise_time)
    return {"key": print_key, "study": case.study, "actuator": case.actuator, "parameter_set": case.set_name,
            "road": s.road, "abs": s.slip_control, "v_start_m_s": s.v_start, "demand_m_s2": s.demand,
            "road_limit_m_s2": road_limit(s.road), **metrics.as_dict(),
            "ideal_time": t_ideal, "ideal_distance": x_ideal, "wall_s": wall}


def _simulate(runner: Runner, case: Case, frames: Path) -> tuple[StopMetrics, float]:
    """Run ``case`` (in a worker process) and keep its thinned frame; (metrics, wall time [s])."""
    t0 = time.perf_counter()
    run = runner(case.actuator, case.params, case.stop)
    wall = time.perf_counter() - t0
    partial = frames / f".{case.key}.csv.part"
    run.frame.iloc[::FRAME_EVERY].to_csv(partial, index=False)
    partial.replace(frames / f"{case.key}.csv")
    return run.metrics, wall


def run_cases(cases: list[Case], out_dir: Path, runner: Runner = fast_runner, *, code: str = "",
              workers: int = 2, progress: bool = True) -> list[dict]:
    """Run every case not yet in ``out_dir/vehicle/cases.jsonl`` under the fingerprint ``code`` on
    ``workers`` processes, appending each as it finishes (with its thinned frame in ``frames/``);
    returns every record, in the order of ``cases``."""
    store = Path(out_dir) / "vehicle"
    frames = store / "frames"
    frames.mkdir(parents=True, exist_ok=True)
    log = store / "cases.jsonl"
    done: dict[str, dict] = {}
    if log.is_file():
        for line in log.read_text().splitlines():
            try:
                record = json.loads(line)
            except json.JSONDecodeError:        # a line cut by an interrupted write: computed again
                continue
            if record.get("code") == code and (frames / f"{record['key']}.csv").is_file():
                done[record["key"]] = record
    distinct = {c.key: c for c in cases}                # a stop both studies ask for runs once
    todo = [c for key, c in distinct.items() if key not in done]
    if progress:
        print(f"{len(distinct)} distinct stops, {len(todo)} to run ({len(distinct) - len(todo)} kept in {log}) on "
              f"{workers} worker(s)", file=sys.stderr, flush=True)
    start = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        futures = {pool.submit(_simulate, runner, case, frames): case for case in todo}
        for i, future in enumerate(as_completed(futures), 1):
            case = futures[future]
            metrics, wall = future.result()
            record = _record(case, metrics, wall, case.key) | {"code": code}
            with log.open("a") as f:
                f.write(json.dumps(record) + "\n")
            done[case.key] = record
            if progress:
                m = metrics
                what = (f"{m.stopping_distance:6.1f} m {m.stopping_time:5.2f} s {m.energy:8.2f} J locked "
                        f"{m.locked_time:.2f} s" if m.stopped else m.status)
                print(f"[{i}/{len(todo)}] {case.actuator} {case.set_name:8s} {case.stop.road:11s} "
                      f"ABS {'on ' if case.stop.slip_control else 'off'}: {what} ({wall:.1f} s; "
                      f"{time.perf_counter() - start:.0f} s so far)", file=sys.stderr, flush=True)
    return [done[c.key] | {"study": c.study} for c in cases]


def read_frame(out_dir: Path, case: Case) -> pd.DataFrame:
    """The thinned frame kept for ``case``."""
    return pd.read_csv(Path(out_dir) / "vehicle" / "frames" / f"{case.key}.csv")


def stopping_table(records: list[dict]) -> pd.DataFrame:
    """Actuator x road x ABS: distance, time, energy, peak power, peak slip, locked time (empty where a
    stop did not end: its status says so)."""
    rows = [r for r in records if r["study"] == "abs"]
    columns = ["actuator", "parameter_set", "road", "abs", "status", "stopping_distance", "stopping_time", "energy",
               "peak_power", "peak_slip", "locked_time", "ideal_distance"]
    return pd.DataFrame(rows)[columns]


def actuator_energy(actuator: str, params: Mapping[str, float]) -> float:
    """Energy [J] of the actuator-level test: the paper's 10 kN step over 2 s, compiled loop."""
    from orchestrator.loop.fastloop import run
    from orchestrator.physics.scenarios import scenario
    return float(run(actuator, params, scenario("step")).frame["E_usage [J]"].iloc[-1])


def ranking(records: list[dict], cases: list[Case]) -> pd.DataFrame:
    """Per actuator and set: the step energy (actuator level) beside the energy of each ranking stop,
    and the rank of each among the sets of the same actuator and among the actuators of the same set."""
    by_key = {r["key"]: r for r in records}
    rows: dict[tuple[str, str], dict] = {}
    for case in cases:
        if case.study != "ranking":
            continue
        row = rows.setdefault((case.actuator, case.set_name), {
            "actuator": case.actuator, "parameter_set": case.set_name,
            "step_energy": actuator_energy(case.actuator, case.params)})
        label = "standard" if case.stop == STANDARD_STOP else "abs_wet"
        r = by_key[case.key]
        row[f"{label}_energy"] = r["energy"] if r["stopped"] else math.nan
        row[f"{label}_distance"] = r["stopping_distance"] if r["stopped"] else math.nan
    table = pd.DataFrame(list(rows.values()))
    for column in ("step_energy", "standard_energy", "abs_wet_energy"):
        table[f"{column}_rank_in_actuator"] = table.groupby("actuator")[column].rank(method="min")
        table[f"{column}_rank_in_set"] = table.groupby("parameter_set")[column].rank(method="min")
    return table


def ranking_verdict(table: pd.DataFrame) -> list[str]:
    """Sentences: for each stop, whether the order of the sets within each actuator and of the
    actuators within each set is the actuator level's."""
    lines = []
    for stop in ("standard", "abs_wet"):
        for within, other in (("actuator", "parameter_set"), ("set", "actuator")):
            same, differ = [], []
            group_col = "actuator" if within == "actuator" else "parameter_set"
            for name, group in table.groupby(group_col, sort=False):
                step = group.sort_values(["step_energy", other])[other].tolist()       # ties by name
                vehicle = group.sort_values([f"{stop}_energy", other])[other].tolist()
                (same if step == vehicle else differ).append(f"{name} ({' < '.join(vehicle)}"
                                                             f"{'' if step == vehicle else '; step: ' + ' < '.join(step)})")
            lines.append(f"{stop} stop, order of the {'sets within each actuator' if within == 'actuator' else 'actuators within each set'}: "
                         f"kept for {', '.join(same) or 'none'}; changed for {', '.join(differ) or 'none'}")
    return lines


def _markdown(frame: pd.DataFrame) -> str:
    lines = ["| " + " | ".join(frame.columns) + " |", "|" + "---|" * len(frame.columns)]
    for row in frame.itertuples(index=False):
        cells = ["" if isinstance(v, float) and math.isnan(v) else f"{v:.4g}" if isinstance(v, float) else str(v)
                 for v in row]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def write_vehicle_results(out_dir: Path | str = "results", *, runner: Runner = fast_runner,
                          actuators=ACTUATORS, workers: int = 2, progress: bool = True) -> dict:
    """Everything `make vehicle` does; returns the paths written."""
    from orchestrator.fmi.plant import FMU_DIRECTORY
    from orchestrator.studies.outputs import check_output_directory
    from orchestrator.studies.vehicle.figures import stop_figure

    out_dir = Path(out_dir)
    check_output_directory(out_dir)
    code = fingerprint(FMU_DIRECTORY) + ("" if runner is fast_runner else f"-{runner.__name__}")
    table_cases = abs_cases(actuators)
    rank_cases = ranking_cases(out_dir, actuators)
    records = run_cases(table_cases + rank_cases, out_dir, runner, code=code, workers=workers, progress=progress)
    everything = pd.DataFrame(records).drop(columns=["code"], errors="ignore")
    everything.to_csv(out_dir / "vehicle.csv", index=False)
    table = stopping_table(records)
    rank = ranking(records, rank_cases)
    rank.to_csv(out_dir / "vehicle_ranking.csv", index=False)
    figures = [stop_figure({c.actuator: read_frame(out_dir, c) for c in table_cases
                            if c.stop.road == r and not c.stop.slip_control},
                           {c.actuator: read_frame(out_dir, c) for c in table_cases
                            if c.stop.road == r and c.stop.slip_control}, r, out_dir / f"vehicle_{r}.png")
               for r in roads.ROADS]
    verdict = ranking_verdict(rank)
    text = ["# Stopping the one-wheel vehicle", "", "Generated by `make vehicle`; every number below was computed "
            "by this run.", "", f"## Full braking from 100 km/h, {TABLE_SET} sets", "", _markdown(table), "",
            "## Energy ranking: actuator level (10 kN step) against vehicle level", "", _markdown(rank), "",
            *[f"- {line}" for line in verdict], "", "## Figures", "", *[f"![{p.stem}]({p.name})" for p in figures]]
    (out_dir / "vehicle.md").write_text("\n".join(text) + "\n")
    return {"csv": out_dir / "vehicle.csv", "ranking": out_dir / "vehicle_ranking.csv",
            "report": out_dir / "vehicle.md", "figures": figures, "verdict": verdict}

