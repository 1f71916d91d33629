"""The stop scenario, its metrics and the slip loop's design (issue 15, items 2, 3 and 6).

The simulated stops (ABS on every road) are in tests/test_vehicle_abs.py.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from orchestrator.control.cascade import design as cascade_design
from orchestrator.physics.parameters import parameter_set
from orchestrator.control import slip as slip_control
from orchestrator.physics import roads
from orchestrator.loop.stop_metrics import ideal_stop, stop_metrics
from orchestrator.physics.stop import (
    V_STOP, Stop, brake_force_per_deceleration, check_stop, full_braking, road_limit, time_limit,
    torque_per_force)
from orchestrator.physics.corner import brake_torque, vehicle_values

G = 9.81


# --- bad input --------------------------------------------------------------------------------------
@pytest.mark.parametrize("stop, words", [
    (Stop(road="gravel"), ["unknown road 'gravel'", "dry_asphalt", "wet_asphalt", "snow", "ice"]),
    (Stop(road="ice", demand=0.8 * G), ["above what ice allows", "at most 0.49", "full_braking('ice')"]),
    (Stop(road="snow", demand=0.2 * G), ["above what snow allows", "0.19"]),
    (Stop(v_start=-10.0), ["v_start = -10", "positive"]),
    (Stop(v_start=0.05), ["at or below 0.1 m/s"]),
    (Stop(v_start=float("nan")), ["v_start = nan"]),
    (Stop(demand=0.0), ["demand = 0.0", "positive"]),
    (Stop(demand=-3.0), ["demand = -3.0"]),
    (Stop(rise_time=-0.1), ["rise_time = -0.1"]),
    (Stop(time_limit=0.1), ["time_limit = 0.1", "longer than the rise time"]),
])
def test_bad_stop_is_refused_naming_what_is_wrong(stop, words):
    with pytest.raises(ValueError) as err:
        check_stop(stop)
    for w in words:
        assert w in str(err.value)


def test_run_stop_refuses_bad_input_before_building_a_plant():
    """The checks come before the controllers are designed and before any plant exists."""
    from orchestrator.loop.stop import run_stop
    built = []
    factory = lambda *args: built.append(args)  # noqa: E731 - records whether the run got that far
    with pytest.raises(ValueError, match="above what wet_asphalt allows"):
        run_stop("EMB", {}, Stop(road="wet_asphalt", demand=0.9 * G), factory)
    with pytest.raises(ValueError, match="unknown actuator"):
        run_stop("ABS", {}, Stop(), factory)
    with pytest.raises(ValueError, match="Table 1's bounds"):
        run_stop("EMB", {"K_t": 5.0}, Stop(), factory)
    assert built == []


def test_full_braking_asks_for_exactly_the_road_limit():
    for name in roads.ROADS:
        stop = check_stop(full_braking(name))
        assert stop.demand == pytest.approx(roads.peak(name)[1] * G, rel=1e-12)
        assert road_limit(name) == stop.demand


def test_driver_force_from_the_wheel_torque_balance():
    """F_ref = (M R + J / R) a / (2 mu_pad r_disc): 0.8 g on the default vehicle needs 12.63 kN."""
    vp = vehicle_values()
    gain = brake_force_per_deceleration("EMB", parameter_set("EMB"), vp)
    expected = (400 * 0.3 + 1.17 / 0.3) * 0.8 * G / (2 * 0.35 * 0.11)
    assert gain * 0.8 * G == pytest.approx(expected, rel=1e-12)
    assert expected == pytest.approx(12.63e3, rel=1e-3)
    stop = Stop(demand=0.8 * G, rise_time=0.2)
    assert [stop.demand_at(t) for t in (-1.0, 0.0, 0.1, 0.2, 5.0)] == pytest.approx([0, 0, 0.4 * G, 0.8 * G, 0.8 * G])


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_torque_per_force_is_the_corner_reference_brake_torque(actuator):
    """k_b against physics.corner.brake_torque on a wheel turning forward far from standstill
    (tanh(1000) = 1), the EWB's wedge at rest; mu_cal moved off mu_pad so the two cannot be confused."""
    params = parameter_set(actuator) | ({"mu_cal": 0.42} if actuator == "EWB" else {})
    vp = vehicle_values()
    x_act = np.zeros(7)
    omega = 1000 * vp["omega_smooth"]
    assert torque_per_force(actuator, params, vp) == pytest.approx(
        brake_torque(actuator, x_act, 1.0, omega, params | vp), rel=1e-12)


