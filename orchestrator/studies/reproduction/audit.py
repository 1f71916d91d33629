"""The audit of the paper's results: run everything ``results/reproduction.md`` reports.

``audit()`` runs the 18 cells under the defaults and under the calibrated profile, checks the
paper's statements against both, runs the sensitivity table and the fits, and derives the causes
and the paper's self-contradictions from those runs and from the paper's own numbers.
``Audit.as_data`` is what ``report.render`` writes.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from orchestrator import ACTUATORS
from orchestrator.physics.bounds import minimum_viscous_energy, motor_angle_for_force
from orchestrator.physics.paper import PAPER_ENERGY_J
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set, parameters, profile_values
from orchestrator.physics.scenarios import DURATION, F_TARGET
from orchestrator.studies.reproduction import fit as fitting
from orchestrator.studies.reproduction.cells import CELLS, CellRun, run_cells
from orchestrator.studies.reproduction.runs import Choices
from orchestrator.studies.reproduction.sensitivity import OPEN_CHOICES, SensitivityRow, sensitivity
from orchestrator.studies.reproduction.statements import (
    PAPER_CONCLUSION_PCT, Statement, designed_settling, reductions, statements)

PROFILE = "paper-fit"


@dataclass(frozen=True)
class Audit:
    default: list[CellRun]
    profile: list[CellRun]
    paper_loop: list[CellRun]
    """The EMB's six cells under the paper's loop (force loop from t = 0 through the clearance)."""
    no_clearance: list[CellRun]
    """The EMB's six cells with x_0 = 0."""
    no_feedforward: list[CellRun]
    """The EMB's and EWB's steps without the friction feed-forward."""
    statements_default: list[Statement]
    statements_profile: list[Statement]
    sensitivity: list[SensitivityRow]
    fits: dict[str, list[fitting.FitPoint]]

    def as_data(self) -> dict:
        """Everything the report prints, as plain data (JSON-ready)."""
        key = lambda r: f"{r.scenario} {r.actuator} {r.set_name}"  # noqa: E731
        cells = lambda runs: {key(r): r.as_dict() | {"paper_J": r.paper_J} for r in runs}  # noqa: E731
        data = {
            "default": cells(self.default), "profile": cells(self.profile),
            "paper_loop": cells(self.paper_loop), "no_clearance": cells(self.no_clearance),
            "no_feedforward": cells(self.no_feedforward),
            "profile_values": {a: profile_values(a, PROFILE) for a in ACTUATORS if profile_values(a, PROFILE)},
            "statements": {"default": [asdict(s) for s in self.statements_default],
                           "profile": [asdict(s) for s in self.statements_profile]},
            "choices": {c.name: {"ours": c.ours, "source": c.source, "actuators": list(c.actuators)}
                        for c in OPEN_CHOICES},
            "sensitivity": [{"choice": r.choice, "label": r.label,
                             "change": {" ".join(k): v for k, v in r.change.items()},
                             "failures": {" ".join(k): v for k, v in r.failures.items()}} for r in self.sensitivity],
            "fit": {a: _fit_data(a, pts) for a, pts in self.fits.items()},
        }
        data["largest"] = _largest(data["sensitivity"])
        data["causes"] = _causes(data, self.fits)
        data["contradictions"] = _contradictions(data, self.fits)
        data["choices_vs_paper"] = _choices_vs_paper(data)
        return data


def _fit_data(actuator: str, points: list[fitting.FitPoint]) -> dict:
    b = fitting.best(points)
    beyond = fitting.best(points, physical_only=False)
    step, ramp = fitting.best_for(points, "step"), fitting.best_for(points, "ramp")
    verdict = (f"Best inside the physical range: {_values(b)} (RMS log {b.rms_log:.3f}); within 15 % there: "
               f"{', '.join(b.within()) or 'none'}. Best with the range lifted: {_values(beyond)} "
               f"(RMS log {beyond.rms_log:.3f}, within 15 %: {', '.join(beyond.within()) or 'none'}). "
               f"The step alone is closest at {_values(step)}, the ramp alone at {_values(ramp)}.")
    return {"names": list(fitting.FIT_GRIDS[actuator]), "best": b.values, "best_beyond": beyond.values,
            "best_step": step.values, "best_ramp": ramp.values, "verdict": verdict,
            "points": [{"values": p.values, "physical": p.physical, "rms_log": p.rms_log, "failure": p.failure,
                        "ratios": [r.ratio for r in p.runs]} for p in points]}


