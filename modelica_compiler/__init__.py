"""FMI 2.0 FMUs (Model Exchange and Co-Simulation) from Modelica models.

Two back ends: OpenModelica's buildModelFMU where omc is installed, and an embedded one that
needs only the registries: rumoca flattens, then this package matches and sorts the equations,
solves them with sympy, generates C and links it with a shared FMI 2.0 runtime and CVODE.
"""

from modelica_compiler.sources import RUNTIME_DIR

__all__ = ["RUNTIME_DIR"]
