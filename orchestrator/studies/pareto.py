"""Pareto fronts of Eq 26's four terms per actuator: the multi-objective search and what a designer
reads off the front (tables, figures, the designs of interest, which of the paper's sets it beats).

The search (``orchestrator.studies.optimization.multiobjective``, NSGA-II) minimizes the step closed loop's
energy, peak power, settling time and overshoot, as measured (the terms of Eq 26 before their
normalization, which would not change which designs are non-dominated), subject to settling
within +/-2 % inside the 2 s run. Table 1's initial set, the paper's TF-based and nonlinear sets
and our two single-objective optima are in its initial population.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

from orchestrator.studies.objectives import Objective, identity  # noqa: E402
from orchestrator.studies.optimization.log import point_key  # noqa: E402
from orchestrator.studies.optimization.multiobjective import MOProblem, MOResult, non_dominated  # noqa: E402
from orchestrator.studies.optimization.space import ParameterSpace  # noqa: E402
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set  # noqa: E402

OBJECTIVES = ("E_usage_J", "max_power_W", "settling_time_s", "overshoot_pct")
"""Eq 26's terms as the step run's metrics: energy [J], peak power [W], settling time [s], overshoot [%]."""
LABELS = {"E_usage_J": "energy [J]", "max_power_W": "peak power [W]", "settling_time_s": "settling time [s]",
          "overshoot_pct": "overshoot [%]"}
SETTLING_LIMIT_S = 2.0
"""Constraint: inside the +/-2 % band within the 2 s step run (a run still outside at its end fails)."""
REFERENCE_MARGIN = 1.1
"""Hypervolume reference point: 1.1 times the initial set's energy and peak power, ..."""
REFERENCE_SETTLING_S = SETTLING_LIMIT_S
"""... the settling limit, ..."""
REFERENCE_OVERSHOOT_PCT = 10.0
"""... and 10 % overshoot (five times the settling band)."""
SEEDED = PARAMETER_SETS + ("ours_tf", "ours_nl")
"""The sets in the initial population: Table 1's three and our two single-objective optima."""


def reference_point(cost: Objective) -> tuple[float, ...]:
    """The hypervolume's reference point in OBJECTIVES' units, from the initial set's raw terms
    (``cost.normalization`` holds them for energy and peak power)."""
    return (REFERENCE_MARGIN * cost.normalization["energy"], REFERENCE_MARGIN * cost.normalization["max_power"],
            REFERENCE_SETTLING_S, REFERENCE_OVERSHOOT_PCT)


def pareto_problem(actuator: str, space: ParameterSpace, cost: Objective) -> MOProblem:
    """The four-objective problem of ``actuator`` (``cost``: its Eq 26 objective, which runs the step)."""
    return MOProblem(f"{actuator}/pareto", space, cost, OBJECTIVES, reference_point(cost),
                     {"settling_time_s": SETTLING_LIMIT_S}, identity(cost))


def seeded_sets(actuator: str, ours: Mapping[str, Mapping[str, float]], space: ParameterSpace) -> dict:
    """The named sets of SEEDED, restricted to the searched parameters."""
    sets = {name: parameter_set(actuator, name) for name in PARAMETER_SETS} | dict(ours)
    return {name: {n: float(sets[name][n]) for n in space.names} for name in SEEDED}


def front_table(result: MOResult, space: ParameterSpace, seeded: Mapping[str, Mapping[str, float]]) -> pd.DataFrame:
    """Every non-dominated design: its parameters, OBJECTIVES, Eq 26's equal-weight cost, the names
    of the seeded sets it is ('' for a design the search found) and whether it is also on the
    two-objective energy-versus-settling-time front; sorted by settling time."""
    names = {}
    for name, values in seeded.items():
        names.setdefault(point_key(result.problem, space.to_unit(values)), []).append(name)
    rows = [{**r.params, **{k: r.metrics[k] for k in OBJECTIVES}, "eq26_cost": r.cost,
             "seeded_as": " ".join(names.get(r.key, []))} for r in result.front]
    frame = pd.DataFrame(rows, columns=[*space.names, *OBJECTIVES, "eq26_cost", "seeded_as"])
    frame["energy_settling_front"] = non_dominated(frame[["E_usage_J", "settling_time_s"]].to_numpy()) \
        if len(frame) else []
    return frame.sort_values(["settling_time_s", "E_usage_J"]).reset_index(drop=True)


