"""Linearization of an FMU through its Model Exchange interface.

Where the FMU provides directional derivatives (``providesDirectionalDerivative``, which the
embedded back end's FMUs do, from the symbolic Jacobian), the columns of A, B, C and D are
``fmi2GetDirectionalDerivative`` with a unit seed. Otherwise:

At an operating point (states x0, inputs u0) the FMU's derivatives f(x, u) and outputs g(x, u)
are differentiated by central differences, one state or input at a time:

    A[:, i] = (f(x0 + d_i e_i, u0) - f(x0 - d_i e_i, u0)) / (2 d_i),   d_i = REL_STEP * |x0_i|

and likewise B, C, D. A state or input that is zero at the operating point gets the step
REL_STEP * scale_i, scale_i from ``OperatingPoint.scales`` (default 1 in the variable's unit: give
one for a zero-valued variable that enters nonlinearly). The relations (max, abs, if) are evaluated once in event mode at x0 and
then stay frozen, so the differences see the branch of the operating point (in contact, sliding)
even where a perturbation would cross a switching surface.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import control as ct
import numpy as np
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Model

from orchestrator.fmi.archive import Unpacked

REL_STEP = 1e-6
"""Relative finite-difference step (central differences: truncation ~ step^2, rounding ~ 1e-16/step)."""


@dataclass(frozen=True)
class OperatingPoint:
    """Where to linearize: state values by variable name (the rest at their start values) and inputs."""

    states: Mapping[str, float]
    """FMU state variable [its unit] -> value; the states not named keep their start values."""
    inputs: Mapping[str, float]
    """FMU input -> value [its unit]."""
    scales: Mapping[str, float] = field(default_factory=dict)
    """Typical magnitude [its unit] of a state or input that is zero at the point (step REL_STEP * scale)."""

    def steps(self, names: list[str], values: np.ndarray, rel_step: float) -> np.ndarray:
        """Finite-difference steps of the variables ``names`` at ``values``."""
        scale = np.array([self.scales.get(n, 1.0) for n in names])
        return rel_step * np.where(values != 0.0, np.abs(values), scale)


def linearize(fmu: Path, parameters: Mapping[str, float], point: OperatingPoint, outputs: list[str],
              rel_step: float = REL_STEP, directional: bool | None = None) -> ct.StateSpace:
    """The FMU linearized at ``point``: python-control StateSpace from its inputs to ``outputs``.

    States are the FMU's continuous states in its own order and units (named after the FMU's
    variables); the inputs are ordered as in ``point.inputs``. ``directional``: take the columns
    from fmi2GetDirectionalDerivative (exact, one call per state or input) instead of central
    differences; None: where the FMU provides them.
    """
    description = read_model_description(str(fmu))
    if description.modelExchange is None:
        raise ValueError(f"{Path(fmu).name} has no Model Exchange interface; rebuild it with `make fmus`")
    variables = {v.name: v for v in description.modelVariables}
    state_names = [d.variable.derivative.name for d in description.derivatives]
    input_names = list(point.inputs)
    unknown = sorted((set(parameters) | set(point.states) | set(input_names) | set(outputs)) - set(variables))
    if unknown:
        raise ValueError(f"{Path(fmu).name} has no variable(s) {unknown}")
    not_states = sorted(set(point.states) - set(state_names))
    if not_states:
        raise ValueError(f"{not_states} are not continuous states of {Path(fmu).name}; states: {state_names}")
    if directional is None:
        directional = bool(description.modelExchange.providesDirectionalDerivative)
    unpacked = Unpacked(fmu)
    try:
        model = FMU2Model(guid=description.guid, unzipDirectory=unpacked.directory,
                          modelIdentifier=description.modelExchange.modelIdentifier, instanceName="linearize")
        model.instantiate()
    except BaseException:
        unpacked.remove()
        raise
    try:
        model.setupExperiment(startTime=0.0)
        model.setReal([variables[n].valueReference for n in parameters], [float(v) for v in parameters.values()])
        model.enterInitializationMode()
        model.exitInitializationMode()
        x0 = np.array(model.getReal([variables[n].valueReference for n in state_names]))
        for name, value in point.states.items():
            x0[state_names.index(name)] = value
        u0 = np.array([float(point.inputs[n]) for n in input_names])
        input_refs = [variables[n].valueReference for n in input_names]
        output_refs = [variables[n].valueReference for n in outputs]
        model.setReal(input_refs, list(u0))
        model.setContinuousStates(_pointer(x0), len(x0))
        model.newDiscreteStates()            # relations take the operating point's branch
        model.enterContinuousTimeMode()

        def evaluate(x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            model.setReal(input_refs, list(u))
            x = np.ascontiguousarray(x, dtype=float)
            model.setContinuousStates(_pointer(x), len(x))
            derivatives = np.empty(len(x))
            model.getDerivatives(_pointer(derivatives), len(x))
            return derivatives, np.array(model.getReal(output_refs))

        if directional:
            evaluate(x0, u0)
            unknowns = [d.variable.valueReference for d in description.derivatives] + output_refs
            state_refs = [variables[n].valueReference for n in state_names]
            A, C = _directional_jacobian(model, unknowns, state_refs, len(x0))
            B, D = _directional_jacobian(model, unknowns, input_refs, len(x0))
        else:
            A, C = _jacobian(lambda x: evaluate(x, u0), x0, point.steps(state_names, x0, rel_step))
            B, D = _jacobian(lambda u: evaluate(x0, u), u0, point.steps(input_names, u0, rel_step))
        model.terminate()
    finally:
        model.freeInstance()
        unpacked.remove()
    return ct.ss(A, B, C, D, inputs=input_names, outputs=outputs, states=state_names, name=f"{Path(fmu).stem} linearized")


def _pointer(array: np.ndarray):
    return array.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def _directional_jacobian(model: FMU2Model, unknowns: list[int], knowns: list[int], n_states: int
                          ) -> tuple[np.ndarray, np.ndarray]:
    """Columns d(derivatives, outputs)/d known, one fmi2GetDirectionalDerivative per known."""
    columns = np.array([model.getDirectionalDerivative(unknowns, [known], [1.0]) for known in knowns]).T
    columns = columns.reshape(len(unknowns), len(knowns))
    return columns[:n_states], columns[n_states:]


def _jacobian(function, at: np.ndarray, steps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Central-difference Jacobians of both outputs of ``function`` (derivatives, outputs) at ``at``."""
    columns_f, columns_g = [], []
    for i, step in enumerate(steps):
        plus, minus = at.copy(), at.copy()
        plus[i] += step
        minus[i] -= step
        (f_plus, g_plus), (f_minus, g_minus) = function(plus), function(minus)
        columns_f.append((f_plus - f_minus) / (2 * step))
        columns_g.append((g_plus - g_minus) / (2 * step))
    return np.array(columns_f).T, np.array(columns_g).T
