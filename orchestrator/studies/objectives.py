"""The paper's two cost functions, normalized by their values at Table 1's initial set.

TF-based (Section 2.3.1, Eq 24):
    alpha_1 ||Y_sys W_Y||_2 + alpha_2 / DC{G_p} + alpha_3 / Bandwidth{G_p}
Y_sys is the product of the loops' Youla functions (reference force to V_in, or to u_b for the
EHB); W_Y the band-pass of Fig. 7 with corners 0.1 and 1e4 times the plant bandwidth; G_p the plant
from V_in (EHB: u_b) to the clamp force, the same linear model the controllers are designed on.

Nonlinear (Section 2.3.2, Eq 26):
    alpha_1 E_usage + alpha_2 max P_usage + alpha_3 T_s + alpha_4 OS%
on the closed loop following the 10 kN step for 2 s, controllers redesigned for every candidate;
the loop runs on the fast path (``orchestrator.loop.fastloop``: compiled master over the plant FMU).

Each term is divided by its value at the initial set (or by NORMALIZATION_FLOOR where that value
is smaller), so the initial set costs the sum of the weights of its nonzero terms. Both objectives are picklable callables (for worker processes) returning
{'cost', 'terms', 'metrics'}.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import control as ct
import numpy as np
import scipy.linalg

from orchestrator.loop import fastloop
from orchestrator.control import plants
from orchestrator.fmi.plant import FMU_DIRECTORY
from orchestrator.control.cascade import design
from orchestrator.loop.metrics import metrics
from orchestrator.physics.parameters import check_values, parameter_set
from orchestrator.physics.scenarios import scenario
from orchestrator.studies.fingerprint import fingerprint as scoring_fingerprint

W_Y_LOW = 0.1
"""omega_L of W_Y as a multiple of the plant bandwidth (Section 2.3.1)."""
W_Y_HIGH = 1e4
"""omega_H of W_Y as a multiple of the plant bandwidth (Section 2.3.1)."""
NORMALIZATION_FLOOR = {"overshoot": 1.0, "settling_time": 0.01}
"""Smallest normalizers [%, s]: an initial set with no overshoot (the EHB's dead band holds the
force below the target) would otherwise divide by zero; 1 % is half the settling band."""


@dataclass(frozen=True)
class TFWeights:
    """alpha_1..3 of Eq 24 (defaults: equal weights, the paper gives none)."""

    youla_h2: float = 1.0
    inverse_dc_gain: float = 1.0
    inverse_bandwidth: float = 1.0


@dataclass(frozen=True)
class NonlinearWeights:
    """alpha_1..4 of Eq 26 (defaults: equal weights, the paper gives none)."""

    energy: float = 1.0
    max_power: float = 1.0
    settling_time: float = 1.0
    overshoot: float = 1.0


def force_plant_tf(actuator: str, p: Mapping[str, float]) -> ct.StateSpace:
    """G_p: V_in [V] (EHB: u_b [1]) to F_cl [N], the linear plant the controllers are designed on."""
    return plants.ehb_plant(p) if actuator == "EHB" else plants.motor_plant(actuator, p)[2, 0]


def band_pass(bandwidth: float) -> ct.StateSpace:
    """W_Y of Fig. 7: first-order high-pass at 0.1 and low-pass at 1e4 times ``bandwidth`` [rad/s]."""
    w_low, w_high = W_Y_LOW * bandwidth, W_Y_HIGH * bandwidth
    return ct.ss(ct.tf([1 / w_low, 0], [1 / w_low, 1]) * ct.tf([1], [1 / w_high, 1]))


def magnitude_bandwidth(G: ct.StateSpace) -> float:
    """-3 dB bandwidth [rad/s] of |G| (python-control's bandwidth() takes the signed DC gain)."""
    return float(ct.bandwidth(G * np.sign(ct.dcgain(G))))


def h2_norm(sys: ct.StateSpace) -> float:
    """H2 norm of a stable, strictly proper system from its controllability Gramian.

    python-control's norm(p=2) without slycot returns inf here (it flags the slow high-pass pole
    of W_Y as near the imaginary axis), so the Lyapunov equation A P + P A' + B B' = 0 is solved
    directly: ||G||_2 = sqrt(trace(C P C')).
    """
    A, B, C, D = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
    if np.any(D != 0):
        raise ValueError("the H2 norm of a system with a direct feed-through (D != 0) is infinite")
    if np.max(np.linalg.eigvals(A).real) >= 0:
        raise ValueError("the H2 norm of an unstable system is infinite")
    gramian = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    return float(np.sqrt(np.trace(C @ gramian @ C.T)))


def tf_terms(actuator: str, params: Mapping[str, float]) -> tuple[dict[str, float], dict[str, float]]:
    """Raw (un-normalized) terms of Eq 24 and the quantities behind them."""
    p = check_values(actuator, dict(params))
    cascade = design(actuator, p, checked=True)
    youla = cascade.loops[0].Y
    for loop in cascade.loops[1:]:
        youla = youla * loop.Y
    G = force_plant_tf(actuator, p)
    dc = abs(float(ct.dcgain(G)))
    bandwidth = magnitude_bandwidth(G)
    scale = math.sqrt(min(abs(youla.poles)) * max(abs(youla.poles)))
    weighted = ct.series(youla.to_ss(scale), band_pass(bandwidth))
    h2 = h2_norm(weighted)
    terms = {"youla_h2": h2, "inverse_dc_gain": 1 / dc, "inverse_bandwidth": 1 / bandwidth}
    return terms, {"dc_gain": dc, "bandwidth_rad_s": bandwidth}


def nonlinear_terms(actuator: str, params: Mapping[str, float]) -> tuple[dict[str, float], dict[str, float]]:
    """Raw terms of Eq 26 from the 10 kN step, and every metric of the run."""
    m = metrics(fastloop.run(actuator, params, scenario("step")))     # fastloop.run checks params
    terms = {"energy": m.E_usage_J, "max_power": m.max_power_W, "settling_time": m.settling_time_s,
             "overshoot": m.overshoot_pct}
    return terms, dataclasses.asdict(m)


_TERMS = {"tf": tf_terms, "nonlinear": nonlinear_terms}


@dataclass(frozen=True)
class Objective:
    """Normalized weighted cost of one actuator; call it with a parameter dict."""

    kind: str
    """'tf' (Eq 24) or 'nonlinear' (Eq 26)."""
    actuator: str
    weights: Mapping[str, float]
    normalization: Mapping[str, float] = field(default_factory=dict)

    def __call__(self, params: Mapping[str, float]) -> dict:
        raw, quantities = _TERMS[self.kind](self.actuator, params)
        terms = {k: v / self.normalization[k] for k, v in raw.items()}
        bad = [k for k, v in terms.items() if not math.isfinite(v)]
        if bad:
            raise ValueError(f"{self.actuator} {self.kind} cost term(s) {bad} are not finite: {raw}")
        cost = sum(self.weights[k] * terms[k] for k in terms)
        return {"cost": cost, "terms": terms, "metrics": {**quantities, **{f"raw_{k}": v for k, v in raw.items()}}}


def objective(kind: str, actuator: str, weights: TFWeights | NonlinearWeights | None = None) -> Objective:
    """The normalized objective of ``kind`` for ``actuator``, normalized at Table 1's initial set."""
    if kind not in _TERMS:
        raise ValueError(f"unknown objective {kind!r}: choose 'tf' (Eq 24) or 'nonlinear' (Eq 26)")
    weights = weights or (TFWeights() if kind == "tf" else NonlinearWeights())
    raw, _ = _TERMS[kind](actuator, parameter_set(actuator, "initial"))
    normalization = {k: max(v, NORMALIZATION_FLOOR.get(k, 0.0)) for k, v in raw.items()}
    zero = [k for k, v in normalization.items() if not v > 0]
    if zero:
        raise ValueError(f"{actuator}: the initial set's {kind} term(s) {zero} are zero; "
                         "they cannot normalize the cost")
    return Objective(kind, actuator, dataclasses.asdict(weights), normalization)


SCORING_ENTRIES = (__name__,)
"""Where the fingerprint starts: this module's terms, and every module they import (``studies.fingerprint``)."""


def fingerprint(kind: str, actuator: str, fmu_directory: Path = FMU_DIRECTORY) -> str:
    """SHA-256 (first 16 hex digits) of what scores a point of ``kind``: the sources this module
    imports, transitively (``orchestrator.studies.fingerprint``), and for 'nonlinear' the actuator's
    FMU (run by the fast loop)."""
    fmus = [Path(fmu_directory) / f"{actuator}.fmu"] if kind == "nonlinear" else []
    return scoring_fingerprint(SCORING_ENTRIES, fmus)


def identity(objective: Objective) -> dict:
    """What a search log's header records of ``objective``: kind, actuator, weights, normalization
    and the fingerprint of the code and FMU that compute it."""
    return {"objective": objective.kind, "actuator": objective.actuator, "weights": dict(objective.weights),
            "normalization": dict(objective.normalization),
            "fingerprint": fingerprint(objective.kind, objective.actuator)}
