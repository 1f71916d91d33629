"""BrakeByWire.Control against the Python controllers of the closed loop, sample for sample.

The recorded closed-loop run of an initial set (test_closed_loop.initial_step, reference plant)
gives the controllers' inputs at every sample (F_ref, F_cl, omega_m, I_m) and their outputs
(V_in, omega_ref, I_ref; or u_b, u_d, u_ctrl). A wrapper model replays the inputs into the
Modelica controller, parameterized by orchestrator.fmi.controllers, and rumoca simulates it.

Timing. The controller updates its state at t_k = k Ts from the values held over [t_(k-1), t_k)
(pre()). The replayed input k is held over [(k + 1/2) Ts, (k + 3/2) Ts), so the update at t_(k+1)
sees input k, and the outputs are read at (k + 3/4) Ts, where the state is x_k and the input is
input k: u_k = C x_k + D e_k, as in SampledController.step.
"""

from __future__ import annotations

import re
import shutil

import numpy as np
import pytest
import rumoca

from orchestrator.control.discrete import SampledController
from orchestrator.fmi.controllers import CONTROLLER_CLASSES, ORDERS, padded_matrices, controller_parameters
from orchestrator.library.frontend import MODELICA_ROOT
from orchestrator.physics.parameters import parameter_set

from test_closed_loop import initial_step

WINDOW = {"EMB": 0.32, "EWB": 0.12, "EHB": 0.6}
"""Replayed stretch [s] from t = 0: EMB clearance approach, first contact (0.185 s) and the force
loop past 1 kN (0.296 s); EWB current limit and its release; EHB the build-up into the dead band."""
INPUTS = {"EMB": ["F_ref", "F_cl", "omega_m", "I_m"], "EWB": ["F_ref", "F_cl", "omega_m", "I_m"],
          "EHB": ["F_ref", "F_cl"]}
OUTPUTS = {"EMB": ["V_in", "omega_ref", "I_ref"], "EWB": ["V_in", "omega_ref", "I_ref"],
           "EHB": ["u_b", "u_d", "u_ctrl"]}
ROUNDING = 1e-10
"""Largest difference as a fraction of the signal's peak: rounding only (the EWB's unstable speed
controller amplifies it to 3e-12; a wrong sample or branch gives a difference of order one)."""


def modifiers(values: dict[str, float]) -> str:
    """Modelica modifiers for scalar parameter values named like FMU variables ('A[i,j]', 'B[i]')."""
    arrays: dict[str, dict[tuple[int, int], float]] = {}
    scalars = []
    for name, value in values.items():
        match = re.fullmatch(r"(\w+)\[(\d+)(?:,(\d+))?\]", name)
        if match:
            arrays.setdefault(match.group(1), {})[(int(match.group(2)), int(match.group(3) or 0))] = value
        elif name == "compensate_friction":
            scalars.append(f"{name}={'true' if value else 'false'}")
        else:
            scalars.append(f"{name}={value!r}")
    for name, entries in arrays.items():
        rows, columns = max(i for i, _ in entries), max(j for _, j in entries)
        if columns == 0:
            literal = ", ".join(repr(entries[(i, 0)]) for i in range(1, rows + 1))
        else:
            literal = ", ".join("{" + ", ".join(repr(entries[(i, j)]) for j in range(1, columns + 1)) + "}"
                                for i in range(1, rows + 1))
        scalars.append(f"{name}={{{literal}}}")
    return ", ".join(scalars)


def replay_model(actuator: str, values: dict[str, float], inputs: dict[str, np.ndarray]) -> str:
    """Package W with model Replay: the controller fed the recorded inputs, held as described above."""
    n, Ts = len(next(iter(inputs.values()))), values["Ts"]
    declarations = "\n".join(
        f"  parameter Real {name}_data[{n}] = {{{', '.join(repr(float(v)) for v in data)}}} \"Recorded {name}\";\n"
        f"  discrete Real {name}_held(start={float(data[0])!r}, fixed=true) \"Replayed {name}\";"
        for name, data in inputs.items())
    updates = "\n".join(f"    {name}_held = {name}_data[min(k, {n})];" for name in inputs)
    connections = "\n".join(f"  c.{name} = {name}_held;" for name in inputs)
    return (f"package W\n model Replay\n{declarations}\n  discrete Integer k(start=0, fixed=true);\n"
            f"  {CONTROLLER_CLASSES[actuator]} c({modifiers(values)});\n equation\n"
            f"  when sample({Ts / 2!r}, {Ts!r}) then\n    k = pre(k) + 1;\n{updates}\n  end when;\n"
            f"{connections}\n end Replay;\nend W;\n")


