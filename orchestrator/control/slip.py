"""Slip control (ABS): a wheel-slip loop around the actuator's clamp-force loop, designed by Youla.

The approach is Soltani and Assadian's for the EHB ("New Slip Control System Considering Actuator
Dynamics", SAE Technical Paper 2015): the slip plant is linearized at the operating slip, the
actuator's closed clamp-force loop is part of the plant the slip controller is designed on, and the
controller follows from a shaped closed loop T through Y = T / G_p, G_c = Y / (1 - T) (the same
``control.youla.design_loop`` as the actuator cascades; an unstable slip plant would be met by its
interpolation condition T(p) = 1).

The plant (``slip_plant``). With wheel speed omega, vehicle speed v and slip s = 1 - omega R / v,

    J omega' = R F_z mu(s) - T_b,   M v' = -F_z mu(s),   T_b = k_b F_cl  (``stop.torque_per_force``),

so v s' = (R / J) T_b - F_z [mu(s) (R^2 / J + (1 - s) / M)] and, linearized at (s_0, v_0) with v
frozen (it changes far more slowly than the slip),

    ds / dF_cl = (R k_b / (J v_0)) / (s + a),  a = F_z [mu'(s_0) (R^2 / J + (1 - s_0) / M) - mu(s_0) / M] / v_0.

On the rising side of the friction curve (mu' > 0) the pole -a is stable; at and beyond the peak it
is unstable (the wheel runs away into lock). The DC gain R k_b / (J a) does not depend on v_0 and
the pole moves left as the vehicle slows, so a loop designed at the start speed keeps its low-frequency
gain and loses lag at lower speeds: it is designed once per stop, at v_start.

The full plant is T_F(s) ds/dF_cl: T_F is the actuator's designed clamp-force loop (the outer loop
of ``control.cascade``, 2 Hz for every actuator). The slip loop's T is a Butterworth form at
``SLIP_BANDWIDTH_HZ`` times (W/(s + W))^k, W = ``SLIP_FILTER_RATIO`` omega_n, with k making Y proper.

The target (``slip_target``): the slip on the rising side of the friction curve where mu reaches
``TARGET_FRACTION`` of the road's peak, so the loop works where the plant is stable and still uses
nearly all the friction. (On ice, whose curve has no interior peak, the same rule gives a slip of
1.1 %, where mu is within 3 % of its largest value.)

The error (``SlipError``): at and above the target it is the slip error s_target - s; below it, the
friction still to gain over the slope at the target, (mu(s_target) - mu(s)) / mu'(s_target). The two
agree to first order at the target, where the loop is designed. Below it the tyre curve is steeper
than at the target, so the plant's gain from force to slip is smaller (by mu'(s_target) / mu'(s),
25 times at zero slip on dry asphalt); measured in slip alone, a loop that has dumped the force
deep into the stable side would take seconds to climb back (the first version did: 3 s on the EHB).
Measured in friction it sees nearly the gain it was designed for.

The loop (``SlipLoop``): sampled at ``SLIP_RATE``; its output is the clamp-force reference, limited
to [0, F_driver]: ABS can lower the driver's demand, never raise it. It rests at the driver's force
until the slip reaches its target and hands back when its output returns to the driver's demand.

The EHB's valve loop under slip control (``ValveHold``). The design above takes the actuator's
force loop as its linear T_F. The EHB's is not linear where ABS works it: Fig. 5 closes both valves
while |F_ref - F_cl| < 100 N (``EHB_DEADBAND``), and its controller's output u (the build duty, with
u_d = 1 - u) is an absolute duty, not a flow. The pressure holds with the valves closed, but u stays
where the build left it: at full braking on wet asphalt 0.76, where the duty that passes equal
flows through the two orifices at the held 3.39 MPa is 0.57 (dry: 0.95 against 0.65). When the slip
loop lowers F_ref out of the dead band, the valves open at that u and fill the cylinder for the
0.1 s the 2 Hz loop needs to bring u below the hold duty: 12.56 -> 16.18 kN while F_ref fell to
10.2 kN (wet), 18.4 -> 24.5 kN (dry, where the wheel locked). That is a loop that first moves the
wrong way, which no linear slip design around T_F allows for. Closed valves amount to the hold duty,
so while the slip loop is engaged the dead band is treated as the valve loop's limiter and the
controller's state tracks it (anti-windup): while the valves are closed the state is the controller's
rest at the hold duty of the measured pressure, and it leaves the dead band from a pressure-neutral
command. (Not before: with Fig. 5's valves, a state reset at every dead-band sample keeps the loop
chattering at the dead band's edge with both valves open, 87 J instead of 29 J on snow, where the
slip loop hardly engages.)
Measured (full braking from 100 km/h): no lock on dry asphalt (was 0.09 s), peak slip 0.10 on wet
(was 0.60), and the stops are those of a loop that follows its reference. The valves themselves:
at u near the hold duty Fig. 5 opens both, so while the slip loop modulates, the force following its
slowly moving reference just outside the dead band, supply flow runs straight to the tank (about
95 W at 12 kN: 123 J per wet stop against 23 J without ABS). While the slip loop is engaged the
valve loop's duty u is therefore passed as the same net flow through one valve (``ValveHold.valves``:
build when u is above the hold duty, dump when below, hold in the dead band, as an ABS modulator's
inlet and outlet valves): the same pressure dynamics, so the same stop to 1e-7, at 23.2 J. The step
scenarios (Tables 2-3) and the stops without ABS keep Fig. 5's loop unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from orchestrator.control.cascade import ZETA, CascadeDesign
from orchestrator.control.discrete import SampledController, discretize
from orchestrator.control.rational import Zpk
from orchestrator.control.youla import LoopDesign, LoopSpec, design_loop
from orchestrator.physics import roads
from orchestrator.physics.stop import brake_force_per_deceleration, torque_per_force

SLIP_BANDWIDTH_HZ = 1.0
"""Butterworth cut-off [Hz] of the slip loop: half the actuators' 2 Hz clamp-force loop, which it
acts through."""
SLIP_FILTER_RATIO = 10.0
"""W = SLIP_FILTER_RATIO omega_n for the slip loop's extra first-order factors."""
TARGET_FRACTION = 0.97
"""The slip target is where mu reaches this fraction of the road's peak, on the rising side."""
CUTOFF_TIME = 0.25
"""Below the speed from which the vehicle, braking at the road's peak friction, would stand within this
time [s] (``cutoff_speed``: CUTOFF_TIME mu_peak g, 2.87 m/s on dry asphalt, 1.97 wet, 0.47 snow, 0.12
ice), the slip loop no longer acts on the measured slip. Engaged, it asks from then on for the force
that brakes at the target slip's friction (``low_speed_force``: the driver's force for a deceleration
of mu(s*) g), never more than the driver's; not engaged, it passes the driver's force and does not
engage. Why: 0.25 s is about the time the actuators' 2 Hz clamp-force loops take to reach 90 % of a
step (0.22-0.27 s for the paper's nonlinear sets), so below this speed no correction of the force
arrives before the stop is over; beyond the friction peak the wheel's runaway pole grows as 1/v
(``slip_plant``: 66 rad/s at 2.5 m/s on dry asphalt against the loops' 12.6); and the slip
1 - omega R / v is measured ever less accurately as v falls (a wheel-speed sensor's pulses thin
out). Production ABS likewise ends its control a few km/h before standstill, where a wheel that
locks costs centimetres (v^2 / (2 mu_peak g) = 0.36 m from 2.87 m/s on dry). Scaled with the road,
the cut-off stays a short, fixed time before the stop: a fixed 2 m/s would end ABS on ice 4 s before
standstill. The force for mu(s*) g rather than the last one: held at the driver's full demand (the
road's peak) the wheel runs past the peak and locks near standstill (the EWB from 5 m/s on dry did,
0.16 s), and a force caught in a dump would coast."""
SLIP_RATE = 1e3
"""Sample rate [Hz] of the slip controller (1 ms, an ABS controller's usual cycle); the actuator's
cascade keeps its own 20 kHz."""


