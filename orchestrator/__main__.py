"""Command line: ``python -m orchestrator {simulate,figures} ...``; every command is a plain function too."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path
from typing import Callable

from orchestrator import ACTUATORS
from orchestrator.loop import fastloop
from orchestrator.errors import ClosedLoopFailure, MachineryFailure
from orchestrator.loop.closed_loop import run
from orchestrator.control.youla import DesignError
from orchestrator.fmi.plant import FMUPlant
from orchestrator.loop.metrics import metrics
from orchestrator.studies.optimization.log import FolderInUse
from orchestrator.studies.outputs import check_output_file
from orchestrator.physics.parameters import PARAMETER_SETS, PROFILES, check_values, parameter_set, profile_values
from orchestrator.physics.scenarios import SCENARIOS, scenario


PLANTS = {
    "fast": "the compiled closed loop over the plant FMU's Model Exchange interface (fastloop)",
    "fmu": "the Python master over the plant FMU's Co-Simulation interface (FMUPlant)",
    "reference": "the Python master over the Python reference equations (ReferencePlant)",
}
"""The ways ``simulate`` can run a closed loop; 'fast' is the default (what the optimizer runs)."""


class OutputWriteError(OSError):
    """The run finished but its signals could not be written; ``metrics`` holds its result."""

    def __init__(self, message: str, metrics: dict):
        super().__init__(message)
        self.metrics = metrics


def simulate(actuator: str, set_name: str = "initial", scenario_name: str = "step",
             overrides: dict[str, float] | None = None, output: Path | None = None, plant: str = "fast",
             show: Callable[[dict], None] | None = None, profile: str | None = None) -> dict:
    """One closed loop on ``plant`` (a key of PLANTS); ``profile`` (a key of parameters.PROFILES, e.g. the
    calibration 'paper-fit') changes the defaults it names, ``overrides`` win over both; writes its signals to ``output`` (CSV) when
    given and returns the metrics. Every input, the output path included, is checked before the
    run (ValueError naming what is wrong). ``show`` gets the metrics before the CSV is written; a
    write that fails raises OutputWriteError, which carries them."""
    if plant not in PLANTS:
        raise ValueError(f"unknown plant {plant!r}: choose one of {', '.join(PLANTS)}")
    params = check_values(actuator, {**parameter_set(actuator, set_name), **profile_values(actuator, profile),
                                     **(overrides or {})})
    run_scenario = scenario(scenario_name)
    if output is not None:
        check_output_file(output)
    if plant == "fast":
        result = fastloop.run(actuator, params, run_scenario, checked=True)
    elif plant == "fmu":
        with FMUPlant(actuator) as fmu:
            result = run(actuator, params, run_scenario, plant=fmu, checked=True)
    else:
        result = run(actuator, params, run_scenario, checked=True)
    values = dataclasses.asdict(metrics(result))
    if show is not None:
        show(values)
    if output is not None:
        try:
            result.frame.to_csv(output, index=False)
        except OSError as err:
            raise OutputWriteError(f"the signals could not be written to {output} ({err.strerror or err}); the run's "
                                   f"metrics: {values}", values) from None
    return values


def _print_metrics(values: dict) -> None:
    for key, value in values.items():
        print(f"{key:>16} = {value:.6g}", flush=True)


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
    sim.add_argument("--profile", choices=tuple(PROFILES),
                     help="a named calibration instead of the defaults it names (never the default)")
    sim.add_argument("--output", type=Path, help="CSV file for the recorded signals")
    sim.add_argument("--plant", default="fast", choices=tuple(PLANTS),
                     help="fast: compiled loop over the plant FMU (default); fmu: Python master over the plant "
                          "FMU; reference: Python master over the reference equations")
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
            print(f"plant: {args.plant}, {PLANTS[args.plant]}", flush=True)
            if args.profile:
                print(f"profile: {args.profile} (a calibration, not the default): "
                      f"{profile_values(args.actuator, args.profile) or 'no change for ' + args.actuator}", flush=True)
            simulate(args.actuator, args.set, args.scenario, _overrides(args.param), args.output, args.plant,
                     show=_print_metrics, profile=args.profile)
        elif args.command == "optimize":
            from orchestrator.studies.optimize import run_optimizations

            summary = run_optimizations(args.output, quick=args.quick, workers=args.workers,
                                        scheduler=args.scheduler, seed=args.seed,
                                        actuators=tuple(args.actuator or ACTUATORS))
            print(f"optimization finished in {summary['total_wall_s']:.1f} s; see {args.output}/report.md")
        else:
            from orchestrator.control.figures import write_bode_figures
            from orchestrator.studies.results import write_closed_loop_results

            table = write_closed_loop_results(args.output, workers=args.workers)
            write_bode_figures(args.output)
            print(table.to_string(index=False))
    except DesignError as err:          # valid parameters whose controllers cannot be designed
        print(f"failed: {err}", file=sys.stderr)
        return 1
    except (ValueError, FileNotFoundError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except ClosedLoopFailure as err:
        print(f"failed: {err}", file=sys.stderr)
        return 1
    except (OutputWriteError, FolderInUse, MachineryFailure) as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
