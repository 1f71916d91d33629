"""Command line: ``python -m orchestrator {simulate,figures} ...``; every command is a plain function too."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from . import ACTUATORS
from .closed_loop import ClosedLoopFailure, run
from .metrics import metrics
from .parameters import PARAMETER_SETS, check_values, parameter_set
from .scenarios import SCENARIOS, scenario


def simulate(actuator: str, set_name: str = "initial", scenario_name: str = "step",
             overrides: dict[str, float] | None = None, output: Path | None = None) -> dict:
    """One closed loop; writes its signals to ``output`` (CSV) when given and returns the metrics."""
    params = check_values(actuator, {**parameter_set(actuator, set_name), **(overrides or {})})
    result = run(actuator, params, scenario(scenario_name))
    if output is not None:
        output.parent.mkdir(parents=True, exist_ok=True)
        result.frame.to_csv(output, index=False)
    return dataclasses.asdict(metrics(result))


def _overrides(pairs: list[str]) -> dict[str, float]:
    values = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        try:
            values[name] = float(value)
        except ValueError:
            raise SystemExit(f"--param {pair!r}: expected NAME=NUMBER in SI units, e.g. --param K_t=0.1") from None
        if not sep:
            raise SystemExit(f"--param {pair!r}: expected NAME=NUMBER in SI units, e.g. --param K_t=0.1")
    return values


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m orchestrator", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    sim = commands.add_parser("simulate", help="one closed loop: metrics to stdout, signals to a CSV")
    sim.add_argument("--actuator", required=True, choices=ACTUATORS)
    sim.add_argument("--set", default="initial", choices=PARAMETER_SETS, help="Table 1 parameter set")
    sim.add_argument("--scenario", default="step", choices=tuple(SCENARIOS))
    sim.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                     help="override one parameter (SI units); repeatable")
    sim.add_argument("--output", type=Path, help="CSV file for the recorded signals")
    fig = commands.add_parser("figures", help="Figures 6 and 8-13 and closed_loop.csv for Table 1's sets")
    fig.add_argument("--output", type=Path, default=Path("results"), help="directory (default results/)")
    fig.add_argument("--workers", type=int, default=2)
    opt = commands.add_parser("optimize", help="both optimizations per actuator, Tables 1-3, figures, report")
    opt.add_argument("--output", type=Path, default=Path("results"), help="directory (default results/)")
    opt.add_argument("--quick", action="store_true", help="small budgets (what the tests run)")
    opt.add_argument("--workers", type=int, default=2, help="local worker processes")
    opt.add_argument("--scheduler", help="Dask scheduler address (tcp://host:port) instead of local workers")
    opt.add_argument("--seed", type=int, help="search seed (default: the budget's)")
    opt.add_argument("--actuator", action="append", choices=ACTUATORS, help="restrict to these (repeatable)")
    args = parser.parse_args(argv)
    try:
        if args.command == "simulate":
            result = simulate(args.actuator, args.set, args.scenario, _overrides(args.param), args.output)
            for key, value in result.items():
                print(f"{key:>16} = {value:.6g}")
        elif args.command == "optimize":
            from .optimize import run_optimizations

            summary = run_optimizations(args.output, quick=args.quick, workers=args.workers,
                                        scheduler=args.scheduler, seed=args.seed,
                                        actuators=tuple(args.actuator or ACTUATORS))
            print(f"optimization finished in {summary['total_wall_s']:.1f} s; see {args.output}/report.md")
        else:
            from .control.figures import write_bode_figures
            from .results import write_closed_loop_results

            table = write_closed_loop_results(args.output, workers=args.workers)
            write_bode_figures(args.output)
            print(table.to_string(index=False))
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except ClosedLoopFailure as err:
        print(f"failed: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