@pytest.mark.parametrize("road", sorted(roads.ROADS))
def test_default_time_limit_covers_a_locked_wheel_stop(road):
    """Longer than the stop of a wheel locked from the first instant (the slowest a stop can be, at
    mu_locked g after the demand's rise; ideal_stop's closed form, itself checked by integration below),
    and not absurdly longer."""
    stop = full_braking(road)
    locked, _ = ideal_stop(stop.v_start, roads.mu_locked(road) * G, stop.rise_time)
    assert locked < time_limit(stop) < 4 * locked
    assert time_limit(Stop(time_limit=9.0)) == 9.0


# --- metrics on a stop with a known answer ----------------------------------------------------------
def _frame(t, v, x, slip, P, E):
    return pd.DataFrame({"time [s]": t, "v [m/s]": v, "x [m]": x, "slip [1]": slip, "P_usage [W]": P,
                         "E_usage [J]": E, "E_brake [J]": 0.5 * 400 * (v[0] ** 2 - v ** 2)})


def test_metrics_of_a_constant_deceleration_stop():
    """v = v0 - a t from 27.78 m/s at 7 m/s^2: the stop ends at (v0 - V_STOP)/a, x and E follow."""
    v0, a, h = 100 / 3.6, 7.0, 1e-3
    t = np.arange(0.0, 5.0, h)
    v = np.maximum(v0 - a * t, 0.0)
    x = np.where(v > 0, v0 * t - a * t**2 / 2, v0**2 / (2 * a))
    slip = np.where((t >= 1.0) & (t < 1.5), 1.0, 0.1)      # locked for exactly 0.5 s
    P = 100.0 * np.sin(np.pi * t / 4)                       # peak 100 W at t = 2 s
    E = 50.0 * t                                            # 50 W drawn throughout
    m = stop_metrics(_frame(t, v, x, slip, P, E))
    t_stop = (v0 - V_STOP) / a
    assert m.stopped and m.status == "stopped"
    assert m.stopping_time == pytest.approx(t_stop, abs=1e-9)          # v is linear: interpolation is exact
    assert m.stopping_distance == pytest.approx(v0 * t_stop - a * t_stop**2 / 2, abs=a * h**2)
    assert m.energy == pytest.approx(50.0 * t_stop, abs=1e-9)
    assert m.peak_power == pytest.approx(100.0, abs=1e-4)
    assert m.locked_time == pytest.approx(0.5, abs=h / 2)
    assert m.peak_slip == 1.0
    assert m.brake_work == pytest.approx(0.5 * 400 * (v0**2 - V_STOP**2), rel=1e-6)


def test_a_stop_that_does_not_end_carries_no_numbers():
    t = np.linspace(0.0, 3.0, 301)
    v = 27.0 - 2.0 * t
    m = stop_metrics(_frame(t, v, np.cumsum(v) * 0.01, np.zeros_like(t), np.ones_like(t), t))
    assert not m.stopped
    assert m.status == "not stopped within 3 s (v = 21 m/s at the limit)"
    assert all(value is None for key, value in m.as_dict().items() if key not in ("stopped", "status"))


def test_ideal_stop_against_integration():
    """ideal_stop's closed form against the trapezoid rule on a fine grid (exact for the piecewise
    linear deceleration, so v is exact and x within h^2)."""
    from scipy.integrate import cumulative_trapezoid
    for v0, a, T in ((27.78, 7.85, 0.2), (27.78, 0.49, 0.2), (0.5, 9.0, 0.5)):
        h = 1e-4
        t = np.arange(0.0, 1.2 * v0 / a + T, h)
        v = v0 - cumulative_trapezoid(a * np.minimum(t / T, 1.0), t, initial=0.0)
        x = cumulative_trapezoid(v, t, initial=0.0)
        k = int(np.argmax(v < V_STOP))
        w = (v[k - 1] - V_STOP) / (v[k - 1] - v[k])
        t_ideal, x_ideal = ideal_stop(v0, a, T)
        assert t_ideal == pytest.approx(t[k - 1] + w * h, abs=1e-7)      # 3.6e-9 measured (v quadratic in the rise)
        assert x_ideal == pytest.approx(x[k - 1] + w * (x[k] - x[k - 1]), abs=1e-6)


