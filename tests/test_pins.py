"""Regression pins (not truths): the closed-loop table of Table 1's nine sets against the values
committed in tests/pins/closed_loop.csv, and the README's results table against a fresh run and the pins.

A pin holds today's numbers so that a change that moves them shows up here; a change meant to move
them rewrites the file with `.venv/bin/python tests/pins/update.py` (and says so in its commit).
The optimization pins (tests/pins/optimization_quick.json) are checked by test_optimize_pipeline.py,
which runs the quick optimization anyway.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pandas as pd
import pytest

from pins.update import (CLOSED_LOOP_COLUMNS, CLOSED_LOOP_PINS, OPTIMIZATION_PINS, closed_loop_table,
                         read_closed_loop_pins)

PIN_TOLERANCE = 1e-9
"""Relative. Measured scatter: none; two runs of the table in separate processes gave the same 54
figures bit for bit, and matched the previous pins (written on another day and printed to 9 digits)
to 3.5e-9, their rounding (/tmp scripts in the note of issue 29). Ten times a zero scatter is no
tolerance, so the bound is set by what it must catch and what it may allow: a 0.1 % change of the
EMB's force-loop bandwidth (2 Hz -> 2.002 Hz) moves the EMB's figures by 1.3e-5 to 1e-3 (measured),
10^4 times the bound; a last-bit difference of another libm, accumulated over the 2e4 steps of a
run, stays near 1e-12. The file holds 17 digits, so its rounding (1e-16) is far below the bound."""
PROVENANCE = re.compile(r"\.venv/bin/python tests/pins/update\.py at [0-9a-f]{40}(\+changes)?$")
README = Path(__file__).parents[1] / "README.md"
KEYS = ["actuator", "parameter_set", "scenario"]
METRICS = [c for c in CLOSED_LOOP_COLUMNS if c not in KEYS]


@pytest.fixture(scope="module")
def pinned() -> pd.DataFrame:
    return read_closed_loop_pins().set_index(KEYS)


@pytest.fixture(scope="module")
def fresh() -> pd.DataFrame:
    return closed_loop_table().set_index(KEYS)


def test_closed_loop_table_holds_its_pins(pinned, fresh):
    assert sorted(fresh.index) == sorted(pinned.index) and len(fresh) == 18
    for key, row in fresh.iterrows():
        for name in METRICS:
            assert row[name] == pytest.approx(pinned.loc[key, name], rel=PIN_TOLERANCE), (key, name)


def test_pin_files_name_the_commit_and_command_that_wrote_them():
    first_line = CLOSED_LOOP_PINS.read_text().splitlines()[0]
    assert PROVENANCE.fullmatch(first_line.removeprefix("# written by ")), first_line
    assert PROVENANCE.fullmatch(json.loads(OPTIMIZATION_PINS.read_text())["written_by"])


@pytest.mark.parametrize("source", ["fresh", "pinned"])
def test_readme_results_table_quotes_our_energies(source, request):
    """The README's table of our energies for Table 1's sets, to the digits it prints: against this
    run's table and against the pins (so a README edited to match a changed pin file also fails here)."""
    pinned = request.getfixturevalue(source)
    text = README.read_text()
    header = "| | EHB step | EMB step | EWB step | EHB ramp | EMB ramp | EWB ramp |"
    assert header in text, "the README's results table changed its layout: update this test"
    columns = [tuple(c.split()) for c in header.strip("|").split("|")[1:]]
    rows = {"initial": "initial", "TF-based (paper)": "paper_tf", "nonlinear (paper)": "paper_nl"}
    quoted = 0
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0] not in rows or len(cells) != 7:
            continue
        for (actuator, scenario), cell in zip(columns, cells[1:]):
            ours = re.match(r"([\d.]+) / [\d.]+$", cell)
            assert ours, f"README cell {cell!r}: expected 'ours / paper'"
            printed = ours.group(1)
            digits = len(printed.replace(".", "").lstrip("0"))
            value = pinned.loc[(actuator, rows[cells[0]], scenario), "E_usage_J"]
            half_unit = 0.5 * 10 ** (math.floor(math.log10(value)) - digits + 1)
            assert abs(float(printed) - value) <= half_unit * (1 + 1e-9), \
                f"README {cells[0]} {actuator} {scenario}: {printed} J, pinned {value:.6g} J"
            quoted += 1
    assert quoted == 18


def test_readme_quick_optimization_ratios_are_the_pinned_ones():
    """The README's quick-budget sentence ("cuts the step energy to 51.6 % (EHB), ...") against the
    pinned ours_nl_over_initial ratios, which test_optimize_pipeline.py holds to a fresh quick run."""
    text = " ".join(README.read_text().split())
    found = re.search(r"the nonlinear search cuts the step energy to ([\d.]+) % \(EHB\), ([\d.]+) % \(EMB\) "
                      r"and ([\d.]+) % \(EWB\)", text)
    assert found, "the README's quick-budget sentence changed: update this test"
    ratios = json.loads(OPTIMIZATION_PINS.read_text())["ratios"]
    for actuator, printed in zip(("EHB", "EMB", "EWB"), found.groups()):
        decimals = len(printed.split(".")[1]) if "." in printed else 0
        assert float(printed) == round(100 * ratios[actuator]["ours_nl_over_initial"], decimals), actuator
