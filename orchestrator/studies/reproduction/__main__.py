"""`make reproduce`: ``python -m orchestrator.studies.reproduction [--output results]``."""

from __future__ import annotations

import argparse
import sys

from orchestrator.studies.outputs import check_output_directory
from orchestrator.studies.reproduction.write import write_reproduction


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m orchestrator.studies.reproduction",
                                     description="the audit of the paper's results: results/reproduction.md")
    parser.add_argument("--output", default="results", help="output directory (default: results)")
    args = parser.parse_args(argv)
    try:
        directory = check_output_directory(args.output)
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    try:
        path = write_reproduction(directory, progress=_progress)
    except FileNotFoundError as err:        # an FMU `make fmus` has not built (the message says so)
        print(f"\nerror: {err}", file=sys.stderr)
        return 2
    print(f"\nwrote {path}")
    return 0


def _progress(stage: str, i: int, n: int) -> None:
    width = 30
    done = int(width * i / n)
    print(f"\r{stage:>18} [{'#' * done}{'.' * (width - done)}] {i}/{n}", end="" if i < n else "\n",
          file=sys.stderr, flush=True)


if __name__ == "__main__":
    sys.exit(main())
