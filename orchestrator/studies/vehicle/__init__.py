"""The actuators with the one-wheel vehicle in the loop (issue 15).

- ``roads``: Burckhardt's tyre-road friction law and its road presets (the one definition; the
  Modelica presets in ``BrakeByWire.Vehicle.Roads`` are held to it by a test).
- ``reference``: the Python reference of actuator + one-wheel vehicle (the oracle of the corner FMUs).

Kept import-light on purpose: ``orchestrator.physics.parameters`` reads the dry-asphalt row from ``roads``.
"""