# --- the slip loop's design -------------------------------------------------------------------------
def test_slip_target_is_below_the_peak_at_the_target_fraction():
    for name in roads.ROADS:
        s_peak, mu_peak = roads.peak(name)
        target = slip_control.slip_target(name)
        assert 0 < target < s_peak
        assert roads.mu(name, target) == pytest.approx(slip_control.TARGET_FRACTION * mu_peak, rel=1e-9)
        assert slip_control.mu_slope(name, target) > 0


def test_slip_plant_matches_the_wheel_equations():
    """The linearized slip plant's pole and DC gain against finite differences of the wheel equations."""
    vp = vehicle_values(road="wet_asphalt")
    R, J, M, F_z = vp["R_eff"], vp["J_y"], vp["M"], vp["M"] * vp["g_n"]
    k_b = torque_per_force("EHB", parameter_set("EHB"), vp)
    v, s0 = 20.0, slip_control.slip_target("wet_asphalt")

    def slip_rate(s, F):   # ds/dt at slip s, clamp force F, speed v (wheel and body equations)
        mu = roads.mu("wet_asphalt", s)
        omega = (1 - s) * v / R
        domega = (R * F_z * mu - k_b * F) / J
        dv = -F_z * mu / M
        return -R * domega / v + omega * R * dv / v**2

    F0 = R * F_z * roads.mu("wet_asphalt", s0) / k_b          # the slip rate is linear in F: any F will do
    ds, dF = 1e-7, 1e-3
    a = -(slip_rate(s0 + ds, F0) - slip_rate(s0 - ds, F0)) / (2 * ds)
    b = (slip_rate(s0, F0 + dF) - slip_rate(s0, F0 - dF)) / (2 * dF)
    plant = slip_control.slip_plant(vp, "wet_asphalt", s0, v, k_b)
    assert plant.poles[0].real == pytest.approx(-a, rel=1e-6)
    assert plant.gain == pytest.approx(b, rel=1e-6)


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_slip_loop_is_internally_stable_on_every_road(actuator):
    """Designed at the target slip and 100 km/h; also stable with the plant at lower speeds (the pole
    moves left as the vehicle slows)."""
    import control as ct
    cascade = cascade_design(actuator, parameter_set(actuator))
    for name in roads.ROADS:
        vp = vehicle_values(road=name)
        slip = slip_control.design(cascade, vp, name, 100 / 3.6)
        assert slip.loop.internally_stable
        T_force = slip_control.force_loop(cascade).T
        for speed in (20.0, 5.0, 1.0):
            k_b = torque_per_force(actuator, cascade.params, vp)
            plant = (T_force * slip_control.slip_plant(vp, name, slip.target, speed, k_b)).to_ss(slip.loop.spec.omega_n)
            closed = ct.feedback(ct.series(slip.loop.controller_ss(), plant), 1)
            assert np.max(np.linalg.eigvals(closed.A).real) < 0, (name, speed)
        loop = slip_control.sampled(slip, 20e3)
        c = loop.controller
        c.x = 5e3 * loop.rest                    # at rest at 5 kN: zero error keeps it there
        outputs = [c.step(0.0)[0] for _ in range(2000)]
        assert outputs == pytest.approx([5e3] * 2000, rel=1e-9)


def test_slip_loop_passes_the_driver_below_the_target_and_releases_above_it():
    """Below the target slip ABS must come to rest at the driver's force, exactly; past it, a locking
    wheel, it must let go. Neither follows from the clamp to
    [0, F_driver]: a loop resting below the driver, or one slow to dump, fails here."""
    cascade = cascade_design("EMB", parameter_set("EMB"))
    design = slip_control.design(cascade, vehicle_values(), "dry_asphalt", 27.0)
    target = slip_control.slip_target("dry_asphalt")
    loop = slip_control.sampled(design, 20e3)
    drivers = 15e3 * np.minimum(np.arange(4000) / 2000, 1.0)
    forces = [loop.step(0.5 * target, float(d), 27.0 - 26.0 * k / 4000) for k, d in enumerate(drivers)]
    assert max(f - d for f, d in zip(forces, drivers)) <= 0.0
    # the ramp's lag (measured: up to 142.5 N, while the integrator climbs from 0), then rest at the driver
    assert forces[-1000:] == pytest.approx([15e3] * 1000, abs=1e-6)
    # 50 ms of a wheel at three times the target slip: measured, below 90 % of the driver after 21 ms
    released = [loop.step(3 * target, 15e3, 20.0) for _ in range(1000)]
    assert released[-1] < 0.9 * 15e3
    assert math.isfinite(loop.force)