def lowest_energy_settling_by(front: pd.DataFrame, settling_s: float) -> pd.Series | None:
    """The front's lowest-energy design that settles within ``settling_s`` [s] (None if none does)."""
    fast = front[front["settling_time_s"] <= settling_s]
    return None if fast.empty else fast.loc[fast["E_usage_J"].idxmin()]


def knee(front: pd.DataFrame) -> pd.Series:
    """The knee of the energy-versus-settling-time front: of its designs on that two-objective front,
    the one farthest from the chord between the fastest and the most frugal, with log10 of the
    energy (the figure's axis) and the settling time each scaled to [0, 1] over that front."""
    two = front[front["energy_settling_front"]]
    x = two["settling_time_s"].to_numpy()
    y = np.log10(two["E_usage_J"].to_numpy())
    span = lambda v: (v - v.min()) / (v.max() - v.min()) if v.max() > v.min() else np.zeros_like(v)  # noqa: E731
    x, y = span(x), span(y)
    a, b = np.array([x[np.argmin(x)], y[np.argmin(x)]]), np.array([x[np.argmax(x)], y[np.argmax(x)]])
    chord = b - a
    length = np.hypot(*chord)
    distance = np.abs(chord[0] * (y - a[1]) - chord[1] * (x - a[0])) / length if length > 0 else np.zeros_like(x)
    return two.iloc[int(np.argmax(distance))]


