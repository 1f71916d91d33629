"""Resume trusts only what a log proves: its header, each record's checksum and values; machinery
failures are retried and never a score; one run per folder; the fast loop and Dask's threads."""

from __future__ import annotations

import json
import subprocess
import sys
import time

import pytest

from orchestrator.studies.optimization.log import (
    EvaluationLog, FolderInUse, LogMismatch, LogRecordWarning, folder_lock)
from orchestrator.errors import MachineryFailure
from orchestrator.studies.optimization.search import Problem, SearchSettings, optimize
from orchestrator.studies.optimization.space import ParameterSpace

import optimization_objectives as objectives

SPACE = ParameterSpace(("x", "y"), (0.0, 1e-4), (1.0, 1e-1))
SETTINGS = SearchSettings(seed=7, maxiter=4, popsize=5, polish_evaluations=6)


def bowl(objective=objectives.shifted_bowl, space=SPACE) -> Problem:
    return Problem("bowl", space, objective)


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    """An uninterrupted run: the result and its log's records by key."""
    log = tmp_path_factory.mktemp("fresh") / "log.jsonl"
    result = optimize(bowl(), log, SETTINGS, progress=False)
    return result, {r.key: r for r in EvaluationLog(log)}


@pytest.mark.parametrize("change", ["seed", "bounds", "start"])
def test_resume_refuses_a_log_of_another_run_saying_how_to_start_afresh(tmp_path, change):
    log = tmp_path / "log.jsonl"
    optimize(bowl(), log, SETTINGS, progress=False)
    before = log.read_text()
    problem, settings, start = bowl(), SETTINGS, None
    if change == "seed":
        settings = SearchSettings(seed=8, maxiter=4, popsize=5, polish_evaluations=6)
    elif change == "bounds":            # narrowed bounds: the same unit-cube points are other values
        problem = bowl(space=ParameterSpace(("x", "y"), (0.0, 1e-4), (0.5, 1e-1)))
    else:
        start = {"x": 0.5, "y": 1e-3}
    with pytest.raises(LogMismatch, match="start afresh, move or delete") as error:
        optimize(problem, log, settings, start=start, progress=False)
    assert {"seed": "settings", "bounds": "space", "start": "start"}[change] in str(error.value)
    assert log.read_text() == before, "a refused log is left as it was"


def test_a_log_without_header_is_refused(tmp_path):
    log = tmp_path / "log.jsonl"
    optimize(bowl(), log, SETTINGS, progress=False)
    log.write_text("\n".join(log.read_text().splitlines()[1:]) + "\n")
    with pytest.raises(LogMismatch, match="has no header"):
        optimize(bowl(), log, SETTINGS, progress=False)


def test_edited_and_foreign_records_are_named_and_evaluated_again(tmp_path, fresh):
    reference, records = fresh
    log = tmp_path / "log.jsonl"
    optimize(bowl(), log, SETTINGS, progress=False)
    header, *lines = log.read_text().splitlines()
    edited = json.loads(lines[3])
    edited["cost"] = -1.0                               # an edited cost must not change the tables
    moved = json.loads(lines[5])
    moved["params"]["x"] += 1e-3                        # values that are not those of its point
    foreign = json.loads(lines[7])
    foreign["problem"] = "other"                        # another search's record, re-checksummed
    from orchestrator.studies.optimization.log import checksum
    foreign["checksum"] = checksum(foreign)
    moved["checksum"] = checksum(moved)
    lines[3], lines[5] = json.dumps(edited), json.dumps(moved)
    log.write_text("\n".join([header, *lines, json.dumps(foreign)]) + "\n")
    with pytest.warns(LogRecordWarning) as caught:
        resumed = optimize(bowl(), log, SETTINGS, progress=False)
    message = str(caught[0].message)
    assert "line 5 (checksum" in message and "line 7 (parameter values" in message
    assert f"line {len(lines) + 2} (problem 'other'" in message
    assert resumed.new_evaluations == 2, "the two damaged records of this search are evaluated again"
    assert resumed.params == reference.params and resumed.cost == reference.cost
    assert {r.key: r.cost for r in EvaluationLog(log)} == {k: r.cost for k, r in records.items()}


def test_a_machinery_failure_is_retried_and_never_a_score(tmp_path, fresh):
    reference, records = fresh
    log = tmp_path / "log.jsonl"
    result = optimize(bowl(objectives.bowl_whose_machinery_fails_once_per_process), log, SETTINGS, workers=2,
                      progress=False)
    assert result.params == reference.params and result.failed == 0
    assert {r.key: r.cost for r in EvaluationLog(log)} == {k: r.cost for k, r in records.items()}
    assert any(r.attempts == 2 for r in EvaluationLog(log))


def test_machinery_that_keeps_failing_stops_the_run_and_resume_evaluates_again(tmp_path, fresh):
    reference, _ = fresh
    log = tmp_path / "log.jsonl"
    with pytest.raises(MachineryFailure, match="nothing was stored as their score"):
        optimize(bowl(objectives.bowl_whose_machinery_always_fails), log, SETTINGS, progress=False)
    stored = [json.loads(line) for line in log.read_text().splitlines()[1:]]
    assert stored and {r["status"] for r in stored} == {"error"} and all(r["attempts"] == 3 for r in stored)
    assert len(EvaluationLog(log)) == 0, "a machinery failure answers no point"
    resumed = optimize(bowl(), log, SETTINGS, progress=False)
    assert resumed.params == reference.params and resumed.new_evaluations == reference.evaluations


def test_a_second_run_in_a_folder_fails_at_once_naming_the_holder(tmp_path):
    holder = subprocess.Popen([sys.executable, "-c", (
        "import sys, time; from orchestrator.studies.optimization.log import folder_lock\n"
        f"with folder_lock({str(tmp_path)!r}, '.log.jsonl.lock'):\n"
        "    print('locked', flush=True); time.sleep(60)\n")], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        started = time.perf_counter()
        with pytest.raises(FolderInUse, match=f"in use by another run \\(process id {holder.pid}\\)"):
            optimize(bowl(), tmp_path / "log.jsonl", SETTINGS, progress=False)
        assert time.perf_counter() - started < 5, "the second run must fail at once"
    finally:
        holder.kill()
        holder.wait()
    optimize(bowl(), tmp_path / "log.jsonl", SETTINGS, progress=False)     # released when its holder died
