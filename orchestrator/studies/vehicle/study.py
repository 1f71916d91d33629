"""`make vehicle`: every actuator stopping the one-wheel vehicle, with and without ABS, on every road.

The stops are those of ``cases`` (the stopping table's and the ranking's). Beside each ranking
set, the actuator-level energy of the paper's test (10 kN step, 2 s, ``fastloop.run``), so the two
rankings can be compared (``ranking``).

Each case's record and its frame (thinned to ``FRAME_EVERY`` samples) are kept under
``results/vehicle/`` as they finish (``cases.jsonl``, the optimization's crash-safe ``RecordLog``,
and ``frames/``), under a header naming the runner and the fingerprint of the code and FMUs that
computed them: an interrupted run resumes where it stopped, and a log written by other code or
FMUs is refused (``LogMismatch``, saying how to start afresh). A kept record whose parameter values
are not its case's (our sets changed in ``results/table1.csv``) is computed again. Then
``results/vehicle.csv`` (every stop), ``results/vehicle_ranking.csv``, ``results/vehicle.md`` and
the figures ``results/vehicle_<road>.png``.
"""

from __future__ import annotations

import math
import sys
import time
from concurrent.futures import as_completed
from pathlib import Path
from typing import Mapping

import pandas as pd

from orchestrator import ACTUATORS
from orchestrator.fmi.plant import FMU_DIRECTORY
from orchestrator.loop import fastloop
from orchestrator.physics import roads
from orchestrator.physics.scenarios import scenario
from orchestrator.studies.optimization.log import RecordLog, folder_lock, restore_non_finite
from orchestrator.studies.optimization.parallel import worker_pool
from orchestrator.studies.outputs import check_output_directory
from orchestrator.studies.vehicle.cases import (
    FRAME_EVERY, STANDARD_STOP, TABLE_SET, Case, Runner, abs_cases, case_record, fast_runner, fingerprint,
    frame_path, ranking_cases, simulate)
from orchestrator.studies.vehicle.figures import stop_figure

LOG_NAME = "cases.jsonl"
"""The study's log, in ``<results>/vehicle/``."""


class StopLog(RecordLog):
    """The stops kept: each ``case_record`` with the case's parameter values ('params'), keyed by
    ``Case.key``; a stop that did not end has NaN metrics, written as strings and read back as floats."""

    def _load(self, fields: dict) -> dict:
        return super()._load(restore_non_finite(fields))


def log_header(runner: Runner, code: str) -> dict:
    """What a log of stops says it holds: the runner, the fingerprint ``code`` and the frames' thinning."""
    return {"log": "vehicle stops", "runner": runner.__name__, "fingerprint": code, "frame_every": FRAME_EVERY}


def run_cases(cases: list[Case], out_dir: Path, runner: Runner = fast_runner, *, code: str,
              workers: int = 2, progress: bool = True) -> list[dict]:
    """Run every case not yet in ``out_dir/vehicle/cases.jsonl`` on ``workers`` worker processes
    (the optimization's ``worker_pool``), appending each as it finishes (with its thinned frame in
    ``frames/``); returns every record, in the order of ``cases``. ``code`` is the fingerprint of
    what computes a stop: a log written under another, or by another runner, is refused
    (LogMismatch). The folder is locked while the run lasts (FolderInUse for a second run)."""
    store = Path(out_dir) / "vehicle"
    frames = store / "frames"
    frames.mkdir(parents=True, exist_ok=True)
    with folder_lock(store):
        log = StopLog(store / LOG_NAME, header=log_header(runner, code))
        distinct = {c.key: c for c in cases}                # a stop both studies ask for runs once
        done = {key: _kept(record) for key, c in distinct.items()
                if (record := log.get(key)) is not None and record["params"] == dict(c.params)
                and frame_path(frames, c).is_file()}
        todo = [c for key, c in distinct.items() if key not in done]
        if progress:
            print(f"{len(distinct)} distinct stops, {len(todo)} to run ({len(distinct) - len(todo)} kept in {log.path}) "
                  f"on {workers} worker(s)", file=sys.stderr, flush=True)
        if todo:
            done |= _compute(todo, runner, frames, log, workers, progress)
    return [done[c.key] | {"study": c.study} for c in cases]


def _compute(todo: list[Case], runner: Runner, frames: Path, log: StopLog, workers: int,
             progress: bool) -> dict[str, dict]:
    """Run ``todo`` on ``workers`` worker processes, logging each stop as it finishes; its records by key."""
    done = {}
    start = time.perf_counter()
    with worker_pool(workers) as pool:
        futures = {pool.submit(simulate, runner, case, frames): case for case in todo}
        for i, future in enumerate(as_completed(futures), 1):
            case = futures[future]
            metrics, wall = future.result()
            record = case_record(case, metrics, wall)
            log.append(record | {"params": dict(case.params)})
            done[case.key] = record
            if progress:
                m = metrics
                what = (f"{m.stopping_distance:6.1f} m {m.stopping_time:5.2f} s {m.energy:8.2f} J locked "
                        f"{m.locked_time:.2f} s" if m.stopped else m.status)
                print(f"[{i}/{len(todo)}] {case.actuator} {case.set_name:8s} {case.stop.road:11s} "
                      f"ABS {'on ' if case.stop.slip_control else 'off'}: {what} ({wall:.1f} s; "
                      f"{time.perf_counter() - start:.0f} s so far)", file=sys.stderr, flush=True)
    return done


def _kept(record: Mapping) -> dict:
    """A logged record as ``case_record`` made it (without the parameter values kept to check it)."""
    return {k: v for k, v in record.items() if k != "params"}


def read_frame(out_dir: Path, case: Case) -> pd.DataFrame:
    """The thinned frame kept for ``case``."""
    return pd.read_csv(frame_path(Path(out_dir) / "vehicle" / "frames", case))


def stopping_table(records: list[dict]) -> pd.DataFrame:
    """Actuator x road x ABS: distance, time, energy, peak power, peak slip, locked time (empty where a
    stop did not end: its status says so)."""
    rows = [r for r in records if r["study"] == "abs"]
    columns = ["actuator", "parameter_set", "road", "abs", "status", "stopping_distance", "stopping_time", "energy",
               "peak_power", "peak_slip", "locked_time", "ideal_distance"]
    return pd.DataFrame(rows)[columns]


def actuator_energy(actuator: str, params: Mapping[str, float]) -> float:
    """Energy [J] of the actuator-level test: the paper's 10 kN step over 2 s, compiled loop."""
    return float(fastloop.run(actuator, params, scenario("step")).frame["E_usage [J]"].iloc[-1])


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
    out_dir = Path(out_dir)
    check_output_directory(out_dir)
    code = fingerprint(FMU_DIRECTORY)
    table_cases = abs_cases(actuators)
    rank_cases = ranking_cases(out_dir, actuators)
    records = run_cases(table_cases + rank_cases, out_dir, runner, code=code, workers=workers, progress=progress)
    everything = pd.DataFrame(records)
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

