"""The reproduction audit (`make reproduce`, issue 24) against its committed reference.

docs/reproduction.md and docs/reproduction.json are the reference copy of what `make reproduce`
writes to results/. These tests hold the text to its data, the README's summary to the text, and the
data to the code: a few of its cells, sensitivity signs and the calibrated profile's residuals are
recomputed here (eight closed loops of the compiled loop, about 3 s), the rest is what
`make reproduce` recomputes.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from orchestrator.physics.parameters import PROFILES, profile_values
from orchestrator.studies.reproduction.cells import CELLS, run_cell
from orchestrator.studies.reproduction.fit import FIT_GRIDS
from orchestrator.studies.reproduction.report import extract_summary, render
from orchestrator.studies.reproduction.runs import Choices, filter_ratios
from orchestrator.studies.reproduction.sensitivity import OPEN_CHOICES
from orchestrator.studies.reproduction.write import load_data

ROOT = Path(__file__).parents[1]
REFERENCE_MD = ROOT / "docs" / "reproduction.md"
REFERENCE_DATA = ROOT / "docs" / "reproduction.json"
TOLERANCE = 3e-4
"""Relative, on an energy: ten times the compiled loop's largest E_usage deviation from the Python
reference loop (2.6e-5 of the peak, tests/test_fastloop.py). The same FMUs rerun give the same digits;
the bound is there for other compilers and libm versions."""


@pytest.fixture(scope="module")
def data() -> dict:
    return load_data(REFERENCE_DATA)


def test_reference_text_is_rendered_from_its_data(data):
    assert render(data) == REFERENCE_MD.read_text(), \
        "docs/reproduction.md is not the rendering of docs/reproduction.json: copy both from one `make reproduce`"


def test_readme_shows_the_reference_summary():
    assert extract_summary((ROOT / "README.md").read_text()) == extract_summary(REFERENCE_MD.read_text()), \
        "README's reproduction summary differs from docs/reproduction.md's: copy the table between the markers"


def test_reference_covers_every_cell_and_open_choice(data):
    assert sorted(data["default"]) == sorted(" ".join(c) for c in CELLS) == sorted(data["profile"])
    assert [r["choice"] for r in data["sensitivity"]] == [c.name for c in OPEN_CHOICES for _ in c.alternatives]


@pytest.mark.parametrize("which, cell", [("default", ("step", "EMB", "initial")),
                                         ("default", ("ramp", "EHB", "paper_nl")),
                                         ("default", ("ramp", "EWB", "paper_tf"))])
def test_default_cells_recompute(data, which, cell):
    ours = run_cell(*cell)
    ref = data[which][" ".join(cell)]
    assert ours.E_usage_J == pytest.approx(ref["E_usage_J"], rel=TOLERANCE), \
        "the code no longer computes docs/reproduction.*: run `make reproduce`, copy results/reproduction.{md,json} there"
    assert ours.settling_s == pytest.approx(ref["settling_s"], abs=50.001e-6)   # one 20 kHz sample


@pytest.mark.parametrize("choice, label, cell, sign", [
    ("P_in", "16 MPa", ("step", "EHB", "initial"), +1),
    ("x_0 (EMB clearance)", "0", ("ramp", "EMB", "initial"), -1),
])
def test_sensitivity_signs_hold(data, choice, label, cell, sign):
    """The key signs: a higher supply pressure costs the EHB energy in every cell, closing no clearance
    saves the EMB energy in every cell; one cell of each recomputed."""
    row = next(r for r in data["sensitivity"] if (r["choice"], r["label"]) == (choice, label))
    actuator = cell[1]
    assert all(math.copysign(1, v) == sign for k, v in row["change"].items() if k.split()[1] == actuator)
    alternative = dict(next(c for c in OPEN_CHOICES if c.name == choice).alternatives)[label]
    base = data["default"][" ".join(cell)]["E_usage_J"]
    change = run_cell(*cell, alternative).E_usage_J / base - 1
    assert change == pytest.approx(row["change"][" ".join(cell)], abs=2 * TOLERANCE)


@pytest.mark.parametrize("cell", [("step", "EMB", "paper_tf"), ("ramp", "EHB", "initial")])
def test_calibrated_profile_residuals_recompute(data, cell):
    """paper-fit's residual against the paper, recomputed; measured: step EMB TF -1.73 %, ramp EHB
    initial +0.25 % (docs/reproduction.json)."""
    ours = run_cell(*cell, Choices(params=profile_values(cell[1], "paper-fit")))
    ref = data["profile"][" ".join(cell)]
    assert ours.ratio - 1 == pytest.approx(ref["E_usage_J"] / ref["paper_J"] - 1, abs=TOLERANCE * ours.ratio)
    assert abs(ours.ratio - 1) < 0.15


def test_profile_is_the_fit(data):
    """PROFILES['paper-fit'] is the fit's best point inside the physical range, for each fitted actuator,
    and sets nothing the fit did not fit."""
    for actuator in FIT_GRIDS:
        assert profile_values(actuator, "paper-fit") == pytest.approx(data["fit"][actuator]["best"])
    assert set(PROFILES["paper-fit"]) == set(FIT_GRIDS)


def test_bad_profile_and_filter_ratio_are_refused():
    with pytest.raises(ValueError, match="unknown parameter profile 'paper'.*paper-fit"):
        profile_values("EHB", "paper")
    with pytest.raises(ValueError, match="unknown filter ratio"):
        with filter_ratios({"W_9": 2.0}):
            pass
    with pytest.raises(ValueError, match="must be positive"):
        with filter_ratios({"W_1": -1.0}):
            pass


def test_readme_prose_quotes_the_reference(data):
    """The numbers of the README's reproduction prose, each against the reference data it comes from."""
    text = " ".join((ROOT / "README.md").read_text().split())
    from orchestrator.physics.paper import PAPER_ENERGY_J
    from orchestrator.studies.reproduction.statements import reductions
    nl = reductions(PAPER_ENERGY_J)["step paper_nl"]
    assert f"Table 2's {nl['EMB']:.1f}, {nl['EWB']:.1f} and {nl['EHB']:.1f} %" in text
    drop = 1 - PAPER_ENERGY_J["step"]["EHB"]["paper_tf"] / PAPER_ENERGY_J["step"]["EHB"]["initial"]
    assert f"yet their energies by {100 * drop:.0f} %" in text
    ehb = {p["values"]["P_in"]: p["ratios"] for p in data["fit"]["EHB"]["points"]}
    closest = min(ehb, key=lambda v: abs(math.log(ehb[v][0])))           # the step's initial cell alone
    assert f"the initial set's step alone needs {closest / 1e6:g} MPa, where its ramp costs {ehb[closest][3]:.1f} times" in text
    overshoots = [data["paper_loop"][f"step EMB {s}"]["overshoot_pct"] for s in ("paper_tf", "paper_nl")]
    assert math.isinf(data["paper_loop"]["step EMB initial"]["settling_s"])
    assert f"overshoots {min(overshoots):.0f}-{max(overshoots):.0f} %" in text
    # "What it reproduces (within 15 %): the EMB's optimized steps and its initial ramp, and one EHB cell
    # of each test."
    within = {k for k, v in data["profile"].items() if abs(v["E_usage_J"] / v["paper_J"] - 1) <= 0.15}
    assert "What it reproduces (within 15 %): the EMB's optimized steps and its initial ramp, and one EHB" in text
    assert within == {"step EMB paper_tf", "step EMB paper_nl", "ramp EMB initial", "step EHB paper_tf",
                      "ramp EHB initial"}


def test_simulate_takes_the_profile_by_name(capsys):
    """`simulate --profile paper-fit` says it runs a calibration and what it changes; a wrong name is
    refused by the parser before any run."""
    from orchestrator.__main__ import main
    assert main(["simulate", "--actuator", "EMB", "--set", "paper_tf", "--profile", "paper-fit"]) == 0
    out = capsys.readouterr().out
    assert "paper-fit (a calibration, not the default): {'x_0': 0.0}" in out
    with pytest.raises(SystemExit) as refused:
        main(["simulate", "--actuator", "EMB", "--profile", "paper"])
    assert refused.value.code == 2 and "invalid choice: 'paper'" in capsys.readouterr().err
