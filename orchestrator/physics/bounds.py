"""Physical lower bounds on the energy of a brake application, to check reported energies against.

To reach a clamp force F the motor must turn through theta(F); viscous friction D_m alone then
dissipates at least D_m theta^2 / T when the travel takes T seconds (constant speed minimizes the
integral of D_m omega^2 for a given angle). Copper, Coulomb and LuGre losses only add to it, and the
spring energy stored in the caliper is not returned within the test, so any reported E_usage below
this bound contradicts the model equations and parameters it was computed with.
"""

from __future__ import annotations

import math
from typing import Mapping

from orchestrator.physics.parameters import check_values


def motor_angle_for_force(actuator: str, params: Mapping[str, float], force: float, *,
                          checked: bool = False) -> float:
    """Motor angle [rad] from rest to clamp force ``force`` [N] (quasi-static, rigid shaft for the EWB).

    ``params`` are completed and checked (check_values) unless ``checked`` says they already are."""
    _require_motor(actuator)
    p = dict(params) if checked else check_values(actuator, dict(params))
    N = p["N_s"] * p["N_p"]
    if actuator == "EMB":
        return (p["x_0"] + force / p["K_cal"]) / N
    travel = (p["x_0"] + force / p["K_cal"]) / math.tan(p["alpha"])
    return travel / (N * math.cos(p["alpha"]))


def minimum_viscous_energy(actuator: str, params: Mapping[str, float], force: float, duration: float) -> float:
    """Least energy [J] that D_m dissipates while the motor reaches ``force`` [N] within ``duration`` [s]."""
    _require_motor(actuator)
    p = check_values(actuator, dict(params))
    theta = motor_angle_for_force(actuator, p, force, checked=True)
    return p["D_m"] * theta**2 / duration


def _require_motor(actuator: str) -> None:
    """ValueError unless ``actuator`` is motor-driven (the bound needs a motor angle)."""
    if actuator not in ("EMB", "EWB"):
        raise ValueError(f"the viscous bound applies to the motor-driven EMB and EWB, not {actuator!r}")
