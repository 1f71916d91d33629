"""ABS in simulated stops: the compiled loop over the corner FMUs (issue 15, item 6's ABS test).

Heavy runs (every actuator from 100 km/h on every road) are in `make vehicle`; here the paper's
nonlinear-optimized sets brake as hard as each road allows, from speeds that keep the stops short:
every actuator on every road. The EHB's corner is the slow one in the kernel (its four stops here
take about 23 s); on snow and ice its force settles at or below the target slip's, so its slip loop
hardly acts there and those stops check only that the wheel does not lock and the tyre works near its
peak.
"""

from __future__ import annotations

import numpy as np
import pytest

from orchestrator.control.discrete import CONTROL_RATE
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics import roads
from orchestrator.physics.stop import full_braking

ABS_STOPS = {"dry_asphalt": 100 / 3.6, "wet_asphalt": 100 / 3.6, "snow": 30 / 3.6, "ice": 10 / 3.6}
"""Start speed [m/s] of each road's full-braking stop: 100 km/h where the stop is short; lower on snow
and ice, whose 100 km/h stops (16 s and 57 s) are in `make vehicle`. A slower start is the harder
case for the slip loop (its plant's unstable pole beyond the peak grows as 1/v)."""
STOP_AGREEMENT = {"F_ref [N]": 1e-5, "F_cl [N]": 2e-4, "v [m/s]": 3e-4, "slip [1]": 0.02, "x [m]": 1.5e-4,
                  "E_usage [J]": 3e-4, "omega [rad/s]": 8e-3, "stopping_time": 2e-4, "stopping_distance": 1.5e-4,
                  "energy": 3e-4, "peak_slip": 2e-5, "locked_time": 2.5e-3}
"""Compiled against Python stop, ten times what was measured: the largest difference of a signal over
its peak (F_ref 7.2e-7 (1.5e-4 before the cut-off speed fixed the low-speed force), F_cl 2.1e-5,
v 3.0e-5, slip 1.9e-3 while the wheel runs to slip 0.99, x 1.3e-5, E_usage 2.9e-5, omega 7.6e-4),
and the relative difference of a metric (stopping time 2.1e-5, distance 1.4e-5, energy 2.9e-5, peak
slip 2.2e-6, locked time one 50 us sample of 0.208 s, 2.4e-4). The FMU and the reference integrate
the same equations with different state variables (momenta against speeds)."""
EHB_ENGAGES = ("dry_asphalt", "wet_asphalt")
"""Where the EHB's slip loop takes over from the driver in these stops, so its valve loop is checked
against the slip loop (on snow and ice its force settles at or below the target slip's)."""
EHB_OVERSHOOT = 2.2e3
"""Largest F_cl - F_ref [N] once the slip loop has engaged: ten times the 221 N (dry) and 165 N (wet)
measured. Without abs.ValveHold the valve loop left the dead band building: 7.2 kN on wet asphalt."""
EHB_ENERGY_GROWTH = 0.13
"""Energy drawn after the slip loop engaged, over the energy drawn until then: at most this (ten times
the 1.3 % (dry) and 0.55 % (wet) measured). With Fig. 5's valves (both open at u_b = u, u_d = 1 - u)
while modulating it was 430 % (wet)."""
FRICTION_USED = 0.85
"""While the vehicle is faster than 1 m/s and the force has been built (t > 1 s), the tyre's mean
friction coefficient is at least this fraction of the road's peak: the slip is held near the peak.
Measured: 0.967-0.972 on dry, wet and snow (the EHB 0.970 on dry and wet, 0.968 on snow), 0.93 (EMB),
0.915 (EWB) and 0.870 (EHB) on ice (the EWB holds ice's slip a little below its 1.1 % target; the
EHB's force stays in its valves' 100 N dead band below the 0.79 kN that ice allows, an eighth of it,
and its slip at 0.007); the slip target itself is at 0.97 of the peak."""


