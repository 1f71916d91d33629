"""Per-actuator Youla designs: the EMB/EWB cascade of Fig. 3 and the EHB loop of Fig. 5.

Fixed design choices (the same for every parameter set, as the paper requires):

- Butterworth damping ratio zeta = 1/sqrt(2) in every loop.
- Bandwidths (the Butterworth omega_n): EMB 200 Hz / 10 Hz / 2 Hz, EWB 500 Hz / 400 Hz / 2 Hz
  (current / speed / clamp force), EHB 2 Hz (Section 2.3.1).
- Current loop: designed on the winding 1/(L_m s + R_m); the back-EMF is a disturbance the loop
  rejects. Designing on the full I/V (Eq 18) would make Y_1 cancel its zeros: lightly damped
  contact modes for the optimized EMB sets (zeta ~ 0.02), a right-half-plane zero for the EWB's
  initial set. T_1 is the plain Butterworth form of Eq 19.
- Speed loop: the plant is the actual closed current loop times omega/I, computed from the linear
  plant (so back-EMF and the current loop's own dynamics are in it). Its zero at s = 0 gives the
  factor s/(s + W_1) of Eq 21b, W_1 = omega_n2 / 5; the filters (W_2/(s + W_2))^2 with
  W_2 = 5 omega_n2 keep Y_2 proper (the plant has relative degree 3).
- Force loop: the plant is T_2 F/omega (Eq 22: T_2 K_cal N / s, for the EWB K_cal N sin(alpha) / s);
  T_3 carries (W_3/(s + W_3))^4 with W_3 = 10 omega_n3 (Eq 23). (Lower W_3 cuts T_3's 4 %
  overshoot but also its low-frequency integral gain, which is what moves a stuck motor: at
  W_3 = 1.5 omega_n3 the gain drops threefold and optimized EMB/EWB sets creep for seconds.)
- Interpolation points (``youla``): poles and zeros in the closed right half plane, and stable ones
  with a damping ratio below 0.3 within ten times the loop's omega_n, are not cancelled. This
  catches the contact modes under current drive of the optimized sets (EMB TF-based zeta 0.03 at
  16.5 rad/s, EMB nonlinear zeta 0.25 at 6.4 rad/s, EWB zeta 0.07 and 0.13 near 3-5 rad/s), which
  a cancelling speed loop would leave as barely damped hidden modes that friction keeps exciting.
- EHB: the plant u_b -> F_cl of Eqs 5-7 (``plants.ehb_plant``) is third order with relative
  degree 3, so T = Butterworth times W/(s + W), W = 10 omega_n.
- EWB design model: rigid shaft. The shaft's axial mode (K_ax, D_ax) sits near 8 kHz with a
  damping ratio of about 3e-9, more than 15 times above the fastest (500 Hz) loop; the cascade is
  checked stable with the full linear model and simulated with the full nonlinear one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import control as ct
import numpy as np

from orchestrator import ACTUATORS
from orchestrator.physics.parameters import check_values
from orchestrator.control import plants
from orchestrator.control.rational import Zpk, from_ss
from orchestrator.control.youla import DesignError, LoopDesign, LoopSpec, design_loop

HZ = 2 * math.pi
ZETA = 1 / math.sqrt(2)
BANDWIDTHS_HZ = {"EMB": (200.0, 10.0, 2.0), "EWB": (500.0, 400.0, 2.0), "EHB": (2.0,)}
"""Butterworth cut-off frequencies [Hz] of the loops, innermost first (Section 2.3.1)."""
ORIGIN_RATIO = 1 / 5
"""W_1 = ORIGIN_RATIO * omega_n2 (Eq 21b)."""
SPEED_FILTER_RATIO = 5.0
"""W_2 = SPEED_FILTER_RATIO * omega_n2 (Eq 21b, squared filter)."""
FORCE_FILTER_RATIO = 10
"""W_3 = FORCE_FILTER_RATIO * omega_n3 (Eq 23b, fourth power)."""
EHB_FILTER_RATIO = 10.0
"""W = EHB_FILTER_RATIO * omega_n for the EHB's extra first-order factor."""

LOOP_SIGNALS = {
    "current": ("I_ref", "I_m", "V_in"),
    "speed": ("omega_ref", "omega_m", "I_ref"),
    "force": ("F_ref", "F_cl", "omega_ref"),
    "clamp force": ("F_ref", "F_cl", "u_b"),
}
"""(reference, measurement, controller output) of each loop."""


@dataclass(frozen=True)
class CascadeDesign:
    """The loops of one actuator for one parameter set, innermost first."""

    actuator: str
    params: Mapping[str, float]
    loops: tuple[LoopDesign, ...]

    def loop(self, name: str) -> LoopDesign:
        for d in self.loops:
            if d.spec.name == name:
                return d
        raise KeyError(f"{self.actuator} has no {name!r} loop; loops: {[d.spec.name for d in self.loops]}")

    def controllers(self) -> list[ct.StateSpace]:
        """Continuous controllers G_c, innermost first, as state-space models."""
        return [d.controller_ss() for d in self.loops]


