"""Reference model: the actuator equations (Eqs 1-4, 8, 9, 10) written directly with numpy.

This is the oracle for the Modelica models and FMUs and the baseline for benchmarks. It shares
the parameter values of :mod:`orchestrator.physics.parameters` and follows the same readings of the paper
as the Modelica package (regularized orifice, |omega| in Eq 10b, load-dependent static friction,
normal force K_cal max(X_w tan(alpha) - x_0, 0) for the wedge). Everything is in SI units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from orchestrator.physics.parameters import check_values
from orchestrator.physics.plant_signals import PLANT_SIGNALS

InputFunction = Callable[[float], Mapping[str, float]]


@dataclass(frozen=True)
class ActuatorEquations:
    """State-space form of one actuator: names, units and the right-hand side."""

    name: str
    states: tuple[tuple[str, str], ...]
    """(name, unit) of each state, in the order of the state vector."""
    inputs: tuple[tuple[str, str], ...]
    outputs: tuple[tuple[str, str], ...]
    derivatives: Callable[[np.ndarray, Mapping[str, float], Mapping[str, float]], np.ndarray]
    """f(x, u, p) -> dx/dt."""
    signals: Callable[[np.ndarray, Mapping[str, float], Mapping[str, float]], dict[str, float]]
    """g(x, u, p) -> the outputs named in ``outputs``."""
    state_scale: tuple[float, ...]
    """Typical magnitude of each state, for the absolute tolerance."""
    clamp_force: Callable[[np.ndarray, Mapping[str, float]], float] | None = None
    """F_cl(x, p) [N], the normal force on the pads (what a vehicle model turns into brake torque)."""

    @property
    def state_names(self) -> list[str]:
        return [n for n, _ in self.states]


# --- LuGre friction, Eq 10 ---------------------------------------------------------------------------
def lugre(omega: float, z: float, F_cl: float, p: Mapping[str, float]) -> tuple[float, float]:
    """Bristle rate dz/dt [rad/s] and friction torque tau_f [N m] (Eq 10, with |omega| in 10b)."""
    tau_c = p["C"] + p["G"] * F_cl
    tau_s = p["tau_s"] + p["G"] * F_cl
    g = tau_c + (tau_s - tau_c) * math.exp(-abs(omega / p["omega_s"]) ** p["j"])
    dz = omega - p["sigma_0"] * abs(omega) * z / g
    tau_f = p["sigma_0"] * z + p["sigma_1"] * dz + p["sigma_2"] * omega
    return dz, tau_f


# --- EMB, Eqs 8a-8d ------------------------------------------------------------------------------------
def _emb_force(x, p):
    return p["K_cal"] * max(x[3] - p["x_0"], 0.0)


def _emb_derivatives(x, u, p):
    I_m, omega, z, X_cal, _ = x
    V = u["V_in"]
    N = p["N_s"] * p["N_p"]
    F_cl = _emb_force(x, p)
    dz, tau_f = lugre(omega, z, F_cl, p)
    return np.array([
        (V - p["R_m"] * I_m - p["K_t"] * omega) / p["L_m"],
        (p["K_t"] * I_m - p["D_m"] * omega - tau_f - N * F_cl) / p["J_m"],
        dz,
        N * omega,
        V * I_m,
    ])


def _motor_signals(force, energy_index: int):
    """Outputs of a motor-driven actuator whose states start with I_m, omega_m."""
    def signals(x, u, p):
        return {"F_cl": force(x, p), "P_usage": u["V_in"] * x[0], "E_usage": x[energy_index],
                "I_m": x[0], "omega_m": x[1]}
    return signals


_MOTOR_INPUTS, _MOTOR_OUTPUTS = PLANT_SIGNALS["EMB"]["inputs"], PLANT_SIGNALS["EMB"]["outputs"]


EMB = ActuatorEquations(
    name="EMB",
    states=(("I_m", "A"), ("omega_m", "rad/s"), ("z", "rad"), ("X_cal", "m"), ("E_usage", "J")),
    inputs=_MOTOR_INPUTS,
    outputs=_MOTOR_OUTPUTS,
    derivatives=_emb_derivatives,
    signals=_motor_signals(_emb_force, 4),
    clamp_force=_emb_force,
    state_scale=(10.0, 100.0, 1e-4, 1e-3, 10.0),
)


# --- EWB, Eqs 9a-9h ------------------------------------------------------------------------------------
def _ewb_force(x, p):
    return p["K_cal"] * max(x[5] * math.tan(p["alpha"]) - p["x_0"], 0.0)


def ewb_derivatives(x, u, p, friction_direction: float = 1.0):
    """dx/dt of the EWB, Eqs 9a-9h.

    ``x``: the states of ``EWB.states`` (I_m [A], omega_m [rad/s], z [rad], q_ax [m], V_w [m/s],
    X_w [m], E_usage [J]); ``u``: {'V_in': motor voltage [V]}; ``p``: checked values (check_values).
    ``friction_direction`` in [-1, 1] is the direction of the pad's friction on the wedge:
    1 for the stand-alone actuator, whose disc is taken to slide forward past the wedge at all times;
    the vehicle corner (orchestrator.physics.corner) sets it from the disc's sliding speed."""
    I_m, omega, z, q_ax, V_w, X_w, _ = x
    V = u["V_in"]
    N = p["N_s"] * p["N_p"]
    tan_a, cos_a = math.tan(p["alpha"]), math.cos(p["alpha"])
    F_cl = _ewb_force(x, p)
    dz, tau_f = lugre(omega, z, F_cl, p)
    dq_ax = N * omega - V_w / cos_a                                   # Eq 9b
    F_m = p["K_ax"] * q_ax + p["D_ax"] * dq_ax                        # Eq 9c
    m_eff = p["m_w"] * (1 + tan_a**2)
    return np.array([
        (V - p["R_m"] * I_m - p["K_t"] * omega) / p["L_m"],           # Eq 9a
        (p["K_t"] * I_m - p["D_m"] * omega - tau_f - N * F_m) / p["J_m"],  # Eq 9d
        dz,
        dq_ax,
        (F_m / cos_a + F_cl * (p["mu_cal"] * friction_direction - tan_a)) / m_eff,  # Eq 9e
        V_w,                                                          # Eq 9f
        V * I_m,
    ])


