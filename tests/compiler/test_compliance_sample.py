"""A fixed sample of the ModelicaCompliance suite (tests/compliance, every 9th test case with the files it
uses; Modelica License 2) holds its verdicts: each case is built (linux64) and run in ME and CS by
``python -m modelica_compiler.compliance`` as ``make compliance`` runs the whole suite, and every verdict
(built, ran, refused, assert failed, crash) must equal the one recorded in tests/compliance/expected.csv.
No case may crash (a traceback or generated C that does not compile), and no case that should pass may
build and then fail its own asserts."""
from __future__ import annotations

import csv
from pathlib import Path

from modelica_compiler.compliance import run_suite, suite_package

SAMPLE = Path(__file__).parents[1] / "compliance"
COMPARED = ("should_pass", "built", "ran", "refused", "assert_failed", "crash", "verdict")


def _expected() -> dict[str, dict[str, str]]:
    with (SAMPLE / "expected.csv").open() as table:
        return {row["name"]: row for row in csv.DictReader(table)}


def test_the_sample_holds_its_verdicts(tmp_path):
    expected = _expected()
    assert len(expected) >= 100
    verdicts = run_suite(suite_package(SAMPLE / "ModelicaCompliance"), tmp_path / "compliance.jsonl", workers=2,
                         progress=lambda line: None)
    assert sorted(v.name for v in verdicts) == sorted(expected)
    assert not [v.name for v in verdicts if v.crash], "crashes: the back end's own fault"
    assert not [v.name for v in verdicts if v.should_pass and v.assert_failed], "built, then failed its own asserts"
    changed = []
    for v in verdicts:
        got = {field: str(getattr(v, field)).lower() for field in COMPARED}
        want = {field: expected[v.name][field] for field in COMPARED}
        if got != want:
            changed.append(f"{v.name}: expected {want}, got {got} ({v.why[:200]})")
    assert not changed, "\n".join(changed)


def _total(summary: Path) -> dict[str, int]:
    """The 'total' row of a compliance.md table."""
    header = None
    for line in summary.read_text().splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if cells and cells[0] == "section":
            header = cells
        elif header and cells and cells[0] == "total":
            row = dict(zip(header, cells))
            return {"should_pass": int(row["shouldPass"]), "passed": int(row["pass"]),
                    "should_fail": int(row["shouldFail"]), "rejected": int(row["rejected"]),
                    "asserts": int(row["asserts failed"]), "crashes": int(row["crashes"])}
    raise AssertionError(f"no total row in {summary}")


def test_the_readmes_suite_figures_are_the_recorded_runs():
    """The figures the READMEs give are those of the whole-suite runs recorded in tests/compliance
    (results/compliance.md of `make compliance`, copied there; the baseline from the code before issue 25)."""
    readmes = [(Path(__file__).parents[2] / name).read_text() for name in ("README.md", "modelica_compiler/README.md")]
    for name in ("suite_after.md", "suite_before.md"):
        t = _total(SAMPLE / name)
        for text in readmes:
            assert f"{t['passed']} of {t['should_pass']}" in text, (name, t)
            assert f"{t['rejected']} of {t['should_fail']}" in text, (name, t)
