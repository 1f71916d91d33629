"""`make bench` on a small budget: every record it writes has the fields results/bench.json promises,
the readable table is built from them, and the goals are judged on ratios taken within the run.

The timings themselves belong to `make bench`: on this shared machine a time, or a ratio of two, from
a two-evaluation run says nothing, so this test holds what a run of make test can: that each goal's
figure is the ratio of the same run's own records (never one taken apart), its verdict follows from
it, and the one figure that does not depend on the machine, the kernel's right-hand-side
evaluations per sample, stays where it was measured."""

from __future__ import annotations

import json
import statistics

import numpy as np
import pytest

from orchestrator import bench
from orchestrator.bench.throughput import BESIDE_DASK

EHB_RHS_PER_SAMPLE = 4.6
"""The EHB's right-hand-side evaluations per 50 us sample on the initial set's 2 s step: measured 4.486
(179,450 evaluations, the same in every run: a count, not a time; 5.486 before the first stage took f
from the sample's own evaluation); a change that costs more Newton iterations shows here."""
EVALUATION_FIELDS = {"actuator", "path", "median_s", "min_s", "max_s", "runs", "speedup_vs_reference"}
THROUGHPUT_FIELDS = {"workers", "backend", "evals_per_s", "threads_per_worker", "rounds", "round_rates"}


def test_bench_records_have_the_promised_fields_and_make_a_table():
    results = bench.evaluations(["EHB"], fast_runs=2, reference_runs=1)
    results["master_loop_profile"] = bench.master_loop_profile(["EHB"])
    results.update(bench.throughput("EHB", evaluations_per_batch=4, rounds=2))
    results["throughput_scaling"] = bench.throughput_scaling(results)
    results["goals"] = bench.goals(results)
    results["machine"] = bench.machine()

    assert {r["path"] for r in results["evaluation"]} == {"fast", "fmu_python", "all_fmu", "reference"}
    for record in results["evaluation"]:
        assert EVALUATION_FIELDS <= record.keys()
        assert 0 < record["min_s"] <= record["median_s"] <= record["max_s"]
    # Every path's speed-up is the reference's median time over its own (the default path, the fast
    # one, is faster than the reference).
    by_path = {r["path"]: r for r in results["evaluation"]}
    for record in results["evaluation"]:
        expected = by_path["reference"]["median_s"] / record["median_s"]
        assert record["speedup_vs_reference"] == pytest.approx(expected, rel=1e-12), record["path"]
    assert by_path["fast"]["speedup_vs_reference"] > 1.0

    assert {(r["workers"], r["backend"]) for r in results["throughput"]} == {(1, "processes"), (2, "processes"),
                                                                               (2, "dask")}
    for record in results["throughput"] + results["throughput_comparisons"]:
        assert THROUGHPUT_FIELDS <= record.keys() and record["evals_per_s"] > 0
        assert len(record["round_rates"]) == record["rounds"]
    assert all(r["threads_per_worker"] == 1 for r in results["throughput"])
    assert {r["threads_per_worker"] for r in results["throughput_comparisons"]} == {1, None}
    # Each 2-over-1 ratio is the median of ratios taken within a round (the back ends took turns on
    # the same batch), not a ratio of rates measured apart.
    rates = {(r["workers"], r["backend"], r["threads_per_worker"]): np.array(r["round_rates"])
             for r in results["throughput"] + results["throughput_comparisons"]}
    scaling = results["throughput_scaling"]
    assert scaling["processes_2_over_1"] == pytest.approx(
        statistics.median(rates[2, "processes", 1] / rates[1, "processes", 1]), rel=1e-12)
    assert scaling["dask_2_over_1_process"] == pytest.approx(
        statistics.median(rates[2, "dask", 1] / rates[1, BESIDE_DASK, 1]), rel=1e-12)

    # The goals: each figure from this run's own records, and the verdict that follows from it.
    profile = {q["actuator"]: q for q in results["profile"]}
    assert profile["EHB"]["rhs_evaluations_per_sample"] == profile["EHB"]["rhs_evaluations"] / 40_000
    assert profile["EHB"]["rhs_evaluations_per_sample"] <= EHB_RHS_PER_SAMPLE
    source = {"fast path over the reference loop": by_path["fast"]["speedup_vs_reference"],
              "right-hand-side evaluations per sample": profile["EHB"]["rhs_evaluations_per_sample"],
              "two-worker Dask cluster over one process": scaling["dask_2_over_1_process"]}
    assert {g["goal"] for g in results["goals"]} == set(source)
    for goal in results["goals"]:
        assert goal["measured"] == source[goal["goal"]], goal
        assert goal["met"] == (goal["measured"] >= goal["bound"] if goal["sense"] == "at least"
                               else goal["measured"] <= goal["bound"]), goal
    assert results["machine"]["cores"] >= 1 and results["machine"]["native_thread_pools"]

    json.dumps(results)  # what --json writes
    text = bench.table(results)
    assert "EHB" in text and "2 workers over 1 process" in text and "right-hand-side evaluations per sample" in text
