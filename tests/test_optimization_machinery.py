"""The search machinery on cheap objectives: determinism across back ends, resume, failures."""

from __future__ import annotations

import json
import os

import pytest

from orchestrator.studies.optimization.log import EvaluationLog
from orchestrator.studies.optimization.search import Problem, SearchSettings, optimize
from orchestrator.studies.optimization.space import ParameterSpace

import optimization_objectives as objectives
from runs import kill_when_logged, on_every_back_end

SPACE = ParameterSpace(("x", "y"), (0.0, 1e-4), (1.0, 1e-1))
SETTINGS = SearchSettings(seed=7, maxiter=12, popsize=6, polish_evaluations=20)


def bowl(objective=objectives.shifted_bowl) -> Problem:
    return Problem("bowl", SPACE, objective)


def test_space_maps_decades_logarithmically():
    assert SPACE.log_scaled == (False, True)
    values = SPACE.to_physical([0.5, 0.5])
    assert values["x"] == pytest.approx(0.5) and values["y"] == pytest.approx(1e-4 * 1000**0.5)
    assert SPACE.to_unit(values) == pytest.approx([0.5, 0.5])
    with pytest.raises(ValueError, match="lower bound"):
        ParameterSpace(("a",), (2.0,), (1.0,))


def test_search_finds_the_minimum_and_logs_every_evaluation(tmp_path):
    result = optimize(bowl(), tmp_path / "log.jsonl", SETTINGS, progress=False)
    assert result.params["x"] == pytest.approx(0.3, abs=2e-3)
    assert result.params["y"] == pytest.approx(2e-3, rel=2e-2)
    header, *lines = (tmp_path / "log.jsonl").read_text().splitlines()
    assert json.loads(header)["header"]["settings"]["seed"] == SETTINGS.seed
    assert len(lines) == result.new_evaluations == result.evaluations
    record = json.loads(lines[0])
    assert {"params", "terms", "metrics", "status", "wall_s", "cost", "checksum"} <= set(record)


def test_same_seed_same_result_with_one_two_workers_and_dask(tmp_path):
    serial, two, dask = on_every_back_end(
        lambda name, **backend: optimize(bowl(), tmp_path / f"{name}.jsonl", SETTINGS, progress=False, **backend))
    assert serial.params == two.params == dask.params
    assert serial.cost == two.cost == dask.cost
    assert serial.evaluations == two.evaluations == dask.evaluations


def test_resume_after_a_kill_gives_the_same_result_without_rerunning(tmp_path):
    reference = optimize(bowl(), tmp_path / "full.jsonl", SETTINGS, progress=False)
    log = tmp_path / "killed.jsonl"
    kill_when_logged("from test_optimization_machinery import bowl, SETTINGS\n"
                     "from orchestrator.studies.optimization.search import optimize\n"
                     f"optimize(bowl(), {str(log)!r}, SETTINGS, progress=False)\n", log, 41)
    done_before = len(EvaluationLog(log))
    assert 40 <= done_before < reference.evaluations, "the run must be interrupted part way"
    resumed = optimize(bowl(), log, SETTINGS, progress=False)
    assert resumed.params == reference.params and resumed.cost == reference.cost
    assert resumed.new_evaluations == reference.evaluations - done_before
    keys = [json.loads(line)["key"] for line in log.read_text().splitlines()[1:]]
    assert len(keys) == len(set(keys)), "an evaluation already logged was run again"


def test_torn_last_line_is_skipped(tmp_path):
    log = tmp_path / "log.jsonl"
    optimize(bowl(), log, SearchSettings(seed=1, maxiter=1, popsize=3, polish_evaluations=0), progress=False)
    n = len(log.read_text().splitlines())       # the header and n - 1 records
    with log.open("a") as f:
        f.write('{"problem": "bowl", "key": "abc", "u": [0.1')
    reread = EvaluationLog(log)
    assert len(reread) == n - 1 and reread.torn_lines == 1
    assert len(log.read_text().splitlines()) == n, "the torn line is dropped from the file"


