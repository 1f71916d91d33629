"""Command line: python -m modelica_compiler [--compiler auto|embedded|omc] [--platforms linux64,win64]
[NAME=Class ...]

Without targets it builds the FMUs of ``make fmus``: the actuators, their controllers and the
reference source. Exit status 1 when any FMU failed to build (the message names the class and, where
known, the equation), 2 for bad usage.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from orchestrator.paths import FMU_DIRECTORY
from modelica_compiler.build import ACTUATOR_LIBRARY, COMPILERS, DEFAULT_TARGETS, Target, build_all
from modelica_compiler.errors import BuildError
from modelica_compiler.platforms import DEFAULT_PLATFORMS, parse_platforms


def _target(text: str) -> Target:
    name, separator, class_name = text.partition("=")
    if not separator or not name.isidentifier() or not class_name:
        raise argparse.ArgumentTypeError(f"'{text}' is not NAME=Modelica.Class (e.g. EHB=BrakeByWire.Actuators.EHB)")
    return Target(name, class_name)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m modelica_compiler",
                                     description="Build FMI 2.0 FMUs (Model Exchange and Co-Simulation) "
                                                 "from Modelica classes.")
    parser.add_argument("targets", nargs="*", type=_target,
                        help="NAME=Modelica.Class pairs (default: the actuators, controllers and reference)")
    parser.add_argument("--compiler", default="auto", choices=COMPILERS,
                        help="auto: OpenModelica when installed, else the embedded back end")
    parser.add_argument("--platforms", default=",".join(p.name for p in DEFAULT_PLATFORMS),
                        help="comma-separated FMI 2.0 platforms of the embedded back end's binaries "
                             "(linux64, win64; default both)")
    parser.add_argument("--library", type=Path, default=ACTUATOR_LIBRARY,
                        help="Modelica package directory (holding package.mo)")
    parser.add_argument("--output", type=Path, default=FMU_DIRECTORY, help="directory for the .fmu files")
    args = parser.parse_args(argv)
    if not (args.library / "package.mo").is_file():
        print(f"error: {args.library} holds no package.mo; pass --library the Modelica package directory",
              file=sys.stderr)
        return 2
    try:
        platforms = parse_platforms(args.platforms)
    except BuildError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    try:
        outcomes = build_all(list(args.targets) or list(DEFAULT_TARGETS), args.library, args.output, args.compiler,
                             platforms)
    except BuildError as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    for outcome in outcomes:
        line = f"{outcome.target.name}: {outcome.status} ({outcome.seconds:.1f} s)"
        if outcome.status == "failed":
            print(f"{line}\n  {outcome.detail}", file=sys.stderr)
        else:
            print(f"{line}{': ' + outcome.detail if outcome.detail else ''}")
    return 1 if any(o.status == "failed" for o in outcomes) else 0


if __name__ == "__main__":
    sys.exit(main())
