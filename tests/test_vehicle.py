"""The one-wheel vehicle braked by the EMB: the physics of Eqs for wheel, mass and tyre hold in rumoca's run."""

from __future__ import annotations

import numpy as np
from scipy.integrate import cumulative_trapezoid

from orchestrator.library import frontend as modelica
from orchestrator.physics.parameters import parameters


def test_emb_brakes_the_one_wheel_vehicle():
    run = modelica.simulate("BrakeByWire.Examples.EMBBrakingVehicle", 2.0, dt=1e-3)
    run = run.assign(time=np.round(run["time"], 9)).drop_duplicates("time", keep="last")
    p = {k: v.value for k, v in parameters("Vehicle").items()}
    t, v, F_cl = run["time"].to_numpy(), run["vehicle.v"].to_numpy(), run["emb.F_cl"].to_numpy()
    assert F_cl.max() > 3e3
    # Brake torque is two pad faces times mu_pad r_disc F_cl while the wheel turns.
    np.testing.assert_allclose(run["vehicle.brake.tau_b"], 2 * p["mu_pad"] * p["r_disc"] * F_cl
                               * np.tanh(run["vehicle.omega"] / 0.1), rtol=1e-9, atol=1e-9)
    # The body decelerates by the tyre force alone: M dv/dt = -F_x.
    dv = v - v[0]
    expected = -cumulative_trapezoid(run["vehicle.car.tyre.F_x"], t, initial=0) / p["M"]
    np.testing.assert_allclose(dv, expected, atol=1e-3 * abs(dv).max())
    assert v[-1] < v[0] - 1.0, "a clamp force of several kN must slow a 400 kg quarter car"
    # Braking slip stays positive and on the stable side of the Burckhardt peak (about 0.17 on dry asphalt).
    slip = run["vehicle.slip"].to_numpy()
    assert slip.min() >= -1e-6 and 0 < slip.max() < 0.17
    # Kinetic energy lost = brake + tyre + bearing dissipation.
    kinetic = 0.5 * p["M"] * v**2 + 0.5 * p["J_y"] * run["vehicle.omega"].to_numpy() ** 2
    lost = cumulative_trapezoid(run["vehicle.brake.lossPower"] + run["vehicle.car.tyre.lossPower"]
                                + run["vehicle.car.bearing.lossPower"], t, initial=0)
    assert abs((kinetic[0] - kinetic[-1]) - lost[-1]) < 0.005 * lost[-1]
