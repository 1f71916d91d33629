"""The reference plant's fixed-step SDIRK against scipy's Radau on the same held inputs."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from orchestrator.loop.plants import ReferencePlant
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.reference import equations

from test_closed_loop import initial_step

WINDOW = 0.05
"""Length [s] of the compared stretch: from 10 ms before the force first exceeds 1 kN, where the
pads touch, the loop acts hard and the force builds up."""


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_sdirk_agrees_with_radau_on_the_recorded_inputs(actuator):
    run = initial_step(actuator)
    eq = equations(actuator)
    p = parameter_set(actuator, "initial")
    names = [n for n, _ in eq.inputs]
    U = run.frame[[f"{n} [{u}]" for n, u in eq.inputs]].to_numpy()
    h = 50e-6
    k0 = max(int(np.argmax(run.frame["F_cl [N]"].to_numpy() > 1e3)) - 200, 0)
    k1 = k0 + int(round(WINDOW / h))
    plant = ReferencePlant(actuator)
    plant.reset(p)
    for k in range(k0):
        plant.set_inputs(dict(zip(names, U[k])))
        plant.do_step(h)
    x_ref = plant.x.copy()
    atol = np.asarray(eq.state_scale) * 1e-11
    F_sdirk, F_radau = [], []
    for k in range(k0, k1):
        u = dict(zip(names, U[k]))
        plant.set_inputs(u)
        plant.do_step(h)
        sol = solve_ivp(lambda t, y: eq.derivatives(y, u, p), (0.0, h), x_ref, method="Radau",
                        rtol=1e-10, atol=atol)
        x_ref = sol.y[:, -1]
        F_sdirk.append(plant.measurements()["F_cl"])
        F_radau.append(eq.signals(x_ref, u, p)["F_cl"])
    F_sdirk, F_radau = np.array(F_sdirk), np.array(F_radau)
    assert np.max(F_radau) > 500, "the window should see the force build up"
    assert np.max(np.abs(F_sdirk - F_radau)) < 1e-4 * 10e3
    energy = plant.x[-1]
    assert abs(energy - x_ref[-1]) < 1e-4 * abs(x_ref[-1])
    # The closed loop recorded the same plant: replaying its inputs reproduces its force.
    np.testing.assert_allclose(F_sdirk, run.frame["F_cl [N]"].to_numpy()[k0 + 1:k1 + 1], rtol=1e-9, atol=1e-6)
