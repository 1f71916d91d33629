"""The paper's statements about its responses (Section 3, beside Figures 8-10, and its conclusion),
each beside what our closed loops give.

The figures themselves are not in the text we hold; the statements are quoted in our words. Each
``Statement`` holds the paper's claim, our measurement (from ``cells.CellRun``s of the default or
another ``Choices``) and whether it holds.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np
import scipy.signal as sg

from orchestrator import ACTUATORS
from orchestrator.control.cascade import BANDWIDTHS_HZ, design
from orchestrator.loop.metrics import SETTLING_BAND
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set
from orchestrator.studies.reproduction.cells import CellRun

PAPER_SETTLING_S = {"EHB": {"initial": 0.5, "paper_tf": 0.3, "paper_nl": 0.2},
                    "EMB": {"initial": 0.2, "paper_tf": 0.2, "paper_nl": 0.2},
                    "EWB": {"initial": 0.5}}
"""Section 3: the EHB's clamp force settles in 0.5 s (initial), about 0.3 s (TF) and 0.2 s (NL); the
EMB's responses are "about the same" and reach steady state around 0.2 s; the EWB's initial set in
around 0.5 s. (The paper gives no number for the optimized EWB sets.)"""
PAPER_EWB_SATURATION_S = 0.3
"""Section 3: the initial EWB's current is saturated for around 0.3 s."""
PAPER_EHB_LEAD_S = (0.1, 0.2)
"""Section 3: the EHB responds at least 0.1-0.2 s faster than the EMB and EWB."""
PAPER_EHB_PRESSURE_S = 0.3
"""Section 3: the initial EHB's cylinder pressure reaches steady state around 0.3 s (as Zhao et al.)."""
PAPER_CONCLUSION_PCT = {"EHB": 10.0, "EMB": 3.0, "EWB": 20.0}
"""Conclusions: energy reduced to around 10 % (EHB), 3 % (EMB) and 20 % (EWB) of the initial sets."""


@dataclass(frozen=True)
class Statement:
    """One claim of the paper beside ours."""

    key: str
    paper: str
    ours: str
    holds: bool
    note: str = ""


def designed_settling(actuator: str, set_name: str = "initial") -> tuple[float, float]:
    """(first entry into, last exit from) +/-2 % [s] of the designed outer loop T's linear step response.

    Every set of an actuator gets the same T (the paper's fixed 2 Hz Butterworth with its filters),
    so without saturation and friction every set would settle alike."""
    T = design(actuator, parameter_set(actuator, set_name)).loops[-1].T
    t = np.linspace(0.0, 2.0, 20001)
    _, y = sg.step(sg.ZerosPolesGain(T.zeros, T.poles, T.gain), T=t)
    inside = np.abs(y - 1.0) <= SETTLING_BAND
    outside = ~inside
    return float(t[np.argmax(inside)]), float(t[np.nonzero(outside)[0][-1] + 1])


def _cell(runs: list[CellRun], scenario: str, actuator: str, set_name: str) -> CellRun:
    return next(r for r in runs if (r.scenario, r.actuator, r.set_name) == (scenario, actuator, set_name))


def reductions(energies: Mapping[str, Mapping[str, Mapping[str, float]]]) -> dict[str, dict[str, float]]:
    """Energy of each optimized set as a percentage of the initial set's, per scenario and actuator."""
    return {f"{sc} {s}": {a: 100 * energies[sc][a][s] / energies[sc][a]["initial"] for a in ACTUATORS}
            for sc in energies for s in ("paper_tf", "paper_nl")}


