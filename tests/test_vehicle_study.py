"""orchestrator/studies/vehicle/study.py's tables and verdicts on hand-made records whose answers are
worked out by hand (the stops themselves: test_vehicle_abs_stops.py, the log: test_vehicle_study_log.py)."""

from __future__ import annotations

import pandas as pd

from orchestrator.studies.vehicle.study import ranking_verdict, stopping_table


def test_ranking_verdict_says_where_the_vehicle_keeps_the_step_order_and_where_not():
    # EMB: step A < B, standard stop A < B (kept), ABS stop B < A (changed);
    # EWB: step B < A, standard stop B < A (kept), ABS stop A < B (changed); an ABS tie in set B is
    # broken by name (EMB < EWB).
    table = pd.DataFrame({"actuator": ["EMB", "EMB", "EWB", "EWB"], "parameter_set": ["A", "B", "A", "B"],
                          "step_energy": [1.0, 2.0, 2.0, 1.0], "standard_energy": [1.0, 2.0, 2.0, 1.0],
                          "abs_wet_energy": [3.0, 2.0, 1.0, 2.0]})
    assert ranking_verdict(table) == [
        "standard stop, order of the sets within each actuator: kept for EMB (A < B), EWB (B < A); changed for none",
        "standard stop, order of the actuators within each set: kept for A (EMB < EWB), B (EWB < EMB); changed for none",
        "abs_wet stop, order of the sets within each actuator: kept for none; changed for EMB (B < A; step: A < B), "
        "EWB (A < B; step: B < A)",
        "abs_wet stop, order of the actuators within each set: kept for none; changed for A (EWB < EMB; step: "
        "EMB < EWB), B (EMB < EWB; step: EWB < EMB)",
    ]


def test_stopping_table_holds_the_abs_study_only_in_its_columns():
    metrics = {"status": "stopped", "stopping_distance": 42.0, "stopping_time": 3.1, "energy": 5.6,
               "peak_power": 900.0, "peak_slip": 0.15, "locked_time": 0.0, "ideal_distance": 36.4}
    records = [{"study": "abs", "actuator": "EMB", "parameter_set": "paper_nl", "road": "dry_asphalt", "abs": True,
                "key": "a", **metrics},
               {"study": "ranking", "actuator": "EMB", "parameter_set": "initial", "road": "dry_asphalt",
                "abs": False, "key": "b", **metrics}]
    table = stopping_table(records)
    assert table.to_dict("records") == [{"actuator": "EMB", "parameter_set": "paper_nl", "road": "dry_asphalt",
                                         "abs": True, **metrics}]
