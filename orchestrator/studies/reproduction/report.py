"""results/reproduction.md: the audit of the paper's results, written from one ``Audit``.

``render`` is a pure function of the audit's data (``Audit.as_data``, also written as
results/reproduction.json), so a test can hold a committed reference of the text to its data.
"""

from __future__ import annotations

import math
from typing import Any

from orchestrator.physics.parameters import PARAMETER_SETS
from orchestrator.studies.reproduction.cells import CELLS, SET_LABELS

SUMMARY_START = "<!-- reproduction summary: start -->"
SUMMARY_END = "<!-- reproduction summary: end -->"
"""The summary table sits between these markers, in results/reproduction.md and in README.md."""


def _g(x: float | None, digits: int = 3) -> str:
    if x is None:
        return ""
    if isinstance(x, float) and math.isnan(x):
        return "fails"
    if isinstance(x, float) and math.isinf(x):
        return "never"
    return f"{x:.{digits}g}"


def _pct(x: float | None) -> str:
    if x is None:
        return ""
    if math.isnan(x):
        return "fails"
    return f"{100 * x:+.1f}"


def _key(cell) -> str:
    return " ".join(cell)


def summary_table(data: dict[str, Any]) -> str:
    """The 18-cell table: paper, default, calibrated profile, with ratios and the cause's short name."""
    lines = ["| cell | paper [J] | default [J] | ratio | paper-fit [J] | ratio | cause |",
             "|---|---|---|---|---|---|---|"]
    for cell in CELLS:
        k = _key(cell)
        d, c = data["default"][k], data["profile"][k]
        lines.append(f"| {cell[0]} {cell[1]} {SET_LABELS[cell[2]]} | {_g(d['paper_J'], 4)} | {_g(d['E_usage_J'])} "
                     f"| {d['E_usage_J'] / d['paper_J']:.2f} | {_g(c['E_usage_J'])} | {c['E_usage_J'] / c['paper_J']:.2f} "
                     f"| {data['causes'][k]['short']} |")
    return "\n".join(lines)


