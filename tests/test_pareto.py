"""The energy-versus-settling-time front."""

from __future__ import annotations

import numpy as np

from orchestrator.optimization.log import Evaluation, EvaluationLog
from orchestrator.pareto import non_dominated, pareto_front


def test_non_dominated_keeps_exactly_the_front():
    energy = np.array([5.0, 4.0, 6.0, 3.0, 4.5, 3.0])
    settling = np.array([0.2, 0.3, 0.1, 0.5, 0.35, 0.6])
    # (0.1, 6), (0.2, 5), (0.3, 4), (0.5, 3) are the front; (0.35, 4.5) and (0.6, 3) are dominated.
    assert non_dominated(energy, settling).tolist() == [True, True, True, True, False, False]


def test_front_from_a_log_skips_failed_evaluations(tmp_path):
    log = EvaluationLog(tmp_path / "log.jsonl")
    points = [(1.0, 0.4, "ok"), (2.0, 0.2, "ok"), (1.5, 0.5, "ok"), (0.1, 0.1, "failed")]
    for i, (energy, settling, status) in enumerate(points):
        metrics = {"E_usage_J": energy, "settling_time_s": settling, "max_power_W": 1.0, "overshoot_pct": 0.0}
        log.append(Evaluation("p", f"k{i}", [0.5], {"x": float(i)}, energy, status,
                              metrics=metrics if status == "ok" else {}))
    front = pareto_front([tmp_path / "log.jsonl", tmp_path / "log.jsonl"])
    assert len(front) == 3, "a point in two logs counts once"
    assert sorted(front[front["on_front"]]["x"]) == [0.0, 1.0]