def cutoff_speed(road: str, vehicle: Mapping[str, float]) -> float:
    """The vehicle speed [m/s] below which the slip loop no longer modulates: CUTOFF_TIME mu_peak g_n."""
    return CUTOFF_TIME * roads.peak(road)[1] * vehicle["g_n"]


def low_speed_force(cascade: CascadeDesign, vehicle: Mapping[str, float], road: str) -> float:
    """The clamp force [N] the slip loop asks for below its cut-off: the driver's force for a
    deceleration of mu(s*) g_n, the target slip's friction (``stop.brake_force_per_deceleration``)."""
    gain = brake_force_per_deceleration(cascade.actuator, cascade.params, vehicle)
    return gain * roads.mu(road, slip_target(road)) * vehicle["g_n"]


def slip_target(road: str) -> float:
    """The slip [1] below the road's peak where mu = TARGET_FRACTION mu_peak (bisection on the rising side)."""
    s_peak, mu_peak = roads.peak(road)
    goal = TARGET_FRACTION * mu_peak
    lo, hi = 0.0, s_peak
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if roads.mu(road, mid) < goal else (lo, mid)
    return 0.5 * (lo + hi)


def mu_slope(road: str, slip: float) -> float:
    """d mu / d slip [1] at braking slip ``slip`` > 0: c1 c2 exp(-c2 s) - c3."""
    r = roads.road(road)
    return r.c1 * r.c2 * math.exp(-r.c2 * slip) - r.c3


