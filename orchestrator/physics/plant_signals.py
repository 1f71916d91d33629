"""The plant's signals: (name, unit) of each actuator's inputs and outputs.

One description for every plant: the reference equations (``orchestrator.physics.reference``), the
plant FMUs, and the closed-loop frame (``orchestrator.loop.frame``) that records them.
"""

from __future__ import annotations

from orchestrator import ACTUATORS

_MOTOR_INPUTS = (("V_in", "V"),)
_MOTOR_OUTPUTS = (("F_cl", "N"), ("P_usage", "W"), ("E_usage", "J"), ("I_m", "A"), ("omega_m", "rad/s"))
PLANT_SIGNALS = {
    "EHB": {"inputs": (("u_b", "1"), ("u_d", "1")),
            "outputs": (("F_cl", "N"), ("P_usage", "W"), ("E_usage", "J"), ("P_cyl", "Pa"))},
    "EMB": {"inputs": _MOTOR_INPUTS, "outputs": _MOTOR_OUTPUTS},
    "EWB": {"inputs": _MOTOR_INPUTS, "outputs": _MOTOR_OUTPUTS},
}
"""(name, unit) of each actuator's plant inputs (build and dump valve openings, or motor voltage)
and outputs (clamp force, power and energy of Eqs 25-26, the measured motor current and speed or the
cylinder pressure)."""


def plant_units(actuator: str, which: str) -> tuple[tuple[str, str], ...]:
    """(name, unit) of the plant's 'inputs' or 'outputs' of ``actuator``; ValueError for an unknown actuator."""
    if actuator not in ACTUATORS:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
    return PLANT_SIGNALS[actuator][which]
