"""Statements of README.md that the code can hold: the FMUs it lists are those `make fmus` builds, the
paper's reductions it quotes are Table 2's, and it points at nothing a reader cannot follow."""

from __future__ import annotations

import re
from pathlib import Path

from orchestrator.fmi.build import MAKE_FMUS_TARGETS
from orchestrator.physics.paper import PAPER_ENERGY_J

README = (Path(__file__).resolve().parent.parent / "README.md").read_text()


def bullet(start: str) -> str:
    """The README's top-level list item that begins with ``start``, continuation lines included."""
    match = re.search(rf"^- {re.escape(start)}.*?(?=^- |^\n|\Z)", README, re.S | re.M)
    assert match, f"README.md has no list item starting {start!r}"
    return match.group(0)


def test_the_fmu_list_is_make_fmus_targets():
    listed = set(re.findall(r"`(\w+)\.fmu`", bullet("`fmus/`")))
    assert listed == {target.name for target in MAKE_FMUS_TARGETS}


def test_the_papers_nonlinear_reductions_are_table_2s():
    # The step energy of the paper's nonlinear set as a share of its initial set's, EHB, EMB, EWB.
    match = re.search(r"the paper's own reductions with its nonlinear sets (\d+) %, (\d+) %, ([\d.]+) %", README)
    assert match, "README.md no longer quotes the paper's reductions"
    step = PAPER_ENERGY_J["step"]
    for quoted, actuator in zip(match.groups(), ("EHB", "EMB", "EWB")):
        share = 100 * step[actuator]["paper_nl"] / step[actuator]["initial"]
        digits = len(quoted.partition(".")[2])
        assert float(quoted) == round(share, digits), f"{actuator}: README says {quoted} %, Table 2 gives {share:.2f} %"


def test_no_issue_numbers_a_reader_cannot_follow():
    # The tracker is not part of the repository: say what a change is, not which issue asked for it.
    assert not re.findall(r"\bissues? \d+", README)
