"""Figures 8-13 of the paper: closed-loop responses of each actuator to the step and the ramp."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from orchestrator.studies.closed_loop_case import CaseResult  # noqa: E402

FIGURE_NUMBER = {("EHB", "step"): 8, ("EMB", "step"): 9, ("EWB", "step"): 10,
                 ("EHB", "ramp"): 11, ("EMB", "ramp"): 12, ("EWB", "ramp"): 13}
"""The paper's figure for each actuator and scenario."""

PANELS = {
    "EHB": (("F_cl [N]", "clamp force [kN]", 1e-3), ("P_cyl [Pa]", "cylinder pressure [MPa]", 1e-6),
            ("u_b [1]", "build valve u_b [1]", 1.0), ("P_usage [W]", "power [W]", 1.0)),
    "EMB": (("F_cl [N]", "clamp force [kN]", 1e-3), ("I_m [A]", "current [A]", 1.0),
            ("V_in [V]", "voltage [V]", 1.0), ("P_usage [W]", "power [W]", 1.0)),
}
PANELS["EWB"] = PANELS["EMB"]

LABELS = {"initial": "Initial", "paper_tf": "TF-based opt. (paper)", "paper_nl": "Nonlinear opt. (paper)",
          "ours_tf": "TF-based opt. (ours)", "ours_nl": "Nonlinear opt. (ours)"}


def closed_loop_figure(actuator: str, scenario: str, results: list[CaseResult], path: Path) -> Path:
    """One figure: the panels of ``PANELS[actuator]`` with one line per parameter set."""
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for ax, (column, label, scale) in zip(axes.flat, PANELS[actuator]):
        for r in results:
            if r.run is None:
                continue
            frame = r.run.frame
            ax.plot(frame["time [s]"], frame[column] * scale, lw=1.1, label=LABELS.get(r.case.set_name, r.case.set_name))
        if column == "F_cl [N]" and results and results[0].run is not None:
            ref = results[0].run.frame
            ax.plot(ref["time [s]"], ref["F_ref [N]"] * scale, "k:", lw=0.9, label="reference")
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    axes[0, 0].legend(fontsize=8)
    failed = [f"{r.case.set_name}: {r.failure}" for r in results if r.run is None]
    title = f"Figure {FIGURE_NUMBER[(actuator, scenario)]}: {actuator}, 10 kN {scenario}"
    fig.suptitle(title + ("\nfailed: " + "; ".join(failed) if failed else ""), fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_closed_loop_figures(results: list[CaseResult], directory: Path | str = "results") -> list[Path]:
    """Figures 8-13 from the runs of ``results`` (grouped by actuator and scenario)."""
    paths = []
    for (actuator, scenario), number in sorted(FIGURE_NUMBER.items(), key=lambda kv: kv[1]):
        group = [r for r in results if r.case.actuator == actuator and r.case.scenario == scenario]
        if group:
            path = Path(directory) / f"figure{number}_{actuator}_{scenario}.png"
            paths.append(closed_loop_figure(actuator, scenario, group, path))
    return paths
