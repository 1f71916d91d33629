"""The command line and the results writers it calls."""

from __future__ import annotations

import pandas as pd

from orchestrator.__main__ import main
from orchestrator.parameters import parameter_set
from orchestrator.results import Case, metrics_table, run_cases
from orchestrator.figures import write_closed_loop_figures


def test_simulate_writes_signals_with_units_and_prints_metrics(tmp_path, capsys):
    out = tmp_path / "ehb.csv"
    assert main(["simulate", "--actuator", "EHB", "--scenario", "step", "--output", str(out)]) == 0
    frame = pd.read_csv(out)
    assert {"time [s]", "F_ref [N]", "F_cl [N]", "P_usage [W]", "E_usage [J]", "u_b [1]", "P_cyl [Pa]"} <= set(frame)
    printed = capsys.readouterr().out
    assert "E_usage_J" in printed and "settling_time_s" in printed


def test_bad_parameter_fails_fast_with_the_bound(capsys):
    assert main(["simulate", "--actuator", "EMB", "--param", "K_t=3"]) == 2
    assert "outside Table 1's bounds [0.05, 0.52]" in capsys.readouterr().err


def test_table_and_figures_from_cases(tmp_path):
    cases = [Case("EHB", "initial", "ramp", parameter_set("EHB", "initial"))]
    results = run_cases(cases, workers=1)
    table = metrics_table(results)
    assert list(table.columns[:8]) == ["actuator", "parameter_set", "scenario", "E_usage_J", "max_power_W",
                                       "settling_time_s", "overshoot_pct", "paper_E_usage_J"]
    assert table.loc[0, "paper_E_usage_J"] == 174.42 and table.loc[0, "status"] == "ok"
    paths = write_closed_loop_figures(results, tmp_path)
    assert [p.name for p in paths] == ["figure11_EHB_ramp.png"] and paths[0].stat().st_size > 10_000
