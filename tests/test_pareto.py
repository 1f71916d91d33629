"""What the report reads off a front: the knee, the lowest-energy design at a given speed, and which
named sets dominate front designs (on hand-made fronts whose answers are known)."""

from __future__ import annotations

import pandas as pd
import pytest

from orchestrator.studies.objectives import objective
from orchestrator.studies.optimization.multiobjective import non_dominated
from orchestrator.studies.pareto import (
    OBJECTIVES, REFERENCE_OVERSHOOT_PCT, SETTLING_LIMIT_S, dominance, dominance_statement, knee,
    lowest_energy_settling_by, reference_point)


def front(points, seeded=None) -> pd.DataFrame:
    """A front table from (energy, power, settling, overshoot) tuples."""
    frame = pd.DataFrame(points, columns=list(OBJECTIVES))
    frame["seeded_as"] = seeded or [""] * len(frame)
    frame["energy_settling_front"] = non_dominated(frame[["E_usage_J", "settling_time_s"]].to_numpy())
    return frame


# Energy falls steeply until 0.3 s, then hardly at all: the bend is at (0.3 s, 1 J).
L_SHAPED = front([(100.0, 5, 0.1, 0), (10.0, 5, 0.2, 0), (1.0, 5, 0.3, 0), (0.9, 5, 0.6, 0), (0.8, 5, 1.0, 0),
                  (50.0, 1, 0.5, 0)])


def test_knee_is_the_bend_of_the_energy_settling_front():
    assert L_SHAPED["energy_settling_front"].tolist() == [True, True, True, True, True, False]
    assert knee(L_SHAPED)["settling_time_s"] == 0.3


def test_lowest_energy_design_within_a_settling_time():
    assert lowest_energy_settling_by(L_SHAPED, 0.25)["E_usage_J"] == 10.0
    assert lowest_energy_settling_by(L_SHAPED, 0.3)["E_usage_J"] == 1.0, "settling exactly as fast counts"
    assert lowest_energy_settling_by(L_SHAPED, 0.05) is None


def test_dominance_counts_and_statement():
    marked = pd.DataFrame([
        {"parameter_set": "initial", "E_usage_J": 200.0, "max_power_W": 9, "settling_time_s": 1.5, "overshoot_pct": 1},
        {"parameter_set": "paper_nl", "E_usage_J": 0.95, "max_power_W": 4, "settling_time_s": 0.25, "overshoot_pct": 0},
    ])
    table = dominance(L_SHAPED, marked).set_index("parameter_set")
    assert table.loc["initial"].tolist() == [6, 0, 6, 0]
    # In energy and settling time paper_nl beats (1 J, 0.3 s) and (50 J, 0.5 s); in all four terms only the
    # first (the second has 1 W peak power); nothing beats it (no design settles by 0.25 s on under 0.95 J).
    assert table.loc["paper_nl"].tolist() == [0, 1, 0, 2]
    text = dominance_statement("EMB", dominance(L_SHAPED, marked).reset_index(drop=True), len(L_SHAPED))
    assert "paper_nl (1) dominates front designs" in text and "paper_nl are themselves on the front" in text


def test_a_set_is_not_compared_with_its_own_evaluation():
    same = front([(1.0, 5, 0.3, 0), (2.0, 5, 0.2, 0)], seeded=["paper_nl", ""])
    marked = pd.DataFrame([{"parameter_set": "paper_nl", "E_usage_J": 1.0 - 1e-12, "max_power_W": 5,
                            "settling_time_s": 0.3, "overshoot_pct": 0}])
    assert dominance(same, marked).iloc[0].tolist()[1:] == [0, 0, 0, 0]


def test_reference_point_is_stated_from_the_initial_set():
    cost = objective("nonlinear", "EMB")
    ref = reference_point(cost)
    assert ref == pytest.approx((1.1 * cost.normalization["energy"], 1.1 * cost.normalization["max_power"],
                                 SETTLING_LIMIT_S, REFERENCE_OVERSHOOT_PCT))
