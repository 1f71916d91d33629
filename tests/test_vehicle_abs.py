"""The stop's controllers in C against their Python definition, and ABS in simulated stops (issue 15).

``loop.stop.StopControllers`` (driver demand, ``control.slip.SlipLoop``, the actuator's cascade) is the
definition; the kernel's stop fields (fastloop/c/loop.c: stop_reference, slip_step, valve_hold) are
held to it sample for sample over measurement sequences that drive the slip loop through engaging,
limiting at zero and at the driver's force, and handing back, and the EHB's valves in and out of
the dead band.
"""

from __future__ import annotations

import numpy as np
import pytest

from orchestrator.control.discrete import CONTROL_RATE
from orchestrator.loop.fastloop import kernel
from orchestrator.physics.plant_signals import plant_units
from orchestrator.physics.parameters import parameter_set
from orchestrator.control import slip as slip_control
from orchestrator.loop.fast_stop import control_sequence, corner_outputs
from orchestrator.loop.stop import StopControllers, prepare
from orchestrator.physics.stop import full_braking

SAMPLES = 8000
"""0.4 s at 20 kHz: 400 slip-controller samples."""
AGREEMENT = 1e-10
"""Largest difference of any signal relative to its largest |value| (or 1). Measured: 1.2e-11 for the
EWB (its initial set's unstable speed controller amplifies rounding sample by sample), 7.5e-15 for
the EMB: the two sum the matrix products in different orders."""


def corner_sequence(actuator: str, target: float, seed: int) -> np.ndarray:
    """Random corner outputs in the order of ``corner_outputs``: the actuator's as noise around a
    force ramp, the vehicle slowing from 27 m/s to below the slip loop's cut-off speed (at 0.31 s),
    the slip swinging from 0 to 4 times the target (the slip loop engages, lowers the force to its
    floor of zero, climbs back to the driver's force)."""
    rng = np.random.default_rng(seed)
    t = np.arange(SAMPLES) / CONTROL_RATE
    slip = target * (2.0 + 2.0 * np.sin(2 * np.pi * 5.0 * t - np.pi / 2)) * np.minimum(t / 0.1, 1.0)
    slip += rng.normal(0.0, 0.05 * target, SAMPLES)
    columns = {"F_cl": 15e3 * np.minimum(t / 0.3, 1.0) + rng.normal(0.0, 300.0, SAMPLES),
               "P_usage": rng.normal(0.0, 50.0, SAMPLES), "E_usage": np.cumsum(rng.random(SAMPLES)),
               "P_cyl": rng.uniform(0.0, 1e7, SAMPLES), "I_m": rng.normal(0.0, 3.0, SAMPLES),
               "omega_m": rng.normal(0.0, 50.0, SAMPLES), "v": np.maximum(27.0 - 80.0 * t, 0.5),
               "omega": 80.0 - 30.0 * t,
               "slip": slip, "x": 27.0 * t, "T_b": rng.uniform(0.0, 1500.0, SAMPLES),
               "E_brake": np.cumsum(rng.random(SAMPLES)), "E_tyre": np.cumsum(rng.random(SAMPLES))}
    return np.column_stack([columns[name] for name in corner_outputs(actuator)])


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_c_stop_controllers_match_python(actuator):
    p = parameter_set(actuator)
    stop = full_braking("wet_asphalt", slip_control=True)
    setup = prepare(actuator, p, stop)
    measured = corner_sequence(actuator, setup.slip.target, seed=len(actuator))
    names = corner_outputs(actuator)
    control = StopControllers(setup)
    inputs = [n for n, _ in plant_units(actuator, "inputs")]
    rows, engaged = [], []
    for k, values in enumerate(measured):
        driver, u, internal = control.step(k / CONTROL_RATE, dict(zip(names, values)))
        rows.append([*driver, *(u[n] for n in inputs), *internal.values()])
        engaged.append(control.slip_loop.engaged)
    definition = np.array(rows)
    c_signals, status, failing = control_sequence(actuator, p, stop, measured)
    assert (status, failing) == (kernel.OK, -1)
    difference = np.max(np.abs(c_signals - definition), axis=0) / np.maximum(np.max(np.abs(definition), axis=0), 1.0)
    assert np.all(difference < AGREEMENT), difference
    # the sequence drove every branch: engaged and not, F_ref at zero, between, and at the driver's force
    F_driver, F_ref = definition[:, 1], definition[:, 2]
    assert any(engaged) and not all(engaged)
    assert np.any(F_ref == 0.0) and np.any((F_ref > 0) & (F_ref < F_driver)) and np.any((F_ref == F_driver) & (F_ref > 0))
    below = measured[:, names.index("v")] < setup.slip.cutoff      # and held below the cut-off
    assert np.any(below & np.array(engaged)) and np.any(~below & np.array(engaged))
    if actuator == "EHB":       # and the valves both closed (abs.ValveHold sets the state) and open
        closed = (definition[:, 3] == 0.0) & (definition[:, 4] == 0.0)
        assert 0 < np.sum(closed) < len(closed) // 2
        assert np.any(closed & np.array(engaged)) and np.any(~closed & np.array(engaged))