def render(data: dict[str, Any]) -> str:
    """The whole of results/reproduction.md from ``data`` (``Audit.as_data``)."""
    out = ["# Reproducing Arasteh and Assadian (2022): the audit",
           "",
           "Written by `make reproduce` (`python -m orchestrator.studies.reproduction`); every number below "
           "is a closed loop of the compiled fast loop (`fastloop`), a derivation or a bound that command "
           "recomputes. `default` is this project's default constants and loop; `paper-fit` is the calibrated "
           "profile (`orchestrator.physics.parameters.PROFILES['paper-fit']`: "
           + ", ".join(f"{a} {n} = {v:g}" for a, vals in data["profile_values"].items() for n, v in vals.items())
           + "), a **calibration** to the paper's own energies, never the default.",
           "",
           "## Tables 2-3: the 18 energies",
           "",
           SUMMARY_START, summary_table(data), SUMMARY_END,
           "",
           "### Causes, with their evidence",
           ""]
    for cell in CELLS:
        k = _key(cell)
        out.append(f"- **{cell[0]} {cell[1]} {SET_LABELS[cell[2]]}** ({data['causes'][k]['short']}): "
                   f"{data['causes'][k]['evidence']}")
    out += ["", "Energy split of our default runs (motor actuators): copper = integral of R_m I_m^2, "
            "viscous = integral of D_m omega_m^2, rest = friction, energy stored in the caliper and the "
            "inductance, less what the disc supplies through the wedge (EWB).", "",
            "| cell | E_usage [J] | copper [J] | viscous [J] | rest [J] |", "|---|---|---|---|---|"]
    for cell in CELLS:
        d = data["default"][_key(cell)]
        if cell[1] != "EHB":
            rest = d["E_usage_J"] - d["copper_J"] - d["viscous_J"]
            out.append(f"| {' '.join(cell)} | {_g(d['E_usage_J'])} | {_g(d['copper_J'])} | {_g(d['viscous_J'])} "
                       f"| {_g(rest)} |")
    out += ["", "## Section 3: the paper's statements about its responses", "",
            "Step responses, settling to +/-2 % of 10 kN; a statement holds when every number is within 15 %.", "",
            "| statement | the paper | default | holds | paper-fit | holds | note |", "|---|---|---|---|---|---|---|"]
    escape = lambda text: text.replace("|", "\\|")  # noqa: E731   (a table cell's text)
    for s, c in zip(data["statements"]["default"], data["statements"]["profile"]):
        out.append(f"| {s['key']} | {escape(s['paper'])} | {escape(s['ours'])} | {'yes' if s['holds'] else 'no'} "
                   f"| {escape(c['ours'])} | {'yes' if c['holds'] else 'no'} | {escape(s['note'])} |")
    out += ["", "## The paper's self-contradictions", ""]
    out += [f"{i}. {c}" for i, c in enumerate(data["contradictions"], 1)]
    out += ["", "## Every open choice, named and measured", "",
            "Change of each energy [%] against the default when one choice takes the value in the row "
            "(blank: the cell does not depend on it). Columns: scenario, actuator, set (i initial, t TF-based, "
            "n nonlinear).", ""]
    short = {"initial": "i", "paper_tf": "t", "paper_nl": "n"}
    out += ["| choice | ours (source) | value | " + " | ".join(f"{c[0][0]} {c[1]} {short[c[2]]}" for c in CELLS) + " |",
            "|---|---|---|" + "---|" * len(CELLS)]
    for row in data["sensitivity"]:
        ch = data["choices"][row["choice"]]
        out.append(f"| {row['choice']} | {ch['ours']} ({ch['source']}) | {row['label']} | "
                   + " | ".join(_pct(row["change"][_key(c)]) for c in CELLS) + " |")
    fails = [(row["choice"], row["label"], k, why) for row in data["sensitivity"] for k, why in row["failures"].items()]
    if fails:
        out += ["", "Runs that failed: " + "; ".join(f"{c} = {lab}, {k}: {why}" for c, lab, k, why in fails) + "."]
    out += ["", "Largest change of each actuator's energies over its open choices:", ""]
    for a, (choice, label, cell, change) in data["largest"].items():
        out.append(f"- {a}: {_pct(change)} % ({choice} = {label}, {cell})")
    out += ["", "## What the paper's own numbers allow: the fit", ""]
    for a, fit in data["fit"].items():
        out.append(f"### {a}")
        out.append("")
        out.append("| " + " | ".join(fit["names"]) + " | physical | RMS log | "
                   + " | ".join(f"{sc} {SET_LABELS[s]}" for sc in ("step", "ramp") for s in PARAMETER_SETS) + " |")
        out.append("|" + "---|" * (len(fit["names"]) + 2 + 6))
        for p in fit["points"]:
            out.append("| " + " | ".join(f"{p['values'][n]:g}" for n in fit["names"])
                       + f" | {'yes' if p['physical'] else 'no'} | {_g(p['rms_log'])} | "
                       + (" | ".join(f"{r:.2f}" for r in p["ratios"]) if p["ratios"] else p["failure"]) + " |")
        out += ["", fit["verdict"], ""]
    out += ["## Where our model differs from the paper's by our choice", ""]
    out += [f"- {line}" for line in data["choices_vs_paper"]]
    out.append("")
    return "\n".join(out)


def extract_summary(text: str) -> str:
    """The summary table between the markers of ``text`` (README.md or results/reproduction.md)."""
    start, end = text.find(SUMMARY_START), text.find(SUMMARY_END)
    if start < 0 or end < start:
        raise ValueError(f"no reproduction summary between {SUMMARY_START!r} and {SUMMARY_END!r}")
    return text[start + len(SUMMARY_START):end].strip()