def slip_plant(vehicle: Mapping[str, float], road: str, slip: float, speed: float, k_b: float) -> Zpk:
    """ds / dF_cl [1/N] linearized at ``slip`` [1] and vehicle speed ``speed`` [m/s], with ``k_b`` the
    brake torque per clamp force [m] (``stop.torque_per_force``; module docstring)."""
    p = vehicle
    if not speed > 0:
        raise ValueError(f"the slip plant needs a positive speed, got {speed!r} m/s")
    R, J, M = p["R_eff"], p["J_y"], p["M"]
    F_z = M * p["g_n"]
    a = F_z * (mu_slope(road, slip) * (R**2 / J + (1 - slip) / M) - roads.mu(road, slip) / M) / speed
    return Zpk([], [-a], R * k_b / (J * speed))


def force_loop(cascade: CascadeDesign) -> LoopDesign:
    """The actuator's outermost loop: the clamp-force loop the slip controller acts through."""
    return cascade.loops[-1]


def slip_spec(force_loop_T: Zpk) -> LoopSpec:
    """The slip loop's shape: Butterworth at SLIP_BANDWIDTH_HZ, filters making Y proper."""
    w = 2 * math.pi * SLIP_BANDWIDTH_HZ
    k = max(force_loop_T.relative_degree + 1 - 2, 0)
    return LoopSpec("slip", w, ZETA, ((SLIP_FILTER_RATIO * w, k),) if k else ())


@dataclass(frozen=True)
class SlipDesign:
    """A designed slip loop: the road, operating point, target and the Youla loop."""

    road: str
    target: float
    """Slip reference [1]."""
    speed: float
    """Vehicle speed [m/s] of the linearization."""
    loop: LoopDesign
    cutoff: float
    """Vehicle speed [m/s] below which the loop no longer acts on the slip (``cutoff_speed``)."""
    low_speed_force: float
    """Clamp force [N] it asks for below the cut-off once engaged (``low_speed_force``)."""


def design(cascade: CascadeDesign, vehicle: Mapping[str, float], road: str, speed: float) -> SlipDesign:
    """Youla design of the slip loop for ``road`` around ``cascade``'s clamp-force loop, linearized
    at the target slip and ``speed`` [m/s]. Raises youla.DesignError when it cannot be made
    internally stable."""
    target = slip_target(road)
    T_force = force_loop(cascade).T
    k_b = torque_per_force(cascade.actuator, cascade.params, vehicle)
    plant = T_force * slip_plant(vehicle, road, target, speed, k_b)
    return SlipDesign(road, target, speed, design_loop(plant, slip_spec(T_force)), cutoff_speed(road, vehicle),
                      low_speed_force(cascade, vehicle, road))