EWB = ActuatorEquations(
    name="EWB",
    states=(("I_m", "A"), ("omega_m", "rad/s"), ("z", "rad"), ("q_ax", "m"), ("V_w", "m/s"),
            ("X_w", "m"), ("E_usage", "J")),
    inputs=_MOTOR_INPUTS,
    outputs=_MOTOR_OUTPUTS,
    derivatives=ewb_derivatives,
    signals=_motor_signals(_ewb_force, 6),
    clamp_force=_ewb_force,
    state_scale=(10.0, 100.0, 1e-4, 1e-5, 0.1, 1e-3, 10.0),
)


# --- EHB, Eqs 1-4 --------------------------------------------------------------------------------------
def orifice_flow(dp: float, opening: float, area: float, p: Mapping[str, float]) -> float:
    """Regularized turbulent orifice [m^3/s]: C_d S u sqrt(2/rho) dp / (dp^2 + dp_smooth^2)^(1/4)."""
    return p["C_d"] * area * opening * math.sqrt(2 / p["rho"]) * dp / (dp**2 + p["dp_smooth"] ** 2) ** 0.25


def _ehb_pressure(x, p):
    return p["beta_hf"] / p["V_cyl"] * x[0]                           # Eq 4


def _ehb_force(x, p):
    return p["K_cal"] * max(x[2] - p["x_0"], 0.0)


def _ehb_flows(x, u, p):
    P_cyl = _ehb_pressure(x, p)
    q_build = orifice_flow(p["P_in"] - P_cyl, u["u_b"], p["S_b"], p)
    q_dump = orifice_flow(P_cyl, u["u_d"], p["S_d"], p)
    return P_cyl, q_build, q_dump


def _ehb_derivatives(x, u, p):
    _, p_p, x_cal, _ = x
    P_cyl, q_build, q_dump = _ehb_flows(x, u, p)
    loss = (p["P_in"] - P_cyl) * q_build + P_cyl * q_dump             # Eqs 25a + 25b
    return np.array([
        q_build - q_dump - p["S_p"] / p["m_p"] * p_p,                 # Eq 1
        p["S_p"] * P_cyl - p["b_p"] * p_p / p["m_p"] - p["K_cal"] * max(x_cal - p["x_0"], 0.0),  # Eq 2
        p_p / p["m_p"],                                               # Eq 3
        loss,
    ])


def _ehb_signals(x, u, p):
    P_cyl, q_build, q_dump = _ehb_flows(x, u, p)
    return {"F_cl": _ehb_force(x, p),
            "P_usage": (p["P_in"] - P_cyl) * q_build + P_cyl * q_dump,
            "E_usage": x[3], "P_cyl": P_cyl}


