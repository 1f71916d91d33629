"""Python reference of an actuator braking the one-wheel vehicle: the oracle of the corner FMUs.

The actuator's reference equations (``orchestrator.physics.reference``) extended by the wheel and body
states, with the same physics as ``BrakeByWire.Vehicle.EHBCorner``, ``EMBCorner`` and ``EWBCorner``:

- wheel:  J_y d(omega)/dt = R_eff F_x - T_b - b_w omega
- body:   M dv/dt = -F_x,  dx/dt = v
- tyre:   F_x = mu(s) M g_n (Burckhardt, ``roads.mu``), s = (v - R_eff omega) / max(|v|, v_min)
- brake:  Coulomb pad friction at the effective radius r_disc, regularized near standstill by
  tanh(sliding speed / (r_disc omega_smooth)). EHB and EMB: two pads, T_b = 2 mu_pad r_disc F_cl
  tanh(omega / omega_smooth). EWB: the wedge's pad (mu_cal) slides at r_disc omega - V_w and its
  friction drags the wedge in that direction (self-reinforcement forward, none at rest, the
  opposite in reverse); the reaction pad (mu_pad) slides at r_disc omega.
- energies: E_brake = int T_b omega dt (what the wheel gives the brake), E_tyre = int F_x (v -
  R_eff omega) dt (contact-patch slip), E_bearing = int b_w omega^2 dt; the vehicle's kinetic energy
  lost equals their sum.

Parameters: the actuator's (``parameters(actuator)``) and the vehicle's (``parameters("Vehicle")``,
whose c1, c2, c3 a road preset sets, ``roads.road_values``). Everything in SI units.
"""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from orchestrator import ACTUATORS
from orchestrator.physics.parameters import check_values, parameters
from orchestrator.physics.reference import ActuatorEquations, InputFunction, ewb_derivatives, equations, integrate
from orchestrator.physics.roads import Road, road_values

VEHICLE_STATES = (("omega", "rad/s"), ("v", "m/s"), ("x", "m"), ("E_brake", "J"), ("E_tyre", "J"),
                  ("E_bearing", "J"))
"""Wheel speed, vehicle speed, distance travelled and the three energies the vehicle loses."""
VEHICLE_SCALE = (100.0, 30.0, 50.0, 1e5, 1e4, 100.0)
"""Typical magnitudes of VEHICLE_STATES in a stop from 100 km/h (kinetic energy 154 kJ)."""
VEHICLE_OUTPUTS = (("v", "m/s"), ("omega", "rad/s"), ("slip", "1"), ("x", "m"), ("T_b", "N.m"),
                   ("E_brake", "J"), ("E_tyre", "J"))
"""The corner's outputs beyond the actuator's (the same names as the corner FMUs')."""


def vehicle_values(values: Mapping[str, float] | None = None, road: str | Road | None = None) -> dict[str, float]:
    """Every vehicle parameter [SI], defaults completed and checked; ``road`` sets c1, c2, c3.

    ValueError names a bad value (e.g. a negative v_start) or an unknown name."""
    merged = dict(values or {})
    if road is not None:
        clash = sorted({"c1", "c2", "c3"} & set(merged))
        if clash:
            raise ValueError(f"give either road or {', '.join(clash)}, not both")
        merged.update(road_values(road))
    return check_values("Vehicle", merged)


def corner_values(actuator: str, values: Mapping[str, float] | None = None,
                  road: str | Road | None = None) -> dict[str, float]:
    """The actuator's and the vehicle's parameters in one checked dict (``values`` may mix both)."""
    if actuator not in ACTUATORS:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
    own, vehicle = set(parameters(actuator)), set(parameters("Vehicle"))
    values = dict(values or {})
    unknown = sorted(set(values) - own - vehicle)
    if unknown:
        raise ValueError(f"the {actuator} corner has no parameter(s) {', '.join(unknown)}; known: "
                         f"{', '.join(sorted(own | vehicle))}")
    return (check_values(actuator, {k: v for k, v in values.items() if k in own})
            | vehicle_values({k: v for k, v in values.items() if k in vehicle}, road))


def slip(v: float, omega: float, p: Mapping[str, float]) -> float:
    """Longitudinal slip [1], positive when braking: (v - R_eff omega) / max(|v|, v_min)."""
    return (v - p["R_eff"] * omega) / max(abs(v), p["v_min"])


