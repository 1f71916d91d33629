"""The stop scenario: the driver's deceleration demand, turned into a clamp-force reference.

A stop starts with the vehicle at ``v_start`` [m/s], the wheel rolling without slip. The driver's
demanded deceleration rises linearly from 0 to ``demand`` [m/s^2] in ``rise_time`` [s] and is then
held (the issue's example: 0.8 g reached in 0.2 s). The demand becomes a clamp-force reference
through the wheel's torque balance at rolling without slip, where the wheel decelerates at a/R_eff
and the tyre carries the body's inertia force M a:

    T_b = (M R_eff + J_y / R_eff) a,    F_ref = T_b / k_b

with k_b the brake torque per clamp force of a forward-turning wheel (``torque_per_force``: two pads
2 mu_pad r_disc for the EHB and EMB; the wedge's pad and the reaction pad r_disc (mu_cal + mu_pad)
for the EWB, as ``physics.corner.brake_torque``); bearing damping, a few N m, is left to the
force loop (``brake_force_per_deceleration``). This is
the reference the actuator's own clamp-force cascade follows; the slip controller (``abs``) can
only lower it.

The stop ends when the vehicle speed falls below ``V_STOP``; one that has not ended by its
``time_limit`` is reported as not stopped (``metrics``), never scored as a number.

Bad input is refused before any simulation (``check_stop``): an unknown road, a speed that is not
positive, and a demand above what the road allows (its peak friction times g: the most a rolling
tyre can transmit). ``full_braking(road)`` is the stop that asks for exactly that most.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Mapping

from orchestrator.physics import roads
from orchestrator.physics.corner import vehicle_values

V_START = 100 / 3.6
"""Initial speed of the stop [m/s] (100 km/h)."""
DEMAND_G = 0.8
"""Demanded deceleration of the default stop, in units of g_n."""
RISE_TIME = 0.2
"""Time [s] in which the driver's demand reaches its final value."""
V_STOP = 0.1
"""Vehicle speed [m/s] below which the stop has ended: the tyre's slip regularization speed v_min,
below which slip (and so ABS and lock) lose their meaning. The distance still to go from there at
the smallest deceleration studied (ice, 0.05 g) is v^2 / (2 a) = 1 cm."""
TIME_LIMIT_FACTOR = 2.0
"""Default time limit: this factor times the rise time plus v_start over the smaller of the demand and
the locked wheel's deceleration (mu_locked g), the slowest a stop that does brake can be."""


@dataclass(frozen=True)
class Stop:
    """One stop: where, from which speed, how hard, with or without slip control."""

    road: str = "dry_asphalt"
    """A key of ``roads.ROADS``."""
    v_start: float = V_START
    """Initial vehicle speed [m/s]."""
    demand: float = DEMAND_G * 9.81
    """Driver's demanded deceleration [m/s^2]."""
    rise_time: float = RISE_TIME
    """Time [s] to reach ``demand`` (0: a step)."""
    slip_control: bool = False
    """True: the ABS slip loop limits the clamp-force reference (``abs``)."""
    time_limit: float | None = None
    """Simulated time [s] after which a stop that has not ended is reported as not stopped;
    None: the default (``default_time_limit``)."""

    def demand_at(self, t: float) -> float:
        """Driver's demanded deceleration [m/s^2] at time t [s]."""
        if self.rise_time <= 0.0:
            return self.demand
        return self.demand * min(max(t, 0.0) / self.rise_time, 1.0)

    @property
    def label(self) -> str:
        return f"{self.road}, {self.v_start * 3.6:.0f} km/h, {self.demand / 9.81:.2f} g, ABS {'on' if self.slip_control else 'off'}"


def torque_per_force(actuator: str, params: Mapping[str, float], vehicle: Mapping[str, float]) -> float:
    """Brake torque [N m] per clamp force [N] on a forward-turning wheel: r_disc (mu_cal + mu_pad) for
    the EWB (wedge pad and reaction pad), 2 mu_pad r_disc for the EHB and EMB (two pads)."""
    if actuator == "EWB":
        return vehicle["r_disc"] * (params["mu_cal"] + vehicle["mu_pad"])
    return 2.0 * vehicle["mu_pad"] * vehicle["r_disc"]


