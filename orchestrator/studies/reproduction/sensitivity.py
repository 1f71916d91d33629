"""Every open choice of the paper, this project's value and source, and how much each of the 18
energies moves when it takes another plausible value."""

from __future__ import annotations

import math
from dataclasses import dataclass

from orchestrator import ACTUATORS
from orchestrator.control import cascade
from orchestrator.control.discrete import CONTROL_RATE, EHB_DEADBAND
from orchestrator.errors import ClosedLoopFailure
from orchestrator.control.youla import DesignError
from orchestrator.physics.parameters import parameters
from orchestrator.studies.reproduction.cells import CELLS, CellRun, run_cell
from orchestrator.studies.reproduction.runs import Choices

_J_M_INITIAL = parameters("EMB")["J_m"].value


def _lugre_stiffness(sigma_0: float) -> dict[str, float]:
    """sigma_0 [N m/rad] with sigma_1 kept critically damped, 2 sqrt(sigma_0 J_m) (our default's rule)."""
    return {"sigma_0": sigma_0, "sigma_1": 2 * math.sqrt(sigma_0 * _J_M_INITIAL)}


@dataclass(frozen=True)
class OpenChoice:
    """One constant or design choice the paper leaves open, with the values we try for it."""

    name: str
    actuators: tuple[str, ...]
    ours: str
    source: str
    alternatives: tuple[tuple[str, Choices], ...]
    """(label, choices) of each plausible other value."""


def _p(**values: float) -> Choices:
    return Choices(params=values)


