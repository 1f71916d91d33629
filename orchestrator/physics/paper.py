"""Results the paper reports, kept as data so our tables can print them beside ours.

Tables 2 and 3 of Arasteh and Assadian (2022): energy [J] used over 2 s by each actuator and
parameter set, for the 10 kN step (Table 2) and the 10 kN/s ramp saturating at 10 kN (Table 3).
"""

from __future__ import annotations

PAPER_ENERGY_J = {
    "step": {
        "EMB": {"initial": 15.5, "paper_tf": 2.73, "paper_nl": 1.69},
        "EWB": {"initial": 60.13, "paper_tf": 1.91, "paper_nl": 2.14},
        "EHB": {"initial": 109.73, "paper_tf": 44.36, "paper_nl": 29.70},
    },
    "ramp": {
        "EMB": {"initial": 5.14, "paper_tf": 2.17, "paper_nl": 1.41},
        "EWB": {"initial": 18.06, "paper_tf": 0.83, "paper_nl": 0.82},
        "EHB": {"initial": 174.42, "paper_tf": 128.67, "paper_nl": 89.72},
    },
}
"""Table 2 (step) and Table 3 (ramp) [J]."""

def paper_energy(scenario: str, actuator: str, parameter_set: str) -> float | None:
    """The paper's energy [J] for one cell of Tables 2-3, or None where it gives none."""
    return PAPER_ENERGY_J.get(scenario, {}).get(actuator, {}).get(parameter_set)