def _values(p: fitting.FitPoint) -> str:
    return ", ".join(f"{n} = {v:g}" for n, v in p.values.items())


def _largest(rows: list[dict]) -> dict[str, tuple]:
    out = {}
    for a in ACTUATORS:
        found = [(r["choice"], r["label"], k, v) for r in rows for k, v in r["change"].items()
                 if v is not None and not math.isnan(v) and k.split()[1] == a]
        out[a] = max(found, key=lambda x: abs(x[3]))
    return out


def viscous_bound(actuator: str, set_name: str) -> float:
    """D_m theta^2 / 2 s [J]: the least viscous loss reaching 10 kN within the run (physics.bounds)."""
    return minimum_viscous_energy(actuator, parameter_set(actuator, set_name), F_TARGET, DURATION)


def _causes(data: dict, fits: dict[str, list[fitting.FitPoint]]) -> dict[str, dict[str, str]]:
    out = {}
    ehb_pts = [p for p in fits["EHB"] if not p.failure]
    pin = lambda p: p.values["P_in"] / 1e6  # noqa: E731
    for cell in CELLS:
        k = " ".join(cell)
        sc, a, s = cell
        d = data["default"][k]
        ratio = d["E_usage_J"] / d["paper_J"]
        if a == "EHB":
            i = [c for c in fitting.cells_of("EHB")].index(cell)
            need = min(ehb_pts, key=lambda p: abs(math.log(p.runs[i].ratio)))
            short = "paper: TF = initial" if s == "paper_tf" else (
                "P_in" if need.physical else f"P_in (this cell alone: {pin(need):g} MPa)")
            evidence = (f"ours {d['E_usage_J']:.3g} J at P_in = 10 MPa; the energy grows about in proportion to P_in "
                        f"({', '.join(f'{pin(p):g} MPa: {p.runs[i].E_usage_J:.3g} J' for p in ehb_pts[::2])}); "
                        f"this cell alone is closest at P_in = {pin(need):g} MPa (ratio {need.runs[i].ratio:.2f}).")
            if s == "paper_tf":
                evidence += (" Table 1's TF set differs from the initial only in S_p and m_p: our TF/initial ratio "
                             f"stays {min(p.runs[i].ratio / p.runs[i - 1].ratio for p in ehb_pts) * data['default'][k]['paper_J'] / data['default'][k.replace('paper_tf', 'initial')]['paper_J']:.2f}"
                             f"-{max(p.runs[i].ratio / p.runs[i - 1].ratio for p in ehb_pts) * data['default'][k]['paper_J'] / data['default'][k.replace('paper_tf', 'initial')]['paper_J']:.2f}"
                             " over every P_in tried, the paper's is "
                             f"{d['paper_J'] / data['default'][k.replace('paper_tf', 'initial')]['paper_J']:.2f}.")
        elif a == "EMB":
            nc, pl = data["no_clearance"][k], data["paper_loop"][k]
            nc_ratio, pl_ratio = nc["E_usage_J"] / d["paper_J"], pl["E_usage_J"] / d["paper_J"]
            if abs(ratio - 1) <= fitting.GOAL:
                short = "within 15 %"
            elif abs(nc_ratio - 1) <= fitting.GOAL:
                short = "clearance x_0 and its approach"
            elif abs(pl_ratio - 1) <= fitting.GOAL and math.isinf(pl["settling_s"]):
                short = "open (the paper's loop through the clearance matches the energy, never settles)"
            else:
                short = f"open (x_0 = 0 leaves {100 * (nc_ratio - 1):+.0f} %)"
            evidence = (f"with x_0 = 0 ours is {nc['E_usage_J']:.3g} J (ratio {nc_ratio:.2f}, "
                        f"settling {nc['settling_s']:.3f} s); closing the 0.15 mm clearance at the approach speed costs "
                        f"{d['E_usage_J'] - nc['E_usage_J']:.3g} J of the default's {d['E_usage_J']:.3g} J. The paper's loop "
                        f"(force loop from t = 0 through the clearance) gives {pl['E_usage_J']:.3g} J (ratio "
                        f"{pl_ratio:.2f}), settling {_time(pl['settling_s'])}, overshoot {pl['overshoot_pct']:.1f} %.")
        else:
            bound = viscous_bound(a, s)
            if s == "initial":
                short = "viscous bound" if bound > d["paper_J"] else "viscous loss (D_m of Table 1)"
                theta = motor_angle_for_force(a, parameter_set(a, s), F_TARGET)
                evidence = (f"reaching 10 kN turns the motor {theta:.0f} rad, so D_m = "
                            f"{parameter_set(a, s)['D_m']:g} N m s dissipates at least {bound:.3g} J in 2 s "
                            f"(`orchestrator.physics.bounds`), {'above' if bound > d['paper_J'] else 'below'} the "
                            f"paper's {d['paper_J']:g} J; our run's viscous loss is {d['viscous_J']:.3g} J of "
                            f"{d['E_usage_J']:.3g} J.")
            else:
                short = "within 15 %" if abs(ratio - 1) <= fitting.GOAL else "open (no choice fits step and ramp)"
                rest = d["E_usage_J"] - d["copper_J"] - d["viscous_J"]
                ewb_x0 = next(r for r in data["sensitivity"] if r["choice"] == "x_0 (EWB clearance)")
                others = max(((r["choice"], r["label"], v) for r in data["sensitivity"]
                              if r["choice"] != "x_0 (EWB clearance)" for key, v in r["change"].items()
                              if key == k and v is not None and not math.isnan(v)), key=lambda x: abs(x[2]))
                evidence = (f"copper {d['copper_J']:.3g} J, viscous {d['viscous_J']:.3g} J, rest (friction, stored, "
                            f"inductance) {rest:.3g} J. A clearance x_0 = {ewb_x0['label']} changes it by "
                            f"{_signed(ewb_x0['change'][k])}, and raises the step and the ramp together, while the paper's "
                            f"step is above ours and its ramp below; the largest change of any other choice is "
                            f"{others[0]} = {others[1]}, {_signed(others[2])} (sensitivity table).")
        out[k] = {"short": short, "evidence": evidence}
    return out