def tyre_force(v: float, omega: float, p: Mapping[str, float]) -> float:
    """Tyre force F_x [N] (decelerates the body, spins up the wheel): mu(s) M g_n."""
    s = slip(v, omega, p)
    a = abs(s)
    mu = math.copysign(p["c1"] * (1.0 - math.exp(-p["c2"] * a)) - p["c3"] * a, s)
    return mu * p["M"] * p["g_n"]


def _wedge_direction(omega: float, V_w: float, p: Mapping[str, float]) -> float:
    """Direction of the wedge pad's friction: the disc's sliding speed past the wedge, regularized."""
    return math.tanh((p["r_disc"] * omega - V_w) / (p["r_disc"] * p["omega_smooth"]))


def brake_torque(actuator: str, x_act: np.ndarray, F_cl: float, omega: float, p: Mapping[str, float]) -> float:
    """Brake torque T_b [N m] on the wheel (positive opposes a forward-turning wheel)."""
    reaction = math.tanh(omega / p["omega_smooth"])
    if actuator == "EWB":
        wedge = _wedge_direction(omega, x_act[4], p)
        return p["r_disc"] * F_cl * (p["mu_cal"] * wedge + p["mu_pad"] * reaction)
    return 2.0 * p["mu_pad"] * p["r_disc"] * F_cl * reaction


def corner_equations(actuator: str) -> ActuatorEquations:
    """The state-space form of ``actuator`` with the one-wheel vehicle (name '<actuator>Corner')."""
    act = equations(actuator)
    n = len(act.states)

    def vehicle_part(x, F_cl, p):
        omega, v = x[n], x[n + 1]
        T_b = brake_torque(actuator, x[:n], F_cl, omega, p)
        F_x = tyre_force(v, omega, p)
        return omega, v, T_b, F_x

    def derivatives(x, u, p):
        F_cl = act.clamp_force(x[:n], p)
        if actuator == "EWB":
            dx_act = ewb_derivatives(x[:n], u, p, _wedge_direction(x[n], x[4], p))
        else:
            dx_act = act.derivatives(x[:n], u, p)
        omega, v, T_b, F_x = vehicle_part(x, F_cl, p)
        slide = v - p["R_eff"] * omega
        return np.concatenate([dx_act, [
            (p["R_eff"] * F_x - T_b - p["b_w"] * omega) / p["J_y"],
            -F_x / p["M"],
            v,
            T_b * omega,
            F_x * slide,
            p["b_w"] * omega * omega,
        ]])

    def signals(x, u, p):
        out = act.signals(x[:n], u, p)
        omega, v, T_b, _ = vehicle_part(x, out["F_cl"], p)
        return out | {"v": v, "omega": omega, "slip": slip(v, omega, p), "x": x[n + 2], "T_b": T_b,
                      "E_brake": x[n + 3], "E_tyre": x[n + 4], "E_bearing": x[n + 5]}

    return ActuatorEquations(
        name=f"{actuator}Corner", states=act.states + VEHICLE_STATES, inputs=act.inputs,
        outputs=act.outputs + VEHICLE_OUTPUTS + (("E_bearing", "J"),), derivatives=derivatives,
        signals=signals, state_scale=act.state_scale + VEHICLE_SCALE, clamp_force=None)


def initial_state(actuator: str, p: Mapping[str, float]) -> np.ndarray:
    """Actuator at rest, wheel rolling without slip at v_start."""
    x = np.zeros(len(equations(actuator).states) + len(VEHICLE_STATES))
    n = len(equations(actuator).states)
    x[n] = p["v_start"] / p["R_eff"]
    x[n + 1] = p["v_start"]
    return x


def simulate(actuator: str, inputs: InputFunction, t_end: float, *, params: Mapping[str, float] | None = None,
             road: str | Road | None = None, dt_out: float = 1e-3, breakpoints: Sequence[float] = (),
             rtol: float = 1e-8) -> pd.DataFrame:
    """Open-loop run of the corner from v_start (scipy Radau); columns ``name [unit]``.

    ``inputs(t)`` gives the actuator's inputs (V_in [V], or u_b and u_d [1]); ``params`` may mix the
    actuator's and the vehicle's parameters; ``road`` a preset name (``roads.ROADS``) or Road."""
    p = corner_values(actuator, params, road)
    return integrate(corner_equations(actuator), p, initial_state(actuator, p), inputs, t_end,
                     dt_out=dt_out, breakpoints=breakpoints, rtol=rtol)

