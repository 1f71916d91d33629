"""Fixed-step L-stable SDIRK integration of a stiff ODE with a cached Jacobian.

Alexander's three-stage, third-order, stiffly accurate SDIRK: every stage solves
k = f(x + h sum a_ij k_j) with the same matrix I - h gamma J, so one LU (here an explicit small
inverse) serves all stages and many steps. J is a finite-difference Jacobian, recomputed only when
the simplified Newton iteration converges slowly; a step whose Newton iteration fails is split in
halves, at most MAX_SPLITS times over. The compiled kernel's SDIRK (orchestrator/loop/fastloop/c/sdirk.c)
is the same algorithm and gets TOLERANCE, MAX_ITERATIONS and MAX_SPLITS from here, through its problem
structure.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from orchestrator.errors import IntegrationError

GAMMA = 0.43586652150845899942
_B1 = -3 * GAMMA**2 / 2 + 4 * GAMMA - 0.25
_B2 = 3 * GAMMA**2 / 2 - 5 * GAMMA + 1.25
TABLEAU = np.array([[GAMMA, 0.0, 0.0],
                    [(1 - GAMMA) / 2, GAMMA, 0.0],
                    [_B1, _B2, GAMMA]])
"""Butcher matrix A (b = last row, c = row sums: gamma, (1 + gamma)/2, 1)."""

TOLERANCE = 1e-8
"""Newton stops when every correction is below TOLERANCE times its state's scale."""
MAX_ITERATIONS = 6
"""Newton iterations per stage before the step counts as not converging."""

MAX_SPLITS = 12
"""Halvings of a failing step before the integration fails: a step of h / 2**12 = h / 4096 that still
fails is an IntegrationError (at 20 kHz, 12 ns). The one limit of both integrators: the kernel gets it
as bbw_problem.max_splits."""

Rhs = Callable[[np.ndarray], np.ndarray]


@dataclass
class Sdirk3:
    """Integrator state: the scales that define convergence and the cached Newton matrix."""

    scale: np.ndarray
    """Typical magnitude of each state; Newton stops when every correction is below tol * scale."""
    tol: float = TOLERANCE
    max_iter: int = MAX_ITERATIONS
    _J: np.ndarray | None = field(default=None, init=False, repr=False)
    _M_inv: np.ndarray | None = field(default=None, init=False, repr=False)
    _h: float = field(default=0.0, init=False, repr=False)
    jacobian_evaluations: int = field(default=0, init=False)

    def reset(self) -> None:
        self._J = self._M_inv = None

    def step(self, f: Rhs, x: np.ndarray, h: float, splits: int = 0) -> np.ndarray:
        """x(t + h) from x(t); ``f`` is the right-hand side with the inputs held (zero-order hold).

        A step that fails with the cached Jacobian is retried with a fresh one, then split in halves,
        at most MAX_SPLITS times over (``splits`` so far): beyond that IntegrationError, since a step
        of 2**-MAX_SPLITS h that still fails means the model is not integrable at these parameters,
        and splitting on would only run for hours."""
        for attempt in range(2):        # a second fresh Jacobian at the same x would be the same
            if self._J is None or attempt > 0:
                self._J = self._jacobian(f, x)
                self._M_inv = None
            if self._M_inv is None or h != self._h:
                self._M_inv = np.linalg.inv(np.eye(len(x)) - h * GAMMA * self._J)
                self._h = h
            result = self._try(f, x, h)
            if result is not None:
                return result
        # Still failing with a fresh Jacobian: split the step.
        if splits >= MAX_SPLITS:
            raise IntegrationError(f"implicit stages do not converge (step {h:.3g} s, split {splits} times)")
        half = self.step(f, x, h / 2, splits + 1)
        return self.step(f, half, h / 2, splits + 1)

    def _try(self, f: Rhs, x: np.ndarray, h: float) -> np.ndarray | None:
        weight = h / self.scale            # Newton corrections in units of tol * scale
        M_inv, hg = self._M_inv, h * GAMMA
        k1 = self._solve_stage(f, x, f(x), hg, M_inv, weight)
        if k1 is None:
            return None
        base2 = x + (h * TABLEAU[1, 0]) * k1
        k2 = self._solve_stage(f, base2, k1, hg, M_inv, weight)
        if k2 is None:
            return None
        base3 = x + (h * TABLEAU[2, 0]) * k1 + (h * TABLEAU[2, 1]) * k2
        k3 = self._solve_stage(f, base3, k2, hg, M_inv, weight)
        if k3 is None:
            return None
        return base3 + hg * k3

    def _solve_stage(self, f: Rhs, base: np.ndarray, guess: np.ndarray, hg: float, M_inv: np.ndarray,
                     weight: np.ndarray) -> np.ndarray | None:
        """Simplified Newton for k = f(base + h gamma k); None if it does not converge."""
        k = guess.copy()
        for _ in range(self.max_iter):
            dk = M_inv @ (k - f(base + hg * k))
            k -= dk
            size = (np.abs(dk) * weight).max()
            if size < self.tol:
                return k
            if not size < 1e30:          # NaN or overflow
                return None
        return None

    def _jacobian(self, f: Rhs, x: np.ndarray) -> np.ndarray:
        self.jacobian_evaluations += 1
        f0 = f(x)
        J = np.empty((len(x), len(x)))
        for i in range(len(x)):
            dx = 1e-7 * max(abs(x[i]), self.scale[i])
            xp = x.copy()
            xp[i] += dx
            J[:, i] = (f(xp) - f0) / dx
        return J
