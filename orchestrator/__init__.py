"""BrakeByWire orchestrator: parameters, reference models, FMU build, controllers and optimization.

Every physical quantity is in SI units; names follow the paper's notation
(Arasteh and Assadian, Energies 15 (2022) 634).
"""

ACTUATORS = ("EHB", "EMB", "EWB")
