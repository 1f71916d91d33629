"""One loop of a Youla design (paper Eqs 11-17): T shaped, Y = T/G_p, G_c = Y/(1 - T).

The closed loop T is a second-order Butterworth form times first-order filters (Eqs 19, 21, 23).
Where the plant has poles or zeros that Y must not cancel, T meets the interpolation conditions
of Eqs 13 and 15: T(p) = 1 at such poles, T(z) = 0 at such zeros. Those are the poles and zeros in
the closed right half plane (where cancelling breaks internal stability) and the lightly damped
ones near the loop's band (where cancelling leaves a barely damped hidden mode, and the
cancellation is lost as soon as the plant moves, for example out of contact). Zeros are put into T
as all-pass-like factors of unit DC gain (s/(s + W_1) for a zero at the origin, as Eq 21b); poles
are met by adding to the shaped T a correction that vanishes at s = 0, at the zeros and at high
frequency. Internal stability (Y, S, T and G_p S stable) is checked and reported; a loop that
cannot be made internally stable raises DesignError.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control as ct
import numpy as np

from orchestrator.control.rational import Zpk, gain_to_s, monic, roots_to_s

LIGHT_DAMPING = 0.3
"""Damping ratio below which a stable plant pole or zero is not cancelled (when near the band).

The optimized EMB set of the nonlinear optimization has its contact mode under current drive at
zeta 0.25: cancelled, it rings at 1 Hz after every stick and the step overshoots 15 %; kept, 1 %."""
NEAR_BAND = 10.0
"""A lightly damped pole or zero counts as near the band below NEAR_BAND * omega_n."""
ORIGIN_TOL = 1e-9
"""Roots within ORIGIN_TOL * omega_n of s = 0 are taken to be at the origin."""


class DesignError(ValueError):
    """The loop cannot be designed internally stable with the given plant and shape."""


@dataclass(frozen=True)
class LoopSpec:
    """The fixed shaping choices of one loop (the same for every parameter set).

    T = omega_n^2/(s^2 + 2 zeta omega_n s + omega_n^2) * prod (W/(s + W))^k over ``filters``,
    times s/(s + origin_pole) when the plant has a zero at the origin (Eq 21b).
    """

    name: str
    omega_n: float
    """Butterworth natural (cut-off) frequency [rad/s]."""
    zeta: float = 1 / np.sqrt(2)
    filters: tuple[tuple[float, int], ...] = ()
    """(W [rad/s], multiplicity) of the extra first-order filters."""
    origin_pole: float | None = None
    """W_1 [rad/s] of the factor s/(s + W_1) used when the plant has a zero at s = 0."""


@dataclass(frozen=True)
class Interpolation:
    """A plant pole (T = 1 there) or zero (T = 0 there) that the design must not cancel."""

    kind: str
    """'pole' or 'zero'."""
    point: complex
    """Location [rad/s] (the upper one of a conjugate pair)."""
    reason: str


@dataclass(frozen=True)
class LoopDesign:
    """A designed loop: plant, closed-loop functions, controller and the stability verdict."""

    spec: LoopSpec
    plant: Zpk
    T: Zpk
    S: Zpk
    Y: Zpk
    GpS: Zpk
    controller: Zpk
    interpolations: tuple[Interpolation, ...]
    closed_loop_poles: np.ndarray = field(repr=False)
    """Eigenvalues [rad/s] of the plant-controller interconnection (state space)."""

    @property
    def stability(self) -> dict[str, float]:
        """Largest real part [rad/s] of the poles of Y, S, T, G_p S and of the interconnection."""
        return {"Y": self.Y.max_pole_real(), "S": self.S.max_pole_real(), "T": self.T.max_pole_real(),
                "GpS": self.GpS.max_pole_real(),
                "closed_loop": float(np.max(self.closed_loop_poles.real))}

    @property
    def internally_stable(self) -> bool:
        return all(v < 0 for v in self.stability.values())

    @property
    def controller_unstable_poles(self) -> np.ndarray:
        """Poles [rad/s] of G_c strictly in the right half plane (integrators not counted)."""
        poles = self.controller.poles
        return poles[poles.real > ORIGIN_TOL * self.spec.omega_n]

    def controller_ss(self) -> ct.StateSpace:
        return self.controller.to_ss(self.spec.omega_n)


def butterworth_poles(omega_n: float, zeta: float) -> np.ndarray:
    """Roots [rad/s] of s^2 + 2 zeta omega_n s + omega_n^2."""
    return np.roots([1.0, 2 * zeta * omega_n, omega_n**2]).astype(complex)


def _upper(roots: np.ndarray, w: float) -> list[complex]:
    """One representative per real root or conjugate pair (the one with Im >= 0)."""
    return [complex(r) for r in roots if r.imag >= -ORIGIN_TOL * w]


def _must_keep(r: complex, w: float) -> str | None:
    """Why the root r [rad/s] must not be cancelled, or None."""
    if r.real >= -ORIGIN_TOL * w:
        return "at the origin" if abs(r) <= ORIGIN_TOL * w else "in the right half plane"
    damping = -r.real / abs(r)
    if damping < LIGHT_DAMPING and abs(r) < NEAR_BAND * w:
        return f"lightly damped (zeta {damping:.3f} at {abs(r):.3g} rad/s, near the loop's band)"
    return None


def _zero_factor(z: complex, spec: LoopSpec) -> Zpk:
    """Unit-DC-gain factor of T that vanishes at z (and its conjugate)."""
    w = spec.omega_n
    if abs(z) <= ORIGIN_TOL * w:
        if spec.origin_pole is None:
            raise DesignError(f"{spec.name} loop: the plant has a zero at the origin, so T needs the "
                              "factor s/(s + W_1); the loop spec gives no W_1 (origin_pole)")
        return Zpk([0.0], [-spec.origin_pole], 1.0)
    if abs(z.imag) <= ORIGIN_TOL * w:
        return Zpk([z.real], [-z.real], -1.0)                   # (z - s)/(z + s): a real zero is in the RHP
    return Zpk([z, np.conj(z)], [-abs(z), -abs(z)], 1.0)


def shaped_T(spec: LoopSpec, zeros_to_keep: list[complex]) -> Zpk:
    """The shaped closed loop: Butterworth times filters times one factor per kept zero."""
    w = spec.omega_n
    T = Zpk([], butterworth_poles(w, spec.zeta), w**2)
    for W, k in spec.filters:
        T = T * Zpk([], [-W] * k, W**k)
    for z in zeros_to_keep:
        T = T * _zero_factor(z, spec)
    return T


def design_loop(plant: Zpk, spec: LoopSpec) -> LoopDesign:
    """Youla design of one loop on ``plant`` (see the module docstring)."""
    w = spec.omega_n
    keep_p = [(p, why) for p in _upper(plant.poles, w) if (why := _must_keep(p, w))]
    keep_z = [(z, why) for z in _upper(plant.zeros, w) if (why := _must_keep(z, w))]
    for p, _ in keep_p:
        if np.sum(np.abs(plant.poles - p) < 1e-6 * max(abs(p), w * 1e-6)) > 1:
            raise DesignError(f"{spec.name} loop: repeated plant pole at {p:.4g} rad/s that must be kept; "
                              "Eq 14's derivative conditions are not implemented")
        for z, _ in keep_z:
            if abs(p - z) < 1e-6 * max(abs(p), w * 1e-6):
                raise DesignError(f"{spec.name} loop: plant pole and zero coincide at {p:.4g} rad/s in the "
                                  "region that must not be cancelled: the loop cannot be internally stable")
    zeros_kept = [z for z, _ in keep_z]
    T0 = shaped_T(spec, zeros_kept)
    if T0.relative_degree < plant.relative_degree:
        raise DesignError(f"{spec.name} loop: the plant has relative degree {plant.relative_degree} but the "
                          f"shaped T only {T0.relative_degree}; Y = T/G_p would be improper (add filters)")
    T = _meet_pole_conditions(T0, plant, [p for p, _ in keep_p], spec)

    # Exact algebra: the kept zeros of T and G_p are the same numbers, so they cancel by construction.
    kept_z_all = _with_conjugates(zeros_kept, w)
    free_T_zeros = _remove(T.zeros, kept_z_all, w, "T zeros")
    free_plant_zeros = _remove(plant.zeros, kept_z_all, w, "plant zeros")
    kept_p_all = _with_conjugates([p for p, _ in keep_p], w)
    S_zeros = roots_to_s(monic(T.poles, w) - _padded(monic(T.zeros, w) * _gain_sigma(T, w),
                                                     len(T.poles) + 1), w)
    Q = _remove(S_zeros, kept_p_all, w, "zeros of S at the kept poles (T(p) = 1 not met)")
    free_plant_poles = _remove(plant.poles, kept_p_all, w, "plant poles")

    S = Zpk(S_zeros, T.poles, 1.0)
    Y = Zpk(np.concatenate([free_T_zeros, plant.poles]), np.concatenate([T.poles, free_plant_zeros]),
            T.gain / plant.gain)
    GpS = Zpk(np.concatenate([plant.zeros, Q]), np.concatenate([free_plant_poles, T.poles]), plant.gain)
    Gc = Zpk(np.concatenate([free_T_zeros, free_plant_poles]), np.concatenate([free_plant_zeros, Q]),
             T.gain / plant.gain)
    loop = ct.feedback(ct.series(Gc.to_ss(w), plant.to_ss(w)), 1)
    interpolations = tuple([Interpolation("pole", p, why) for p, why in keep_p]
                           + [Interpolation("zero", z, why) for z, why in keep_z])
    design = LoopDesign(spec, plant, T, S, Y, GpS, Gc, interpolations, np.linalg.eigvals(loop.A))
    if not design.internally_stable:
        bad = {k: v for k, v in design.stability.items() if v >= 0}
        raise DesignError(f"{spec.name} loop is not internally stable: largest pole real parts {bad} rad/s")
    return design


def _gain_sigma(G: Zpk, w: float) -> float:
    return G.gain * w ** (len(G.zeros) - len(G.poles))


def _padded(poly: np.ndarray, n: int) -> np.ndarray:
    return np.concatenate([np.zeros(n - len(poly)), poly])


def _with_conjugates(roots: list[complex], w: float) -> list[complex]:
    out = []
    for r in roots:
        out.append(r)
        if abs(r.imag) > ORIGIN_TOL * w:
            out.append(np.conj(r))
    return out


def _remove(roots: np.ndarray, targets: list[complex], w: float, what: str) -> np.ndarray:
    """``roots`` without one match of each target; DesignError if a target has no close match."""
    roots = list(np.asarray(roots, dtype=complex))
    for t in targets:
        if not roots:
            raise DesignError(f"no root left to match {t:.6g} rad/s among the {what}")
        d = [abs(r - t) for r in roots]
        j = int(np.argmin(d))
        if d[j] > 1e-4 * abs(t) + 1e-7 * w:
            raise DesignError(f"{what}: no root near {t:.6g} rad/s (closest {roots[j]:.6g})")
        roots.pop(j)
    return np.array(roots, dtype=complex)


def _meet_pole_conditions(T0: Zpk, plant: Zpk, poles: list[complex], spec: LoopSpec) -> Zpk:
    """T = T0 + Zfix C / E with T(p) = 1 at each kept pole p (Eq 13).

    Zfix vanishes at s = 0 and at the kept zeros, so T keeps T0's value there; E has a double
    pole at -|p| per real p (a triple one per pair), so the correction is a bump near |p| that
    dies out at high frequency; extra poles at the largest filter pole keep Y proper.
    """
    if not poles:
        return T0
    w = spec.omega_n
    kept_zeros = [z for z in T0.zeros]
    has_origin = any(abs(z) <= ORIGIN_TOL * w for z in kept_zeros)
    Zfix = monic(kept_zeros + ([] if has_origin else [0.0]), w)
    E_roots = []
    n_conditions = 0
    for p in poles:
        real = abs(p.imag) <= ORIGIN_TOL * w
        n_conditions += 1 if real else 2
        E_roots += [-abs(p) / w] * (2 if real else 3)
    hf = max([W for W, _ in spec.filters], default=NEAR_BAND * w) / w
    needed = max(plant.relative_degree, 1)
    while len(E_roots) - (len(Zfix) - 1) - (n_conditions - 1) < needed:
        E_roots.append(-hf)
    E = monic(E_roots, 1.0)
    rows, rhs = [], []
    for p in poles:
        sig = p / w
        target = (1 - T0(p)) * np.polyval(E, sig) / np.polyval(Zfix, sig)
        powers = sig ** np.arange(n_conditions)
        rows.append(powers.real)
        rhs.append(target.real)
        if abs(p.imag) > ORIGIN_TOL * w:
            rows.append(powers.imag)
            rhs.append(target.imag)
    coeffs = np.linalg.solve(np.array(rows), np.array(rhs))[::-1]       # highest power first
    k0 = _gain_sigma(T0, w)
    N0 = monic(T0.zeros, w) * k0
    D0 = monic(T0.poles, w)
    num = np.polyadd(np.polymul(N0, E), np.polymul(np.polymul(Zfix, coeffs), D0))
    num = np.trim_zeros(num, "f")
    # Keep the kept zeros exact: divide them out and put the exact values back.
    kept = monic(kept_zeros, w)
    quotient, remainder = np.polydiv(num, kept)
    if np.max(np.abs(remainder), initial=0.0) > 1e-8 * np.max(np.abs(num)):
        raise DesignError(f"{spec.name} loop: correction lost the kept zeros of T")
    free = roots_to_s(quotient, w)
    poles_T = np.concatenate([T0.poles, np.asarray(E_roots, dtype=complex) * w])
    zeros_T = np.concatenate([np.asarray(kept_zeros, dtype=complex), free])
    gain = gain_to_s(quotient[0], len(zeros_T), len(poles_T), w)
    return Zpk(zeros_T, poles_T, gain)
