"""The sampled controllers of a design as parameter values of the Modelica controller blocks.

``BrakeByWire.Control.MotorController`` (EMB, EWB) and ``BrakeByWire.Control.EHBController`` hold
their controllers' matrices as parameters of fixed, maximum orders (ORDERS). A design of lower
order is padded with zeros: the extra states start at zero, are driven by nothing (zero rows of
B, zero block of A) and seen by nothing (zero entries of C), so the input-output sequence is the
same up to the summation order of the longer matrix products (1e-16 relative). ``controller_parameters`` returns the scalar parameter values, named as
an FMU of those blocks names them (``A_force[i,j]``, 1-based), for one actuator's parameter set.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

from orchestrator.control.cascade import CascadeDesign, design
from orchestrator.control.discrete import (
    CONTACT_FORCE, CONTROL_RATE, CURRENT_LIMIT, EHB_DEADBAND, FRICTION_BAND, VOLTAGE_LIMIT, SampledController,
    sampled_controllers)
from orchestrator.control.steps import motor_aids
from orchestrator.physics.parameters import check_values

CONTROLLER_CLASSES = {"EMB": "BrakeByWire.Control.MotorController", "EWB": "BrakeByWire.Control.MotorController",
                      "EHB": "BrakeByWire.Control.EHBController"}
"""Modelica class of each actuator's controller."""
CONTROLLER_FMUS = {"EMB": "EMBController", "EWB": "EWBController", "EHB": "EHBController"}
"""Controller FMU (fmus/<name>.fmu) of each actuator: its CONTROLLER_CLASSES block with the actuator's
initial design as defaults."""
CONTROLLER_MODELS = {actuator: f"BrakeByWire.ClosedLoop.Controllers.{name}" for actuator, name in CONTROLLER_FMUS.items()}
"""Modelica class (the FMU's modelName) of each controller FMU."""
CONTROLLER_INPUTS = {"EMB": ("F_cl", "omega_m", "I_m"), "EWB": ("F_cl", "omega_m", "I_m"), "EHB": ("F_cl",)}
"""Plant measurements fed to the controller FMU (same names on the plant FMU); F_ref comes from the scenario."""
ORDERS = {"current": 2, "speed": 12, "force": 14, "clamp force": 4}
"""Order of each loop's controller in the Modelica blocks (the padded maximum)."""
SUFFIX = {"current": "current", "speed": "speed", "force": "force", "clamp force": "force"}
"""Parameter-name suffix of each loop in the Modelica blocks."""


def controller_parameters(actuator: str, params: Mapping[str, float], *, rate: float = CONTROL_RATE,
                          controller_design: CascadeDesign | None = None,
                          compensate_friction: bool = True, checked: bool = False) -> dict[str, float]:
    """Parameter values of the actuator's controller block for physical parameters ``params``.

    ``params`` are completed and checked (check_values) unless ``checked`` says they already are.
    The controllers are those closed_loop.run uses: ``sampled_controllers(design(actuator, p), rate)``
    unless ``controller_design`` is given. ValueError when a loop's order exceeds ORDERS.
    """
    return scalar_parameters(controller_values(actuator, params, rate=rate, controller_design=controller_design,
                                               compensate_friction=compensate_friction, checked=checked))


def controller_values(actuator: str, params: Mapping[str, float], *, rate: float = CONTROL_RATE,
                      controller_design: CascadeDesign | None = None,
                      compensate_friction: bool = True, checked: bool = False) -> dict[str, float | np.ndarray]:
    """``controller_parameters`` with each loop's A, B, C as one padded array (the Modelica block's
    array parameters: ``A_force`` of shape (ORDERS, ORDERS), ``B_force`` and ``C_force`` of ORDERS)."""
    p = dict(params) if checked else check_values(actuator, dict(params))
    controllers = sampled_controllers(controller_design or design(actuator, p, checked=True), rate)
    values: dict[str, float | np.ndarray] = {"Ts": 1.0 / rate}
    for controller in controllers:
        values |= padded_arrays(controller)
    if actuator == "EHB":
        (force,) = controllers
        values |= {"k_aw_force": float(force.k_aw), "deadband": EHB_DEADBAND}
        return values
    current, speed, _ = controllers
    _, approach = motor_aids(actuator, p)
    values |= {"k_aw_current": float(current.k_aw), "k_aw_speed": float(speed.k_aw), "V_max": VOLTAGE_LIMIT,
               "I_max": CURRENT_LIMIT, "band": FRICTION_BAND,
               "omega_approach": float(approach.omega_approach), "F_contact": CONTACT_FORCE,
               "approach_on": float(approach.enabled),
               "compensate_friction": float(compensate_friction)}
    values |= {name: float(p[name]) for name in FRICTION_MODEL}
    return values


FRICTION_MODEL = ("C", "G", "tau_s", "omega_s", "j", "K_t")
"""The plant's friction parameters that the motor controller's feed-forward uses (the same values)."""


def padded_arrays(controller: SampledController) -> dict[str, float | np.ndarray]:
    """A, B, C (padded with zeros to the loop's ORDERS entry) and D of one loop, named as the block names them."""
    order, n = ORDERS[controller.name], controller.A.shape[0]
    if n > order:
        raise ValueError(f"the {controller.name} controller has order {n}, more than the {order} of the "
                         f"Modelica block: raise ORDERS[{controller.name!r}] and the block's default order")
    A = np.zeros((order, order))
    A[:n, :n] = controller.A
    B, C = np.zeros(order), np.zeros(order)
    B[:n], C[:n] = controller.B, controller.C
    suffix = SUFFIX[controller.name]
    return {f"A_{suffix}": A, f"B_{suffix}": B, f"C_{suffix}": C, f"D_{suffix}": float(controller.D)}


def padded_matrices(controller: SampledController) -> dict[str, float]:
    """A, B, C, D of one loop padded to its ORDERS entry, as scalar parameter values."""
    return scalar_parameters(padded_arrays(controller))


def scalar_parameters(values: Mapping[str, float | np.ndarray]) -> dict[str, float]:
    """Array values as the scalar parameters an FMU has (``A_force[i,j]``, ``B_force[i]``, 1-based)."""
    out: dict[str, float] = {}
    for name, value in values.items():
        array = np.asarray(value, dtype=float)
        if array.ndim == 0:
            out[name] = float(array)
        elif array.ndim == 1:
            out |= {f"{name}[{i + 1}]": float(array[i]) for i in range(array.shape[0])}
        else:
            out |= {f"{name}[{i + 1},{j + 1}]": float(array[i, j]) for i in range(array.shape[0])
                    for j in range(array.shape[1])}
    return out
