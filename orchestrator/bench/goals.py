"""Issue 28's speed goals, judged on the ratios of one `make bench` run (results/bench.json "goals").

The bench's times are machine-bound, and this machine's speed drifts by tens of percent within
seconds, so each goal is a ratio or a count taken within one run: the fast path over the Python
reference loop (medians of the same run, side by side), the kernel's right-hand-side evaluations
per 50 us controller sample (a count, the same on any machine for the same FMUs), and the two-worker
Dask cluster over one worker process (ratios within the rounds they shared).
"""

from __future__ import annotations

import operator

FAST_OVER_REFERENCE = 250.0
"""At least this many times the Python reference loop's evaluation time, per actuator."""
RHS_PER_SAMPLE = 2.5
"""At most this many right-hand-side evaluations per controller sample, per actuator."""
DASK_OVER_ONE_PROCESS = 1.9
"""A two-worker Dask cluster at least this many times one worker process's evaluations per second."""


def _goal(name: str, actuator: str | None, measured: float, bound: float, at_least: bool) -> dict:
    compare = operator.ge if at_least else operator.le
    return {"goal": name, "actuator": actuator, "measured": measured, "bound": bound,
            "sense": "at least" if at_least else "at most", "met": bool(compare(measured, bound))}


def goals(results: dict) -> list[dict]:
    """Each goal of issue 28 with the figure this run measured and whether it is met, from the
    records ``evaluations`` (and ``throughput_scaling``, when the run measured throughput) wrote."""
    out = [_goal("fast path over the reference loop", r["actuator"], r["speedup_vs_reference"],
                 FAST_OVER_REFERENCE, True) for r in results["evaluation"] if r["path"] == "fast"]
    out += [_goal("right-hand-side evaluations per sample", q["actuator"], q["rhs_evaluations_per_sample"],
                  RHS_PER_SAMPLE, False) for q in results["profile"]]
    if "throughput_scaling" in results:
        out.append(_goal("two-worker Dask cluster over one process", None,
                         results["throughput_scaling"]["dask_2_over_1_process"], DASK_OVER_ONE_PROCESS, True))
    return out


def goals_table(records: list[dict]) -> str:
    """The goals as readable lines."""
    def line(g: dict) -> str:
        where = f" ({g['actuator']})" if g["actuator"] else ""
        return f"{'met    ' if g['met'] else 'NOT MET'} {g['goal']}{where}: {g['measured']:.3g} ({g['sense']} {g['bound']:g})"
    return "\n".join(line(g) for g in records)
