"""Zero-pole-gain transfer functions and polynomial algebra in a frequency-scaled variable.

The loops span six decades (an EWB pole at 0.04 rad/s, current loops at 3e3 rad/s), so
polynomials are formed in sigma = s / w with w the loop's natural frequency; coefficients stay
near one and roots stay accurate. State-space realizations are built in sigma too, then rescaled to s.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
from scipy.linalg import matrix_balance


@dataclass(frozen=True)
class Zpk:
    """G(s) = gain * prod(s - zeros) / prod(s - poles), s in rad/s; complex roots in conjugate pairs."""

    zeros: np.ndarray
    poles: np.ndarray
    gain: float

    def __post_init__(self):
        object.__setattr__(self, "zeros", np.asarray(self.zeros, dtype=complex))
        object.__setattr__(self, "poles", np.asarray(self.poles, dtype=complex))
        object.__setattr__(self, "gain", float(np.real(self.gain)))

    @property
    def relative_degree(self) -> int:
        return len(self.poles) - len(self.zeros)

    def __call__(self, s):
        s = np.asarray(s, dtype=complex)
        num = np.prod(s[..., None] - self.zeros, axis=-1) if len(self.zeros) else np.ones_like(s)
        den = np.prod(s[..., None] - self.poles, axis=-1) if len(self.poles) else np.ones_like(s)
        return self.gain * num / den

    def __mul__(self, other: "Zpk") -> "Zpk":
        return Zpk(np.concatenate([self.zeros, other.zeros]), np.concatenate([self.poles, other.poles]),
                   self.gain * other.gain)

    def is_stable(self) -> bool:
        return bool(np.all(self.poles.real < 0))

    def max_pole_real(self) -> float:
        """Largest real part of the poles [rad/s] (negative for a stable function)."""
        return float(np.max(self.poles.real)) if len(self.poles) else -np.inf

    def dc_gain(self) -> float:
        return float(np.real(self(0.0)))

    def to_ss(self, w: float) -> ct.StateSpace:
        """A real state-space realization, built in sigma = s / w [rad/s] and rescaled to s.

        With G(s) = C (sigma I - A)^-1 B + D, s = w sigma gives A_s = w A and B_s = w B.
        """
        if self.relative_degree < 0:
            raise ValueError(f"improper transfer function: {len(self.zeros)} zeros, {len(self.poles)} poles")
        k_sigma = self.gain * w ** (len(self.zeros) - len(self.poles))
        sys = ct.ss(ct.tf(k_sigma * monic(self.zeros, w), monic(self.poles, w)))
        if sys.nstates == 0:
            return sys
        # A companion form with roots over six decades is badly scaled; a diagonal similarity
        # (LAPACK's balancing) brings its rows and columns to comparable norms.
        _, (scale, _) = matrix_balance(sys.A, permute=False, separate=True)
        A = sys.A / scale[:, None] * scale[None, :]
        B = sys.B / scale[:, None]
        C = sys.C * scale[None, :]
        return ct.ss(w * A, w * B, C, sys.D)


def from_ss(sys: ct.StateSpace, w: float, *, tol: float = 1e-9) -> Zpk:
    """Poles (eigenvalues), invariant zeros and gain of a SISO state-space model.

    ``w`` [rad/s] is the scale used to snap roots within ``tol * w`` of the origin to zero and to
    evaluate the gain at s = j w.
    """
    poles = np.linalg.eigvals(sys.A)
    zeros = np.asarray(ct.zeros(sys), dtype=complex) if sys.nstates else np.array([])
    zeros = zeros[np.isfinite(zeros)]
    poles = np.where(np.abs(poles) < tol * w, 0.0, poles)
    zeros = np.where(np.abs(zeros) < tol * w, 0.0, zeros)
    s0 = 1j * w
    value = complex(np.asarray(sys(s0)).reshape(-1)[0])
    shape = Zpk(zeros, poles, 1.0)(s0)
    return Zpk(zeros, poles, (value / shape).real)


def monic(roots, w: float) -> np.ndarray:
    """Coefficients (highest power first) of prod(sigma - r/w)."""
    roots = np.asarray(roots, dtype=complex)
    return np.real(np.poly(roots / w)) if len(roots) else np.array([1.0])


def roots_to_s(poly: np.ndarray, w: float) -> np.ndarray:
    """Roots, in rad/s, of a polynomial in sigma = s/w."""
    poly = np.trim_zeros(np.asarray(poly, dtype=float), "f")
    return np.roots(poly) * w if len(poly) > 1 else np.array([], dtype=complex)


def gain_to_s(gain_sigma: float, n_zeros: int, n_poles: int, w: float) -> float:
    """Gain in s of gain_sigma * prod(sigma - z)/prod(sigma - p) with sigma = s / w."""
    return gain_sigma * w ** (n_poles - n_zeros)
