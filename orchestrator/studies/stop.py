"""The one-wheel vehicle stopped by one actuator, as a user asks for it: a Table 1 set on a road,
ABS off or on, on the compiled loop (default) or the Python reference.

``vehicle_stop`` is what ``python -m orchestrator stop`` runs and what a notebook calls; `make
vehicle` runs many of them (``orchestrator.studies.vehicle``).
"""

from __future__ import annotations

from orchestrator.loop.fast_stop import run_stop as run_fast_stop
from orchestrator.loop.plants import CornerPlant
from orchestrator.loop.stop import StopRun, run_stop
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.stop import V_START, Stop, full_braking

STOP_PLANTS = {
    "fast": "the compiled loop over the corner FMU (loop.fast_stop)",
    "reference": "the Python master over the corner's reference equations (CornerPlant)",
}
"""The ways ``vehicle_stop`` can run; 'fast' is the default (what `make vehicle` runs)."""


def vehicle_stop(actuator: str, set_name: str = "initial", road: str = "dry_asphalt", *, slip_control: bool = False,
                 demand: float | None = None, v_start: float = V_START, overrides: dict[str, float] | None = None,
                 plant: str = "fast") -> StopRun:
    """Stop the one-wheel vehicle with one actuator and return the run (frame and metrics).

    Parameters
    ----------
    actuator : str
        'EHB', 'EMB' or 'EWB'.
    set_name : str
        Table 1's parameter set: 'initial', 'paper_tf' or 'paper_nl'.
    road : str
        A Burckhardt road of ``orchestrator.physics.roads.ROADS``: 'dry_asphalt', 'wet_asphalt',
        'snow' or 'ice'.
    slip_control : bool
        True: the ABS slip loop limits the clamp-force reference.
    demand : float, optional
        The driver's deceleration demand [m/s^2], reached in 0.2 s; None asks for the most the road
        allows (its peak friction times g: full braking).
    v_start : float
        Initial speed [m/s] (default 100 km/h).
    overrides : dict of str to float, optional
        Parameter values [SI units] that replace the set's (within Table 1's bounds).
    plant : str
        A key of ``STOP_PLANTS``: 'fast' (default) or 'reference'.

    Returns
    -------
    orchestrator.loop.stop.StopRun
        ``frame`` (every 50 us control sample) and ``metrics`` (stopping distance [m] and time [s],
        energy [J], peak power [W], peak slip [1], time locked [s]; None where the stop did not end).

    Raises
    ------
    ValueError
        A bad input (unknown actuator, set, road or plant; a speed that is not positive; a demand
        above what the road allows; a bad parameter), before any simulation.
    orchestrator.errors.ClosedLoopFailure
        A loop that cannot go on.
    """
    if plant not in STOP_PLANTS:
        raise ValueError(f"unknown plant {plant!r}: choose one of {', '.join(STOP_PLANTS)}")
    params = {**parameter_set(actuator, set_name), **(overrides or {})}
    braking = full_braking(road, slip_control=slip_control, v_start=v_start)
    stop = braking if demand is None else Stop(road=road, demand=demand, v_start=v_start, slip_control=slip_control)
    if plant == "fast":
        return run_fast_stop(actuator, params, stop)
    return run_stop(actuator, params, stop, lambda a, vp: CornerPlant(a, vp))
