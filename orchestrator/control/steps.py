"""One control sample of each actuator's cascade, outside in: what every Python closed loop runs.

``motor_step`` is Fig. 3's EMB/EWB cascade (clamp force -> motor speed -> motor current -> voltage)
with its two aids (``motor_aids``: the friction feed-forward and the clearance approach);
``ehb_step`` is Fig. 5's EHB valve loop with its dead band. Each takes the sampled controllers
(``discrete.sampled_controllers``, innermost first), the clamp-force reference and the plant's
measurements, advances the controllers' states by one sample and returns the plant inputs to hold
over the next sample and the internal signals the frame records. The C kernel's control()
(``loop/fastloop/c/loop.c``) and the controller FMUs compute the same sequence.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

from orchestrator.control.discrete import (
    APPROACH_SPEED, EHB_DEADBAND, ClearanceApproach, FrictionFeedforward, SampledController)
from orchestrator.control.plants import force_per_angle

if TYPE_CHECKING:
    from orchestrator.control.slip import ValveHold


def motor_aids(actuator: str, p: Mapping[str, float],
               compensate_friction: bool = True) -> tuple[FrictionFeedforward | None, ClearanceApproach]:
    """The friction feed-forward and the clearance approach of the motor actuator ``actuator``.

    Parameters
    ----------
    actuator : 'EMB' or 'EWB'.
    p : checked values (``check_values``) of the actuator's parameters [SI].
    compensate_friction : False: no friction feed-forward (None in its place).

    Returns
    -------
    (FrictionFeedforward or None, ClearanceApproach): the feed-forward current [A] model of the
    LuGre friction, and the approach at the motor speed [rad/s] that closes the clearance x_0 [m] at
    APPROACH_SPEED [m/s] (disabled when x_0 = 0). A fresh approach each call: it keeps state.
    """
    friction = (FrictionFeedforward(p["C"], p["G"], p["tau_s"], p["omega_s"], p["j"], p["K_t"])
                if compensate_friction else None)
    return friction, ClearanceApproach(APPROACH_SPEED * p["K_cal"] / force_per_angle(actuator, p),
                                       enabled=p["x_0"] > 0)


def motor_step(controllers: list[SampledController], F_ref: float, y: Mapping[str, float],
               friction: FrictionFeedforward | None,
               approach: ClearanceApproach) -> tuple[dict[str, float], dict[str, float]]:
    """One sample of the EMB/EWB cascade (Fig. 3).

    Parameters
    ----------
    controllers : the sampled (current, speed, force) controllers; their states advance.
    F_ref : clamp-force reference [N].
    y : measurements: F_cl [N], omega_m [rad/s], I_m [A].
    friction, approach : the aids of ``motor_aids`` (the approach keeps its state between samples).

    Returns
    -------
    ({'V_in': motor voltage [V]}, {'omega_ref': speed reference [rad/s], 'I_ref': current reference [A]}).
    Until first contact the speed reference is the approach speed and the force controller is held at rest.
    """
    current, speed, force = controllers
    error = F_ref - y["F_cl"]
    if approach.active(F_ref, y["F_cl"]):
        force.reset()
        omega_ref = approach.omega_approach
    else:
        _, omega_ref = force.step(error)
    I_ff = friction.current(error, y["F_cl"], y["omega_m"]) if friction else 0.0
    _, I_ref = speed.step(omega_ref - y["omega_m"], I_ff)
    _, V_in = current.step(I_ref - y["I_m"])
    return {"V_in": V_in}, {"omega_ref": omega_ref, "I_ref": I_ref}


def ehb_step(controllers: list[SampledController], F_ref: float, y: Mapping[str, float],
             hold: ValveHold | None = None) -> tuple[dict[str, float], dict[str, float]]:
    """One sample of the EHB's valve loop (Fig. 5).

    Parameters
    ----------
    controllers : the sampled (clamp force,) controller; its state advances.
    F_ref : clamp-force reference [N].
    y : measurements: F_cl [N], and P_cyl [Pa] when ``hold`` is given.
    hold : a ``slip.ValveHold``, given only while a slip loop is engaged: inside the dead band it
        sets the controller's state to the cylinder pressure's hold duty, outside it passes the duty
        through one valve at a time.

    Returns
    -------
    ({'u_b': build valve opening [1], 'u_d': dump valve opening [1]}, {'u_ctrl': the controller's
    unlimited output [1]}). Within EHB_DEADBAND [N] of the reference both valves are closed.
    """
    (force,) = controllers
    error = F_ref - y["F_cl"]
    u, u_b = force.step(error)
    if abs(error) < EHB_DEADBAND:       # Fig. 5: hold the pressure with both valves closed
        if hold is not None:
            force.x = hold.state(y["P_cyl"])
        return {"u_b": 0.0, "u_d": 0.0}, {"u_ctrl": u}
    if hold is not None:
        u_b, u_d = hold.valves(u_b, y["P_cyl"])
        return {"u_b": u_b, "u_d": u_d}, {"u_ctrl": u}
    return {"u_b": u_b, "u_d": 1.0 - u_b}, {"u_ctrl": u}
