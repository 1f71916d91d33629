"""`make fmus`: BrakeByWire's FMUs, built through :mod:`modelica_compiler`'s API.

The targets (the actuators, their controllers, the reference source and the vehicle corners) and
the ``PRODUCER`` that says who made them: the project's version and license (pyproject.toml), Table 1's
parameter sets and the project's checks on every FMU's documentation page
(:mod:`orchestrator.fmi.documentation`). The same functions as the compiler's, with the library,
producer and library path preset.

Command line: ``python -m orchestrator.fmi.build [--compiler auto|embedded|omc] [--platforms linux64,win64]
[NAME=Class ...]``; without targets it builds those of ``make fmus``.
"""
from __future__ import annotations

import argparse
import sys
import tomllib
from pathlib import Path

from modelica_compiler import DEFAULT_PLATFORMS, Outcome, Platform, Producer, Target
from modelica_compiler import build_all as compiler_build_all
from modelica_compiler import build_fmus as compiler_build_fmus
from modelica_compiler import build_target as compiler_build_target
from modelica_compiler.cli import add_build_options, parse_target, run_build
from orchestrator.fmi import documentation, records
from orchestrator.paths import FMU_DIRECTORY, MODELICA_DIRECTORY, PACKAGE_DIRECTORY

ACTUATOR_LIBRARY = MODELICA_DIRECTORY / "BrakeByWire"
"""The Modelica package directory of BrakeByWire."""
ACTUATOR_TARGETS = (
    Target("EHB", "BrakeByWire.Actuators.EHB"),
    Target("EMB", "BrakeByWire.Actuators.EMB"),
    Target("EWB", "BrakeByWire.Actuators.EWB"),
)
CONTROLLER_TARGETS = (
    Target("EMBController", "BrakeByWire.ClosedLoop.Controllers.EMBController"),   # MotorController, EMB design
    Target("EWBController", "BrakeByWire.ClosedLoop.Controllers.EWBController"),   # MotorController, EWB design
    Target("EHBController", "BrakeByWire.ClosedLoop.Controllers.EHBController"),
    Target("ForceReference", "BrakeByWire.Control.ForceReference"),     # F_ref of the scenarios, for SSP
)
"""The controllers as FMUs, one per actuator, whose default parameters are the cascade designed for its
Table 1 initial set (orchestrator.fmi.records; other sets: orchestrator.fmi.controllers, or the .ssv
files of `make ssp`), and the reference signal source."""
VEHICLE_TARGETS = (
    Target("EHBCorner", "BrakeByWire.Vehicle.EHBCorner"),
    Target("EMBCorner", "BrakeByWire.Vehicle.EMBCorner"),
    Target("EWBCorner", "BrakeByWire.Vehicle.EWBCorner"),
)
"""Each actuator braking the one-wheel vehicle (its inputs, outputs and parameters plus the vehicle's)."""
DEFAULT_TARGETS = ACTUATOR_TARGETS + CONTROLLER_TARGETS + VEHICLE_TARGETS
"""The FMUs the loops, studies and their tests use."""
CLOSED_LOOP_TARGETS = (
    Target("EMBClosedLoop", "BrakeByWire.ClosedLoop.EMBClosedLoop"),
    Target("EWBClosedLoop", "BrakeByWire.ClosedLoop.EWBClosedLoop"),
    Target("EHBClosedLoop", "BrakeByWire.ClosedLoop.EHBClosedLoop"),
)
"""The paper's closed loops, each one FMU for users' tools (its reference and design are parameters).
Not in DEFAULT_TARGETS: nothing of the orchestrator runs them, and the test suite's own builds stay
those the loops need (tests/test_closed_loop_models.py checks these in fmus/)."""
MAKE_FMUS_TARGETS = DEFAULT_TARGETS + CLOSED_LOOP_TARGETS
"""What ``make fmus`` builds."""

PYPROJECT = PACKAGE_DIRECTORY.parent / "pyproject.toml"
_PROJECT = tomllib.loads(PYPROJECT.read_text())["project"] if PYPROJECT.is_file() else {}
PRODUCER = Producer(
    name="brakebywire",
    author="BrakeByWire contributors",
    version=_PROJECT.get("version", "unknown"),
    copyright="Copyright (c) BrakeByWire contributors",
    license=_PROJECT.get("license", {}).get("text", "MIT"),
    sections=documentation.sections,
    checks=documentation.CHECKS,
    inputs=tuple(p for p in (PACKAGE_DIRECTORY / "physics" / "parameters.py", PYPROJECT) if p.is_file()),
)
"""Who makes BrakeByWire's FMUs: the modelDescription attributes and the documentation page's sections.
The page's Table 1 is read from orchestrator.physics.parameters, so a change there rebuilds the FMUs."""
LIBRARY_PATH = (MODELICA_DIRECTORY,)
"""Other libraries built here (the tests' models) may use BrakeByWire's classes."""


def build_target(target: Target, library: Path, output_dir: Path, compiler: str,
                 platforms: tuple[Platform, ...] = DEFAULT_PLATFORMS) -> Outcome:
    """:func:`modelica_compiler.build_target` with BrakeByWire's producer and library path."""
    return compiler_build_target(target, library, output_dir, compiler, platforms, producer=PRODUCER,
                                 library_path=LIBRARY_PATH)


def build_all(targets: list[Target], library: Path, output_dir: Path, requested_compiler: str,
              platforms: tuple[Platform, ...] = DEFAULT_PLATFORMS) -> list[Outcome]:
    """:func:`modelica_compiler.build_all` with BrakeByWire's producer and library path."""
    return compiler_build_all(targets, library, output_dir, requested_compiler, platforms, producer=PRODUCER,
                              library_path=LIBRARY_PATH)


def build_fmus(targets: list[Target], library: Path, output_dir: Path, requested_compiler: str = "embedded",
               platforms: tuple[Platform, ...] = DEFAULT_PLATFORMS) -> dict[str, Path]:
    """:func:`modelica_compiler.build_fmus` with BrakeByWire's producer and library path."""
    return compiler_build_fmus(targets, library, output_dir, requested_compiler, platforms, producer=PRODUCER,
                               library_path=LIBRARY_PATH)


def main(argv: list[str] | None = None) -> int:
    """`make fmus`."""
    parser = argparse.ArgumentParser(prog="python -m orchestrator.fmi.build",
                                     description="Build BrakeByWire's FMI 2.0 FMUs (Model Exchange and Co-Simulation).")
    parser.add_argument("targets", nargs="*", type=parse_target,
                        help="NAME=Modelica.Class pairs (default: the actuators, controllers, reference, corners and closed loops)")
    add_build_options(parser, FMU_DIRECTORY)
    parser.add_argument("--library", type=Path, default=ACTUATOR_LIBRARY,
                        help="Modelica package directory (holding package.mo)")
    args = parser.parse_args(argv)
    targets = list(args.targets) or list(MAKE_FMUS_TARGETS)
    if any(t.class_name.startswith("BrakeByWire.ClosedLoop.") for t in targets):
        problems = records.record_problems(args.library / "ClosedLoop")
        for problem in problems:                      # refused before a compiler runs: it would say less
            print(f"error: {problem}", file=sys.stderr)
        if problems:
            return 1
    return run_build(args.library, args.platforms, lambda platforms: build_all(
        targets, args.library, args.output, args.compiler, platforms))

if __name__ == "__main__":
    sys.exit(main())
