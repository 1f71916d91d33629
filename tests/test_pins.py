"""Regression pins (not truths): the closed-loop table of Table 1's nine sets against the values
committed in tests/pins/closed_loop.csv, and the README's results table against those values.

A pin holds today's numbers so that a change that moves them shows up here; a change meant to move
them rewrites the file with `.venv/bin/python tests/pins/update.py` (and says so in its commit).
The optimization pins (tests/pins/optimization_quick.json) are checked by test_optimize_pipeline.py,
which runs the quick optimization anyway.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import pandas as pd
import pytest

from pins.update import CLOSED_LOOP_COLUMNS, CLOSED_LOOP_PINS, closed_loop_table

PIN_TOLERANCE = 0.005
"""Relative: 0.5 % of the committed value (the issue's bound for a regression pin). The runs are
deterministic on one machine (same FMUs, same kernel: a rerun gives the same digits); the bound is
there for other compilers and libm versions."""
README = Path(__file__).parents[1] / "README.md"
KEYS = ["actuator", "parameter_set", "scenario"]
METRICS = [c for c in CLOSED_LOOP_COLUMNS if c not in KEYS]


@pytest.fixture(scope="module")
def pinned() -> pd.DataFrame:
    return pd.read_csv(CLOSED_LOOP_PINS).set_index(KEYS)


def test_closed_loop_table_holds_its_pins(pinned):
    table = closed_loop_table().set_index(KEYS)
    assert sorted(table.index) == sorted(pinned.index) and len(table) == 18
    for key, row in table.iterrows():
        for name in METRICS:
            assert row[name] == pytest.approx(pinned.loc[key, name], rel=PIN_TOLERANCE), (key, name)


def test_readme_results_table_quotes_the_pinned_energies(pinned):
    """The README's table of our energies for Table 1's sets, to the digits it prints."""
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
