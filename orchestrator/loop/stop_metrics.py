"""What a brake engineer asks of a stop: how far, how fast, how much energy, and did the wheel lock.

``stop_metrics(frame)`` reads a stop's recorded frame (one row per control sample, columns
``name [unit]``: time, the actuator's F_cl, P_usage, E_usage and the vehicle's v, slip, x, E_brake).
The stop ends at the first crossing of ``stop.V_STOP`` (interpolated linearly between the two
samples around it); everything is measured up to there. A frame in which the speed never falls
below V_STOP is a stop that did not end within its time limit: its metrics carry the status and no
numbers at all.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

from orchestrator.physics.stop import V_STOP

LOCK_SLIP = 0.95
"""The wheel counts as locked while its slip is at least this (rim speed below 5 % of the road
speed), as long as the vehicle still moves faster than V_STOP."""


@dataclass(frozen=True)
class StopMetrics:
    """Metrics of one stop; the numbers are None when it did not end (``stopped`` False)."""

    stopped: bool
    status: str
    """'stopped', or 'not stopped within T s (v = ... m/s at the limit)'."""
    stopping_time: float | None = None
    """Time [s] from the start of the demand to v = V_STOP."""
    stopping_distance: float | None = None
    """Distance [m] travelled until then."""
    energy: float | None = None
    """Energy the actuator drew from its supply (E_usage, Eqs 25-26) until then [J]."""
    peak_power: float | None = None
    """Largest power the actuator drew (P_usage) until then [W]."""
    brake_work: float | None = None
    """Work the brake dissipated until then (E_brake) [J]."""
    peak_slip: float | None = None
    """Largest wheel slip while v > V_STOP [1]."""
    locked_time: float | None = None
    """Time [s] with slip >= LOCK_SLIP while v > V_STOP."""

    def as_dict(self) -> dict:
        return asdict(self)


def column(frame: pd.DataFrame, name: str) -> np.ndarray:
    """The column of ``frame`` whose name is ``name`` or starts with ``name [``."""
    for c in frame.columns:
        if c == name or c.startswith(f"{name} ["):
            return frame[c].to_numpy(dtype=float)
    raise KeyError(f"the stop's frame has no column {name!r}; columns: {list(frame.columns)}")


def stop_metrics(frame: pd.DataFrame) -> StopMetrics:
    """The metrics of the stop recorded in ``frame`` (see the module docstring)."""
    t, v = column(frame, "time"), column(frame, "v")
    if len(t) < 2:
        raise ValueError("a stop's frame needs at least two samples")
    below = np.nonzero(v < V_STOP)[0]
    if len(below) == 0:
        return StopMetrics(False, f"not stopped within {t[-1]:.3g} s (v = {v[-1]:.3g} m/s at the limit)")
    k = int(below[0])
    if k == 0:
        raise ValueError(f"the stop's frame starts below {V_STOP} m/s: nothing to stop")
    w = (v[k - 1] - V_STOP) / (v[k - 1] - v[k])           # fraction of the last interval before the crossing
    at_stop = lambda y: float(y[k - 1] + w * (y[k] - y[k - 1]))   # noqa: E731
    slip = column(frame, "slip")[:k]
    h = np.diff(t[:k + 1])                                  # each sample held until the next
    return StopMetrics(
        stopped=True, status="stopped",
        stopping_time=at_stop(t),
        stopping_distance=at_stop(column(frame, "x")),
        energy=at_stop(column(frame, "E_usage")),
        peak_power=float(np.max(column(frame, "P_usage")[:k])),
        brake_work=at_stop(column(frame, "E_brake")),
        peak_slip=float(np.max(slip)),
        locked_time=float(np.sum(h[slip >= LOCK_SLIP])),
    )


def ideal_stop(v_start: float, deceleration: float, rise_time: float) -> tuple[float, float]:
    """(time [s], distance [m]) to V_STOP under a deceleration that rises linearly to ``deceleration``
    [m/s^2] in ``rise_time`` [s] and stays: the stop a perfect brake would make (a yardstick)."""
    a, T = deceleration, rise_time
    v_rise = v_start - a * T / 2
    if v_rise <= V_STOP:                                    # ends during the rise: v0 - a t^2 / (2T) = V_STOP
        t = math.sqrt(2 * T * (v_start - V_STOP) / a)
        return t, v_start * t - a * t**3 / (6 * T)
    x_rise = v_start * T - a * T**2 / 6
    t_rest = (v_rise - V_STOP) / a
    return T + t_rest, x_rise + (v_rise**2 - V_STOP**2) / (2 * a)