OPEN_CHOICES = (
    OpenChoice("x_0 (EMB clearance)", ("EMB",), "0.15 mm",
               "the first author's model, in code commented out there",
               (("0", _p(x_0=0.0)), ("0.3 mm", _p(x_0=0.3e-3)))),
    OpenChoice("clearance handling (EMB)", ("EMB",), "approach at 2 mm/s, force loop from first contact (ours)",
               "this project (the paper's Fig. 3 cascade has no such mode)",
               (("force loop from t = 0 (the paper's loop)", Choices(approach=False)),)),
    OpenChoice("friction feed-forward (EMB, EWB)", ("EMB", "EWB"), "on: the Stribeck level of Eq 10a, scaled by the force error",
               "this project (the paper's cascade has none)",
               (("off", Choices(friction_feedforward=False)),)),
    OpenChoice("x_0 (EHB clearance)", ("EHB",), "0.15 mm", "estimate: the EMB's",
               (("0", _p(x_0=0.0)), ("0.3 mm", _p(x_0=0.3e-3)))),
    OpenChoice("x_0 (EWB clearance)", ("EWB",), "0", "Eqs 9e, 9g carry none",
               (("0.05 mm", _p(x_0=0.05e-3)),)),
    OpenChoice("P_in", ("EHB",), "10 MPa", "estimate (supplies run 8-16 MPa)",
               (("8 MPa", _p(P_in=8e6)), ("16 MPa", _p(P_in=16e6)))),
    OpenChoice("LuGre sigma_0 (sigma_1 critically damped)", ("EMB", "EWB"), "1e3 N m/rad", "estimate (bristle mode 300 Hz)",
               (("5e2", Choices(params=_lugre_stiffness(5e2))), ("2e3", Choices(params=_lugre_stiffness(2e3))))),
    OpenChoice("LuGre omega_s", ("EMB", "EWB"), "0.5 rad/s", "estimate",
               (("0.1 rad/s", _p(omega_s=0.1)), ("2 rad/s", _p(omega_s=2.0)))),
    OpenChoice("W_1 (Eq 21b)", ("EMB", "EWB"), f"{cascade.ORIGIN_RATIO:g} omega_n2", "ours; the paper: 'not affecting the bandwidth'",
               (("0.1 omega_n2", Choices(ratios={"W_1": 0.1})), ("0.4 omega_n2", Choices(ratios={"W_1": 0.4})))),
    OpenChoice("W_2 (Eq 21a)", ("EMB", "EWB"), f"{cascade.SPEED_FILTER_RATIO:g} omega_n2", "ours",
               (("3 omega_n2", Choices(ratios={"W_2": 3.0})), ("10 omega_n2", Choices(ratios={"W_2": 10.0})))),
    OpenChoice("W_3 (Eq 23)", ("EMB", "EWB"), f"{cascade.FORCE_FILTER_RATIO:g} omega_n3", "ours",
               (("5 omega_n3", Choices(ratios={"W_3": 5.0})), ("20 omega_n3", Choices(ratios={"W_3": 20.0})))),
    OpenChoice("EHB filter (Eq 19's extra pole)", ("EHB",), f"{cascade.EHB_FILTER_RATIO:g} omega_n", "ours",
               (("5 omega_n", Choices(ratios={"W_EHB": 5.0})), ("20 omega_n", Choices(ratios={"W_EHB": 20.0})))),
    OpenChoice("b_p", ("EHB",), "2e3 N s/m", "estimate (damping ratio 0.1)",
               (("1e3", _p(b_p=1e3)), ("4e3", _p(b_p=4e3)))),
    OpenChoice("S_d", ("EHB",), "4e-7 m2", "estimate (as S_b)",
               (("2e-7", _p(S_d=2e-7)), ("8e-7", _p(S_d=8e-7)))),
    OpenChoice("rho", ("EHB",), "850 kg/m3", "estimate (oil; brake fluid about 1040)",
               (("750", _p(rho=750.0)), ("1040", _p(rho=1040.0)))),
    OpenChoice("beta_hf", ("EHB",), "1.4e9 Pa", "estimate (oil)",
               (("1.0e9", _p(beta_hf=1.0e9)), ("1.8e9", _p(beta_hf=1.8e9)))),
    OpenChoice("sample rate", ACTUATORS, f"{CONTROL_RATE / 1e3:g} kHz", "ours (the paper's controllers are continuous)",
               (("10 kHz", Choices(rate=10e3)), ("40 kHz", Choices(rate=40e3)))),
    OpenChoice("dead band (EHB)", ("EHB",), f"{EHB_DEADBAND:g} N", "ours (Fig. 5 shows one, no width)",
               (("50 N", Choices(deadband=50.0)), ("200 N", Choices(deadband=200.0)))),
)
"""The open choices of the issue's list, in its order."""


@dataclass(frozen=True)
class SensitivityRow:
    """One alternative value of one open choice: the change of each cell it applies to, ours under
    it over ours under the defaults, minus one (None: the cell does not depend on it; nan: the run
    failed, ``failures`` says why)."""

    choice: str
    label: str
    change: dict[tuple[str, str, str], float | None]
    failures: dict[tuple[str, str, str], str]


def sensitivity(baseline: list[CellRun], choices=OPEN_CHOICES, progress=None) -> list[SensitivityRow]:
    """The sensitivity table against ``baseline`` (the 18 cells under the defaults)."""
    base = {(r.scenario, r.actuator, r.set_name): r.E_usage_J for r in baseline}
    todo = [(c, label, alt) for c in choices for label, alt in c.alternatives]
    n = sum(len([k for k in CELLS if k[1] in c.actuators]) for c, _, _ in todo)
    done = 0
    rows = []
    for c, label, alt in todo:
        change, failures = {}, {}
        for cell in CELLS:
            if cell[1] not in c.actuators:
                change[cell] = None
                continue
            try:
                change[cell] = run_cell(*cell, alt).E_usage_J / base[cell] - 1
            except (ClosedLoopFailure, DesignError) as err:
                change[cell], failures[cell] = math.nan, str(err).splitlines()[0][:120]
            done += 1
            if progress:
                progress(done, n)
        rows.append(SensitivityRow(c.name, label, change, failures))
    return rows

