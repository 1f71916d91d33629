"""`make bench` on a small budget: every record it writes has the fields results/bench.json promises,
and the readable table is built from them (the timings themselves belong to `make bench`)."""

from __future__ import annotations

import json

import pytest

from orchestrator import bench

EVALUATION_FIELDS = {"actuator", "path", "median_s", "min_s", "max_s", "runs", "speedup_vs_reference"}
THROUGHPUT_FIELDS = {"workers", "backend", "evals_per_s", "threads_per_worker", "rounds", "round_rates"}


def test_bench_records_have_the_promised_fields_and_make_a_table():
    results = bench.evaluations(["EHB"], fast_runs=2, reference_runs=1)
    results["master_loop_profile"] = bench.master_loop_profile(["EHB"])
    results.update(bench.throughput("EHB", evaluations_per_batch=4, rounds=2))
    results["throughput_scaling"] = bench.throughput_scaling(results)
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
    assert results["throughput_scaling"]["processes_2_over_1"] > 0
    assert results["machine"]["cores"] >= 1 and results["machine"]["native_thread_pools"]

    json.dumps(results)  # what --json writes
    text = bench.table(results)
    assert "EHB" in text and "2 workers over 1 process" in text