def brake_force_per_deceleration(actuator: str, params: Mapping[str, float], vehicle: Mapping[str, float]) -> float:
    """Clamp force [N] per demanded deceleration [m/s^2]: (M R_eff + J_y / R_eff) / k_b."""
    v = vehicle
    return (v["M"] * v["R_eff"] + v["J_y"] / v["R_eff"]) / torque_per_force(actuator, params, vehicle)


def road_limit(road: str, vehicle: Mapping[str, float] | None = None) -> float:
    """The largest deceleration [m/s^2] the road allows a rolling tyre: its peak friction times g_n."""
    g = (vehicle or vehicle_values())["g_n"]
    return roads.peak(road)[1] * g


def full_braking(road: str, **changes) -> Stop:
    """The stop that demands the most ``road`` allows (``road_limit``), reached in RISE_TIME."""
    return replace(Stop(road=road, demand=road_limit(road)), **changes)


def default_time_limit(stop: Stop, vehicle: Mapping[str, float] | None = None) -> float:
    """TIME_LIMIT_FACTOR (rise_time + v_start / min(demand, mu_locked g)) [s]."""
    g = (vehicle or vehicle_values())["g_n"]
    slowest = min(stop.demand, roads.mu_locked(stop.road) * g)
    return TIME_LIMIT_FACTOR * (stop.rise_time + stop.v_start / slowest)


def time_limit(stop: Stop, vehicle: Mapping[str, float] | None = None) -> float:
    """The stop's time limit [s]: its own, or the default."""
    return stop.time_limit if stop.time_limit is not None else default_time_limit(stop, vehicle)


def check_stop(stop: Stop, vehicle: Mapping[str, float] | None = None) -> Stop:
    """``stop`` if it can be simulated; ValueError naming what is wrong and what to do otherwise."""
    if not isinstance(stop, Stop):
        raise TypeError(f"expected a Stop, got {type(stop).__name__}")
    roads.road(stop.road)                                   # unknown road: ValueError listing the known ones
    if not (isinstance(stop.v_start, (int, float)) and math.isfinite(stop.v_start) and stop.v_start > 0):
        raise ValueError(f"v_start = {stop.v_start!r} m/s: the stop needs a positive, finite initial speed "
                         f"(forward driving; e.g. {V_START:.2f} m/s = 100 km/h)")
    if stop.v_start <= V_STOP:
        raise ValueError(f"v_start = {stop.v_start:g} m/s is at or below {V_STOP:g} m/s, where a stop counts as "
                         f"ended: start faster")
    if not (math.isfinite(stop.demand) and stop.demand > 0):
        raise ValueError(f"demand = {stop.demand!r} m/s^2: the driver's demanded deceleration must be positive "
                         f"and finite (e.g. {DEMAND_G} g = {DEMAND_G * 9.81:.2f} m/s^2)")
    vehicle = vehicle or vehicle_values()
    limit = road_limit(stop.road, vehicle)
    if stop.demand > limit * (1 + 1e-9):
        s_peak, mu_peak = roads.peak(stop.road)
        raise ValueError(f"demand = {stop.demand:.3g} m/s^2 ({stop.demand / vehicle['g_n']:.3g} g) is above what "
                         f"{stop.road} allows: at most {limit:.3g} m/s^2 ({mu_peak:.3g} g, Burckhardt's peak "
                         f"friction at slip {s_peak:.3g}); ask for at most that (full_braking('{stop.road}'))")
    if not (math.isfinite(stop.rise_time) and stop.rise_time >= 0):
        raise ValueError(f"rise_time = {stop.rise_time!r} s must be zero (a step) or positive")
    if stop.time_limit is not None and not (math.isfinite(stop.time_limit) and stop.time_limit > stop.rise_time):
        raise ValueError(f"time_limit = {stop.time_limit!r} s must be finite and longer than the rise time "
                         f"({stop.rise_time:g} s); None takes the default")
    return stop

