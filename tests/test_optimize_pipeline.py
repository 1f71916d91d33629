"""`make optimize QUICK=1` end to end: tables, figures, report; same seed same tables; resume."""

from __future__ import annotations

import json
import shutil

import pandas as pd
import pytest

from orchestrator.optimize import run_optimizations

ACTUATORS = ("EHB", "EMB")
"""Two actuators keep the test short; the third runs the same code."""


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("first")
    summary = run_optimizations(out, quick=True, workers=2, actuators=ACTUATORS, progress=False)
    return out, summary


def test_quick_run_writes_every_table_figure_and_the_report(first_run):
    out, summary = first_run
    for name in ("table1.csv", "table2.csv", "table3.csv", "report.md", "pareto_EHB.csv", "pareto_EMB.png",
                 "figure8_EHB_step.png", "figure12_EMB_ramp.png"):
        assert (out / name).is_file(), name
    step = pd.read_csv(out / "table2.csv")
    assert set(step["parameter_set"]) == {"initial", "paper_tf", "paper_nl", "ours_tf", "ours_nl"}
    assert list(step.columns[:7]) == ["actuator", "parameter_set", "E_usage_J", "max_power_W", "settling_time_s",
                                      "overshoot_pct", "paper_E_usage_J"]
    assert (step["status"] == "ok").all()
    t1 = pd.read_csv(out / "table1.csv")
    assert ((t1["ours_nl"] >= t1["lower"] * (1 - 1e-12)) & (t1["ours_nl"] <= t1["upper"] * (1 + 1e-12))).all()
    # The searches start from the initial set (TF) and from the TF result (nonlinear): never worse.
    for search in summary["searches"]:
        assert search["cost"] <= (3.0 if search["problem"].endswith("/tf") else 4.0) + 1e-9
    logs = list((out / "optimization_quick").glob("*.jsonl"))
    assert len(logs) == 5 * len(ACTUATORS), "tf, nonlinear and three Pareto-sweep searches per actuator"
    record = json.loads(logs[0].read_text().splitlines()[0])
    assert {"params", "terms", "metrics", "status", "wall_s"} <= set(record)


def test_same_seed_gives_identical_tables(first_run, tmp_path):
    out, _ = first_run
    run_optimizations(tmp_path, quick=True, workers=1, actuators=ACTUATORS, progress=False)
    for name in ("table1.csv", "table2.csv", "table3.csv"):
        pd.testing.assert_frame_equal(pd.read_csv(out / name), pd.read_csv(tmp_path / name))


def test_a_resumed_run_reruns_nothing_and_ends_the_same(first_run, tmp_path):
    out, summary = first_run
    shutil.copytree(out / "optimization_quick", tmp_path / "optimization_quick")
    log = tmp_path / "optimization_quick" / "EMB_nonlinear.jsonl"
    lines = log.read_text().splitlines()
    log.write_text("\n".join(lines[: len(lines) // 2]) + "\n" + lines[len(lines) // 2][:25])  # cut mid-record
    resumed = run_optimizations(tmp_path, quick=True, workers=2, actuators=ACTUATORS, progress=False)
    for name in ("table1.csv", "table2.csv", "table3.csv"):
        pd.testing.assert_frame_equal(pd.read_csv(out / name), pd.read_csv(tmp_path / name))
    new = {s["problem"]: s["new"] for s in resumed["searches"]}
    assert new.pop("EMB/nonlinear") == len(lines) - len(lines) // 2
    assert set(new.values()) == {0}, new
    keys = [json.loads(line)["key"] for line in log.read_text().splitlines()]
    assert len(keys) == len(set(keys))
