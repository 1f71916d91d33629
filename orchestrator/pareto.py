"""Energy versus settling time: the non-dominated points among all step closed loops the searches ran."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from .optimization.log import EvaluationLog  # noqa: E402


def non_dominated(energy: np.ndarray, settling: np.ndarray) -> np.ndarray:
    """Mask of the points no other point beats in both energy and settling time."""
    order = np.lexsort((energy, settling))
    keep = np.zeros(len(energy), dtype=bool)
    best = np.inf
    for i in order:
        if energy[i] < best:
            keep[i] = True
            best = energy[i]
    return keep


def pareto_front(log_paths: list[Path]) -> pd.DataFrame:
    """Every successful evaluation of the given step-closed-loop logs (each point once), with a
    column marking the energy-versus-settling-time front."""
    rows = {}
    for path in log_paths:
        for r in EvaluationLog(path):
            if r.ok:
                key = tuple(sorted(r.params.items()))
                rows[key] = {**r.params, "E_usage_J": r.metrics["E_usage_J"],
                             "settling_time_s": r.metrics["settling_time_s"], "max_power_W": r.metrics["max_power_W"],
                             "overshoot_pct": r.metrics["overshoot_pct"], "search": r.problem}
    frame = pd.DataFrame(list(rows.values()))
    if frame.empty:
        return frame
    frame["on_front"] = non_dominated(frame["E_usage_J"].to_numpy(), frame["settling_time_s"].to_numpy())
    return frame.sort_values(["on_front", "settling_time_s"], ascending=[False, True]).reset_index(drop=True)


def pareto_figure(actuator: str, front: pd.DataFrame, marked: pd.DataFrame, path: Path) -> Path:
    """Scatter of all evaluations, the front as a line, and the named sets of ``marked`` as markers."""
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    if not front.empty:
        ax.scatter(front["settling_time_s"], front["E_usage_J"], s=8, c="0.75", label="evaluations")
        on = front[front["on_front"]].sort_values("settling_time_s")
        ax.step(on["settling_time_s"], on["E_usage_J"], where="post", color="C0", label="non-dominated")
    for i, row in enumerate(marked.itertuples()):
        ax.scatter(row.settling_time_s, row.E_usage_J, marker="*^sDo"[i % 5], s=70, label=row.parameter_set, zorder=3)
    ax.set_yscale("log")
    ax.set_xlabel("settling time to +/-2 % [s]")
    ax.set_ylabel("energy over 2 s [J]")
    ax.set_title(f"{actuator}: energy vs settling time, 10 kN step")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