@dataclass(frozen=True)
class SlipError:
    """The slip loop's error at slip s: s_target - s at and above the target, (mu(s_target) - mu(s)) /
    mu'(s_target) below it (module docstring). Burckhardt's law with the road's coefficients."""

    target: float
    c1: float
    c2: float
    c3: float

    @property
    def mu_target(self) -> float:
        return self.c1 * (1.0 - math.exp(-self.c2 * self.target)) - self.c3 * self.target

    @property
    def slope_target(self) -> float:
        return self.c1 * self.c2 * math.exp(-self.c2 * self.target) - self.c3

    def __call__(self, slip: float) -> float:
        if slip >= self.target:
            return self.target - slip
        a = abs(slip)
        mu = math.copysign(self.c1 * (1.0 - math.exp(-self.c2 * a)) - self.c3 * a, slip)
        return (self.mu_target - mu) / self.slope_target


def slip_error(road: str, target: float) -> SlipError:
    """The error of a slip loop holding ``target`` on ``road``."""
    r = roads.road(road)
    return SlipError(target, r.c1, r.c2, r.c3)


@dataclass
class SlipLoop:
    """The sampled slip controller, every ``every``-th sample of the actuator's rate, held in between.

    Disengaged, it passes the driver's force and rests at it: its state is the equilibrium whose
    output is F_driver at zero error (``rest``, the integrator's direction), so taking over is
    bumpless. It engages when the slip reaches its target and then sets F_ref = G_c e(s) (``error``),
    limited to [0, F_driver] with the cascades' anti-windup, until its output climbs back to the
    driver's demand. Below ``cutoff`` it no longer acts on the slip: engaged, it asks for
    ``low_speed_force``; not engaged, it passes the driver's force (CUTOFF_TIME). The reference is
    never above the driver's current demand.
    """

    controller: SampledController
    error: SlipError
    every: int
    """Actuator samples per slip-controller sample."""
    rest: np.ndarray
    """Controller state per newton of output at rest (zero error)."""
    cutoff: float
    """Vehicle speed [m/s] below which it no longer acts on the slip."""
    low_speed_force: float
    """Force [N] it asks for below ``cutoff`` once engaged."""
    force: float = field(default=0.0, init=False)
    """The force reference [N] the controller last asked for."""
    engaged: bool = field(default=False, init=False)
    count: int = field(default=0, init=False)

    def reset(self) -> None:
        self.controller.reset()
        self.force, self.engaged, self.count = 0.0, False, 0

    def step(self, slip: float, driver_force: float, speed: float) -> float:
        """The clamp-force reference [N] for this actuator sample at wheel slip ``slip`` [1], the
        driver's force ``driver_force`` [N] and vehicle speed ``speed`` [m/s]."""
        if self.count % self.every == 0:
            modulating = speed >= self.cutoff
            self.engaged = self.engaged or (modulating and slip >= self.error.target)
            c = self.controller
            if self.engaged and modulating:
                c.upper = max(driver_force, 0.0)
                u, self.force = c.step(self.error(slip))
                self.engaged = u < c.upper
            elif self.engaged:
                self.force = self.low_speed_force
            if not self.engaged:
                self.force = driver_force
                c.x = self.rest * driver_force
        self.count += 1
        return min(self.force, driver_force)


def rest_direction(A: np.ndarray, C: np.ndarray) -> np.ndarray:
    """The state x with A x = x and C x = 1: the controller at rest with unit output (the eigenvector
    of its integrator's eigenvalue 1). ValueError when the controller has no integrator to rest on."""
    values, vectors = np.linalg.eig(A)
    j = int(np.argmin(np.abs(values - 1.0)))
    if abs(values[j] - 1.0) > 1e-9:
        raise ValueError("the slip controller has no integrator: it cannot rest at the driver's force")
    x = np.real(vectors[:, j] / (C @ vectors[:, j]))
    return x


