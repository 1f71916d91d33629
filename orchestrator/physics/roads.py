"""Burckhardt's tyre-road friction law and his road presets: the one definition of both.

mu(s) = c1 (1 - exp(-c2 s)) - c3 s for braking slip s in [0, 1], extended as an odd function of s
(the same law as ``BrakeByWire.Vehicle.BurckhardtTyre``). The coefficients are Burckhardt's fits to
measured mu-slip curves (M. Burckhardt, *Fahrwerktechnik: Radschlupf-Regelsysteme*, Vogel, Wuerzburg,
1993), as tabulated by U. Kiencke and L. Nielsen, *Automotive Control Systems*, Springer, in their
table of tyre-road friction parameters. The dry-asphalt row is also the first author's model's tyre.

The Modelica library carries the same four rows as constants in ``BrakeByWire.Vehicle.Roads``;
``tests/test_vehicle_roads.py`` holds them to this module, and ``orchestrator.physics.parameters``'s
"Vehicle" table takes its c1, c2, c3 defaults from the dry-asphalt row here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SOURCE = ("Burckhardt (1993), Fahrwerktechnik: Radschlupf-Regelsysteme, Vogel; "
          "tabulated in Kiencke and Nielsen, Automotive Control Systems, Springer")


@dataclass(frozen=True)
class Road:
    """One road surface: Burckhardt's three coefficients (all dimensionless) and where they come from."""

    name: str
    c1: float
    """Asymptote of the exponential rise (mu tends to c1 - c3 s for large c2 s)."""
    c2: float
    """Steepness of the rise: the slope of mu at s = 0 is c1 c2 - c3."""
    c3: float
    """Linear fall beyond the peak: the difference between the rise's asymptote and mu at s = 1."""
    source: str = SOURCE


ROADS: dict[str, Road] = {
    "dry_asphalt": Road("dry_asphalt", 1.2801, 23.99, 0.52),
    "wet_asphalt": Road("wet_asphalt", 0.857, 33.822, 0.347),
    "snow": Road("snow", 0.1946, 94.129, 0.0646),
    "ice": Road("ice", 0.05, 306.39, 0.0),
}
"""Burckhardt's rows for the four roads the issue asks for (his table has more: concrete, cobblestones)."""


def road(name: str | Road) -> Road:
    """The preset called ``name`` (a Road passes through); ValueError listing the known roads otherwise."""
    if isinstance(name, Road):
        return name
    try:
        return ROADS[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown road {name!r}: choose one of {', '.join(ROADS)}") from None


def mu(surface: str | Road, slip):
    """Friction coefficient [1] at longitudinal slip ``slip`` [1] (scalar or array; odd in slip).

    Positive slip is braking: the tyre force then decelerates the vehicle.
    """
    r = road(surface)
    s = np.asarray(slip, dtype=float)
    if not np.all(np.isfinite(s)):
        raise ValueError(f"slip must be finite, got {slip!r}")
    a = np.abs(s)
    value = np.sign(s) * (r.c1 * (1.0 - np.exp(-r.c2 * a)) - r.c3 * a)
    return float(value) if value.ndim == 0 else value


def peak(surface: str | Road) -> tuple[float, float]:
    """(slip at the friction peak [1], peak friction coefficient [1]) on braking slip in [0, 1].

    d mu / ds = c1 c2 exp(-c2 s) - c3 vanishes at s* = ln(c1 c2 / c3) / c2. Where c3 = 0 (ice) the
    curve rises monotonically and has no interior peak: the maximum on [0, 1] is at s = 1, although
    mu is within 1e-3 of it from s = ln(1000) / c2 on (0.023 on ice).
    """
    r = road(surface)
    s_peak = 1.0 if r.c3 <= 0.0 else min(1.0, math.log(r.c1 * r.c2 / r.c3) / r.c2)
    return s_peak, mu(r, s_peak)


def mu_locked(surface: str | Road) -> float:
    """Friction coefficient [1] of a locked wheel (slip 1): c1 (1 - exp(-c2)) - c3."""
    return mu(surface, 1.0)


def road_values(surface: str | Road) -> dict[str, float]:
    """The road's coefficients as model parameters: {"c1": ..., "c2": ..., "c3": ...}."""
    r = road(surface)
    return {"c1": r.c1, "c2": r.c2, "c3": r.c3}