def column(frame, signal: str) -> np.ndarray:
    (name,) = [c for c in frame.columns if c.split(" [")[0] == signal]
    return frame[name].to_numpy()


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_modelica_controller_reproduces_the_python_controllers(actuator, tmp_path):
    frame = initial_step(actuator).frame
    n = int(round(WINDOW[actuator] * 20e3))
    frame = frame.iloc[:n]
    values = controller_parameters(actuator, parameter_set(actuator, "initial"))
    shutil.copytree(MODELICA_ROOT / "BrakeByWire", tmp_path / "BrakeByWire")
    (tmp_path / "W").mkdir()
    (tmp_path / "W" / "package.mo").write_text(
        replay_model(actuator, values, {name: column(frame, name) for name in INPUTS[actuator]}))
    model = rumoca.Session(roots=[str(tmp_path)]).load(str(tmp_path / "W" / "package.mo"), model="W.Replay")
    Ts = values["Ts"]
    result = model.simulate((0.0, (n - 1) * Ts), dt=Ts / 4)
    time = np.asarray(result.time)
    read_at = (np.arange(n - 1) + 0.75) * Ts
    rows = np.searchsorted(time, read_at - 1e-12 * Ts)
    assert np.allclose(time[rows], read_at, rtol=0, atol=1e-9 * Ts), "the result grid must hold the read instants"
    for signal in OUTPUTS[actuator]:
        modelica, python = np.asarray(result[f"c.{signal}"])[rows], column(frame, signal)[:n - 1]
        deviation = np.max(np.abs(modelica - python)) / np.max(np.abs(python))
        assert deviation < ROUNDING, f"{actuator} {signal}: {deviation:.3g} of peak"
    # the window exercises the logic it is meant to
    if actuator == "EHB":
        closed = (column(frame, "u_b") == 0) & (column(frame, "u_d") == 0)
        assert closed.any() and (~closed).any(), "the EHB window must enter the dead band"
    elif actuator == "EWB":
        assert np.max(np.abs(column(frame, "I_ref"))) == 25.0, "the EWB window must reach the current limit"
    else:
        omega_ref, F_cl = column(frame, "omega_ref"), column(frame, "F_cl")
        assert omega_ref[0] == values["omega_approach"] and np.max(F_cl) > 1e3, "approach, then contact"


def test_padding_with_zeros_leaves_the_controller_exact():
    rng = np.random.default_rng(4)
    n, order = 3, ORDERS["speed"]
    A = np.diag([0.9, 0.5, -0.3]) + 0.05 * rng.standard_normal((n, n))
    small = SampledController("speed", A, rng.standard_normal(n), rng.standard_normal(n), 0.7, -1.0, 1.0, 0.4)
    padded_values = padded_matrices(small)
    A_p = np.array([[padded_values[f"A_speed[{i},{j}]"] for j in range(1, order + 1)] for i in range(1, order + 1)])
    B_p = np.array([padded_values[f"B_speed[{i}]"] for i in range(1, order + 1)])
    C_p = np.array([padded_values[f"C_speed[{i}]"] for i in range(1, order + 1)])
    padded = SampledController("speed", A_p, B_p, C_p, padded_values["D_speed"], -1.0, 1.0, 0.4)
    for e in 3.0 * rng.standard_normal(500):
        assert padded.step(e) == pytest.approx(small.step(e), rel=1e-14, abs=1e-14)


def test_a_controller_above_the_block_order_is_refused():
    big = SampledController("current", np.eye(3), np.ones(3), np.ones(3), 0.0)
    with pytest.raises(ValueError, match="raise ORDERS"):
        padded_matrices(big)
