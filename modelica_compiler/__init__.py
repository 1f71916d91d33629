"""A Modelica-to-FMU compiler: FMI 2.0 FMUs (Model Exchange and Co-Simulation) from Modelica classes.

Two back ends: OpenModelica's buildModelFMU where omc is installed, and an embedded one that needs
only the registries: rumoca flattens (the front end), then this package matches and sorts the
equations, solves them with sympy, generates C and links it with a shared FMI 2.0 runtime and CVODE.

The public API::

    from modelica_compiler import compile_fmu
    fmu = compile_fmu("path/to/MyLibrary", "MyLibrary.Examples.Model", "fmus", platforms=(LINUX64,))

``build_fmus``/``build_all`` build several ``Target`` s at once, rebuilding only what changed; a
``Producer`` says who made the FMUs (modelDescription's author, version, license, and the project's
own sections of documentation/index.html). What cannot be compiled correctly is refused with a
``BuildError`` naming the class, the construct and what to do. The package imports nothing of the
projects that use it.
"""
from modelica_compiler.build import COMPILERS, Outcome, Target, build_all, build_fmus, build_target, compile_fmu
from modelica_compiler.errors import BuildError
from modelica_compiler.platforms import DEFAULT_PLATFORMS, LINUX64, WIN64, Platform, parse_platforms
from modelica_compiler.producer import DEFAULT_PRODUCER, Producer
from modelica_compiler.sources import RUNTIME_DIR

__all__ = ["COMPILERS", "DEFAULT_PLATFORMS", "DEFAULT_PRODUCER", "LINUX64", "RUNTIME_DIR", "WIN64", "BuildError",
           "Outcome", "Platform", "Producer", "Target", "build_all", "build_fmus", "build_target", "compile_fmu",
           "parse_platforms"]
