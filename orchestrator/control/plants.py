"""Linear plants of the actuators, derived from the physical parameters (SI units).

EMB and EWB: in contact, friction neglected (the paper's Eqs 18, 20, 22 and their EWB analogue
from Eqs 9). EHB: Eqs 5-7 linearized at u_0, q_c0 with the corrected A11 of docs/paper-readings.md.
Every plant is a python-control StateSpace with named inputs and outputs.
"""

from __future__ import annotations

import math
from typing import Mapping

import control as ct
import numpy as np

EHB_U0 = 0.3
"""Build-valve duty ratio of the EHB linearization (paper, Section 2.2)."""
EHB_Q_FRACTION = 0.3
"""q_c0 = 0.3 q_0 (paper, Section 2.2)."""
EHB_FORCE_TARGET = 10e3
"""Clamp force [N] whose cylinder volume q_0 = V_cyl/beta_hf F/S_p defines the operating point."""


def gear_ratio(p: Mapping[str, float]) -> float:
    """Force-side gear ratio N = N_s N_p [m/rad] (only the product enters Eqs 8 and 9)."""
    return p["N_s"] * p["N_p"]


def force_per_angle(actuator: str, p: Mapping[str, float]) -> float:
    """dF_cl/dtheta [N/rad] in contact: EMB K_cal N; EWB (rigid shaft) K_cal N sin(alpha)."""
    N = gear_ratio(p)
    if actuator == "EMB":
        return p["K_cal"] * N
    if actuator == "EWB":
        return p["K_cal"] * N * math.sin(p["alpha"])
    raise ValueError(f"force_per_angle is defined for the motor-driven EMB and EWB, not {actuator!r}")


def motor_plant(actuator: str, p: Mapping[str, float], *, in_contact: bool = True,
                rigid_shaft: bool = True) -> ct.StateSpace:
    """Linear EMB or EWB from V_in [V] to (I_m [A], omega_m [rad/s], F_cl [N]).

    Friction is neglected (Section 2.3.1). ``in_contact=False`` sets the contact stiffness to
    zero (inside the clearance). For the EWB, ``rigid_shaft=True`` gives the reduced model used for
    design: the shaft (K_ax, D_ax) is taken as rigid, so V_w = N cos(alpha) omega, the wedge mass
    adds m_w N^2 to the inertia and the wedge's negative stiffness (Eq 9e) appears on the motor
    angle as N^2 K_cal sin(alpha) cos(alpha) (tan(alpha) - mu_cal). ``rigid_shaft=False`` keeps
    Eqs 9b-9c and the essentially undamped axial mode near 8 kHz.
    """
    L, R, K_t, J, D = p["L_m"], p["R_m"], p["K_t"], p["J_m"], p["D_m"]
    N = gear_ratio(p)
    K = p["K_cal"] if in_contact else 0.0
    if actuator == "EMB":
        A = [[-R / L, -K_t / L, 0.0],
             [K_t / J, -D / J, -N * N * K / J],
             [0.0, 1.0, 0.0]]
        B = [[1 / L], [0.0], [0.0]]
        C = [[1, 0, 0], [0, 1, 0], [0, 0, K * N]]
        return ct.ss(A, B, C, np.zeros((3, 1)), inputs=["V_in"], outputs=["I_m", "omega_m", "F_cl"],
                     states=["I_m", "omega_m", "theta"], name=f"{actuator} plant")
    if actuator != "EWB":
        raise ValueError(f"motor_plant is for 'EMB' or 'EWB', not {actuator!r}")
    a, mu, m_w = p["alpha"], p["mu_cal"], p["m_w"]
    tan_a, cos_a, sin_a = math.tan(a), math.cos(a), math.sin(a)
    if rigid_shaft:
        J_eff = J + m_w * N * N
        k_theta = N * N * K * sin_a * cos_a * (tan_a - mu)
        A = [[-R / L, -K_t / L, 0.0],
             [K_t / J_eff, -D / J_eff, -k_theta / J_eff],
             [0.0, 1.0, 0.0]]
        B = [[1 / L], [0.0], [0.0]]
        C = [[1, 0, 0], [0, 1, 0], [0, 0, K * N * sin_a]]
        return ct.ss(A, B, C, np.zeros((3, 1)), inputs=["V_in"], outputs=["I_m", "omega_m", "F_cl"],
                     states=["I_m", "omega_m", "theta"], name=f"{actuator} plant")
    K_ax, D_ax = p["K_ax"], p["D_ax"]
    m_eff = m_w * (1 + tan_a**2)
    # States [I_m, omega_m, q_ax, V_w, X_w]; F_m = K_ax q_ax + D_ax (N omega - V_w / cos a) (Eq 9c).
    F_m = np.array([0.0, D_ax * N, K_ax, -D_ax / cos_a, 0.0])
    A = np.array([
        [-R / L, -K_t / L, 0, 0, 0],
        np.array([K_t, -D, 0, 0, 0]) / J - N * F_m / J,
        [0, N, 0, -1 / cos_a, 0],
        F_m / (cos_a * m_eff) + np.array([0, 0, 0, 0, K * tan_a * (mu - tan_a)]) / m_eff,
        [0, 0, 0, 1, 0],
    ])
    B = [[1 / L], [0], [0], [0], [0]]
    C = [[1, 0, 0, 0, 0], [0, 1, 0, 0, 0], [0, 0, 0, 0, K * tan_a]]
    return ct.ss(A, B, C, np.zeros((3, 1)), inputs=["V_in"], outputs=["I_m", "omega_m", "F_cl"],
                 states=["I_m", "omega_m", "q_ax", "V_w", "X_w"], name=f"{actuator} plant")


