"""BrakeByWire orchestrator: the actuators' closed loops, their controllers and the paper's optimizations.

In layers, each importing only those below it (import-linter contracts in pyproject.toml):
``bench`` > ``studies`` > ``loop`` > ``fmi`` > ``control`` > ``physics`` | ``library`` > ``errors`` |
``paths``. The FMUs are compiled by the separate package ``modelica_compiler`` (``fmi.build``).

Every physical quantity is in SI units; names follow the paper's notation
(Arasteh and Assadian, Energies 15 (2022) 634).
"""

ACTUATORS = ("EHB", "EMB", "EWB")
"""The actuators, as every layer names them."""
