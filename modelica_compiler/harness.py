"""Run FMUs the way a co-simulation master does, and compare them with a reference model.

``cosimulate`` drives an FMU's Co-Simulation interface through FMPy with inputs held over each
communication step; ``deviations`` measures the largest difference of each signal from a
reference run as a fraction of the reference's peak, the measure of the project's 0.5% criterion.
"""
from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from collections.abc import Callable, Mapping

import numpy as np
import pandas as pd
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

InputFunction = Callable[[float], Mapping[str, float]]


@dataclass(frozen=True)
class Deviation:
    """Largest |fmu - reference| of a signal [its unit], its reference peak, and their ratio."""

    signal: str
    largest: float
    peak: float

    @property
    def fraction_of_peak(self) -> float:
        return self.largest / self.peak if self.peak > 0 else float("inf")


def cosimulate(fmu: Path, inputs: InputFunction, stop_time: float, step: float = 1e-3,
               parameters: Mapping[str, float] | None = None, outputs: list[str] | None = None) -> pd.DataFrame:
    """Co-simulate ``fmu`` from 0 to ``stop_time`` [s] with communication step ``step`` [s].

    inputs(t) gives the inputs applied over [t, t + step); ``parameters`` are set before
    initialization. Returns time [s] and the outputs (default: all outputs) at every
    communication point.
    """
    description = read_model_description(str(fmu))
    references = {v.name: v.valueReference for v in description.modelVariables}
    names = outputs or [v.name for v in description.modelVariables if v.causality == "output"]
    unknown = sorted((set(parameters or {}) | set(names) | set(inputs(0.0))) - set(references))
    if unknown:
        raise ValueError(f"{fmu.name} has no variable(s) {', '.join(unknown)}")
    with tempfile.TemporaryDirectory(prefix="modelica-compiler-cosimulate-") as unzipped:    # removed afterwards
        return _cosimulate(fmu, description, extract(str(fmu), unzipdir=unzipped), inputs, stop_time, step,
                           parameters, references, names)


def _cosimulate(fmu, description, unzipped, inputs, stop_time, step, parameters, references, names) -> pd.DataFrame:
    slave = FMU2Slave(guid=description.guid, unzipDirectory=unzipped,
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName=fmu.stem)
    slave.instantiate()
    try:
        slave.setupExperiment(startTime=0.0)
        for name, value in (parameters or {}).items():
            slave.setReal([references[name]], [float(value)])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        n_steps = int(round(stop_time / step))
        output_references = [references[n] for n in names]
        rows = []
        for k in range(n_steps + 1):
            t = k * step
            for name, value in inputs(t).items():
                slave.setReal([references[name]], [float(value)])
            rows.append([t, *slave.getReal(output_references)])
            if k < n_steps:
                slave.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        slave.terminate()
    finally:
        slave.freeInstance()
    return pd.DataFrame(rows, columns=["time", *names])


def deviations(fmu_run: pd.DataFrame, reference_run: pd.DataFrame, signals: list[str]) -> list[Deviation]:
    """Largest deviation of each signal, on the reference's time grid.

    reference_run has a time column 'time' or 'time [s]' and signal columns named 'name' or
    'name [unit]'; fmu_run comes from ``cosimulate``.
    """
    reference_columns = {c.split(" [")[0]: c for c in reference_run.columns}
    t_reference = reference_run[reference_columns["time"]].to_numpy()
    result = []
    for signal in signals:
        reference = reference_run[reference_columns[signal]].to_numpy()
        fmu = np.interp(t_reference, fmu_run["time"].to_numpy(), fmu_run[signal].to_numpy())
        result.append(Deviation(signal, float(np.max(np.abs(fmu - reference))), float(np.max(np.abs(reference)))))
    return result
