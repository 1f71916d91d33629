"""The one master loop (orchestrator.loop.master): the order of a sample, its stop and its failures,
on a plant that records what it is asked."""

from __future__ import annotations

import pytest

from orchestrator.errors import ClosedLoopFailure, IntegrationError
from orchestrator.loop.master import FailureWords, RowSignals, run_master

WORDS = FailureWords(over_budget=lambda t: f"budget at {t:.4f}",
                     integration_failed=lambda t, err: f"integration at {t:.4f}: {err}")


class CountingPlant:
    """A motor plant whose clamp force is the number of steps taken; its step number ``fail_at`` fails."""

    actuator = "EMB"

    def __init__(self, fail_at: int | None = None):
        self.steps, self.fail_at, self.calls = 0, fail_at, []

    def set_inputs(self, values):
        self.calls.append(("set", dict(values)))

    def do_step(self, h):
        if self.steps == self.fail_at:
            raise IntegrationError("stuck")
        self.steps += 1
        self.calls.append(("step", h))

    def measurements(self):
        return {"F_cl": float(self.steps), "P_usage": 0.0, "E_usage": 0.0, "I_m": 0.0, "omega_m": 0.0}


def control(t, y):
    return (t * 10,), {"V_in": y["F_cl"]}, {"omega_ref": 1.0, "I_ref": 2.0}


def run(plant, **options):
    options = {"h": 0.5, "n_steps": 5, "signals": RowSignals.of("EMB"), "words": WORDS} | options
    return run_master("EMB", plant, options.pop("control", control), **options)


def test_a_row_per_sample_the_inputs_applied_before_the_step():
    plant = CountingPlant()
    rows = run(plant, n_steps=2)
    assert [row[:5] for row in rows] == [(0.0, 0.0, 1.0, 2.0, 0.0), (0.5, 5.0, 1.0, 2.0, 1.0),
                                         (1.0, 10.0, 1.0, 2.0, 2.0)]
    assert plant.calls == [("set", {"V_in": 0.0}), ("step", 0.5), ("set", {"V_in": 1.0}), ("step", 0.5),
                           ("set", {"V_in": 2.0})]      # no step after the last sample


def test_until_ends_the_run_at_the_sample_it_holds_for():
    plant = CountingPlant()
    rows = run(plant, n_steps=10, until=lambda y: y["F_cl"] >= 3.0)
    assert len(rows) == 4 and plant.steps == 3


def test_failures_carry_the_loops_wording():
    with pytest.raises(ClosedLoopFailure, match=r"^integration at 0.5000: stuck$"):
        run(CountingPlant(fail_at=1))
    with pytest.raises(ClosedLoopFailure, match=r"^budget at 0.0000$"):
        run(CountingPlant(), wall_budget=-1.0)
    nan_control = lambda t, y: ((t,), {"V_in": float("nan")}, {"omega_ref": 1.0, "I_ref": 2.0})  # noqa: E731
    with pytest.raises(ClosedLoopFailure, match="EMB closed loop diverged at t = 0.0000 s: controller signals"):
        run(CountingPlant(), control=nan_control)