def electrical_plant(p: Mapping[str, float]) -> ct.StateSpace:
    """Winding alone, V_in [V] -> I_m [A]: 1/(L_m s + R_m), back-EMF left to the loop to reject."""
    return ct.ss([[-p["R_m"] / p["L_m"]]], [[1 / p["L_m"]]], [[1.0]], [[0.0]],
                 inputs=["V_in"], outputs=["I_m"], states=["I_m"], name="winding")


def ehb_operating_point(p: Mapping[str, float]) -> tuple[float, float]:
    """(q_c0 [m^3], P_c0 [Pa]): q_c0 = 0.3 q_0 with q_0 = V_cyl/beta_hf * 10 kN / S_p."""
    q_0 = p["V_cyl"] / p["beta_hf"] * EHB_FORCE_TARGET / p["S_p"]
    q_c0 = EHB_Q_FRACTION * q_0
    return q_c0, p["beta_hf"] / p["V_cyl"] * q_c0


def ehb_plant(p: Mapping[str, float]) -> ct.StateSpace:
    """Eqs 5-7 from u_b [1] to F_cl [N] with u_d = 1 - u_b, in contact, affine term dropped.

    A11 is the derivative of Eq 1 (docs/paper-readings.md), not the misprinted entry; B is a column.
    """
    _, P_c0 = ehb_operating_point(p)
    stiff = p["beta_hf"] / p["V_cyl"]
    u0, Cd, rho = EHB_U0, p["C_d"], p["rho"]
    dP_build = p["P_in"] - P_c0
    if not dP_build > 0:
        raise ValueError(f"EHB.P_in = {p['P_in']:g} Pa cannot fill the cylinder at the design's operating "
                         f"pressure {P_c0:g} Pa: allowed P_in > {P_c0:g} Pa for these V_cyl, beta_hf and S_p")
    A11 = (-Cd * p["S_b"] * u0 * stiff / math.sqrt(2 * rho * dP_build)
           - Cd * p["S_d"] * (1 - u0) * stiff / math.sqrt(2 * rho * P_c0))
    B1 = Cd * p["S_b"] * math.sqrt(2 / rho * dP_build) + Cd * p["S_d"] * math.sqrt(2 / rho * P_c0)
    m_p, S_p = p["m_p"], p["S_p"]
    A = [[A11, -S_p / m_p, 0.0],
         [S_p * stiff, -p["b_p"] / m_p, -p["K_cal"]],
         [0.0, 1 / m_p, 0.0]]
    return ct.ss(A, [[B1], [0.0], [0.0]], [[0.0, 0.0, p["K_cal"]]], [[0.0]],
                 inputs=["u_b"], outputs=["F_cl"], states=["q_cyl", "p_p", "x_cal"], name="EHB plant")


def free_motion(actuator: str, p: Mapping[str, float], *, rigid_shaft: bool = True) -> ct.StateSpace:
    """The motor plant out of contact (K_cal = 0), without its position state, V_in -> (I_m, omega_m).

    Out of contact the position (theta, or X_w for the compliant EWB) feeds back into nothing, so
    it is a pure integrator that no loop sees; dropping it leaves the modes the current and speed
    loops act on.
    """
    sys = motor_plant(actuator, p, in_contact=False, rigid_shaft=rigid_shaft)
    keep = [i for i, name in enumerate(sys.state_labels) if name not in ("theta", "X_w")]
    return ct.ss(sys.A[np.ix_(keep, keep)], sys.B[keep, :], sys.C[:2][:, keep], sys.D[:2],
                 inputs=["V_in"], outputs=["I_m", "omega_m"], states=[sys.state_labels[i] for i in keep],
                 name=f"{actuator} free motion")
