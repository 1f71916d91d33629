"""The actuators braking the one-wheel vehicle (Vehicle.EHBCorner, EMBCorner, EWBCorner).

Physics: a locked wheel on dry asphalt stops in v^2 / (2 mu_lock g); the kinetic energy lost is the
brake work plus the tyre and bearing losses; actuator and vehicle together keep the power balance.
Numerics: the corner FMUs (`make fmus`) agree with the Python reference (orchestrator.physics.corner),
the compiled closed loop over a corner FMU with the Python loop over the reference, and the example
simulated by rumoca with the reference. The EWB's wedge: self-reinforcing while the disc turns forward,
not at rest, the other way in reverse. Bad input: clear errors.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import read_model_description
from scipy.integrate import cumulative_trapezoid

from orchestrator.loop import closed_loop
from orchestrator.library import frontend as modelica
from orchestrator.loop.fastloop import loop
from orchestrator.loop.plants import CornerPlant
from orchestrator.fmi.plant import FMUSlave, fmu_path
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.reference import equations
from orchestrator.physics.scenarios import Scenario
from orchestrator.physics import corner
from orchestrator.physics import roads

from test_parameter_asserts import initialize

T_OPEN = 0.6
"""Open-loop runs [s]: the clamp force builds up and the tyre slips (the wheel locks under the EMB)."""
H = 1e-3
"""Communication and output step of the open-loop runs [s]."""
APPLY = 0.02
"""The input steps on at this time [s]."""
SIGNALS = ("F_cl", "E_usage", "v", "omega", "slip", "x", "T_b", "E_brake", "E_tyre")
AGREEMENT = 2e-4
"""FMU vs Python reference, each signal's largest difference over its peak (or FLOOR). Measured 1.8e-5
(EMB on snow, T_b), 9.4e-6 (EWB at rest, T_b), 8.5e-6 (EWB slip): the FMU's CVODE and Radau at rtol 1e-8."""
ENERGY = 2.5e-7
"""Kinetic energy lost vs E_brake + E_tyre + E_bearing, over the kinetic energy at the start.
Measured 2.2e-8 (reference, EWB; Radau integrates the energies as states), 1.4e-9 (FMU, EMB on snow)."""
POWER = 2e-4
"""Actuator + vehicle power balance: residual of the trapezoid-integrated powers over the energy moved.
Measured 1.4e-5 (EWB at rest, on its 0.1 ms grid: FINE), 1.3e-5 (EHB) on the 1 ms grid."""
FINE = {"EWB at rest": 1e-4}
"""Output step [s] of the power-balance run where 1 ms does not resolve the powers: the wedge pad on the
still disc damps the wedge's first millisecond of travel (1.3e-3 residual on 1 ms, 1.4e-5 on 0.1 ms)."""
LOCK = 1e-2
"""Locked-wheel stopping distance vs v^2 / (2 mu_lock g): the issue's 1 %. Measured 8.2e-4 (the
distance from the instant the slip passes 0.99; the wheel is still slowing its last revolution)."""
LOOP = 1.5e-4
"""Compiled loop over the corner FMU vs the Python loop over the reference, each signal over its peak.
Measured 1.25e-5 (EWB on snow, E_tyre; slip 1.1e-5)."""


def inputs(actuator: str):
    """Open-loop input: full build valve (EHB) or 3 V (EMB, EWB) from APPLY on."""
    if actuator == "EHB":
        return lambda t: {"u_b": 1.0 if t >= APPLY else 0.0, "u_d": 0.0}
    return lambda t: {"V_in": 3.0 if t >= APPLY else 0.0}


def run_fmu(actuator: str, params: dict[str, float], names: list[str], h: float = H) -> np.ndarray:
    """The corner FMU in Co-Simulation, inputs of ``inputs`` held over each step; one row per ``h``."""
    fmu = FMUSlave(fmu_path(f"{actuator}Corner"), f"{actuator}_corner")
    try:
        fmu.start(params, 1e-8)
        u = inputs(actuator)
        in_names = list(u(0.0))
        in_refs, in_values = fmu.vector(in_names)
        out_refs, out_values = fmu.vector(names)
        rows, n = [], int(round(T_OPEN / h))
        for k in range(n + 1):
            values = u(k * h + 1e-12)
            in_values[:] = [values[name] for name in in_names]
            fmu.set(in_refs, in_values)
            fmu.get(out_refs, out_values)
            rows.append(list(out_values))
            if k < n:
                fmu.step(k * h, h)
        return np.array(rows)
    finally:
        fmu.close()


CASES = {"EHB": ("EHB", "dry_asphalt", {}), "EMB": ("EMB", "dry_asphalt", {}),
         "EWB": ("EWB", "dry_asphalt", {}), "EWB at rest": ("EWB", "dry_asphalt", {"v_start": 0.0}),
         "EMB on snow": ("EMB", "snow", {})}