EHB = ActuatorEquations(
    name="EHB",
    states=(("q_cyl", "m3"), ("p_p", "kg.m/s"), ("x_cal", "m"), ("E_usage", "J")),
    inputs=PLANT_SIGNALS["EHB"]["inputs"],
    outputs=PLANT_SIGNALS["EHB"]["outputs"],
    derivatives=_ehb_derivatives,
    signals=_ehb_signals,
    clamp_force=_ehb_force,
    state_scale=(1e-7, 1e-2, 1e-3, 100.0),
)

EQUATIONS = {"EHB": EHB, "EMB": EMB, "EWB": EWB}


def equations(actuator: str) -> ActuatorEquations:
    """The reference equations of ``actuator`` ('EHB', 'EMB' or 'EWB')."""
    try:
        return EQUATIONS[actuator]
    except KeyError:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(EQUATIONS)}") from None


def simulate(actuator: str, inputs: InputFunction, t_end: float = 2.0, *,
             params: Mapping[str, float] | None = None, dt_out: float = 1e-4,
             breakpoints: Sequence[float] = (), rtol: float = 1e-8) -> pd.DataFrame:
    """Open-loop simulation of the reference model from rest.

    ``inputs(t)`` returns the input values (V_in [V], or u_b and u_d [1]) at time t [s];
    ``breakpoints`` are the times [s] where the inputs jump, so the integrator restarts there.
    ``params`` overrides defaults (checked against Table 1's bounds). Integration: scipy Radau
    (stiff, implicit). Returns one row per output time with columns ``name [unit]``.
    """
    eq = equations(actuator)
    p = check_values(actuator, dict(params or {}))
    return integrate(eq, p, np.zeros(len(eq.states)), inputs, t_end, dt_out=dt_out, breakpoints=breakpoints,
                     rtol=rtol)


def integrate(eq: ActuatorEquations, p: Mapping[str, float], x0: np.ndarray, inputs: InputFunction,
              t_end: float, *, dt_out: float = 1e-4, breakpoints: Sequence[float] = (),
              rtol: float = 1e-8) -> pd.DataFrame:
    """``simulate`` for any equations ``eq`` with checked parameters ``p`` from the state ``x0``."""
    if not t_end > 0:
        raise ValueError(f"t_end must be positive, got {t_end}")
    t_grid = np.round(np.arange(0.0, t_end + dt_out / 2, dt_out), 12)
    edges = [0.0] + sorted(b for b in breakpoints if 0 < b < t_end) + [t_end]
    atol = np.asarray(eq.state_scale) * rtol * 10
    x = np.array(x0, dtype=float)
    times, states = [], []
    for start, stop in zip(edges[:-1], edges[1:]):
        # Evaluate the input just inside the segment, so a jump at `start` is seen.
        u_seg = dict(inputs(start + 1e-12 * max(1.0, start)))
        mask = (t_grid >= start) & (t_grid < stop) if stop < t_end else (t_grid >= start)
        t_eval = np.union1d(t_grid[mask], [stop])
        sol = solve_ivp(lambda t, y: eq.derivatives(y, u_seg, p), (start, stop), x,
                        method="Radau", t_eval=t_eval, rtol=rtol, atol=atol)
        if sol.status != 0:
            raise RuntimeError(f"{eq.name} reference integration failed at t={sol.t[-1]:.6g} s: {sol.message}")
        keep = np.isin(sol.t, t_grid[mask])
        times.append(sol.t[keep])
        states.append(sol.y.T[keep])
        x = sol.y[:, -1].copy()
    t = np.concatenate(times)
    X = np.vstack(states)
    return _frame(eq, t, X, [dict(inputs(ti)) for ti in t], p)


def _frame(eq: ActuatorEquations, t, X, U, p) -> pd.DataFrame:
    rows = []
    for xi, ui in zip(X, U):
        row = {f"{n} [{unit}]": ui[n] for n, unit in eq.inputs}
        row.update({f"{n} [{unit}]": v for (n, unit), v in zip(eq.states, xi)})
        signals = eq.signals(xi, ui, p)
        row.update({f"{n} [{unit}]": signals[n] for n, unit in eq.outputs})
        rows.append(row)
    frame = pd.DataFrame(rows)
    frame.insert(0, "time [s]", t)
    return frame
