"""Command line: ``python -m orchestrator {simulate,stop,figures,optimize} ...``.

Each command only calls a plain function a notebook can call too: ``simulate``
(``orchestrator.studies.simulate``), ``vehicle_stop`` (``orchestrator.studies.stop``),
``write_closed_loop_results`` and ``write_bode_figures`` (figures) and ``optimize``
(``orchestrator.studies.optimize``).
"""

from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path

from orchestrator import ACTUATORS
from orchestrator.control.youla import DesignError
from orchestrator.errors import ClosedLoopFailure, MachineryFailure
from orchestrator.physics.parameters import PARAMETER_SETS, PROFILES, OutsideTable1Bounds, profile_values
from orchestrator.physics.roads import ROADS
from orchestrator.physics.scenarios import SCENARIOS
from orchestrator.studies.optimization.log import FolderInUse
from orchestrator.studies.simulate import PLANTS, OutputWriteError, simulate
from orchestrator.studies.stop import STOP_PLANTS, vehicle_stop


def _print_metrics(values: dict) -> None:
    for key, value in values.items():
        print(f"{key:>16} = {value:.6g}", flush=True)


def _print_warning(message, category, filename, lineno, file=None, line=None) -> None:
    print(f"warning: {message}", file=sys.stderr, flush=True)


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
    stop = commands.add_parser("stop", help="the one-wheel vehicle stopped by one actuator: metrics to stdout")
    stop.add_argument("--actuator", required=True, choices=ACTUATORS)
    stop.add_argument("--set", default="initial", choices=PARAMETER_SETS, help="Table 1 parameter set")
    stop.add_argument("--road", default="dry_asphalt", choices=tuple(ROADS))
    stop.add_argument("--abs", action="store_true", help="the ABS slip loop on")
    stop.add_argument("--demand", type=float, help="deceleration demand [m/s^2] (default: the most the road allows)")
    stop.add_argument("--v-start", type=float, default=100 / 3.6, help="initial speed [m/s] (default 100 km/h)")
    stop.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                      help="override one parameter (SI units); repeatable")
    stop.add_argument("--plant", default="fast", choices=tuple(STOP_PLANTS))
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
    with warnings.catch_warnings():
        warnings.simplefilter("always", OutsideTable1Bounds)
        warnings.showwarning = _print_warning
        return _run(args)


def _run(args: argparse.Namespace) -> int:
    try:
        if args.command == "simulate":
            print(f"plant: {args.plant}, {PLANTS[args.plant]}", flush=True)
            if args.profile:
                print(f"profile: {args.profile} (a calibration, not the default): "
                      f"{profile_values(args.actuator, args.profile) or 'no change for ' + args.actuator}", flush=True)
            simulate(args.actuator, args.set, args.scenario, _overrides(args.param), args.output, args.plant,
                     show=_print_metrics, profile=args.profile)
        elif args.command == "stop":
            print(f"plant: {args.plant}, {STOP_PLANTS[args.plant]}", flush=True)
            run = vehicle_stop(args.actuator, args.set, args.road, slip_control=args.abs, demand=args.demand,
                               v_start=args.v_start, overrides=_overrides(args.param), plant=args.plant)
            print(run.metrics.status, flush=True)
            _print_metrics({k: v for k, v in run.metrics.as_dict().items() if isinstance(v, float)})
        elif args.command == "optimize":
            from orchestrator.studies.optimize import optimize

            summary = optimize(args.output, quick=args.quick, workers=args.workers, scheduler=args.scheduler,
                               seed=args.seed, actuators=tuple(args.actuator or ACTUATORS))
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
