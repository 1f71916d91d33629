"""`make vehicle`: ``python -m orchestrator.studies.vehicle [--output results] [--plant fast|reference] [--workers N]``."""

from __future__ import annotations

import argparse
import sys

from orchestrator.studies.optimization.log import FolderInUse, LogMismatch
from orchestrator.studies.vehicle.cases import fast_runner, reference_runner
from orchestrator.studies.vehicle.study import write_vehicle_results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m orchestrator.studies.vehicle", description=__doc__)
    parser.add_argument("--output", default="results", help="results directory (default: results)")
    parser.add_argument("--plant", choices=("fast", "reference"), default="fast",
                        help="fast: the compiled loop over the corner FMUs (default); reference: the Python "
                             "loop over the corner reference (hours for the ice stops)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default: 2)")
    args = parser.parse_args(argv)
    if args.workers < 1:
        parser.error(f"--workers must be at least 1, got {args.workers}")
    runner = fast_runner if args.plant == "fast" else reference_runner
    print(f"make vehicle: plant {args.plant}, results in {args.output}/", file=sys.stderr, flush=True)
    try:
        written = write_vehicle_results(args.output, runner=runner, workers=args.workers)
    except (LogMismatch, FolderInUse) as err:     # a log of other code or FMUs, a run already there
        print(f"error: {err}", file=sys.stderr)
        return 2
    for line in written["verdict"]:
        print(line)
    print(f"wrote {written['csv']}, {written['ranking']}, {written['report']} and {len(written['figures'])} figures")
    return 0


if __name__ == "__main__":
    sys.exit(main())