def loop_specs(actuator: str) -> tuple[LoopSpec, ...]:
    """The fixed loop shapes of ``actuator``, innermost first."""
    w = [HZ * f for f in BANDWIDTHS_HZ[actuator]]
    if actuator == "EHB":
        return (LoopSpec("clamp force", w[0], ZETA, ((EHB_FILTER_RATIO * w[0], 1),)),)
    return (LoopSpec("current", w[0], ZETA),
            LoopSpec("speed", w[1], ZETA, ((SPEED_FILTER_RATIO * w[1], 2),), ORIGIN_RATIO * w[1]),
            LoopSpec("force", w[2], ZETA, ((FORCE_FILTER_RATIO * w[2], 4),)))


def design(actuator: str, params: Mapping[str, float], *, checked: bool = False) -> CascadeDesign:
    """Design the controllers of ``actuator`` ('EHB', 'EMB', 'EWB') for a physical parameter set.

    ``params`` may be partial; it is completed with the defaults and checked against Table 1's
    bounds (check_values), unless ``checked`` says it already is (a caller that checked them).
    Raises ValueError for bad input and youla.DesignError for a loop that cannot be made
    internally stable.
    """
    if actuator not in ACTUATORS:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
    p = dict(params) if checked else check_values(actuator, dict(params))
    try:
        return _design(actuator, p)
    except (np.linalg.LinAlgError, ArithmeticError) as err:     # physical, but too extreme to compute with
        raise DesignError(f"{actuator} controllers cannot be designed for these parameters: the design's "
                          f"numerics failed ({type(err).__name__}: {err})") from err


def _design(actuator: str, p: Mapping[str, float]) -> CascadeDesign:
    """``design`` for ``p``: checked values (check_values)."""
    specs = loop_specs(actuator)
    if actuator == "EHB":
        plant = from_ss(plants.ehb_plant(p), specs[0].omega_n)
        return CascadeDesign(actuator, p, (design_loop(plant, specs[0]),))
    current_spec, speed_spec, force_spec = specs
    current = design_loop(from_ss(plants.electrical_plant(p), current_spec.omega_n), current_spec)
    motor = plants.motor_plant(actuator, p)
    speed_plant = from_ss(close_current_loop(motor, current.controller_ss())[1, 0], speed_spec.omega_n)
    speed = design_loop(speed_plant, speed_spec)
    force = design_loop(force_plant(speed.T, plants.force_per_angle(actuator, p)), force_spec)
    return CascadeDesign(actuator, p, (current, speed, force))


def close_current_loop(motor: ct.StateSpace, current_controller: ct.StateSpace) -> ct.StateSpace:
    """Motor plant with V_in = G_c1 (I_ref - I_m): from I_ref to (I_m, omega_m, F_cl)."""
    forward = ct.series(current_controller, motor)
    return ct.feedback(forward, ct.ss([], [], [], [[1.0, 0.0, 0.0]]), sign=-1)


def force_plant(T_speed: Zpk, force_per_angle: float) -> Zpk:
    """G_p3 = T_2 * F/omega = T_2 * dF/dtheta / s, with T_2's zero at the origin cancelling 1/s (Eq 22)."""
    zeros = list(T_speed.zeros)
    j = int(np.argmin(np.abs(zeros)))
    if abs(zeros[j]) != 0.0:
        raise ValueError("T_2 has no zero at the origin to cancel the integrator of F/omega")
    zeros.pop(j)
    return Zpk(zeros, T_speed.poles, T_speed.gain * force_per_angle)


def cascade_system(design_: CascadeDesign, plant: ct.StateSpace) -> ct.StateSpace:
    """Continuous linear closed loop of the cascade around ``plant``: from F_ref to (F_cl, I_m, omega_m).

    ``plant`` is a motor plant of ``plants.motor_plant`` (any variant: in or out of contact, rigid
    or compliant shaft) or the EHB plant. Its state matrix holds every mode, hidden ones included,
    so its eigenvalues decide internal stability of the whole cascade.
    """
    controllers = design_.controllers()
    if design_.actuator == "EHB":
        return ct.feedback(ct.series(controllers[0], plant), 1)
    c1, c2, c3 = controllers
    inner = close_current_loop(plant, c1)
    middle = ct.feedback(ct.series(c2, inner), ct.ss([], [], [], [[0.0, 1.0, 0.0]]), sign=-1)
    return ct.feedback(ct.series(c3, middle), ct.ss([], [], [], [[0.0, 0.0, 1.0]]), sign=-1)


def max_closed_loop_real(design_: CascadeDesign, plant: ct.StateSpace) -> float:
    """Largest real part [rad/s] of the cascade's closed-loop poles around ``plant``."""
    return float(np.max(np.linalg.eigvals(cascade_system(design_, plant).A).real))
