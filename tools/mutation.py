"""`make mutation`: mutation testing (mutmut) of the modules that compute the paper's numbers, the
score per module.

    .venv/bin/python tools/mutation.py [--modules metrics,stop_metrics] [--workers 2]

Each module is mutated in its own scratch copy of the checkout (build/mutation/<module>), against
the test files that hold it (:data:`MODULES`), so a module's score says what its own tests catch and
modules can be run one at a time. mutmut runs each mutant only against the tests that reach the
mutated function (it records which ones in a first, plain run). Not part of `make test`: minutes per
module (the note of issue 29 has the measured times and scores). Writes build/mutation/report.md and
build/mutation/scores.json, and prints each module's score as it finishes.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WORK = ROOT / "build" / "mutation"
COPIED = ("orchestrator", "modelica_compiler", "tests", "modelica", "fmus", "pyproject.toml")
"""What a scratch copy holds: the code, its tests and what the tests read (the FMUs of `make fmus`)."""
GOAL = 0.85
"""The issue's goal: at least 85 % of the mutants killed in each module."""

MODULES = {
    "metrics": ("orchestrator/loop/metrics.py", ["tests/test_metrics.py"]),
    "stop_metrics": ("orchestrator/loop/stop_metrics.py", ["tests/test_vehicle_stop.py"]),
    "objectives": ("orchestrator/studies/objectives.py", ["tests/test_objectives.py"]),
    # test_multiobjective.py's clean run failed under mutmut (2026-12-22; not investigated): not used
    "pareto": ("orchestrator/studies/pareto.py", ["tests/test_pareto.py"]),
    "cascade": ("orchestrator/control/cascade.py", ["tests/test_control_design.py"]),
    "youla": ("orchestrator/control/youla.py", ["tests/test_control_design.py"]),
    "discrete": ("orchestrator/control/discrete.py", ["tests/test_control_design.py",
                                                      "tests/test_controller_implementations.py"]),
    "steps": ("orchestrator/control/steps.py", ["tests/test_controller_implementations.py"]),
    "reference": ("orchestrator/physics/reference.py", ["tests/test_closed_loop_accuracy.py",
                                                         "tests/test_vehicle_corners.py"]),
}
"""Module -> (its file, the test files that hold it)."""


def scratch_copy(name: str, source: str, tests: list[str]) -> Path:
    """A copy of the checkout for one module, with mutmut's configuration in its setup.cfg."""
    directory = WORK / name
    if directory.exists():
        shutil.rmtree(directory)
    directory.mkdir(parents=True)
    for item in COPIED:
        origin = ROOT / item
        if origin.is_dir():
            shutil.copytree(origin, directory / item, symlinks=True,
                            ignore=shutil.ignore_patterns("__pycache__", "mutants"))
        elif origin.exists():
            shutil.copy2(origin, directory / item)
    def listing(items) -> str:          # setup.cfg's lists: one item a line (mutmut passes each as one argument)
        return "".join(f"\n    {item}" for item in items)
    (directory / "setup.cfg").write_text(
        "[mutmut]\n"
        f"source_paths = {source}\n"
        f"also_copy ={listing(COPIED)}\n"
        f"pytest_add_cli_args_test_selection ={listing(tests)}\n"
        f"pytest_add_cli_args ={listing(['-p', 'no:cacheprovider', '-p', 'no:xdist'])}\n")
    return directory


def statuses(directory: Path) -> dict[str, str]:
    """Mutant name -> mutmut's verdict ('killed', 'survived', 'timeout', 'no tests', ...)."""
    listing = subprocess.run([sys.executable, "-m", "mutmut", "results", "--all", "true"], cwd=directory,
                             capture_output=True, text=True, check=True).stdout
    verdicts = {}
    for line in listing.splitlines():
        name, _, verdict = line.strip().rpartition(": ")
        if name:
            verdicts[name] = verdict
    return verdicts


def run_module(name: str, workers: int) -> dict:
    source, tests = MODULES[name]
    directory = scratch_copy(name, source, tests)
    started = time.monotonic()
    run = subprocess.run([sys.executable, "-m", "mutmut", "run", "--max-children", str(workers)], cwd=directory,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, check=False)
    verdicts = statuses(directory)
    killed = sum(v in ("killed", "timeout") for v in verdicts.values())
    total = sum(v not in ("skipped", "not checked") for v in verdicts.values())
    failed = run.returncode != 0 or total == 0
    return {"module": name, "file": source, "tests": tests, "mutants": total, "killed": killed,
            "score": None if failed else killed / total, "minutes": (time.monotonic() - started) / 60,
            "failed": run.stderr.strip().splitlines()[-1] if failed and run.stderr.strip() else failed,
            "survivors": sorted(n for n, v in verdicts.items() if v not in ("killed", "timeout", "skipped",
                                                                            "not checked"))}


def report(results: list[dict]) -> str:
    lines = ["# Mutation scores (mutmut; `make mutation`)", "",
             "| module | file | mutants | killed | score | minutes |", "|---|---|---|---|---|---|"]
    for r in results:
        score = f"run failed: {r['failed']}" if r["score"] is None else f"{100 * r['score']:.1f} %"
        lines.append(f"| {r['module']} | {r['file']} | {r['mutants']} | {r['killed']} | {score} | {r['minutes']:.1f} |")
    for r in results:
        if r["survivors"]:
            lines += ["", f"## Survivors in {r['module']} (`mutmut show NAME` in build/mutation/{r['module']})", ""]
            lines += [f"- {name}" for name in r["survivors"]]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="tools/mutation.py", description=__doc__.splitlines()[0])
    parser.add_argument("--modules", default=",".join(MODULES),
                        help=f"comma-separated, from: {', '.join(MODULES)} (default: all)")
    parser.add_argument("--workers", type=int, default=2, help="mutants tested at once (default 2)")
    args = parser.parse_args(argv)
    names = [n.strip() for n in args.modules.split(",") if n.strip()]
    unknown = [n for n in names if n not in MODULES]
    if unknown:
        parser.error(f"unknown module(s) {', '.join(unknown)}: choose from {', '.join(MODULES)}")
    if not (ROOT / "fmus" / "EMB.fmu").is_file():
        parser.error("fmus/ has no FMUs: run `make fmus` first (some of the tests run them)")
    results = []
    for name in names:
        result = run_module(name, args.workers)
        results.append(result)
        score = f"run failed: {result['failed']}" if result["score"] is None else f"{100 * result['score']:.1f} %"
        print(f"{name}: {result['killed']}/{result['mutants']} killed ({score}) in {result['minutes']:.1f} min",
              flush=True)
        WORK.mkdir(parents=True, exist_ok=True)
        (WORK / "scores.json").write_text(json.dumps(results, indent=1) + "\n")
        (WORK / "report.md").write_text(report(results))
    below = [r["module"] for r in results if r["score"] is not None and r["score"] < GOAL]
    print(f"wrote {WORK / 'report.md'}" + (f"; below {GOAL:.0%}: {', '.join(below)}" if below else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
