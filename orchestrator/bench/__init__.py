"""`make bench` and `make soak`: timings of every closed-loop path side by side (:mod:`.timing`),
the optimizer's throughput (:mod:`.throughput`) and the memory soak (:mod:`.soak`).

Run it with ``python -m orchestrator.bench`` (``--json results/bench.json`` to write the records);
`make bench` does that, and `make soak` runs the 10,000-evaluation soak into results/soak.json.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from threadpoolctl import threadpool_limits

from orchestrator import ACTUATORS
from orchestrator.bench.closed_loop_fmus import closed_loop_fmu_table, closed_loop_fmu_timings
from orchestrator.bench.goals import goals, goals_table
from orchestrator.bench.soak import soak, soak_in_worker, soak_table
from orchestrator.bench.throughput import throughput, throughput_scaling
from orchestrator.bench.timing import evaluations, fmus_from_clean, machine, master_loop_profile

__all__ = ["closed_loop_fmu_table", "closed_loop_fmu_timings", "evaluations", "fmus_from_clean",
           "goals", "goals_table", "machine", "main", "master_loop_profile", "soak",
           "soak_in_worker", "soak_table", "table", "throughput", "throughput_scaling"]


def table(results: dict) -> str:
    """The records side by side as readable text."""
    lines = [f"{'actuator':8} {'path':10} {'median s':>9} {'min s':>8} {'max s':>8} {'runs':>5} {'x ref':>7}"]
    for r in results["evaluation"]:
        lines.append(f"{r['actuator']:8} {r['path']:10} {r['median_s']:9.4f} {r['min_s']:8.4f} {r['max_s']:8.4f} "
                     f"{r['runs']:5d} {r['speedup_vs_reference']:7.1f}")
    if "master_loop_profile" in results:
        lines.append("")
        lines.append(f"{'actuator':8} {'FMU-plant loop s':>16} {'in FMU s':>9} {'in Python s':>11} {'FMU share':>9}")
        for q in results["master_loop_profile"]:
            lines.append(f"{q['actuator']:8} {q['total_s']:16.3f} {q['in_fmu_s']:9.3f} {q['in_python_s']:11.3f} "
                         f"{q['fmu_share']:9.2f}")
    if "throughput" in results:
        lines.append("")
        lines.append(f"{'workers':>7} {'backend':22} {'threads':>7} {'evals/s':>8} {'min':>6} {'max':>6} "
                     f"{'rounds':>6} {'s per eval in worker':>20} {'master CPU s/eval':>17}")
        for r in results["throughput"] + results.get("throughput_comparisons", []):
            threads = "all" if r["threads_per_worker"] is None else str(r["threads_per_worker"])
            lines.append(f"{r['workers']:7d} {r['backend']:22} {threads:>7} {r['evals_per_s']:8.2f} "
                         f"{r['evals_per_s_min']:6.2f} {r['evals_per_s_max']:6.2f} {r['rounds']:6d} "
                         f"{r['eval_median_s']:20.4f} {r['this_process_cpu_s_per_eval']:17.4f}")
        if "throughput_scaling" in results:
            q = results["throughput_scaling"]
            lines.append("2 workers over 1 process, median (min-max) of the rounds: " + "; ".join(
                f"{label} {q[key]:.2f} ({q[key + '_min']:.2f}-{q[key + '_max']:.2f})"
                for label, key in (("processes", "processes_2_over_1"), ("dask", "dask_2_over_1_process"),
                                   ("processes without the one-thread cap", "uncapped_processes_2_over_1"))))
    if "fmus_from_clean" in results:
        lines.append(f"\nmake fmus from clean: {results['fmus_from_clean']['wall_s']:.2f} s "
                     f"for {results['fmus_from_clean']['targets']} FMUs")
    lines.append("")
    lines.append(f"{'actuator':8} {'F_cl dev %':>10} {'P dev %':>9} {'E dev %':>9}   "
                 f"{'E_usage J fast/ref':>22} {'max P W fast/ref':>20} {'T_s s fast/ref':>17} {'OS % fast/ref':>15}")
    for a in results["accuracy"]:
        lines.append(f"{a['actuator']:8} {a['F_cl_dev_pct_of_peak']:10.2e} {a['P_usage_dev_pct_of_peak']:9.2e} "
                     f"{a['E_usage_dev_pct_of_peak']:9.2e}   "
                     f"{a['fast_E_usage_J']:10.4f}/{a['reference_E_usage_J']:<11.4f} "
                     f"{a['fast_max_power_W']:9.3f}/{a['reference_max_power_W']:<10.3f} "
                     f"{a['fast_settling_time_s']:8.5f}/{a['reference_settling_time_s']:<8.5f} "
                     f"{a['fast_overshoot_pct']:7.4f}/{a['reference_overshoot_pct']:<7.4f}")
    lines.append("")
    lines.append(f"{'actuator':8} {'design s':>9} {'kernel s':>9} {'rest s':>8} {'RHS evals':>10} {'per sample':>10} "
                 f"{'Jacobians':>10} {'events':>7} {'us/RHS':>7} {'us/sample':>9}")
    for q in results["profile"]:
        lines.append(f"{q['actuator']:8} {q['design_s']:9.4f} {q['kernel_s']:9.4f} {q['rest_s']:8.4f} "
                     f"{q['rhs_evaluations']:10d} {q['rhs_evaluations_per_sample']:10.2f} "
                     f"{q['jacobian_evaluations']:10d} {q['state_events']:7d} {q['kernel_us_per_rhs']:7.3f} {q['kernel_us_per_sample']:9.3f}")
    if "goals" in results:
        lines += ["", goals_table(results["goals"])]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> dict:
    """Print the benchmark table and return the records (and write them as JSON with --json)."""
    parser = argparse.ArgumentParser(prog="python -m orchestrator.bench", description=__doc__.split("\n")[0])
    parser.add_argument("--fast-runs", type=int, default=20)
    parser.add_argument("--reference-runs", type=int, default=3)
    parser.add_argument("--actuators", nargs="+", default=list(ACTUATORS), choices=ACTUATORS)
    parser.add_argument("--json", type=Path, help="write the records (and the machine) to this file")
    parser.add_argument("--soak", type=int, default=0, metavar="N",
                        help="also run N consecutive evaluations in one process and report memory")
    parser.add_argument("--soak-only", action="store_true", help="run only the soak (with --soak N)")
    args = parser.parse_args(argv)
    if args.soak_only and not args.soak:
        parser.error("--soak-only needs --soak N (N evaluations, e.g. --soak 10000)")
    results = {}
    if not args.soak_only:
        with threadpool_limits(limits=1):  # one evaluation on one core, as a worker runs it
            results = evaluations(args.actuators, args.fast_runs, args.reference_runs)
            results["master_loop_profile"] = master_loop_profile(args.actuators)
        results.update(throughput())
        results["throughput_scaling"] = throughput_scaling(results)
        results["fmus_from_clean"] = fmus_from_clean()
        results["closed_loop_fmus"] = closed_loop_fmu_timings(args.actuators)
        results["goals"] = goals(results)
    if args.soak:
        results["soak"] = soak_in_worker(evaluations=args.soak)
    results["machine"] = machine()
    if not args.soak_only:
        print(table(results))
        print("\n" + closed_loop_fmu_table(results["closed_loop_fmus"]))
    if args.soak:
        print(soak_table(results["soak"]))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return results