def _time(t: float) -> str:
    return "never within 2 s" if math.isinf(t) else f"{t:.3f} s"


def _signed(change: float) -> str:
    return f"{100 * change:+.0f} %"


def _contradictions(data: dict, fits: dict[str, list[fitting.FitPoint]]) -> list[str]:
    e = PAPER_ENERGY_J
    ehb = parameters("EHB")
    dS = ehb["S_p"].paper_tf / ehb["S_p"].value - 1
    dm = ehb["m_p"].paper_tf / ehb["m_p"].value - 1
    pts = [p for p in fits["EHB"] if not p.failure]
    tf_over_initial = [p.runs[1].E_usage_J / p.runs[0].E_usage_J for p in pts]
    red = reductions(e)
    red_text = "; ".join(f"{k}: " + ", ".join(f"{a} {v:.1f} %" for a, v in row.items()) for k, row in red.items())
    step_nl = red["step paper_nl"]
    ehb_i = data["default"]["step EHB initial"]
    out = [
        f"**EHB initial against TF-based.** Table 1's two sets differ only in S_p ({100 * dS:+.2f} %) and m_p "
        f"({100 * dm:+.2f} %), yet Table 2 gives {e['step']['EHB']['initial']:g} J against {e['step']['EHB']['paper_tf']:g} J "
        f"(TF/initial {e['step']['EHB']['paper_tf'] / e['step']['EHB']['initial']:.2f}) and Table 3 "
        f"{e['ramp']['EHB']['initial']:g} against {e['ramp']['EHB']['paper_tf']:g} J "
        f"({e['ramp']['EHB']['paper_tf'] / e['ramp']['EHB']['initial']:.2f}). Our step's TF/initial ratio is "
        f"{min(tf_over_initial):.3f}-{max(tf_over_initial):.3f} at every P_in from "
        f"{min(p.values['P_in'] for p in pts) / 1e6:g} to {max(p.values['P_in'] for p in pts) / 1e6:g} MPa; "
        f"a 6 % larger piston lowers the pressure needed for 10 kN by 6 %, and the 2 Hz loop is the same, so no "
        f"reading of Eqs 1-4 turns these two changes into -60 %.",
        f"**The conclusion's reductions against Table 2.** The conclusion says the energy fell to around "
        + ", ".join(f"{v:g} % ({a})" for a, v in PAPER_CONCLUSION_PCT.items())
        + f". The paper's own tables give {red_text}. In Table 2's column order (EMB, EWB, EHB) the nonlinear "
        f"reductions read {step_nl['EMB']:.1f}, {step_nl['EWB']:.1f} and {step_nl['EHB']:.1f} %: the conclusion's "
        f"10, 3, 20 % is that sequence with the labels EHB, EMB, EWB, and 20 % is still not "
        f"{step_nl['EHB']:.0f} %. No row of the tables gives the EHB 10 % or the EWB 20 %.",
        f"**EHB pressure against clamp force.** Section 3 says the initial EHB's cylinder pressure is steady at about "
        f"0.3 s and its clamp force settles in 0.5 s. The pad (m_p {ehb['m_p'].value:g} kg on K_cal "
        f"{ehb['K_cal'].value:.3g} N/m) has its mode at {np.sqrt(ehb['K_cal'].value / ehb['m_p'].value) / (2 * np.pi):.0f} Hz, "
        f"so the clamp force follows the pressure within milliseconds: our run settles the pressure at "
        f"{ehb_i['pressure_settling_s']:.3f} s and the force at {ehb_i['settling_s']:.3f} s.",
        f"**EWB initial ramp below its own viscous bound.** With Table 1's initial EWB (D_m "
        f"{parameter_set('EWB')['D_m']:g} N m s, N_s N_p, K_cal, alpha) reaching 10 kN turns the motor "
        f"{motor_angle_for_force('EWB', parameter_set('EWB'), F_TARGET):.0f} rad, so Eq 8b's viscous term alone "
        f"dissipates at least {viscous_bound('EWB', 'initial'):.1f} J within 2 s, more than Table 3's "
        f"{e['ramp']['EWB']['initial']:g} J.",
        f"**EWB power against energy.** Section 3 says the nonlinear EWB set uses \"a significantly lesser amount of "
        f"actuation power\" than the TF-based one, while Table 2 gives it more energy ({e['step']['EWB']['paper_nl']:g} J "
        f"against {e['step']['EWB']['paper_tf']:g} J). (The text may mean peak power: a weak contradiction.)",
        "**0.2 s against the 2 Hz design.** The paper fixes every clamp-force loop at a 2 Hz Butterworth T. "
        + ", ".join(f"{a}'s designed T first enters +/-2 % at {designed_settling(a)[0]:.3f} s"
                    for a in ("EHB", "EMB"))
        + "; the stated 0.2 s settling (EMB all sets, EHB nonlinear) is faster than the loop the paper says "
          "it designed, and sets sharing one T can differ in settling (EHB 0.5 / 0.3 / 0.2 s) only through "
          "saturation, which our EHB runs never reach (build valve at its limit "
          + f"{max(data['default'][f'step EHB {s}']['saturated_s'] for s in PARAMETER_SETS):.3f} s).",
    ]
    return out