def statements(runs: list[CellRun]) -> list[Statement]:
    """The paper's response statements checked against ``runs`` (the 18 cells of one ``Choices``)."""
    step = {(r.actuator, r.set_name): r for r in runs if r.scenario == "step"}
    ts = lambda a, s: step[a, s].settling_s  # noqa: E731
    fmt = lambda a, sets=PARAMETER_SETS: " / ".join(f"{ts(a, s):.3f}" for s in sets)  # noqa: E731
    out = []
    band = 0.15
    for a, claims in PAPER_SETTLING_S.items():
        sets = tuple(claims)
        paper = " / ".join(f"{v:g}" for v in claims.values())
        holds = all(abs(ts(a, s) / v - 1) <= band for s, v in claims.items())
        entry, last = designed_settling(a)
        out.append(Statement(f"{a} settling", f"{a} clamp force settles in about {paper} s ({', '.join(sets)})",
                             f"{fmt(a, sets)} s", holds,
                             f"the designed {BANDWIDTHS_HZ[a][-1]:g} Hz loop T alone enters +/-2 % at "
                             f"{entry:.3f} s and leaves it last at {last:.3f} s, the same T for every set"))
    emb = [ts("EMB", s) for s in PARAMETER_SETS]
    spread = max(emb) / min(emb) - 1
    out.append(Statement("EMB alike", "EMB responses about the same for all sets (same bandwidth)",
                         f"settling spread {100 * spread:.0f} % ({fmt('EMB')} s)", spread <= band))
    emb_i = step["EMB", "initial"]
    out.append(Statement("EMB saturation", "the initial EMB's current reaches its 25 A limit",
                         f"peak current {emb_i.peak_current_A:.1f} A, demand at the limit {emb_i.saturated_s:.3f} s",
                         emb_i.saturated_s > 0))
    ewb_i = step["EWB", "initial"]
    out.append(Statement("EWB saturation", f"the initial EWB's current saturated for about {PAPER_EWB_SATURATION_S:g} s",
                         f"demand at the 25 A limit for {ewb_i.saturated_s:.3f} s (peak current {ewb_i.peak_current_A:.1f} A)",
                         abs(ewb_i.saturated_s / PAPER_EWB_SATURATION_S - 1) <= band))
    order = ts("EWB", "paper_nl") < ts("EWB", "paper_tf") < ts("EWB", "initial")
    out.append(Statement("EWB order", "EWB: the nonlinear set responds faster than the TF-based and the initial",
                         f"{fmt('EWB')} s (initial / TF / NL)", order))
    os_ = step["EWB", "paper_nl"].overshoot_pct < step["EWB", "paper_tf"].overshoot_pct
    out.append(Statement("EWB overshoot", "EWB: the nonlinear set overshoots slightly less than the TF-based",
                         f"{step['EWB', 'paper_nl'].overshoot_pct:.2f} % against {step['EWB', 'paper_tf'].overshoot_pct:.2f} %",
                         os_))
    under = all(step["EWB", s].undershoot for s in PARAMETER_SETS)
    out.append(Statement("EWB undershoot", "EWB: voltage and current undershoot (go negative) for every set",
                         ", ".join(f"{s}: {'yes' if step['EWB', s].undershoot else 'no'}" for s in PARAMETER_SETS),
                         under))
    ehb = step["EHB", "initial"]
    out.append(Statement("EHB pressure", f"initial EHB: cylinder pressure steady at about {PAPER_EHB_PRESSURE_S:g} s, "
                         f"clamp force at {PAPER_SETTLING_S['EHB']['initial']:g} s",
                         f"pressure {ehb.pressure_settling_s:.3f} s, clamp force {ehb.settling_s:.3f} s",
                         abs(ehb.pressure_settling_s / PAPER_EHB_PRESSURE_S - 1) <= band,
                         "the pad follows the pressure within milliseconds (pad mode sqrt(K_cal/m_p) = "
                         f"{np.sqrt(4.3e7 / 1.973) / (2 * np.pi):.0f} Hz), so the paper's 0.3 s and 0.5 s cannot both hold"))
    leads = {f"{a} {s}": ts(a, s) - ts("EHB", s) for a in ("EMB", "EWB") for s in PARAMETER_SETS}
    lo = min(leads.values())
    out.append(Statement("EHB faster", "the EHB responds at least 0.1-0.2 s faster than the EMB and EWB",
                         "EHB lead " + ", ".join(f"{k} {v:+.3f} s" for k, v in leads.items()),
                         lo >= PAPER_EHB_LEAD_S[0]))
    after = [step["EHB", s].after_settling_J / step["EHB", s].E_usage_J for s in PARAMETER_SETS]
    out.append(Statement("EHB holds", "EHB: the power stops once the clamp force reaches its steady state (both "
                         "valves closed)", "energy used after settling: " + " / ".join(f"{100 * x:.2f}" for x in after)
                         + " % of the run's (initial / TF / NL)", max(after) < SETTLING_BAND,
                         "the valves close inside the 100 N dead band, within the 200 N settling band: they still "
                         "trim a little after settling"))
    both = {(r.scenario, r.actuator, r.set_name): r.E_usage_J for r in runs}
    lower = [(sc, s) for sc in ("step", "ramp") for s in PARAMETER_SETS
             if all(both[sc, a, s] < both[sc, "EHB", s] for a in ("EMB", "EWB"))]
    out.append(Statement("dry less energy", "Tables 2-3: the EMB and EWB use significantly less energy than the EHB",
                         "true for " + (", ".join(f"{sc} {s}" for sc, s in lower) or "no cell") + " of the six "
                         "(scenario, set) pairs", len(lower) == 6,
                         "the paper's own tables: true for all six"))
    power = [step["EWB", s].max_power_W for s in PARAMETER_SETS]
    energy = [step["EWB", s].E_usage_J for s in PARAMETER_SETS]
    out.append(Statement("EWB power", "EWB: TF-based set slightly less power than the initial, the nonlinear set "
                         "significantly less",
                         "peak power " + " / ".join(f"{p:.3g}" for p in power) + " W, energy "
                         + " / ".join(f"{e:.3g}" for e in energy) + " J (initial / TF / NL)",
                         power[2] < power[1] < power[0],
                         "the paper's own Table 2 gives the nonlinear set more energy than the TF-based (2.14 > 1.91 J)"))
    return out
