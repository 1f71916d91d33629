"""The analytic linear plants of control.plants against a numerical linearization of the FMUs.

The FMUs are linearized by central differences of their Model Exchange derivatives
(orchestrator.fmi.linearize) in contact, and compared by the poles (the FMU's zero poles are the
energy integrator E_usage, which feeds back into nothing, and, with the bristles off, the LuGre
state) and by the frequency responses from the input to every measured output.

Friction. The analytic plants neglect friction (Section 2.3.1). Two comparisons:

* LuGre off (sigma_0 = sigma_1 = sigma_2 = 0, so the friction torque is zero): the FMU is the
  analytic plant, and the responses agree to rounding (FRICTION_OFF_TOLERANCE).
* LuGre on, at a sliding operating point (omega_0 = 50 rad/s, a hundred Stribeck speeds, where
  the Stribeck term exp(-|omega/omega_s|^j) vanishes). There the bristle deflection sits at
  z_0 = g_0 / sigma_0, g_0 = C + G F_0, and the LuGre equations linearize to

      d(dz)/dt = -a dz + b dF_cl,   d(tau_f) = sigma_0 dz + sigma_1 d(dz)/dt,
      a = sigma_0 omega_0 / g_0,  b = omega_0 G / g_0,

  a first-order lag (corner a, about 90 kHz for the EMB) behind the load-dependent Coulomb
  torque G dF_cl. Below the corner the friction is a stiffness G dF_cl/dtheta on the motor
  angle, which the friction-free analytic plant lacks: at F_0 = 5 kN it moves the EMB's
  response by SLIDING_FRICTION_EFFECT or more at 1 Hz. The analytic plant augmented with the
  linearized LuGre state above agrees with the FMU to rounding.
* EHB: no friction; Eqs 5-7 at u_0 = 0.3, q_c0 = 0.3 q_0 with u_d = 1 - u_b; the FMU's valves are
  regularized within dp_smooth = 1 kPa of zero pressure drop, far from the operating point, so
  the agreement is to the finite differences' truncation (EHB_TOLERANCE).
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from orchestrator.control.plants import EHB_U0, ehb_operating_point, ehb_plant, force_per_angle, motor_plant
from orchestrator.fmi.linearize import OperatingPoint, linearize
from orchestrator.physics.parameters import parameter_set

FREQUENCIES_HZ = (1.0, 10.0, 100.0, 1e3, 3e3)
FRICTION_OFF_TOLERANCE = 1e-6
"""Largest relative difference of a frequency response or a pole, LuGre off (the model is linear)."""
SLIDING_TOLERANCE = 1e-5
"""The same with the LuGre on at the sliding point (the LuGre equations are not linear)."""
EHB_TOLERANCE = 1e-5
RIGID_SHAFT_TOLERANCE = 3e-3
"""The rigid-shaft EWB design model against the FMU below 100 Hz: the shaft's static compliance
(K_ax in series with the wedge's stiffness) moves F_cl/V_in by 1.3e-3, the rest by under 1e-5."""
SLIDING_FRICTION_EFFECT = 0.05
"""Relative change of the EMB's response at 1 Hz that the sliding friction must cause, at least."""
F_0 = 5e3
"""Clamp force [N] at the operating point."""
OMEGA_0 = 50.0
"""Motor speed [rad/s] at the sliding operating point."""
MOTOR_OUTPUTS = ["I_m", "omega_m", "F_cl"]


@pytest.fixture(scope="module")
def fmus(built_fmus):
    return built_fmus


def relative_differences(fmu: ct.StateSpace, analytic: ct.StateSpace) -> np.ndarray:
    """|G_fmu(j w) / G_analytic(j w) - 1| for every output and FREQUENCIES_HZ."""
    return np.array([np.abs(fmu(2j * np.pi * f) / analytic(2j * np.pi * f) - 1.0).ravel()
                     for f in FREQUENCIES_HZ])


def pole_difference(fmu: ct.StateSpace, analytic: ct.StateSpace) -> float:
    """Largest relative distance between the FMU's non-zero poles and the analytic poles."""
    poles = np.linalg.eigvals(fmu.A)
    poles = np.sort_complex(poles[np.abs(poles) > 1e-9 * np.max(np.abs(poles))])
    expected = np.sort_complex(np.linalg.eigvals(analytic.A))
    assert len(poles) == len(expected), (poles, expected)
    return float(np.max(np.abs(poles - expected) / np.abs(expected)))


def contact_point(actuator: str, p: dict[str, float], z_0: float = 0.0) -> OperatingPoint:
    """In contact at F_0, the motor turning at OMEGA_0, bristles at z_0, V_in = 0."""
    x_caliper = p["x_0"] + F_0 / p["K_cal"]
    return OperatingPoint({"caliper.x": x_caliper, "drive.inertia.p": p["J_m"] * OMEGA_0, "drive.friction.z": z_0},
                          {"V_in": 0.0})


def with_sliding_lugre(plant: ct.StateSpace, p: dict[str, float]) -> ct.StateSpace:
    """``plant`` (omega_m its second state, F_cl its third output) with the LuGre linearized at OMEGA_0, F_0."""
    n = plant.nstates
    g_0 = p["C"] + p["G"] * F_0
    a = p["sigma_0"] * OMEGA_0 / g_0
    b = OMEGA_0 * p["G"] / g_0
    force_row = plant.C[2]
    A = np.zeros((n + 1, n + 1))
    A[:n, :n] = plant.A
    A[n, :n] = b * force_row
    A[n, n] = -a
    torque = np.concatenate((p["sigma_1"] * b * force_row, [p["sigma_0"] - p["sigma_1"] * a]))
    A[1] -= torque / p["J_m"]
    return ct.ss(A, np.vstack((plant.B, [[0.0]])), np.hstack((plant.C, np.zeros((3, 1)))), plant.D)


@pytest.mark.parametrize("actuator", ["EMB", "EWB"])
def test_motor_plant_is_the_fmu_without_friction(fmus, actuator):
    p = parameter_set(actuator, "initial")
    without_friction = {**p, "sigma_0": 0.0, "sigma_1": 0.0, "sigma_2": 0.0}
    fmu = linearize(fmus[actuator], without_friction, contact_point(actuator, p), MOTOR_OUTPUTS)
    analytic = motor_plant(actuator, p, in_contact=True, rigid_shaft=False)
    assert np.max(relative_differences(fmu, analytic)) < FRICTION_OFF_TOLERANCE
    assert pole_difference(fmu, analytic) < FRICTION_OFF_TOLERANCE


@pytest.mark.parametrize("actuator", ["EMB", "EWB"])
def test_motor_plant_with_the_sliding_lugre_is_the_fmu(fmus, actuator):
    p = parameter_set(actuator, "initial")
    z_0 = (p["C"] + p["G"] * F_0) / p["sigma_0"]
    fmu = linearize(fmus[actuator], p, contact_point(actuator, p, z_0), MOTOR_OUTPUTS)
    analytic = motor_plant(actuator, p, in_contact=True, rigid_shaft=False)
    assert np.max(relative_differences(fmu, with_sliding_lugre(analytic, p))) < SLIDING_TOLERANCE
    assert pole_difference(fmu, with_sliding_lugre(analytic, p)) < SLIDING_TOLERANCE
    if actuator == "EMB":   # the friction is not negligible: the friction-free plant misses it
        assert np.max(relative_differences(fmu, analytic)[0]) > SLIDING_FRICTION_EFFECT


def test_rigid_shaft_ewb_plant_matches_the_fmu_below_the_axial_mode(fmus):
    """The design model (rigid shaft) against the FMU, friction off, up to 100 Hz (axial mode: 8 kHz)."""
    p = parameter_set("EWB", "initial")
    fmu = linearize(fmus["EWB"], {**p, "sigma_0": 0.0, "sigma_1": 0.0, "sigma_2": 0.0},
                    contact_point("EWB", p), MOTOR_OUTPUTS)
    rigid = motor_plant("EWB", p, in_contact=True, rigid_shaft=True)
    for f in (1.0, 10.0, 100.0):
        assert np.max(np.abs(fmu(2j * np.pi * f) / rigid(2j * np.pi * f) - 1.0)) < RIGID_SHAFT_TOLERANCE, f
    assert force_per_angle("EWB", p) == pytest.approx(rigid.C[2, 2])


def test_ehb_plant_is_the_fmu_at_the_design_point(fmus):
    p = parameter_set("EHB", "initial")
    q_c0, _ = ehb_operating_point(p)
    point = OperatingPoint({"fluid.q": q_c0, "caliper.x": p["x_0"] + F_0 / p["K_cal"]},
                           {"u_b": EHB_U0, "u_d": 1.0 - EHB_U0})
    fmu = linearize(fmus["EHB"], p, point, ["F_cl"])
    # u_d = 1 - u_b: the response to u_b is the build input's less the dump input's
    from_u_b = ct.ss(fmu.A, fmu.B[:, [0]] - fmu.B[:, [1]], fmu.C, fmu.D[:, [0]] - fmu.D[:, [1]])
    analytic = ehb_plant(p)
    assert np.max(relative_differences(from_u_b, analytic)) < EHB_TOLERANCE
    assert pole_difference(from_u_b, analytic) < EHB_TOLERANCE


def test_linearize_names_a_wrong_variable(fmus):
    with pytest.raises(ValueError, match="no variable"):
        linearize(fmus["EMB"], {}, OperatingPoint({"caliper.y": 1.0}, {"V_in": 0.0}), ["F_cl"])
    with pytest.raises(ValueError, match="not continuous states"):
        linearize(fmus["EMB"], {}, OperatingPoint({"I_m": 1.0}, {"V_in": 0.0}), ["F_cl"])