def _choices_vs_paper(data: dict) -> list[str]:
    pl = {s: data["paper_loop"][f"step EMB {s}"] for s in PARAMETER_SETS}
    nc = {s: data["no_clearance"][f"step EMB {s}"] for s in PARAMETER_SETS}
    de = {s: data["default"][f"step EMB {s}"] for s in PARAMETER_SETS}
    return [
        "**The EMB's clearance approach (ours).** The paper's loop (Fig. 3) has none: its force loop runs from "
        "t = 0. Run that way through the 0.15 mm clearance, the EMB steps settle in "
        + " / ".join(_time(pl[s]["settling_s"]) for s in PARAMETER_SETS) + " with overshoots "
        + " / ".join(f"{pl[s]['overshoot_pct']:.1f}" for s in PARAMETER_SETS)
        + " % (initial / TF / NL); ours with the approach "
        + " / ".join(_time(de[s]["settling_s"]) for s in PARAMETER_SETS)
        + "; with no clearance (x_0 = 0) " + " / ".join(_time(nc[s]["settling_s"]) for s in PARAMETER_SETS)
        + ". The paper says the three EMB responses are about the same (settling around 0.2 s): only the "
          "x_0 = 0 runs are alike. The paper's figures are therefore read as a loop without a clearance in it, "
          "not as the paper's loop through one; the clearance x_0 = 0.15 mm comes from code the first author "
          "left commented out. Proposed default: EMB x_0 = 0 (the approach then switches itself off); until "
          "the lead adopts it the default keeps 0.15 mm and the approach, and `paper-fit` carries x_0 = 0.",
        "**The friction feed-forward (ours).** The paper's cascade has none. Without it the steps settle in "
        + "; ".join(f"{a} " + " / ".join(_time(data["no_feedforward"][f"step {a} {s}"]["settling_s"])
                                         for s in PARAMETER_SETS) for a in ("EMB", "EWB"))
        + " (initial / TF / NL; with it " + "; ".join(f"{a} " + " / ".join(_time(data["default"][f"step {a} {s}"]["settling_s"])
                                                                         for s in PARAMETER_SETS) for a in ("EMB", "EWB"))
        + "): without it the EWB's static friction holds its force outside +/-2 % to the end of the run, "
          "against the paper's settled responses. Its energy effect is in the sensitivity table. Kept.",
        "**The EHB's supply pressure.** No P_in gives the paper's step and ramp together; the default keeps "
        "10 MPa inside the 8-16 MPa range of brake supplies, `paper-fit` takes the fit's value inside that range.",
        "**The EWB.** Its initial set is bounded by D_m's viscous loss (above the paper's ramp); its only "
        "open constant that matters, x_0, is 0 as Eqs 9e and 9g have it, and the fit keeps it there.",
    ]