def test_failed_evaluations_are_logged_with_reasons_and_the_run_goes_on(tmp_path):
    result = optimize(bowl(objectives.bowl_that_fails_sometimes), tmp_path / "log.jsonl", SETTINGS,
                      workers=2, progress=False)
    failed = [r for r in EvaluationLog(tmp_path / "log.jsonl") if not r.ok]
    assert result.failed == len(failed) > 0
    reasons = {r.reason.split(":")[0] for r in failed}
    assert reasons == {"FloatingPointError", "ValueError"}
    assert all(r.cost == 1e9 for r in failed)
    assert result.params["x"] == pytest.approx(0.3, abs=5e-3)


def test_a_worker_that_dies_is_replaced_retried_alone_then_logged(tmp_path):
    """A point that kills a fresh worker of its own on every attempt has failed (its design crashes)."""
    from orchestrator.studies.optimization.parallel import MACHINERY_ATTEMPTS

    settings = SearchSettings(seed=3, maxiter=2, popsize=6, polish_evaluations=0)
    result = optimize(bowl(objectives.bowl_that_kills_its_worker), tmp_path / "log.jsonl", settings,
                      workers=2, progress=False)
    records = list(EvaluationLog(tmp_path / "log.jsonl"))
    died = [r for r in records if "died" in r.reason]
    assert died and all(r.params["x"] < 0.05 and r.attempts == MACHINERY_ATTEMPTS for r in died)
    assert all(r.ok for r in records if r.params["x"] >= 0.05)
    assert result.evaluations == len(records)


def test_every_back_end_evaluates_on_one_native_thread(monkeypatch):
    """OpenBLAS starts a thread per core; an evaluation must use one, or two workers fight over the
    cores. The in-process cap ends with the run."""
    from distributed import LocalCluster
    from threadpoolctl import threadpool_info

    from orchestrator.studies.optimization.parallel import (
        NATIVE_THREAD_VARIABLES, DaskBackend, ProcessBackend, SerialBackend)

    def native_threads(backend) -> set[int]:
        jobs = [(k, {"x": 0.1 * k, "y": 1e-3}) for k in range(4)]
        try:
            return {r.metrics["native_threads"] for _, r in backend.run(objectives.bowl_reporting_native_threads, jobs)}
        finally:
            backend.close()

    before = max(pool["num_threads"] for pool in threadpool_info())
    assert native_threads(SerialBackend()) == {1}
    assert max(pool["num_threads"] for pool in threadpool_info()) == before
    assert native_threads(ProcessBackend(2)) == {1}
    if os.cpu_count() > 1:  # the control: uncapped, OpenBLAS starts a thread per core
        for variable in NATIVE_THREAD_VARIABLES:  # an earlier LocalCluster may have set them
            monkeypatch.delenv(variable, raising=False)
        assert native_threads(ProcessBackend(1, threads_per_worker=None)) == {os.cpu_count()}
    # Last: Dask's LocalCluster leaves OPENBLAS_NUM_THREADS=1 in this process's environment.
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        assert native_threads(DaskBackend(cluster.scheduler_address)) == {1}


def test_warnings_of_an_evaluation_go_into_its_record_not_onto_the_console(tmp_path, capfd):
    settings = SearchSettings(seed=3, maxiter=1, popsize=3, polish_evaluations=0)
    optimize(bowl(objectives.bowl_that_warns), tmp_path / "log.jsonl", settings, workers=2, progress=False)
    records = list(EvaluationLog(tmp_path / "log.jsonl"))
    assert records and all(r.ok for r in records)
    expected = "RuntimeWarning: divide by zero encountered in log (at optimization_objectives.py:"
    assert all(len(r.warnings) == 1 and r.warnings[0].startswith(expected) for r in records), records[0].warnings
    assert "divide by zero" not in capfd.readouterr().err
