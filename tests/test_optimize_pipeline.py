"""`make optimize QUICK=1` end to end: tables, figures, report; the optimization's claims on the quick
budget against their regression pins (tests/pins/optimization_quick.json, rewritten only by
tests/pins/update.py); same seed same tables; resume."""

from __future__ import annotations

import json
import shutil

import pandas as pd
import pytest

from orchestrator.studies.objectives import objective
from orchestrator.studies.optimize import optimize
from orchestrator.physics.parameters import parameter_set

from pins.update import OPTIMIZATION_PINS

ACTUATORS = ("EHB", "EMB", "EWB")
PIN_TOLERANCE = 1e-9
"""Relative, for every pinned cost, energy ratio and Table 2 figure. Measured scatter: none; two quick
runs (workers=2) gave the same 96 figures bit for bit, and matched the previous pins to 1.3e-15
(JSON's round trip). As for tests/test_pins.py's closed-loop pins, the bound is set well above any
rounding and far below what a 0.1 % change of the cascade design moves (1e-5 and more, measured there)."""


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("first")
    summary = optimize(out, quick=True, workers=2, actuators=ACTUATORS, progress=False)
    return out, summary


def test_quick_run_writes_every_table_figure_and_the_report(first_run):
    out, summary = first_run
    for name in ("table1.csv", "table2.csv", "table3.csv", "report.md", "pareto_EHB.csv", "pareto_EMB.png",
                 "pareto_hv_EWB.csv", "hypervolume.png", "figure8_EHB_step.png", "figure12_EMB_ramp.png"):
        assert (out / name).is_file(), name
    step = pd.read_csv(out / "table2.csv")
    assert set(step["parameter_set"]) == {"initial", "paper_tf", "paper_nl", "ours_tf", "ours_nl"}
    assert list(step.columns[:7]) == ["actuator", "parameter_set", "E_usage_J", "max_power_W", "settling_time_s",
                                      "overshoot_pct", "paper_E_usage_J"]
    assert (step["status"] == "ok").all()
    t1 = pd.read_csv(out / "table1.csv")
    assert ((t1["ours_nl"] >= t1["lower"] * (1 - 1e-12)) & (t1["ours_nl"] <= t1["upper"] * (1 + 1e-12))).all()
    logs = list((out / "optimization_quick").glob("*.jsonl"))
    assert len(logs) == 3 * len(ACTUATORS), "tf, nonlinear and four-objective searches per actuator"
    record = json.loads(logs[0].read_text().splitlines()[1])
    assert {"params", "terms", "metrics", "status", "wall_s"} <= set(record)


def test_quick_optimization_holds_its_pins(first_run):
    """Regression pins: every search's best cost, the step-energy ratios and Table 2's rows."""
    _, summary = first_run
    pins = json.loads(OPTIMIZATION_PINS.read_text())
    costs = {s["problem"]: s["cost"] for s in summary["searches"]}
    assert costs == pytest.approx(pins["searches"], rel=PIN_TOLERANCE)
    for row in summary["ratios"]:
        expected = pins["ratios"][row["actuator"]]
        assert {k: row[k] for k in expected} == pytest.approx(expected, rel=PIN_TOLERANCE), row["actuator"]
    rows = {(r["actuator"], r["parameter_set"]): r for r in summary["table2"]}
    assert sorted(rows) == sorted((r["actuator"], r["parameter_set"]) for r in pins["table2"])
    for expected in pins["table2"]:
        row = rows[expected["actuator"], expected["parameter_set"]]
        for name, value in expected.items():
            if name not in ("actuator", "parameter_set"):
                assert row[name] == pytest.approx(value, rel=PIN_TOLERANCE, abs=1e-12), (expected["actuator"],
                                                                                          expected["parameter_set"], name)


def test_quick_searches_lower_the_cost_of_the_initial_set(first_run):
    """The nonlinear search of every actuator ends below the initial set's Eq 26 cost (computed here,
    not taken from the search), and its set uses less step energy than the initial set. The quick TF
    search lowers Eq 24 for the EMB and EWB; for the EHB its 3 x 3 population finds nothing better than
    the initial set (its cost, 3.0, is pinned with the others)."""
    out, summary = first_run
    costs = {s["problem"]: s["cost"] for s in summary["searches"]}
    step = pd.read_csv(out / "table2.csv").set_index(["actuator", "parameter_set"])
    for actuator in ACTUATORS:
        initial = objective("nonlinear", actuator)(parameter_set(actuator, "initial"))["cost"]
        assert costs[f"{actuator}/nonlinear"] < 0.75 * initial, actuator
        assert step.loc[(actuator, "ours_nl"), "E_usage_J"] < 0.6 * step.loc[(actuator, "initial"), "E_usage_J"]
    assert costs["EMB/tf"] < 0.75 * 3.0 and costs["EWB/tf"] < 0.75 * 3.0


def test_same_seed_gives_identical_tables(first_run, tmp_path):
    """The EMB again, on one worker instead of two: the same rows of every table and the same front (one
    actuator, since each actuator's searches are independent; all three again took 27 s of make test)."""
    out, _ = first_run
    optimize(tmp_path, quick=True, workers=1, actuators=("EMB",), progress=False)
    for name in ("table1.csv", "table2.csv", "table3.csv"):
        first, again = pd.read_csv(out / name), pd.read_csv(tmp_path / name)
        assert set(again["actuator"]) == {"EMB"}, name
        pd.testing.assert_frame_equal(first[first["actuator"] == "EMB"].reset_index(drop=True), again)
    pd.testing.assert_frame_equal(pd.read_csv(out / "pareto_EMB.csv"), pd.read_csv(tmp_path / "pareto_EMB.csv"))


def test_a_resumed_run_reruns_nothing_and_ends_the_same(first_run, tmp_path):
    out, summary = first_run
    shutil.copytree(out / "optimization_quick", tmp_path / "optimization_quick")
    log = tmp_path / "optimization_quick" / "EMB_nonlinear.jsonl"
    lines = log.read_text().splitlines()
    log.write_text("\n".join(lines[: len(lines) // 2]) + "\n" + lines[len(lines) // 2][:25])  # cut mid-record
    resumed = optimize(tmp_path, quick=True, workers=2, actuators=ACTUATORS, progress=False)
    for name in ("table1.csv", "table2.csv", "table3.csv", *(f"pareto_{a}.csv" for a in ACTUATORS)):
        pd.testing.assert_frame_equal(pd.read_csv(out / name), pd.read_csv(tmp_path / name))
    new = {s["problem"]: s["new"] for s in resumed["searches"]}
    assert new.pop("EMB/nonlinear") == len(lines) - len(lines) // 2
    assert set(new.values()) == {0}, new
    keys = [json.loads(line)["key"] for line in log.read_text().splitlines()[1:]]
    assert len(keys) == len(set(keys))


