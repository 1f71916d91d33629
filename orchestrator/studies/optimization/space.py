"""A box of physical parameters mapped to the unit cube, log-scaled where the bounds span decades."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

LOG_SCALE_RATIO = 10.0
"""Bounds whose upper/lower ratio reaches this are searched in log space."""


@dataclass(frozen=True)
class ParameterSpace:
    """Named parameters with bounds; ``to_physical`` maps u in [0, 1]^d to parameter values."""

    names: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]

    def __post_init__(self):
        if not (len(self.names) == len(self.lower) == len(self.upper)):
            raise ValueError("names, lower and upper must have the same length")
        for n, lo, hi in zip(self.names, self.lower, self.upper):
            if not lo < hi:
                raise ValueError(f"parameter {n}: lower bound {lo} must be below upper bound {hi}")

    @property
    def log_scaled(self) -> tuple[bool, ...]:
        return tuple(lo > 0 and hi / lo >= LOG_SCALE_RATIO for lo, hi in zip(self.lower, self.upper))

    @property
    def dimension(self) -> int:
        return len(self.names)

    def to_physical(self, u: Sequence[float]) -> dict[str, float]:
        """Parameter values for a point u of the unit cube."""
        values = {}
        for n, lo, hi, log, ui in zip(self.names, self.lower, self.upper, self.log_scaled, u):
            ui = min(max(float(ui), 0.0), 1.0)
            values[n] = lo * (hi / lo) ** ui if log else lo + (hi - lo) * ui
        return values

    def to_unit(self, values: Mapping[str, float]) -> np.ndarray:
        """The unit-cube point of a parameter set (inverse of ``to_physical``)."""
        u = []
        for n, lo, hi, log in zip(self.names, self.lower, self.upper, self.log_scaled):
            v = float(values[n])
            u.append(math.log(v / lo) / math.log(hi / lo) if log else (v - lo) / (hi - lo))
        return np.clip(np.array(u), 0.0, 1.0)
