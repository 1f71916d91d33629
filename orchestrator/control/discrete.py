"""Sampled controllers: Tustin-discretized state space with saturation and gain anti-windup.

Control rate 20 kHz (Ts = 50 us): 40 times the fastest loop (the EWB's 500 Hz current loop) and
100 times the EMB's; the zero-order hold then costs 500 Hz * Ts/2 * 360 deg = 4.5 deg of phase at
the EWB current loop's cut-off. Tustin (bilinear) maps the stable left half plane onto the unit
disc (and an unstable controller pole, as the EWB's initial speed loop needs, stays unstable);
its frequency warping is 0.2 % at 500 Hz and under 2 % below 1.4 kHz.

Anti-windup (Fig. 4): the excess u_sat - u of a saturated output is fed back, times a gain
k_aw, to the controller's input before the state update. k_aw = 1/|G_c(j omega_n)|, the inverse
of the controller's gain at its loop's cut-off, so one unit of excess cancels about one unit of
error at the frequencies where the loop acts. The paper puts it on the current limit (the speed
controller's output); here every limited output has it: the current limit +/-25 A, the voltage
limit +/-42 V (the EWB's TF-based set, L_m = 4.7 mH, saturates the voltage) and the EHB's valve
range [0, 1].

Stiction and the clearance (beyond the paper's linear design, needed for +/-2 % settling):
``FrictionFeedforward`` adds the steady LuGre friction current in the direction the force must
move, and ``ClearanceApproach`` closes the pad clearance at a fixed pad speed with the force loop
at rest, so the force loop does not wind up while the pads travel.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import control as ct
import numpy as np

from orchestrator.control.cascade import CascadeDesign, LOOP_SIGNALS

CONTROL_RATE = 20e3
"""Control (and communication) rate [Hz]."""
CURRENT_LIMIT = 25.0
"""Motor current limit [A] (Section 2.2): saturates the speed controller's output I_ref."""
VOLTAGE_LIMIT = 42.0
"""Supply voltage limit [V] (Section 2.2): saturates the current controller's output V_in."""
EHB_DEADBAND = 100.0
"""Both EHB valves close while |F_ref - F_cl| < EHB_DEADBAND [N] (Fig. 5): 1 % of 10 kN, half the
2 % settling band, so a force held inside the dead band is settled."""


@dataclass
class SampledController:
    """x[k+1] = A x[k] + B (e[k] + k_aw (u_sat - u)), u = C x[k] + D e[k], u_sat = clip(u)."""

    name: str
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: float
    lower: float = -np.inf
    upper: float = np.inf
    k_aw: float = 0.0
    x: np.ndarray = field(init=False)

    def __post_init__(self):
        self.B = np.asarray(self.B, dtype=float).reshape(-1)
        self.C = np.asarray(self.C, dtype=float).reshape(-1)
        self.reset()

    def reset(self) -> None:
        self.x = np.zeros(self.A.shape[0])

    def step(self, error: float, feedforward: float = 0.0) -> tuple[float, float]:
        """Advance one sample with input ``error``; ``feedforward`` is added before the limiter.

        Returns (u, u_sat).
        """
        u = float(self.C @ self.x + self.D * error) + feedforward
        u_sat = min(max(u, self.lower), self.upper)
        self.x = self.A @ self.x + self.B * (error + self.k_aw * (u_sat - u))
        return u, u_sat


def discretize(sys: ct.StateSpace, rate: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Tustin discretization of a SISO controller at ``rate`` [Hz]: (A, B, C, D)."""
    d = ct.c2d(sys, 1.0 / rate, method="tustin")
    return np.asarray(d.A), np.asarray(d.B), np.asarray(d.C), float(np.asarray(d.D).reshape(-1)[0])


def sampled_controllers(design: CascadeDesign, rate: float = CONTROL_RATE) -> list[SampledController]:
    """The loops of ``design`` as sampled controllers, innermost first, with their limits."""
    out = []
    for loop in design.loops:
        if 2 * np.pi * rate < 10 * loop.spec.omega_n:
            raise ValueError(f"control rate {rate:g} Hz is below 10 x the {loop.spec.name} loop's "
                             f"{loop.spec.omega_n / (2 * np.pi):g} Hz")
        A, B, C, D = discretize(loop.controller_ss(), rate)
        output = LOOP_SIGNALS[loop.spec.name][2]
        lower, upper = {"V_in": (-VOLTAGE_LIMIT, VOLTAGE_LIMIT), "I_ref": (-CURRENT_LIMIT, CURRENT_LIMIT),
                        "u_b": (0.0, 1.0)}.get(output, (-np.inf, np.inf))
        k_aw = 1.0 / abs(loop.controller(1j * loop.spec.omega_n)) if np.isfinite(upper) else 0.0
        out.append(SampledController(loop.spec.name, A, B, C, D, lower, upper, k_aw))
    return out


FRICTION_BAND = 100.0
"""Force error [N] over which the friction feed-forward goes from zero to its full value: 1 % of
10 kN, so a force that sticks inside it is inside the 2 % settling band."""


@dataclass(frozen=True)
class FrictionFeedforward:
    """Current [A] that cancels the steady LuGre friction in the direction the force must move.

    I_ff = g(omega_m) / K_t * clip(e_F / FRICTION_BAND, -1, 1), with g the Stribeck curve of Eq 10a
    (tau_s at rest, tau_c in motion; both grow with G F_cl, Eq 10d). Static friction at 10 kN is
    a large share of the load torque (about 56 % for the EMB's initial set, more than the wedge's
    own torque for the optimized EWB sets): without this term the 2 Hz force loop's integral action
    needs seconds to move the current across the stuck band, and the force freezes outside +/-2 %.
    """

    C: float
    G: float
    tau_s: float
    omega_s: float
    j: float
    K_t: float

    def current(self, force_error: float, force: float, omega: float) -> float:
        load = self.G * max(force, 0.0)
        tau_c, tau_s = self.C + load, self.tau_s + load
        g = tau_c + (tau_s - tau_c) * math.exp(-abs(omega / self.omega_s) ** self.j)
        return g / self.K_t * min(max(force_error / FRICTION_BAND, -1.0), 1.0)


APPROACH_SPEED = 2e-3
"""Pad speed [m/s] at which the clearance is closed before the force loop takes over (0.15 mm in 75 ms)."""


CONTACT_FORCE = 1.0
"""Clamp force [N] that counts as first contact for the clearance approach: far below the 2 %
settling band, and above zero so that a plant whose contact force is sampled at events (an FMU's
max(x - x_0, 0)) and one evaluated continuously hand over at the same sample."""


@dataclass
class ClearanceApproach:
    """Closes the pad clearance at a fixed speed; the force loop starts from rest at first contact.

    The force loop is designed on the in-contact plant (Eq 22). Inside the clearance F_cl stays
    zero, the loop's integrator winds up while the pads travel, and the force overshoots at
    contact (by 3-30 % for Table 1's EMB sets); with stiction an overshoot beyond 2 % freezes. So
    until the first contact, while more force is asked for, the speed reference is the
    approach speed and the force controller is held at rest; from first contact (F_cl above
    CONTACT_FORCE) on the force loop is in charge for the rest of the run.
    """

    omega_approach: float
    """Motor speed [rad/s] that moves the pads at APPROACH_SPEED."""
    enabled: bool = True
    """False for an actuator without clearance (x_0 = 0): the pads touch from the start."""
    touched: bool = False

    def active(self, force_ref: float, force: float) -> bool:
        self.touched = self.touched or force > CONTACT_FORCE
        return self.enabled and not self.touched and force_ref > 0.0