def sampled(slip: SlipDesign, actuator_rate: float) -> SlipLoop:
    """The slip loop as a ``SlipLoop`` at SLIP_RATE under an actuator sampled at ``actuator_rate`` [Hz]."""
    every = int(round(actuator_rate / SLIP_RATE))
    if every < 1 or abs(every * SLIP_RATE - actuator_rate) > 1e-9 * actuator_rate:
        raise ValueError(f"the actuator rate {actuator_rate:g} Hz must be a whole multiple of the slip "
                         f"controller's {SLIP_RATE:g} Hz")
    loop = slip.loop
    A, B, C, D = discretize(loop.controller_ss(), SLIP_RATE)
    k_aw = 1.0 / abs(loop.controller(1j * loop.spec.omega_n))
    controller = SampledController("slip", A, B, C, D, 0.0, np.inf, k_aw)
    return SlipLoop(controller, slip_error(slip.road, slip.target), every, rest_direction(controller.A, controller.C),
                    slip.cutoff, slip.low_speed_force)


@dataclass(frozen=True)
class ValveHold:
    """The EHB valve loop's state while the dead band holds both valves closed, under slip control
    (module docstring): the controller's rest at the hold duty of the cylinder pressure."""

    S_b: float
    """Build valve area [m^2]."""
    S_d: float
    """Dump valve area [m^2]."""
    P_in: float
    """Supply pressure [Pa]."""
    dp_smooth: float
    """The orifices' regularization pressure [Pa] (``reference.orifice_flow``)."""
    rest: np.ndarray
    """Valve controller state per unit of duty at rest (``rest_direction``)."""

    def openings(self, P_cyl: float) -> tuple[float, float]:
        """(build, dump) flow of the fully open valves at ``P_cyl`` [Pa], over C_d sqrt(2 / rho):
        S_b g(P_in - P) and S_d g(P), g(dp) = dp / (dp^2 + dp_smooth^2)^(1/4) (``reference.orifice_flow``),
        the pressure taken within [0, P_in], where the two flows can balance."""
        P = min(max(P_cyl, 0.0), self.P_in)
        build = self.S_b * (self.P_in - P) / ((self.P_in - P) ** 2 + self.dp_smooth ** 2) ** 0.25
        return build, self.S_d * P / (P ** 2 + self.dp_smooth ** 2) ** 0.25

    def duty(self, P_cyl: float) -> float:
        """The build duty u [1] (dump 1 - u) at which build and dump flows cancel at ``P_cyl`` [Pa]:
        u S_b g(P_in - P) = (1 - u) S_d g(P)."""
        build, dump = self.openings(P_cyl)
        return dump / (build + dump)

    def valves(self, u: float, P_cyl: float) -> tuple[float, float]:
        """(u_b, u_d) [1] that pass the same net flow into the cylinder as Fig. 5's u_b = u, u_d = 1 - u
        at ``P_cyl`` [Pa], with one valve closed: (u - u_hold)(B_b + B_d) through the build valve when
        u is above the hold duty, through the dump valve when below (each within [0, 1], reached at
        u = 1 and u = 0)."""
        build, dump = self.openings(P_cyl)
        excess = (u - dump / (build + dump)) * (build + dump)       # net flow, over C_d sqrt(2 / rho)
        if excess > 0.0:
            return min(excess / build, 1.0), 0.0
        if excess < 0.0:
            return 0.0, min(-excess / dump, 1.0)
        return 0.0, 0.0

    def state(self, P_cyl: float) -> np.ndarray:
        """The controller state whose output at zero error is ``duty(P_cyl)``."""
        return self.rest * self.duty(P_cyl)


def valve_hold(params: Mapping[str, float], valve_controller: SampledController) -> ValveHold:
    """The ``ValveHold`` of an EHB with parameters ``params`` and its sampled valve controller."""
    return ValveHold(params["S_b"], params["S_d"], params["P_in"], params["dp_smooth"],
                     rest_direction(valve_controller.A, valve_controller.C))
