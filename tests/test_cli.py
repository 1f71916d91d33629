"""The command line and the results writers it calls."""

from __future__ import annotations

import time
from pathlib import Path

import pandas as pd
import pytest

from orchestrator.__main__ import main
from orchestrator.physics.parameters import parameter_set
from orchestrator.studies.results import Case, metrics_table, run_cases
from orchestrator.studies.figures import write_closed_loop_figures


def test_simulate_writes_signals_with_units_and_prints_metrics(tmp_path, capsys):
    out = tmp_path / "ehb.csv"
    assert main(["simulate", "--actuator", "EHB", "--scenario", "step", "--output", str(out)]) == 0
    frame = pd.read_csv(out)
    assert {"time [s]", "F_ref [N]", "F_cl [N]", "P_usage [W]", "E_usage [J]", "u_b [1]", "P_cyl [Pa]"} <= set(frame)
    printed = capsys.readouterr().out
    assert "E_usage_J" in printed and "settling_time_s" in printed


def test_a_value_that_is_not_physical_fails_fast_with_its_range(capsys):
    assert main(["simulate", "--actuator", "EMB", "--param", "K_t=-3"]) == 2
    assert "EMB.K_t = -3 N.m/A is not physical" in capsys.readouterr().err


def test_a_value_outside_table1s_bounds_runs_with_a_warning_naming_the_bound(capsys):
    # alpha = 0.5 rad (28.6 deg) is a physical wedge, outside the paper's box [10, 24.5] deg.
    assert main(["simulate", "--actuator", "EWB", "--param", "alpha=0.5"]) == 0
    printed = capsys.readouterr()
    assert "warning: EWB.alpha = 0.5 rad is outside Table 1's bounds [0.174533, 0.427606] rad" in printed.err
    assert "E_usage_J" in printed.out


def test_table_and_figures_from_cases(tmp_path):
    cases = [Case("EHB", "initial", "ramp", parameter_set("EHB", "initial"))]
    results = run_cases(cases, workers=1)
    table = metrics_table(results)
    assert list(table.columns[:8]) == ["actuator", "parameter_set", "scenario", "E_usage_J", "max_power_W",
                                       "settling_time_s", "overshoot_pct", "paper_E_usage_J"]
    assert table.loc[0, "paper_E_usage_J"] == 174.42 and table.loc[0, "status"] == "ok"
    paths = write_closed_loop_figures(results, tmp_path)
    assert [p.name for p in paths] == ["figure11_EHB_ramp.png"] and paths[0].stat().st_size > 10_000


@pytest.mark.parametrize("where", ["directory", "under a file", "read-only file system"])
def test_a_bad_output_path_is_refused_before_the_run(tmp_path, where, capsys):
    (tmp_path / "file.txt").write_text("")
    output = {"directory": tmp_path, "under a file": tmp_path / "file.txt" / "run.csv",
              "read-only file system": Path("/proc/run.csv")}[where]
    started = time.monotonic()
    assert main(["simulate", "--actuator", "EHB", "--plant", "reference", "--output", str(output)]) == 2
    assert time.monotonic() - started < 2, "refused before the (several seconds long) reference run"
    error = capsys.readouterr().err
    assert error.startswith("error: --output") and ("choose another path" in error or "give a file name" in error)


def test_metrics_are_printed_before_a_write_error(capsys):
    """/dev/full accepts the open and fails the write (ENOSPC), as a full disk does after the check."""
    assert main(["simulate", "--actuator", "EHB", "--output", "/dev/full"]) == 1
    captured = capsys.readouterr()
    assert "E_usage_J = 22.6" in captured.out                       # the result, not lost
    assert "could not be written to /dev/full" in captured.err and "'E_usage_J': 22.6" in captured.err