FLOOR = {"slip": 0.01, "T_b": 10.0, "E_brake": 1.0, "E_tyre": 1.0, "v": 1.0, "omega": 1.0}
"""Smallest scale of a signal in the agreement test. A wheel at rest ("EWB at rest") slips by 2e-5,
carries 0.75 N m and loses 6e-7 J in the tyre (the wedge pad sliding in over the still disc drags it
round by half a millimetre), inside the regularization band of the friction laws, where both
integrators agree to 9.4e-5 N m, 4e-9 slip, 1.3e-10 J and 5e-8 m/s (measured): such near-zeros are
measured against 1 % slip, 10 N m (1 % of a locking torque), 1 J, 1 m/s and 1 rad/s."""
EXTRA = ["car.E_bearing", "P_source", "P_lossCorner", "E_storedCorner"]
EWB_EXTRA = ["wedgePad.F_B"]


@pytest.fixture(scope="module")
def open_loop():
    """case -> (reference frame, FMU columns by name, parameters)."""
    out = {}
    for case, (actuator, road, values) in CASES.items():
        p = corner.corner_values(actuator, values, road)
        ref = corner.simulate(actuator, inputs(actuator), T_OPEN, params=values, road=road, dt_out=H,
                              breakpoints=[APPLY])
        names = list(SIGNALS) + EXTRA + (EWB_EXTRA if actuator == "EWB" else [])
        fmu = run_fmu(actuator, p, names)
        out[case] = ref, dict(zip(names, fmu.T)), p
    return out


def column(frame, name: str, actuator: str) -> np.ndarray:
    units = dict(corner.corner_equations(actuator).outputs)
    return frame[f"{name} [{units[name]}]"].to_numpy()


@pytest.mark.parametrize("case", CASES)
def test_fmu_agrees_with_the_python_reference(open_loop, case):
    ref, fmu, _ = open_loop[case]
    actuator = CASES[case][0]
    for name in SIGNALS:
        expected = column(ref, name, actuator)
        scale = max(np.max(np.abs(expected)), FLOOR.get(name, 0.0))
        error = np.max(np.abs(fmu[name] - expected)) / scale
        print(f"{case} {name}: {error:.2e}")
        assert error < AGREEMENT, f"{case}: {name} differs by {error:.2e} of its peak"


@pytest.mark.parametrize("case", CASES)
def test_kinetic_energy_lost_is_brake_work_plus_tyre_and_bearing_losses(open_loop, case):
    ref, fmu, p = open_loop[case]
    actuator = CASES[case][0]
    for source, get in (("FMU", lambda n: fmu["car.E_bearing" if n == "E_bearing" else n]),
                        ("reference", lambda n: column(ref, n, actuator))):
        v, omega = get("v"), get("omega")
        kinetic = 0.5 * p["M"] * v**2 + 0.5 * p["J_y"] * omega**2
        lost = get("E_brake") + get("E_tyre") + get("E_bearing")
        scale = max(kinetic[0], 1.0)
        residual = np.max(np.abs((kinetic[0] - kinetic) - lost)) / scale
        print(f"{case} {source}: energy residual {residual:.2e}")
        assert residual < ENERGY, source
        if p["v_start"] > 0:
            assert lost[-1] > 0.01 * kinetic[0], f"{case}: the stop must take a fair share of the energy"


@pytest.mark.parametrize("case", CASES)
def test_actuator_and_vehicle_keep_the_power_balance(open_loop, case):
    _, fmu, p = open_loop[case]
    h = FINE.get(case, H)
    if h != H:
        fmu = dict(zip(EXTRA, run_fmu(CASES[case][0], p, EXTRA, h).T))
    t = np.arange(len(fmu["P_source"])) * h
    source = cumulative_trapezoid(fmu["P_source"], t, initial=0)
    lost = cumulative_trapezoid(fmu["P_lossCorner"], t, initial=0)
    stored = fmu["E_storedCorner"] - fmu["E_storedCorner"][0]
    scale = max(np.max(np.abs(source)), np.max(np.abs(lost)), np.max(np.abs(stored)))
    residual = np.max(np.abs(source - stored - lost)) / scale
    print(f"{case}: power residual {residual:.2e}")
    assert residual < POWER


def test_balance_detects_a_missing_tyre_loss(open_loop):
    """The energy check above can fail: leave the tyre out of the ledger and it does."""
    ref, _, p = open_loop["EMB"]
    v, omega = column(ref, "v", "EMB"), column(ref, "omega", "EMB")
    kinetic = 0.5 * p["M"] * v**2 + 0.5 * p["J_y"] * omega**2
    lost = column(ref, "E_brake", "EMB") + column(ref, "E_bearing", "EMB")
    assert np.max(np.abs((kinetic[0] - kinetic) - lost)) / kinetic[0] > 100 * ENERGY