@pytest.fixture(scope="module")
def corner_fmus():
    from orchestrator.fmi.plant import FMU_DIRECTORY
    missing = [a for a in ("EHB", "EMB", "EWB") if not (FMU_DIRECTORY / f"{a}Corner.fmu").is_file()]
    if missing:
        pytest.fail(f"corner FMUs {missing} missing: run `make fmus`")
    return FMU_DIRECTORY


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_abs_keeps_the_wheel_from_locking_on_every_road(corner_fmus, actuator):
    """Full braking (the road's peak deceleration asked for in 0.2 s) with the slip loop: the wheel never
    locks (slip below LOCK_SLIP while v > V_STOP) and the tyre works near its friction peak. The EHB's
    valve loop does not build against the slip loop, nor waste flow while it modulates."""
    from orchestrator.loop.fast_stop import run_stop
    from orchestrator.loop.stop_metrics import column
    p = parameter_set(actuator, "paper_nl")
    used = {}
    for road, v_start in ABS_STOPS.items():
        run = run_stop(actuator, p, full_braking(road, slip_control=True, v_start=v_start))
        m = run.metrics
        assert m.stopped, (road, m.status)
        assert m.locked_time == 0.0, (road, m)
        t, v, slip, F_ref, F_driver, F_cl, E = (column(run.frame, name) for name in
                                                 ("time", "v", "slip", "F_ref", "F_driver", "F_cl", "E_usage"))
        built = (t > 1.0) & (v > 1.0)
        used[road] = float(np.mean(roads.mu(road, slip[built]))) / roads.peak(road)[1]
        if actuator == "EHB" and road in EHB_ENGAGES:
            engaged = int(np.argmax((F_ref < F_driver) & (t > full_braking(road).rise_time)))
            assert engaged > 0, road
            assert np.max(F_cl[engaged:] - F_ref[engaged:]) <= EHB_OVERSHOOT, road
            assert m.energy - E[engaged] <= EHB_ENERGY_GROWTH * E[engaged], (road, m.energy, E[engaged])
    assert min(used.values()) >= FRICTION_USED, used


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_below_the_cut_off_speed_the_slip_loop_asks_a_fixed_force(corner_fmus, actuator):
    """Full braking from 5 m/s on dry asphalt with ABS: no lock while the vehicle is faster than the slip
    loop's cut-off speed (abs.CUTOFF_TIME: 2.87 m/s here); below it the slip loop no longer acts on the
    slip and asks for abs.low_speed_force. Measured: the EHB and EWB do not lock at all; the EMB's
    2 Hz force loop cannot catch the wheel once it is past the peak at this speed, and it locks from
    2.06 m/s to the end (0.21 s, 0.17 s without the cut-off), below the cut-off."""
    from orchestrator.control import slip as slip_control
    from orchestrator.loop.fast_stop import run_stop
    from orchestrator.loop.stop import prepare
    from orchestrator.loop.stop_metrics import LOCK_SLIP, column
    p = parameter_set(actuator, "paper_nl")
    stop = full_braking("dry_asphalt", slip_control=True, v_start=5.0)
    design = prepare(actuator, p, stop).slip
    run = run_stop(actuator, p, stop)
    assert run.metrics.stopped, run.metrics.status
    t, v, slip, F_ref, F_driver = (column(run.frame, n) for n in ("time", "v", "slip", "F_ref", "F_driver"))
    assert not np.any((slip >= LOCK_SLIP) & (v > design.cutoff))
    below = np.nonzero(v < design.cutoff)[0]
    assert len(below) > 100
    held = below[int(CONTROL_RATE / slip_control.SLIP_RATE):]      # from the first slip-loop sample below
    assert np.all(F_ref[held] == np.minimum(design.low_speed_force, F_driver[held]))
    assert np.all(F_ref[held] < F_driver[held])                   # engaged: less than the driver asks


def test_without_abs_the_same_stop_locks_and_is_longer(corner_fmus):
    """The check above can fail: with the slip loop off, the wet-asphalt stop locks the EMB's wheel.
    And the README's verdict, on the same stop: with ABS the EMB stops shorter than locked (the full
    `make vehicle` table: 57.9 m against 66.1 m, 12 % shorter; held here as at least 5 %)."""
    from orchestrator.loop.fast_stop import run_stop
    p = parameter_set("EMB", "paper_nl")
    m = run_stop("EMB", p, full_braking("wet_asphalt")).metrics
    assert m.stopped and m.locked_time > 0.5, m
    with_abs = run_stop("EMB", p, full_braking("wet_asphalt", slip_control=True)).metrics
    assert with_abs.stopped and with_abs.locked_time == 0.0, with_abs
    assert with_abs.stopping_distance < 0.95 * m.stopping_distance, (with_abs.stopping_distance, m.stopping_distance)


def test_compiled_stop_matches_the_python_stop(corner_fmus):
    """loop.fast_stop.run_stop (C kernel, corner FMU) against loop.stop.run_stop (Python master, corner
    reference): a short full-braking stop with ABS, sample for sample and in its metrics. From 5 m/s
    the slip loop cannot keep the EMB's wheel from locking below 2.06 m/s (the force loop is slower
    than the wheel at this speed), and below the cut-off it asks a fixed force: both loops must say
    so alike."""
    from orchestrator.loop.fast_stop import run_stop as fast_stop
    from orchestrator.loop.stop import run_stop
    from orchestrator.loop.plants import CornerPlant
    p = parameter_set("EMB", "paper_nl")
    stop = full_braking("dry_asphalt", slip_control=True, v_start=5.0)
    python = run_stop("EMB", p, stop, lambda a, vp: CornerPlant(a, vp))
    compiled = fast_stop("EMB", p, stop)
    assert list(compiled.frame.columns) == list(python.frame.columns)
    assert len(compiled.frame) == len(python.frame)
    for name in ("F_ref [N]", "F_cl [N]", "v [m/s]", "slip [1]", "x [m]", "E_usage [J]", "omega [rad/s]"):
        a, b = compiled.frame[name].to_numpy(), python.frame[name].to_numpy()
        assert np.max(np.abs(a - b)) <= STOP_AGREEMENT[name] * np.max(np.abs(b)), name
    for key in ("stopping_time", "stopping_distance", "energy", "peak_slip", "locked_time"):
        assert getattr(compiled.metrics, key) == pytest.approx(getattr(python.metrics, key), rel=STOP_AGREEMENT[key],
                                                              abs=1e-12), key
