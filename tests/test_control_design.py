"""Youla designs: interpolation conditions, internal stability in and out of contact, plants, bad input."""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

from orchestrator.control import cascade, plants
from orchestrator.control.discrete import CONTROL_RATE, discretize
from orchestrator.control.figures import bode_magnitudes
from orchestrator.control.rational import Zpk
from orchestrator.physics.parameters import parameter_set
from orchestrator.control.youla import DesignError, LoopSpec, design_loop
from orchestrator.physics.parameters import PARAMETER_SETS
from orchestrator.physics.reference import equations

CASES = [(a, s) for a in ("EHB", "EMB", "EWB") for s in PARAMETER_SETS]


def _design(actuator, name):
    return cascade.design(actuator, parameter_set(actuator, name))


@pytest.mark.parametrize("actuator,name", CASES)
def test_every_loop_is_internally_stable_and_exact(actuator, name):
    d = _design(actuator, name)
    for loop in d.loops:
        # internal stability from python-control, not from the design's own verdict (design_loop raises
        # when its verdict fails): the series-feedback realisation keeps every state of controller and
        # plant, so a cancelled unstable pole or zero stays among its eigenvalues
        w_n = loop.spec.omega_n
        closed = ct.feedback(ct.series(loop.controller.to_ss(w_n), loop.plant.to_ss(w_n)), 1)
        assert np.max(np.linalg.eigvals(closed.A).real) < 0, (loop.spec.name, np.linalg.eigvals(closed.A))
        w = loop.spec.omega_n * np.logspace(-3, 2, 25)
        s = 1j * w
        Gp, Gc = loop.plant(s), loop.controller(s)
        np.testing.assert_allclose(loop.Y(s) * Gp, loop.T(s), rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(Gc * Gp / (1 + Gc * Gp), loop.T(s), rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(loop.S(s), 1 - loop.T(s), rtol=1e-6, atol=1e-9)
        for c in loop.interpolations:
            expected = 1.0 if c.kind == "pole" else 0.0
            assert abs(loop.T(c.point) - expected) < 1e-6, (loop.spec.name, c)


@pytest.mark.parametrize("actuator,name", [c for c in CASES if c[0] != "EHB"])
def test_cascade_stable_in_contact_and_inner_loops_stable_out_of_contact(actuator, name):
    d = _design(actuator, name)
    p = d.params
    assert cascade.max_closed_loop_real(d, plants.motor_plant(actuator, p)) < 0
    if actuator == "EWB":   # the design model has a rigid shaft; the compliant one must stay stable
        assert cascade.max_closed_loop_real(d, plants.motor_plant(actuator, p, rigid_shaft=False)) < 0
    c1, c2, _ = d.controllers()
    for rigid in ((True, False) if actuator == "EWB" else (True,)):
        free = plants.free_motion(actuator, p, rigid_shaft=rigid)
        inner = ct.feedback(ct.series(c1, free), ct.ss([], [], [], [[1.0, 0.0]]), sign=-1)
        speed = ct.feedback(ct.series(c2, inner), ct.ss([], [], [], [[0.0, 1.0]]), sign=-1)
        assert np.max(np.linalg.eigvals(speed.A).real) < 0, f"out of contact, rigid shaft {rigid}"


@pytest.mark.parametrize("actuator,name", CASES)
def test_sampled_cascade_is_stable(actuator, name):
    """Tustin controllers at 20 kHz around the zero-order-hold plant (EWB: compliant shaft)."""
    d = _design(actuator, name)
    h = 1 / CONTROL_RATE
    if actuator == "EHB":
        plant = plants.ehb_plant(d.params)
    else:
        plant = plants.motor_plant(actuator, d.params, rigid_shaft=False)
    plant_d = ct.c2d(plant, h, "zoh")
    ctrl = [ct.ss(*discretize(c, CONTROL_RATE), h) for c in d.controllers()]
    if actuator == "EHB":
        loop = ct.feedback(ct.series(ctrl[0], plant_d), 1)
    else:
        inner = ct.feedback(ct.series(ctrl[0], plant_d), ct.ss([], [], [], [[1.0, 0, 0]], h), sign=-1)
        mid = ct.feedback(ct.series(ctrl[1], inner), ct.ss([], [], [], [[0, 1.0, 0]], h), sign=-1)
        loop = ct.feedback(ct.series(ctrl[2], mid), ct.ss([], [], [], [[0, 0, 1.0]], h), sign=-1)
    assert np.max(np.abs(np.linalg.eigvals(loop.A))) < 1


def test_ewb_initial_speed_loop_meets_both_interpolation_conditions():
    speed = _design("EWB", "initial").loop("speed")
    kinds = {(c.kind, round(c.point.real, 3)) for c in speed.interpolations}
    assert ("zero", 0.0) in kinds
    rhp = [c.point for c in speed.interpolations if c.kind == "pole"]
    assert len(rhp) == 1 and 0.03 < rhp[0].real < 0.06
    assert len(speed.controller_unstable_poles) == 1    # parity interlacing: an unstable controller


def test_emb_optimized_contact_mode_is_not_cancelled():
    """paper_tf: the lightly damped mode under current drive is an interpolation point of the speed loop."""
    speed = _design("EMB", "paper_tf").loop("speed")
    poles = [c.point for c in speed.interpolations if c.kind == "pole"]
    assert poles and all(-p.real / abs(p) < 0.1 for p in poles)
    assert min(abs(speed.GpS.poles - poles[0])) > 0.1 * abs(poles[0])   # G_p S no longer carries the mode


def _numerical_jacobian(actuator, x, u, p):
    eq = equations(actuator)
    f0 = eq.derivatives(x, u, p)
    J = np.empty((len(x), len(x)))
    for i in range(len(x)):
        dx = 1e-6 * max(abs(x[i]), eq.state_scale[i])
        xp = x.copy()
        xp[i] += dx
        J[:, i] = (eq.derivatives(xp, u, p) - f0) / dx
    return J


@pytest.mark.parametrize("actuator", ["EMB", "EWB"])
def test_linear_motor_plant_matches_the_reference_equations(actuator):
    """Friction off, in contact: finite differences of the reference right-hand side give plants.motor_plant."""
    p = parameter_set(actuator, "initial")
    p.update(sigma_0=0.0, sigma_1=0.0, sigma_2=0.0)
    eq = equations(actuator)
    x = np.zeros(len(eq.states))
    if actuator == "EMB":
        x[3] = p["x_0"] + 1e-4                      # X_cal in contact
        idx = [0, 1, 3]                             # I_m, omega_m, X_cal (= x_0 + N theta)
        scale = np.diag([1, 1, plants.gear_ratio(p)])
    else:
        x[5] = 1e-3                                 # X_w in contact
        idx = [0, 1, 3, 4, 5]
        scale = np.eye(5)
    J = _numerical_jacobian(actuator, x, {"V_in": 0.0}, p)[np.ix_(idx, idx)]
    lin = plants.motor_plant(actuator, p, rigid_shaft=False)
    A = scale @ lin.A @ np.linalg.inv(scale)         # theta -> X_cal for the EMB
    np.testing.assert_allclose(J, A, rtol=1e-4, atol=1e-6 * np.max(np.abs(A)))


def test_ehb_plant_matches_the_reference_valve_law():
    p = parameter_set("EHB", "initial")
    q_c0, P_c0 = plants.ehb_operating_point(p)
    x = np.array([q_c0, 0.0, p["x_0"] + 1e-4, 0.0])
    J = _numerical_jacobian("EHB", x, {"u_b": 0.3, "u_d": 0.7}, p)
    lin = plants.ehb_plant(p)
    np.testing.assert_allclose(J[:3, :3], lin.A, rtol=1e-4)
    eq = equations("EHB")
    d = 1e-6
    dq = (eq.derivatives(x, {"u_b": 0.3 + d, "u_d": 0.7 - d}, p)[0]
          - eq.derivatives(x, {"u_b": 0.3, "u_d": 0.7}, p)[0]) / d
    assert math.isclose(dq, lin.B[0, 0], rel_tol=1e-4)


def test_ewb_reduced_model_agrees_with_the_compliant_shaft_below_the_axial_mode():
    p = parameter_set("EWB", "initial")
    rigid, full = plants.motor_plant("EWB", p), plants.motor_plant("EWB", p, rigid_shaft=False)
    for w in np.logspace(-1, 3.5, 10):
        r, f = rigid(1j * w)[2, 0], full(1j * w)[2, 0]
        assert abs(r / f - 1) < 0.01, w


def test_bad_input_fails_fast():
    with pytest.raises(ValueError, match="unknown actuator"):
        cascade.design("ABS", {})
    with pytest.raises(ValueError, match="outside Table 1's bounds"):
        cascade.design("EMB", {"K_t": 5.0})
    spec = LoopSpec("test", 10.0)
    with pytest.raises(DesignError, match="cannot be internally stable"):
        design_loop(Zpk([1.0], [1.0, -5.0], 1.0), spec)         # unstable pole-zero cancellation
    with pytest.raises(DesignError, match="relative degree"):
        design_loop(Zpk([], [-1.0, -2.0, -3.0], 1.0), spec)    # Butterworth alone is too short
    with pytest.raises(DesignError, match="origin"):
        design_loop(Zpk([0.0], [-1.0, -2.0], 1.0), spec)       # zero at s = 0 but no W_1


def test_bode_figure_written(tmp_path):
    path = bode_magnitudes(_design("EMB", "initial"), "initial", tmp_path)
    assert path.exists() and path.stat().st_size > 10_000