def dominates(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether point ``a`` dominates each row of ``b`` (no worse anywhere, better somewhere)."""
    return np.all(a <= b, axis=1) & np.any(a < b, axis=1)


def dominated_by(F: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Whether each row of ``F`` dominates the point ``p``."""
    return np.all(F <= p, axis=1) & np.any(F < p, axis=1)


def dominance(front: pd.DataFrame, marked: pd.DataFrame) -> pd.DataFrame:
    """For each set of ``marked`` (Table 2's rows of one actuator): how many front designs dominate
    it and how many it dominates, in all four terms and in energy and settling time alone. The
    set's own evaluation in the search (its parameters clipped to the bounds and taken through the
    unit cube, so its metrics may differ in the last digits) is left out of its comparison."""
    rows = []
    for row in marked.itertuples(index=False):
        others = front[~front["seeded_as"].str.split().apply(lambda names: row.parameter_set in names)]
        F4, F2 = others[list(OBJECTIVES)].to_numpy(), others[["E_usage_J", "settling_time_s"]].to_numpy()
        p4 = np.array([getattr(row, k) for k in OBJECTIVES])
        p2 = p4[[0, 2]]
        rows.append({"parameter_set": row.parameter_set,
                     "front_designs_dominating_it": int(dominated_by(F4, p4).sum()),
                     "front_designs_it_dominates": int(dominates(p4, F4).sum()),
                     "front_designs_dominating_it_in_E_Ts": int(dominated_by(F2, p2).sum()),
                     "front_designs_it_dominates_in_E_Ts": int(dominates(p2, F2).sum())})
    return pd.DataFrame(rows)


def dominance_statement(actuator: str, table: pd.DataFrame, front_size: int) -> str:
    """Which of the paper's sets still dominates a front design, in all four terms and in energy and
    settling time alone."""
    paper = table[table["parameter_set"].isin(PARAMETER_SETS)]
    beating = [f"{r.parameter_set} ({r.front_designs_it_dominates})" for r in paper.itertuples()
               if r.front_designs_it_dominates > 0]
    beating_2d = [f"{r.parameter_set} ({r.front_designs_it_dominates_in_E_Ts})" for r in paper.itertuples()
                  if r.front_designs_it_dominates_in_E_Ts > 0]
    on_front = [r.parameter_set for r in paper.itertuples() if r.front_designs_dominating_it == 0]
    return (f"{actuator}: in all four terms, {', '.join(beating) if beating else 'no paper set'} dominates "
            f"{'front designs (how many in brackets)' if beating else 'any'} of the {front_size} front designs; "
            f"{'the paper set(s) ' + ', '.join(on_front) + ' are themselves on the front' if on_front else 'every paper set is dominated by front designs'}. "
            f"In energy and settling time alone, {', '.join(beating_2d) if beating_2d else 'no paper set'} "
            f"beats {'front designs (how many in brackets), on the front for their peak power or overshoot' if beating_2d else 'any front design'}.")


MARKERS = {"initial": "o", "paper_tf": "s", "paper_nl": "D", "ours_tf": "^", "ours_nl": "v"}


def front_figure(actuator: str, front: pd.DataFrame, marked: pd.DataFrame, highlights: Mapping[str, pd.Series],
                 path: Path) -> Path:
    """Energy against settling time of every front design, coloured by peak power; the sets of
    ``marked`` (Table 2's rows) and the designs of ``highlights`` marked."""
    fig, ax = plt.subplots(figsize=(7, 4.8))
    power = front["max_power_W"].clip(lower=1e-3)
    norm = LogNorm(vmin=power.min(), vmax=max(power.max(), power.min() * 1.01))
    points = ax.scatter(front["settling_time_s"], front["E_usage_J"], c=power, norm=norm, cmap="viridis", s=14,
                        label=f"non-dominated designs ({len(front)})")
    fig.colorbar(points, ax=ax, label="peak power [W]")
    two = front[front["energy_settling_front"]].sort_values("settling_time_s")
    ax.step(two["settling_time_s"], two["E_usage_J"], where="post", color="0.4", lw=0.8,
            label="energy-settling front")
    for row in marked.itertuples(index=False):
        ax.scatter(row.settling_time_s, row.E_usage_J, marker=MARKERS.get(row.parameter_set, "x"), s=60,
                   facecolors="none", edgecolors="C3" if row.parameter_set.startswith("paper") or
                   row.parameter_set == "initial" else "C1", linewidths=1.5, label=row.parameter_set, zorder=3)
    for (name, design), colour in zip(highlights.items(), ("k", "C6")):
        if design is not None:
            ax.scatter(design["settling_time_s"], design["E_usage_J"], marker="*", s=160, c=colour, label=name,
                       zorder=4)
    ax.set_yscale("log")
    ax.set_xlabel("settling time to +/-2 % [s]")
    ax.set_ylabel("energy over 2 s [J]")
    ax.set_title(f"{actuator}: four-objective front, 10 kN step (red: paper's sets, orange: ours)", fontsize=9)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def hypervolume_figure(results: Mapping[str, MOResult], path: Path) -> Path:
    """Hypervolume per generation of each actuator's search: as a fraction of the box between the
    origin and its reference point (stated in the legend), and its shortfall from the final value."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    for actuator, result in results.items():
        hv = np.array([h["hypervolume"] for h in result.history]) / float(np.prod(result.reference))
        gens = np.arange(len(hv))
        left.plot(gens, hv, marker=".", label=f"{actuator}: ref = ({result.reference[0]:.3g} J, "
                  f"{result.reference[1]:.3g} W, {result.reference[2]:g} s, {result.reference[3]:g} %)")
        shortfall = 1 - hv / hv[-1] if hv[-1] > 0 else np.zeros_like(hv)
        right.semilogy(gens[:-1], np.maximum(shortfall[:-1], 1e-6), marker=".", label=actuator)
    left.set_ylabel("hypervolume / volume of [0, ref]")
    left.set_title("Feasible non-dominated set of all evaluations so far", fontsize=9)
    right.set_ylabel("1 - hypervolume / final hypervolume")
    right.set_title("Shortfall from the final front (floored at 1e-6)", fontsize=9)
    for ax in (left, right):
        ax.set_xlabel("generation (0: initial population)")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def history_table(result: MOResult) -> pd.DataFrame:
    """The hypervolume history with the reference point and the box fraction."""
    frame = pd.DataFrame(result.history)
    frame["hypervolume_fraction"] = frame["hypervolume"] / float(np.prod(result.reference))
    for name, value in zip(OBJECTIVES, result.reference):
        frame[f"reference_{name}"] = value
    return frame
