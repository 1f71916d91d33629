"""The paper's 18 energies (Tables 2-3) and what one closed loop of each says beyond its energy.

A cell is (scenario, actuator, Table 1 set). ``CellRun`` keeps, besides the metrics, what explains an
energy: the copper and viscous losses of a motor actuator (R_m I^2, D_m omega^2 integrated; the rest
is friction, the energy stored in the caliper and the inductance), the time the build valve or the
current limit saturates, and the EHB's cylinder-pressure settling.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from orchestrator import ACTUATORS
from orchestrator.control.discrete import CURRENT_LIMIT
from orchestrator.loop.metrics import SETTLING_BAND, metrics
from orchestrator.physics.paper import paper_energy
from orchestrator.physics.parameters import PARAMETER_SETS, check_values, parameter_set
from orchestrator.studies.reproduction.runs import DEFAULT, Choices, run_choice

SCENARIO_NAMES = ("step", "ramp")
CELLS = tuple((sc, a, s) for sc in SCENARIO_NAMES for a in ACTUATORS for s in PARAMETER_SETS)
"""The 18 cells of Tables 2-3: (scenario, actuator, set)."""
SET_LABELS = {"initial": "initial", "paper_tf": "TF-based", "paper_nl": "nonlinear"}
SATURATED = 0.999
"""A limited signal counts as saturated above this fraction of its limit."""


@dataclass(frozen=True)
class CellRun:
    """One cell's closed loop under one ``Choices``: energies [J], times [s], peaks."""

    scenario: str
    actuator: str
    set_name: str
    E_usage_J: float
    max_power_W: float
    settling_s: float
    overshoot_pct: float
    copper_J: float = float("nan")
    """Motor actuators: integral of R_m I_m^2 [J]."""
    viscous_J: float = float("nan")
    """Motor actuators: integral of D_m omega_m^2 [J]."""
    peak_current_A: float = float("nan")
    """Motor actuators: max |I_m| [A]."""
    saturated_s: float = 0.0
    """Time [s] the current demand (EMB/EWB) or the build valve (EHB) sits at its limit."""
    undershoot: bool = False
    """Motor actuators: voltage and current both go negative during the run."""
    pressure_settling_s: float = float("nan")
    """EHB: last time [s] P_cyl is outside +/-2 % of its final value."""
    after_settling_J: float = float("nan")
    """Energy [J] used after the settling time (nan if the run never settles)."""

    @property
    def paper_J(self) -> float:
        return paper_energy(self.scenario, self.actuator, self.set_name)

    @property
    def ratio(self) -> float:
        """Ours over the paper's energy."""
        return self.E_usage_J / self.paper_J

    def as_dict(self) -> dict:
        return asdict(self)


def _last_outside(t: np.ndarray, x: np.ndarray, final: float) -> float:
    outside = np.abs(x - final) > SETTLING_BAND * abs(final)
    if outside[-1]:
        return float("inf")
    return float(t[np.nonzero(outside)[0][-1] + 1]) if outside.any() else 0.0


def run_cell(scenario: str, actuator: str, set_name: str, choices: Choices = DEFAULT) -> CellRun:
    """Run one cell under ``choices`` and measure it (see ``CellRun``)."""
    result = run_choice(actuator, set_name, scenario, choices)
    m = metrics(result)
    f = result.frame
    t = f["time [s]"].to_numpy()
    h = float(t[1] - t[0])
    energy = f["E_usage [J]"].to_numpy()
    settled = np.searchsorted(t, m.settling_time_s) if np.isfinite(m.settling_time_s) else None
    base = dict(scenario=scenario, actuator=actuator, set_name=set_name, E_usage_J=m.E_usage_J,
                max_power_W=m.max_power_W, settling_s=m.settling_time_s, overshoot_pct=m.overshoot_pct,
                after_settling_J=float(energy[-1] - energy[settled]) if settled is not None else float("nan"))
    if actuator == "EHB":
        P = f["P_cyl [Pa]"].to_numpy()
        u_b = f["u_b [1]"].to_numpy()
        return CellRun(**base, saturated_s=float(np.sum(u_b >= SATURATED) * h),
                       pressure_settling_s=_last_outside(t, P, float(P[-1])))
    p = check_values(actuator, parameter_set(actuator, set_name) | dict(choices.params))
    current = f["I_m [A]"].to_numpy()
    omega = f["omega_m [rad/s]"].to_numpy()
    demand = f["I_ref [A]"].to_numpy()
    trapezoid = lambda y: float(np.sum((y[1:] + y[:-1]) / 2) * h)  # noqa: E731
    return CellRun(**base, copper_J=p["R_m"] * trapezoid(current**2), viscous_J=p["D_m"] * trapezoid(omega**2),
                   peak_current_A=float(np.max(np.abs(current))),
                   saturated_s=float(np.sum(np.abs(demand) >= SATURATED * CURRENT_LIMIT) * h),
                   undershoot=bool(f["V_in [V]"].min() < 0 and current.min() < 0))


def run_cells(choices: Choices = DEFAULT, cells=CELLS, progress=None) -> list[CellRun]:
    """``run_cell`` for each of ``cells`` (default the 18); ``progress(i, n)`` after each."""
    out = []
    for i, cell in enumerate(cells):
        out.append(run_cell(*cell, choices))
        if progress:
            progress(i + 1, len(cells))
    return out