def test_slip_error_is_the_slip_error_at_the_target_and_friction_below():
    """Above the target e = s* - s; below it (mu(s*) - mu(s)) / mu'(s*): continuous with the same slope
    at s*, and larger below (the tyre curve is concave), so a deep dump is climbed back quickly."""
    for name in roads.ROADS:
        target = slip_control.slip_target(name)
        error = slip_control.slip_error(name, target)
        assert error(target) == 0.0 and error(target + 0.1) == pytest.approx(-0.1)
        ds = 1e-7 * target
        assert (error(target - ds) - error(target)) / ds == pytest.approx(1.0, rel=1e-5)
        assert error(0.0) == pytest.approx(roads.mu(name, target) / slip_control.mu_slope(name, target), rel=1e-12)
        assert error(0.0) > 5 * target


@pytest.mark.parametrize("parameter_set_name", ["initial", "paper_nl"])
def test_valve_hold_duty_balances_the_orifice_flows(parameter_set_name):
    """ValveHold.duty: at the duty u it returns for a pressure, the build valve (open u, from P_in) and the
    dump valve (open 1 - u, to the tank) pass the same flow in the plant's orifice law, so closed valves
    and that duty hold the same pressure; the state it sets is the valve controller's rest at u."""
    from orchestrator.control.discrete import sampled_controllers
    from orchestrator.physics.reference import orifice_flow
    p = parameter_set("EHB", parameter_set_name)
    (valves,) = sampled_controllers(cascade_design("EHB", p))
    hold = slip_control.valve_hold(p, valves)
    for P in (0.0, 1e3, 2e5, 3.39e6, 6e6, 0.999 * p["P_in"], p["P_in"]):
        u = hold.duty(P)
        assert 0.0 <= u <= 1.0
        build = orifice_flow(p["P_in"] - P, u, p["S_b"], p)
        dump = orifice_flow(P, 1.0 - u, p["S_d"], p)
        assert build == pytest.approx(dump, rel=1e-12, abs=1e-18), P
    assert hold.duty(-1e5) == 0.0 and hold.duty(2 * p["P_in"]) == 1.0
    valves.x = hold.state(3.39e6)
    assert valves.step(0.0)[0] == pytest.approx(hold.duty(3.39e6), rel=1e-9)


def test_stop_metrics_edges_with_known_answers():
    """The edges mutation testing found unheld (tools/mutation.py): a stop ending at the second sample,
    a slip exactly at the lock threshold, the status of a stop still running, and the bad frames."""
    from orchestrator.loop.stop_metrics import LOCK_SLIP, column
    t = np.array([0.0, 0.1])
    m = stop_metrics(_frame(t, np.array([1.0, 0.0]), np.array([0.0, 0.05]), np.full(2, LOCK_SLIP),
                            np.zeros(2), np.zeros(2)))
    assert m.stopped and m.stopping_time == pytest.approx(0.09, rel=1e-12)   # v crosses 0.1 m/s at 0.09 s
    assert m.locked_time == pytest.approx(0.1, rel=1e-12)    # slip = LOCK_SLIP is locked, the sample held 0.1 s
    running = stop_metrics(_frame(np.array([0.0, 1.0, 2.0]), np.array([25.0, 23.0, 21.0]), np.zeros(3),
                                  np.zeros(3), np.zeros(3), np.zeros(3)))
    assert running.stopped is False and running.status == "not stopped within 2 s (v = 21 m/s at the limit)"
    with pytest.raises(ValueError, match="at least two samples"):
        stop_metrics(_frame(t[:1], np.array([1.0]), np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1)))
    with pytest.raises(ValueError, match=r"starts below 0.1 m/s: nothing to stop"):
        stop_metrics(_frame(t, np.array([0.05, 0.0]), np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2)))
    with pytest.raises(KeyError, match=r"no column 'omega'; columns: \['time \[s\]'"):
        column(_frame(t, np.array([1.0, 0.0]), np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2)), "omega")
