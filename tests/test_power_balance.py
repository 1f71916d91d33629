"""Bond-graph power balance: source energy = stored energy + dissipated energy, per actuator."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

from orchestrator.physics.examples import EXAMPLES

from conftest import rumoca_run

LARGEST_RESIDUAL = 4e-3
"""Residual as a fraction of the energy moved (powers integrated by the trapezoid rule on rumoca's
0.1 ms output grid). Measured: 4.0e-4 (EHB), 1.3e-4 (EMB), 5.0e-5 (EWB); the bound is ten times the largest."""


@pytest.mark.parametrize("example", sorted(EXAMPLES))
def test_energy_from_sources_equals_stored_plus_lost(example):
    ex, run = EXAMPLES[example], rumoca_run(example)
    t = run["time"].to_numpy()
    source = cumulative_trapezoid(run[f"{ex.instance}.P_source"], t, initial=0)
    lost = cumulative_trapezoid(run[f"{ex.instance}.P_loss"], t, initial=0)
    stored = run[f"{ex.instance}.E_stored"].to_numpy()
    stored = stored - stored[0]
    scale = max(np.max(np.abs(source)), np.max(np.abs(stored + lost)))
    assert scale > 0.1, f"{example}: too little energy moves to check a balance ({scale} J)"
    residual = np.max(np.abs(source - stored - lost)) / scale
    assert residual < LARGEST_RESIDUAL, f"{example}: power-balance residual {residual:.3%} of the energy delivered"


def test_balance_detects_a_missing_loss():
    """The check above can fail: dropping the winding loss from the ledger breaks the balance."""
    ex, run = EXAMPLES["EMBVoltageSteps"], rumoca_run("EMBVoltageSteps")
    t = run["time"].to_numpy()
    source = cumulative_trapezoid(run["emb.P_source"], t, initial=0)
    lost = cumulative_trapezoid(run["emb.P_loss"] - run["emb.drive.winding.lossPower"], t, initial=0)
    stored = run["emb.E_stored"].to_numpy() - run["emb.E_stored"].iloc[0]
    assert np.max(np.abs(source - stored - lost)) / np.max(np.abs(source)) > 0.05
