"""The paper's closed-loop metrics (Section 2.3.2) from a closed-loop run's DataFrame.

Power is the paper's: V_in I_m for the EMB and EWB, the valve losses of Eqs 25a-b for the EHB.
``E_usage`` is the plant's integral of that power over the run (regenerated power, V I < 0,
is credited, as the paper's definition implies); ``E_drawn`` counts only the energy drawn from the
supply (negative power not credited). The tables (Tables 2-3) are compared with E_usage.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from orchestrator.loop.frame import ClosedLoopRun

SETTLING_BAND = 0.02
"""Settling band: +/-2 % of the final reference."""


@dataclass(frozen=True)
class Metrics:
    E_usage_J: float
    """Energy over the run [J], regenerated energy credited."""
    E_drawn_J: float
    """Energy drawn from the supply [J], regenerated energy not credited."""
    max_power_W: float
    settling_time_s: float
    """Last time [s] the force is outside +/-2 % of the final reference; inf if still outside at the end."""
    overshoot_pct: float
    """(max F_cl - target) / target * 100, at least 0."""


def metrics(result: ClosedLoopRun) -> Metrics:
    """The metrics of one run (a failed run raises before it has a frame, so there is none)."""
    f: pd.DataFrame = result.frame
    t = f["time [s]"].to_numpy()
    F = f["F_cl [N]"].to_numpy()
    target = result.scenario.target
    outside = np.abs(F - target) > SETTLING_BAND * target
    if outside[-1]:
        settling = math.inf
    elif outside.any():
        settling = float(t[np.nonzero(outside)[0][-1] + 1])
    else:
        settling = 0.0
    power = f["P_usage [W]"].to_numpy()
    return Metrics(E_usage_J=float(f["E_usage [J]"].iloc[-1]),
                   E_drawn_J=_energy_drawn(result),
                   max_power_W=float(np.max(power)),
                   settling_time_s=settling,
                   overshoot_pct=max(0.0, (float(np.max(F)) - target) / target * 100))


def _energy_drawn(result: ClosedLoopRun) -> float:
    """Integral of max(P, 0) [J].

    EMB/EWB: V_in is held over each sample and I_m is continuous, so each interval carries
    V_k (I_k + I_k+1)/2 h; intervals with a negative product return energy and count zero.
    EHB: the valve losses are never negative, so this is E_usage.
    """
    f = result.frame
    if result.actuator == "EHB":
        return float(f["E_usage [J]"].iloc[-1])
    t = f["time [s]"].to_numpy()
    V = f["V_in [V]"].to_numpy()[:-1]
    I = f["I_m [A]"].to_numpy()
    energy = V * (I[:-1] + I[1:]) / 2 * np.diff(t)
    return float(np.sum(np.maximum(energy, 0.0)))