def audit(progress=None) -> Audit:
    """Run the whole audit; ``progress(stage, i, n)`` as it goes."""
    say = (lambda stage: (lambda i, n: progress(stage, i, n))) if progress else (lambda stage: None)
    default = run_cells(progress=say("default"))
    profile_runs = []
    for i, cell in enumerate(CELLS):
        values = profile_values(cell[1], PROFILE)
        profile_runs += run_cells(Choices(params=values), cells=[cell])
        if progress:
            progress("paper-fit", i + 1, len(CELLS))
    emb = [c for c in CELLS if c[1] == "EMB"]
    paper_loop = run_cells(Choices(approach=False), cells=emb, progress=say("paper loop"))
    no_clearance = run_cells(Choices(params={"x_0": 0.0}), cells=emb, progress=say("x_0 = 0"))
    motor_steps = [c for c in CELLS if c[1] != "EHB" and c[0] == "step"]
    no_feedforward = run_cells(Choices(friction_feedforward=False), cells=motor_steps, progress=say("no feed-forward"))
    rows = sensitivity(default, progress=say("sensitivity"))
    fits = {a: fitting.fit_grid(a, progress=say(f"fit {a}")) for a in fitting.FIT_GRIDS}
    return Audit(default, profile_runs, paper_loop, no_clearance, no_feedforward, statements(default), statements(profile_runs),
                 rows, fits)