def test_ewb_wedge_does_not_reinforce_at_rest(open_loop):
    (_, moving, p), (_, at_rest, _) = open_loop["EWB"], open_loop["EWB at rest"]
    # Same motor voltage: forward, the disc drags the wedge in with mu_cal F_cl; on a still disc the pad's
    # friction only resists the wedge's travel (F_B <= 0), a small fraction of mu_cal F_cl.
    assert moving["wedgePad.F_B"][-1] == pytest.approx(p["mu_cal"] * moving["F_cl"][-1], rel=1e-6)
    assert np.all(at_rest["wedgePad.F_B"] <= 1e-9)
    assert -at_rest["wedgePad.F_B"][-1] < 0.05 * p["mu_cal"] * at_rest["F_cl"][-1]
    # Only the wedge pad sliding in over the still disc turns it: by less than a millimetre.
    assert np.max(np.abs(at_rest["x"])) < 1e-3 and np.max(np.abs(at_rest["T_b"])) < 1e-2 * np.max(moving["T_b"])


def test_ewb_wedge_friction_follows_the_disc_direction():
    p = corner.corner_values("EWB")
    eq = corner.corner_equations("EWB")
    n = len(equations("EWB").states)
    x = corner.initial_state("EWB", p)
    x[5] = 1.5e-3 / math.tan(p["alpha"])                # wedge travel X_w: the pads pressed in by 1.5 mm
    F_cl = equations("EWB").clamp_force(x[:n], p)
    assert F_cl > 1e3

    def wedge_acceleration(omega: float) -> float:
        state = x.copy()
        state[n] = omega
        return eq.derivatives(state, {"V_in": 0.0}, p)[4]

    forward, rest, reverse = wedge_acceleration(50.0), wedge_acceleration(0.0), wedge_acceleration(-50.0)
    m_eff = p["m_w"] * (1 + math.tan(p["alpha"]) ** 2)
    # The pad's friction mu_cal F_cl drags the wedge in forward, vanishes at rest, pulls it out in reverse.
    assert forward - rest == pytest.approx(p["mu_cal"] * F_cl / m_eff, rel=1e-9)
    assert reverse - rest == pytest.approx(-p["mu_cal"] * F_cl / m_eff, rel=1e-9)
    # The stand-alone EWB keeps its disc sliding forward at all times.
    assert equations("EWB").derivatives(x[:n], {"V_in": 0.0}, p)[4] == pytest.approx(forward, rel=1e-12)
    # Brake torque: both pads forward, opposite in reverse.
    T_forward = corner.brake_torque("EWB", x[:n], F_cl, 50.0, p)
    assert T_forward == pytest.approx((p["mu_cal"] + p["mu_pad"]) * p["r_disc"] * F_cl, rel=1e-9)
    assert corner.brake_torque("EWB", x[:n], F_cl, -50.0, p) == pytest.approx(-T_forward, rel=1e-9)


def test_locked_wheel_stops_in_v_squared_over_two_mu_lock_g():
    """Dry asphalt, the EMB's cascade holding 25 kN (the wheel locks at 1.4 kN m): the compiled loop
    over fmus/EMBCorner.fmu. From the instant the wheel locks, the vehicle slides on mu_lock."""
    vehicle = corner.vehicle_values(road="dry_asphalt")
    run = loop.run("EMB", parameter_set("EMB", "initial"), Scenario("lock", target=25e3, duration=4.2),
                   vehicle=vehicle)
    f = run.frame
    t, v, slip, x = (f[c].to_numpy() for c in ("time [s]", "v [m/s]", "slip [1]", "x [m]"))
    locked = int(np.argmax(slip > 0.99))
    stopped = int(np.argmax(v < 1e-4))
    assert 0 < locked < stopped and v[stopped] < 1e-4, "the wheel must lock and the vehicle stop"
    # Locked: the brake's regularized Coulomb friction lets the wheel creep at 0.05 rad/s (a rim speed of
    # 1.5 cm/s: slip 0.985 at 1 m/s); below 1 m/s the slip's regularization (v_min) takes over.
    sliding = v[locked:stopped] > 1.0
    assert np.all(slip[locked:stopped][sliding] > 0.98), "the wheel must stay locked"
    mu_lock = roads.mu_locked("dry_asphalt")
    expected = v[locked] ** 2 / (2 * mu_lock * vehicle["g_n"])
    print(f"locked-wheel distance {x[stopped] - x[locked]:.4f} m, v^2/(2 mu g) {expected:.4f} m")
    assert (x[stopped] - x[locked]) / expected == pytest.approx(1.0, abs=LOCK)
    # From 100 km/h the stop is longer by the distance covered while the force builds up.
    assert x[stopped] > (100 / 3.6) ** 2 / (2 * mu_lock * vehicle["g_n"])


