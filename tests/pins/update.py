"""Rewrite the regression pins of tests/test_pins.py from a fresh run (after `make fmus`):

    .venv/bin/python tests/pins/update.py

(4-5 min measured on the shared 2-core machine, most of it the quick optimization). Each file
records the commit and command that wrote it (a commit marked "+changes" had uncommitted edits
outside tests/pins). The values are written to full precision (17 significant digits), since the
tests hold them to 1e-9 (see PIN_TOLERANCE there). A late change of a physical default (parameters.py)
moves them: rerun this, then check the README's results table (tests/test_pins.py says which cell).

Regression pins are not truths: they hold today's numbers so that a change that moves them shows up
in `make test`. Rewrite them only for a change meant to move them (say which in the commit), after
checking the new numbers.
- closed_loop.csv: the closed loops of Table 1's nine sets (3 actuators x 3 sets) on the step and the
  ramp, on the default (fast) path: energy, peak power, settling time (the README's results table).
- optimization_quick.json: `make optimize QUICK=1` for the three actuators: every search's best cost
  and the step energy of each set over its actuator's initial set (the README's optimization claims).
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent))

CLOSED_LOOP_PINS = HERE / "closed_loop.csv"
OPTIMIZATION_PINS = HERE / "optimization_quick.json"
COMMAND = ".venv/bin/python tests/pins/update.py"
CLOSED_LOOP_COLUMNS = ["actuator", "parameter_set", "scenario", "E_usage_J", "max_power_W", "settling_time_s"]


def read_closed_loop_pins():
    """The committed closed-loop pins (the first line, a comment, says who wrote them)."""
    import pandas as pd

    return pd.read_csv(CLOSED_LOOP_PINS, comment="#")


def closed_loop_table():
    """The nine sets on both scenarios, through the same code as `make figures` (one process)."""
    from orchestrator.studies.results import metrics_table, run_cases, table1_cases

    table = metrics_table(run_cases(table1_cases(), workers=1))
    assert (table["status"] == "ok").all(), table
    return table[CLOSED_LOOP_COLUMNS]


def optimization_summary(out_dir: Path, workers: int = 2) -> dict:
    """What the pins hold from a quick run: searches' costs, step-energy ratios, Table 2's rows."""
    from orchestrator.studies.optimize import optimize

    summary = optimize(out_dir, quick=True, workers=workers, progress=False)
    return {"searches": {s["problem"]: s["cost"] for s in summary["searches"]},
            "ratios": {r["actuator"]: {k: v for k, v in r.items() if k != "actuator"} for r in summary["ratios"]},
            "table2": [{k: r[k] for k in ("actuator", "parameter_set", "E_usage_J", "max_power_W",
                                           "settling_time_s", "overshoot_pct")} for r in summary["table2"]]}


def written_by() -> str:
    """The commit of the checkout, "+changes" when files outside tests/pins differ from it, and the command."""
    def git(*args: str) -> str:
        return subprocess.run(["git", *args], cwd=HERE, capture_output=True, text=True, check=True).stdout
    commit = git("rev-parse", "HEAD").strip()
    changed = [line for line in git("status", "--porcelain", "--untracked-files=no").splitlines()
               if not line[3:].startswith("tests/pins/")]
    return f"{COMMAND} at {commit}{'+changes' if changed else ''}"


def main() -> None:
    provenance = written_by()
    table = closed_loop_table()
    with CLOSED_LOOP_PINS.open("w") as file:
        file.write(f"# written by {provenance}\n")
        table.to_csv(file, index=False, float_format="%.17g")
    with tempfile.TemporaryDirectory() as directory:
        summary = {"written_by": provenance, **optimization_summary(Path(directory))}
    OPTIMIZATION_PINS.write_text(json.dumps(summary, indent=1) + "\n")
    print(f"wrote {CLOSED_LOOP_PINS} and {OPTIMIZATION_PINS}")


if __name__ == "__main__":
    main()
