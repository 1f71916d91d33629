"""The closed-loop FMUs' run time in FMPy beside the fast path (`make bench`).

``closed_loop_fmu_timings`` times, per actuator, one 2 s run of ``fmus/<actuator>ClosedLoop.fmu`` in FMPy
as a user runs it (``simulate_fmu`` with its default settings: Co-Simulation, the FMU's default
experiment, Table 1's initial set and the 10 kN step) and, in the same process and loop, one
``fastloop.run`` of the same case with its metrics: medians of ``runs`` each, after a warm-up of both.
"""

from __future__ import annotations

import statistics
import time

from fmpy import simulate_fmu

from orchestrator import ACTUATORS
from orchestrator.fmi.plant import FMU_DIRECTORY, fmu_path
from orchestrator.loop import fastloop
from orchestrator.loop.closed_loop_fmu import CLOSED_LOOP_FMUS
from orchestrator.loop.metrics import metrics
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.scenarios import SCENARIOS


def closed_loop_fmu_timings(actuators=ACTUATORS, runs: int = 3, fmu_directory=FMU_DIRECTORY) -> list[dict]:
    """Per actuator: the median wall time [s] of the FMPy run and of the fast path, and their ratio."""
    records = []
    for actuator in actuators:
        fmu = str(fmu_path(CLOSED_LOOP_FMUS[actuator], fmu_directory))
        fast = lambda: metrics(fastloop.run(actuator, parameter_set(actuator, "initial"), SCENARIOS["step"]))  # noqa: E731
        fmpy_run = lambda: simulate_fmu(fmu)                                                               # noqa: E731
        fast(), fmpy_run()                                                   # warm-up: kernel build, unpacking
        times: dict[str, list[float]] = {"fmpy": [], "fast": []}
        for _ in range(runs):
            for name, function in (("fmpy", fmpy_run), ("fast", fast)):
                start = time.perf_counter()
                function()
                times[name].append(time.perf_counter() - start)
        fmpy_s, fast_s = statistics.median(times["fmpy"]), statistics.median(times["fast"])
        records.append({"actuator": actuator, "fmpy_closed_loop_fmu_s": fmpy_s, "fast_s": fast_s,
                        "fmpy_over_fast": fmpy_s / fast_s, "runs": runs})
    return records


def closed_loop_fmu_table(records: list[dict]) -> str:
    """The records as readable text."""
    lines = [f"{'actuator':8} {'FMPy closed-loop FMU s':>22} {'fast s':>8} {'FMPy / fast':>11}"]
    lines += [f"{r['actuator']:8} {r['fmpy_closed_loop_fmu_s']:22.3f} {r['fast_s']:8.4f} {r['fmpy_over_fast']:11.1f}"
              for r in records]
    return "\n".join(lines)