class RecordingCornerPlant(CornerPlant):
    """The reference corner as closed_loop.run's plant, keeping every sample's measurements."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.samples: list[dict[str, float]] = []

    def set_inputs(self, values):
        super().set_inputs(values)
        self.samples.append(self.measurements())       # what closed_loop.run records for this sample


def test_compiled_loop_over_the_corner_fmu_agrees_with_the_python_loop():
    scenario = Scenario("short", duration=0.25)
    p = parameter_set("EWB", "initial")
    plant = RecordingCornerPlant("EWB", road="snow")
    closed_loop.run("EWB", p, scenario, plant=plant)
    fast = loop.run("EWB", p, scenario, vehicle=corner.vehicle_values(road="snow")).frame
    assert list(fast.columns) == loop.corner_columns("EWB")
    for name, unit in (("F_cl", "N"), ("E_usage", "J")) + corner.VEHICLE_OUTPUTS:
        expected = np.array([s[name] for s in plant.samples])
        error = np.max(np.abs(fast[f"{name} [{unit}]"].to_numpy() - expected)) / np.max(np.abs(expected))
        print(f"loop {name}: {error:.2e}")
        assert error < LOOP, f"{name} differs by {error:.2e} of its peak"


def test_example_on_wet_asphalt_agrees_with_the_reference():
    """rumoca's run of Examples.EWBCornerOnWetAsphalt (its road a Vehicle.Roads preset) vs the reference."""
    run = modelica.simulate("BrakeByWire.Examples.EWBCornerOnWetAsphalt", 1.0, dt=1e-3)
    run = run.assign(time=np.round(run["time"], 9)).drop_duplicates("time", keep="last")
    ref = corner.simulate("EWB", lambda t: {"V_in": 3.0 if t >= APPLY else 0.0}, 1.0, road="wet_asphalt",
                          dt_out=1e-3, breakpoints=[APPLY])
    for name in ("F_cl", "v", "omega", "slip", "E_brake"):
        expected = column(ref, name, "EWB")
        got = np.interp(ref["time [s]"], run["time"], run[f"corner.{name}"])
        print(f"rumoca {name}: {np.max(np.abs(got - expected)) / np.max(np.abs(expected)):.2e}")
        # rumoca's BDF at rtol 1e-8 against Radau: measured 6.5e-6 of the peak (slip).
        assert np.max(np.abs(got - expected)) / np.max(np.abs(expected)) < 6e-5, name


def test_bad_input_gets_a_clear_error(capsys):
    with pytest.raises(ValueError, match=r"v_start >= 0 m/s"):
        corner.corner_values("EMB", {"v_start": -5.0})
    with pytest.raises(ValueError, match=r"unknown road 'mud': choose one of dry_asphalt"):
        corner.vehicle_values(road="mud")
    with pytest.raises(ValueError, match=r"give either road or c1, not both"):
        corner.vehicle_values({"c1": 1.0}, road="snow")
    with pytest.raises(ValueError, match=r"the EWB corner has no parameter\(s\) speed"):
        corner.corner_values("EWB", {"speed": 27.0})
    with pytest.raises(ValueError, match=r"unknown actuator 'ABS'"):
        corner.corner_values("ABS")
    with pytest.raises(ValueError, match=r"v_start >= 0 m/s"):
        loop.run("EMB", parameter_set("EMB", "initial"), Scenario("s", duration=0.01), vehicle={"v_start": -1.0})
    # The FMU refuses a negative speed at initialization, naming it.
    ok, logged = initialize(fmu_path("EMBCorner"), {"v_start": -1.0}, capsys)
    assert not ok and "v_start (initial vehicle speed) must be zero or positive" in logged, logged


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_corner_fmu_defaults_are_the_python_parameters(actuator):
    """Every parameter of the actuator's and the vehicle's tables is a tunable parameter of the corner
    FMU with the same default (the Modelica defaults held to orchestrator.physics.parameters)."""
    description = read_model_description(str(fmu_path(f"{actuator}Corner")))
    start = {v.name: float(v.start) for v in description.modelVariables
             if v.causality == "parameter" and v.start is not None}
    for name, value in corner.corner_values(actuator).items():
        assert name in start, f"{actuator}Corner.fmu has no parameter {name}"
        assert start[name] == pytest.approx(value, rel=1e-12), f"{actuator}Corner.{name}"
