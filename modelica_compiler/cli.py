"""The command line: python -m modelica_compiler LIBRARY CLASS [CLASS ...] [--output DIR]
[--platforms linux64,win64] [--compiler auto|embedded|omc] [--library-path DIR ...]

LIBRARY is the package directory (holding package.mo); each CLASS is a class of it
(``MyLibrary.Examples.Model``) or NAME=Class to give the FMU another name. Exit status 1 when any
FMU failed to build (the message names the class and, where known, the equation), 2 for bad usage.

``parse_target``, ``add_build_options`` and ``run_build`` serve other command lines that build
through the compiler (a project's ``make fmus``).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Callable

from modelica_compiler.build import COMPILERS, Outcome, Target, build_all
from modelica_compiler.errors import BuildError
from modelica_compiler.platforms import DEFAULT_PLATFORMS, Platform, parse_platforms
from modelica_compiler.producer import Producer


def parse_target(text: str) -> Target:
    """``NAME=Modelica.Class`` or ``Modelica.Class`` (named by its last identifier) as a Target."""
    name, separator, class_name = text.rpartition("=")
    if not separator:
        name = class_name.rsplit(".", 1)[-1]
    if not name.isidentifier() or not class_name or not all(part.isidentifier() for part in class_name.split(".")):
        raise argparse.ArgumentTypeError(f"'{text}' is not a Modelica class name or NAME=Modelica.Class "
                                         f"(e.g. EHB=BrakeByWire.Actuators.EHB)")
    return Target(name, class_name)


def report(outcomes) -> int:
    """Print one line per outcome (failures with their reason on standard error); the exit status."""
    for outcome in outcomes:
        line = f"{outcome.target.name}: {outcome.status} ({outcome.seconds:.1f} s)"
        if outcome.status == "failed":
            print(f"{line}\n  {outcome.detail}", file=sys.stderr)
        else:
            print(f"{line}{': ' + outcome.detail if outcome.detail else ''}")
    return 1 if any(o.status == "failed" for o in outcomes) else 0


def add_build_options(parser: argparse.ArgumentParser, output: Path) -> None:
    """The options every build command shares: compiler, platforms, output."""
    parser.add_argument("--compiler", default="auto", choices=COMPILERS,
                        help="auto: OpenModelica when installed, else the embedded back end")
    parser.add_argument("--platforms", default=",".join(p.name for p in DEFAULT_PLATFORMS),
                        help="comma-separated FMI 2.0 platforms of the embedded back end's binaries "
                             "(linux64, win64; default both)")
    parser.add_argument("--output", type=Path, default=output, help="directory for the .fmu files")


def run_build(library: Path, platforms_text: str, build: Callable[[tuple[Platform, ...]], list[Outcome]]) -> int:
    """The command lines' shared run: refuse a directory without package.mo and unknown platforms
    (status 2) before any work, then ``build(platforms)``, then one line per outcome (status 1 when
    any failed)."""
    if not (library / "package.mo").is_file():
        print(f"error: {library} holds no package.mo; give the Modelica package directory", file=sys.stderr)
        return 2
    try:
        platforms = parse_platforms(platforms_text)
    except BuildError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    try:
        outcomes = build(platforms)
    except BuildError as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    return report(outcomes)


def main(argv: list[str] | None = None) -> int:
    """``python -m modelica_compiler``: the exit status."""
    parser = argparse.ArgumentParser(prog="python -m modelica_compiler",
                                     description="Compile Modelica classes to FMI 2.0 FMUs (Model Exchange and "
                                                 "Co-Simulation).")
    parser.add_argument("library", type=Path, help="Modelica package directory (holding package.mo)")
    parser.add_argument("targets", nargs="+", type=parse_target, help="classes to compile (or NAME=Class)")
    add_build_options(parser, Path("fmus"))
    parser.add_argument("--library-path", type=Path, action="append", default=[],
                        help="a directory holding packages the library uses (repeatable)")
    parser.add_argument("--author", default=Producer.author, help="modelDescription's author")
    parser.add_argument("--model-version", default=Producer.version, help="modelDescription's version")
    parser.add_argument("--license", default=Producer.license, help="the model's license (SPDX)")
    args = parser.parse_args(argv)
    producer = Producer(author=args.author, version=args.model_version, license=args.license)
    return run_build(args.library, args.platforms, lambda platforms: build_all(
        list(args.targets), args.library, args.output, args.compiler, platforms, producer=producer,
        library_path=tuple(args.library_path)))
