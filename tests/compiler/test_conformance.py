"""The conformance suite of the embedded back end: small standard Modelica models (tests/models/conformance).

Each supported model is built, validated by FMPy and simulated in Model Exchange (FMPy's CVODE) and
Co-Simulation (the FMU's CVODE), and compared with its analytic solution. Each refused model is
checked for the message and the position (file:line) of the refusal. The errors measured are in
the comments; the tolerances are about ten times those.
"""
from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
import zipfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from modelica_compiler import Target
from modelica_compiler import build_fmus as compiler_build_fmus
from modelica_compiler.errors import BuildError
from modelica_compiler.frontend import load_flat_model
from modelica_compiler.embedded import generate_sources
from modelica_compiler.platforms import LINUX64

LIBRARY = Path(__file__).parents[1] / "models" / "conformance" / "Conformance"
LIBRARY_PATH = (Path(__file__).parents[2] / "modelica",)
"""The suite's vehicle models build on BrakeByWire's classes (as Modelica source)."""


def build_fmus(targets, library, output_dir, **options):
    """The compiler's build_fmus with the library path the suite needs."""
    return compiler_build_fmus(targets, library, output_dir, library_path=LIBRARY_PATH, **options)


def _table_of_squares(x: np.ndarray) -> np.ndarray:
    """Linear interpolation of k^2 between the integers k = 0..3: k^2 + (2k + 1)(x - k)."""
    k = np.clip(np.floor(x), 0, 2)
    return k ** 2 + (2 * k + 1) * (x - k)


def _cubic_root(c: np.ndarray) -> np.ndarray:
    """The real root of y^3 + y = c (Cardano)."""
    d = np.sqrt(c ** 2 / 4 + 1 / 27)
    return np.cbrt(c / 2 + d) + np.cbrt(c / 2 - d)


def _decay(rate: float, x0: float) -> Callable[[np.ndarray], dict[str, np.ndarray]]:
    return lambda t: {"x": x0 * np.exp(-rate * t)}


# model -> (analytic solution of the recorded variables at times t, largest error allowed in ME and CS)
SUPPORTED: dict[str, tuple[Callable[[np.ndarray], dict[str, np.ndarray]], float]] = {
    # measured (FMPy defaults, output every 0.01 s): ME 7.8e-8, CS 1.8e-7
    "Decay": (_decay(2.0, 1.5), 2e-6),
    # measured: ME 6.0e-8, CS 3.2e-8
    "InitialStateFromParameter": (_decay(1.0, 1.5), 6e-7),
    # measured: ME 7.9e-8, CS 3.1e-8
    "FinalParameter": (_decay(3.0, 1.0), 8e-7),
    # measured: ME 5.8e-8, CS 2.1e-8
    "Asserted": (_decay(1.0, 1.0), 6e-7),
    # initialization systems. measured: ME 1.2e-7, CS 4.3e-8
    "AlgebraicFixedStart": (lambda t: {"x": np.exp(-t), "y": 2 * np.exp(-t)}, 1.2e-6),
    # measured: ME 1.2e-7, CS 4.3e-8
    "PreferredAlgebraicFixedStart": (lambda t: {"x": np.exp(-t), "y": 2 * np.exp(-t)}, 1.2e-6),
    # measured: ME 5.8e-8, CS 1.2e-7 (p exact)
    "FreeParameter": (lambda t: {"x": np.exp(-2 * t), "p": np.full_like(t, 2.0)}, 1.2e-6),
    # measured: ME 0, CS 0 (the steady state holds exactly)
    "SteadyState": (lambda t: {"x": np.full_like(t, 1.5)}, 1e-12),
    # measured: ME 2.1e-7, CS 4.3e-8
    "ImplicitInitial": (_decay(1.0, 2.0), 2e-6),
    # measured: ME 0, CS 0
    "MixedInitial": (lambda t: {"x": np.ones_like(t), "p": np.full_like(t, 2.0)}, 1e-12),
    # user-defined functions (Conformance/Functions). measured: ME 8.4e-8, CS 2.3e-8
    "FunctionCalls": (lambda t: {"x": np.exp(-t / 6), "s": (1 - t / 2) ** 2, "p": np.cos(t), "v": -np.sin(t),
                                 "r": np.full_like(t, 2.0), "phi": -t, "e": np.zeros_like(t),
                                 "first": np.full_like(t, 4.0)}, 1e-6),
    # Newton through functions: measured ME 5.6e-16, CS 5.6e-16
    "FunctionLoop": (lambda t: {"y": _cubic_root(1 + t), "z": (np.sqrt(5 + 4 * t) - 1) / 2}, 1e-14),
    # array inputs (a table, a matrix). measured: ME 3.6e-15, CS 7.1e-15
    "FunctionArrays": (lambda t: {"y": _table_of_squares(t), "q": 2 * t ** 2 + 2 * t + 3,
                                  "z": np.where(t <= 1, (1 + t) / 2, (3 + t) / 4),
                                  "r[1]": t * np.cos(t) - np.sin(t), "r[2]": t * np.sin(t) + np.cos(t),
                                  "c[1]": np.ones_like(t), "c[2]": 1 + t, "c[3]": 1 + t + t ** 2}, 1e-13),
    # external C from the package's Resources. measured: ME 2.3e-7, CS 8.6e-8
    "ExternalFunctions": (lambda t: {"x": np.exp(-t), "y": _cubic_root(2 * np.exp(-t)), "q": np.exp(-t) / 4,
                                     "p": 4 * np.exp(-t)}, 2.5e-6),
    # algorithm sections. measured: ME 4.1e-7, CS 1.5e-7
    "AlgorithmSection": (lambda t: {"x": np.exp(-t), "w": 7 * np.exp(-t), "v": 7 * np.exp(-t) + 3,
                                    "q": np.full_like(t, 4.0)}, 4e-6),
    # measured: ME 8.4e-7, CS 4.5e-7
    "AlgorithmComponents": (lambda t: {"a.w": 7 * np.exp(-t), "b.w": 14 * np.exp(-t), "b.v": 14 * np.exp(-t) + 3,
                                       "total": 21 * np.exp(-t)}, 8e-6),
}



def _linear(matrix: np.ndarray, start: np.ndarray, names: list[str]) -> Callable[[np.ndarray], dict[str, np.ndarray]]:
    """The solution z(t) = expm(matrix t) z(0) of z' = matrix z, recorded as the named elements of z."""
    return lambda t: dict(zip(names, np.array([scipy.linalg.expm(matrix * tk) @ start for tk in t]).T))


def _chain(with_integrals: bool) -> Callable[[np.ndarray], dict[str, np.ndarray]]:
    """ArrayChain and ComponentChain: masses m between springs c, walls at both ends (and the time
    integrals w of the displacements for ComponentChain)."""
    m, c, n = np.array([1, 2, 1.5, 0.5]), np.array([10, 20, 15, 5, 8.0]), 4
    stiffness = np.diag(-(c[:-1] + c[1:]) / m) + np.diag(c[1:-1] / m[1:], -1) + np.diag(c[1:-1] / m[:-1], 1)
    states = 3 * n if with_integrals else 2 * n
    matrix = np.zeros((states, states))
    matrix[:n, n:2 * n], matrix[n:2 * n, :n] = np.eye(n), stiffness
    if with_integrals:
        matrix[2 * n:, :n] = np.eye(n)
    start = np.zeros(states)
    start[:n] = [0.1, 0, -0.05, 0]
    velocity = "mass[%d].v" if with_integrals else "v[%d]"
    names = [f"x[{i}]" for i in range(1, n + 1)] + [velocity % i for i in range(1, n + 1)]
    return _linear(matrix, start, names + [f"w[{i}]" for i in range(1, n + 1)] if with_integrals else names)


def _array_whole(t: np.ndarray) -> dict[str, np.ndarray]:
    k, x0, a = np.array([1.0, 2, 3]), np.array([1, 0.5, 2]), np.array([[1.0, 2, 3], [4, 5, 6]])
    x = x0[:, None] * np.exp(-k[:, None] * t)
    y, z = a @ x, x[1:3] + a[:, :1]
    return {"x[1]": x[0], "x[2]": x[1], "x[3]": x[2], "y[1]": y[0], "y[2]": y[1], "z[1]": z[0], "z[2]": z[1],
            "w": 6 * x[0] + 2, "u": 2 * x[1]}


def _matrix_state(t: np.ndarray) -> dict[str, np.ndarray]:
    m, x0 = np.array([[-1, 0.5], [-0.5, -2]]), np.array([[1, 0], [0.5, 2]])
    x = np.array([scipy.linalg.expm(m * tk) @ x0 for tk in t])
    return {"X[1,1]": x[:, 0, 0], "X[1,2]": x[:, 0, 1], "X[2,1]": x[:, 1, 0], "X[2,2]": x[:, 1, 1],
            "r[1]": x[:, 1, 0], "r[2]": x[:, 1, 1], "c[1]": x[:, 0, 0], "c[2]": x[:, 1, 0],
            "d": x[:, 0, 1] - x[:, 1, 0], "B[1,1]": x[:, 1, 0], "B[1,2]": x[:, 1, 1], "b[1]": x[:, 0, 1] - 0.5, "b[2]": x[:, 1, 1] - 2}


def _array_builtins(t: np.ndarray) -> dict[str, np.ndarray]:
    k, x0, a = np.array([1.0, 2, 0.5]), np.array([1.0, 3, 0.5]), np.array([1.0, -2, 0.5])
    b = np.array([[1.0, 2], [3, 4], [5, 6]])
    x = x0[:, None] * np.exp(-k[:, None] * t)
    cross, bt = np.cross(x.T, a).T, b.T @ x
    s, p = x.sum(axis=0), x.prod(axis=0)
    named = {"s": s, "p": p, "hi": x.max(axis=0), "lo": x.min(axis=0), "n": np.full_like(t, 8.5),
             "T[1]": bt[0], "T[2]": bt[1], "z[4]": s, "z[5]": p, "tr": s, "q": (a @ x) ** 2}
    for i in range(3):
        named |= {f"x[{i + 1}]": x[i], f"c[{i + 1}]": cross[i], f"l[{i + 1}]": (1 + 0.5 * i) * x[i],
                  f"f[{i + 1}]": 2 * x[i] + 1, f"z[{i + 1}]": x[i], f"sk[{i + 1}]": -cross[i],
                  f"r[{i + 1}]": np.sqrt(x[i])}
    return named


# arrays (modelica_compiler/arrays.py): subscripts, slices, for-equations, der() of arrays,
# whole-array equations, the array built-ins, component arrays connected in for-loops
ARRAYS: dict[str, tuple[Callable[[np.ndarray], dict[str, np.ndarray]], float]] = {
    # measured (FMPy defaults, output every 0.01 s): ME 2.6e-6, CS 7.3e-8
    "ArrayChain": (_chain(with_integrals=False), 3e-5),
    # measured: ME 2.9e-6, CS 5.4e-8
    "ComponentChain": (_chain(with_integrals=True), 3e-5),
    # measured: ME 1.5e-6, CS 5.7e-7
    "ArrayWhole": (_array_whole, 1.5e-5),
    # measured: ME 1.8e-7, CS 1.0e-8 (X from an array initial equation)
    "ArrayMatrixState": (_matrix_state, 2e-6),
    # x(0) from a for-loop of initial equations (u = 0: x[i] = i - 0.1 i exp(-t)). measured: ME 1.8e-7, CS 3.6e-8
    "ArrayInitialFor": (lambda t: {"x[1]": 1 - 0.1 * np.exp(-t), "x[2]": 2 - 0.2 * np.exp(-t),
                                   "x[3]": 3 - 0.3 * np.exp(-t), "y[1]": 1 - 0.1 * np.exp(-t),
                                   "y[2]": 3 - 0.3 * np.exp(-t)}, 2e-6),
    # measured: ME 4.5e-6, CS 1.1e-6 (max and min change hands at events within the run)
    "ArrayBuiltins": (_array_builtins, 5e-5),
}
SUPPORTED |= ARRAYS
LINUX64_ONLY = (*ARRAYS, "FunctionLoop", "FunctionArrays", "AlgorithmSection", "AlgorithmComponents", "FunctionAssert",
                "FunctionTerminate")

# model -> texts the refusal must contain (class, file:line of the construct, what is wrong, remedy)
REFUSED: dict[str, list[str]] = {
    "NeverState": ["Conformance/NeverState.mo:3:", "stateSelect=StateSelect.never but is differentiated",
                   "remove stateSelect=StateSelect.never"],
    "AlwaysState": ["Conformance/AlwaysState.mo:4:", "stateSelect=StateSelect.always but is not differentiated",
                    "write the model with der(y)"],
    "OverdeterminedStart": ["over-determined initialization", "Conformance/OverdeterminedStart.mo:5: x = 2",
                            "x is fixed=true: conformance/Conformance/OverdeterminedStart.mo:3:",
                            "remove the initial equation or the fixed=true"],
    "UnderdeterminedInitial": ["under-determined initialization: nothing determines p",
                               "add an initial equation that determines p"],
    "ParameterNominal": ["Conformance/ParameterNominal.mo:4:", "nominal value of 'x' is not a literal number"],
    "PartialDecay": ["Conformance/PartialDecay.mo:2:", "the class is partial"],
    "ArrayVariableIndex": ["Conformance/ArrayVariableIndex.mo:11: y = x[k]", "array index 'k' is not a literal "
                           "Integer", "write the choice as an if-expression"],
    "ArrayDerInLoop": ["Conformance.ArrayDerInLoop", "Conformance/ArrayDerInLoop.mo:8: a[i] = der(mass[i].v);",
                       "der(...) must have exactly one resolved variable-reference operand",
                       "write the der() in the component's class"],
    "ArrayIndexInDeclaration": ["Conformance/ArrayIndexInDeclaration.mo:5: Real y = x[k]",
                                "array index 'k' is not a literal Integer"],
    "ArrayThreeDimensions": ["Conformance/ArrayThreeDimensions.mo:3:", "'X' has 3 dimensions",
                             "split it into matrices"],
    "WhenReadsAssigned": ["Conformance/WhenReadsAssigned.mo:12:", "the update of 'b' reads a, which when-equations "
                          "assign, at the event", "read it as pre(a)"],
    "AlgorithmEvent": ["Conformance.AlgorithmEvent", "Conformance/AlgorithmEvent.mo:9: if y < 0.5 then",
                       "would generate events", "wrap the relation in noEvent(...)"],
    "ExternalInLoop": ["algebraic loop in z, q needs a derivative that cannot be formed",
                       "ExternalSplit is an external function without annotation(derivative=...)",
                       "ExternalInLoop.mo:7: (q, p) = Functions.ExternalSplit(z, 2)", "annotation(derivative=...)"],
    "ExternalNoSource": ["ExternalNoSource.mo:5: der(x) = -Functions.ExternalPrebuilt(x)",
                         "Functions/ExternalPrebuilt.mo:2:", "library 'prebuilt' has no C source",
                         "Conformance/Resources/Library/prebuilt.c"],
    "FunctionNoDerivative": ["algebraic loop in z needs a derivative that cannot be formed",
                             "Functions/SquareZeroDerivative.mo:7:", "excludes input 'x'",
                             "FunctionNoDerivative.mo:5: Functions.SquareZeroDerivative(z) + z = 1 + time",
                             "annotation(derivative=...)"],
}

# model -> texts of the error that fmi2ExitInitializationMode logs (built, but fails to initialize)
FAILS_TO_INITIALIZE = {
    "UnsolvableInitial": ["initialization: the algebraic loop in x did not converge",
                          "Conformance/UnsolvableInitial.mo:5: x^2 + 1 = 0"],
}


# hybrid models and models with failures at run time, checked by their own tests below
HYBRID = ("BouncingBall", "WhenOperators", "FunctionAssert", "FunctionTerminate")

# packages of components and functions that the models above are built from
PARTS = ("Parts", "Functions")

# the four-corner vehicle and its single corner, checked by their own tests below
VEHICLE = ("FourCornerVehicle", "SingleCorner")


@pytest.fixture(scope="module")
def fmus(tmp_path_factory) -> dict[str, Path]:
    names = [*SUPPORTED, *FAILS_TO_INITIALIZE, *HYBRID]
    directory = tmp_path_factory.mktemp("conformance")
    built = build_fmus([Target(name, f"Conformance.{name}") for name in names if name not in LINUX64_ONLY], LIBRARY,
                       directory)
    # the array and most function models run on linux64 only (FMPy here); their C is that of the other
    # models (FunctionCalls and ExternalFunctions are built for win64 too)
    return built | build_fmus([Target(name, f"Conformance.{name}") for name in LINUX64_ONLY], LIBRARY, directory,
                              platforms=(LINUX64,))


def _simulate(fmu: Path, fmi_type: str, **options) -> np.ndarray:
    """FMPy's simulate_fmu. The FMU's messages go to FMPy's default logger (stdout, read with capfd):
    a logger callback passed here would stay registered in FMPy's native logging proxy after the
    run and be called, freed, by the next FMU that logs (a crash seen with FMPy 0.3.32)."""
    return simulate_fmu(str(fmu), fmi_type=fmi_type, output_interval=0.01, **options)


def test_every_model_of_the_package_is_in_the_suite():
    names = (LIBRARY / "package.order").read_text().split()
    assert sorted(names) == sorted([*SUPPORTED, *REFUSED, *FAILS_TO_INITIALIZE, *HYBRID, *PARTS, *VEHICLE])


@pytest.mark.parametrize("name", [*SUPPORTED, *HYBRID])
def test_supported_model_validates(fmus, name):
    assert validate_fmu(str(fmus[name])) == []


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("name", SUPPORTED)
def test_supported_model_matches_its_analytic_solution(fmus, name, fmi_type):
    solution, tolerance = SUPPORTED[name]
    result = _simulate(fmus[name], fmi_type, output=list(solution(np.zeros(1))))
    expected = solution(result["time"])
    for variable, values in expected.items():
        error = np.max(np.abs(result[variable] - values))
        assert error < tolerance, f"{name} {fmi_type} {variable}: error {error:.3g}"


@pytest.mark.parametrize("name", REFUSED)
def test_refused_model_names_what_and_where(name):
    with pytest.raises(BuildError) as caught:
        flat = load_flat_model(LIBRARY / "package.mo", f"Conformance.{name}", LIBRARY.parent, LIBRARY_PATH)
        generate_sources(flat, name)
    message = str(caught.value)
    for text in REFUSED[name]:
        assert text in message, f"{text!r} missing from:\n{message}"
    assert "what to do:" in message


def _model_variable(fmu: Path, name: str) -> ET.Element:
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    return next(v for v in root.iter("ScalarVariable") if v.get("name") == name)


def test_a_final_parameter_is_not_tunable(fmus):
    k = _model_variable(fmus["FinalParameter"], "k")
    assert (k.get("causality"), k.get("variability")) == ("calculatedParameter", "fixed")
    with pytest.raises(Exception):
        _simulate(fmus["FinalParameter"], "ModelExchange", start_values={"k": 1.0})


def test_parameters_read_only_by_initial_equations_or_asserts_stay_tunable(fmus):
    assert _model_variable(fmus["Asserted"], "limit").get("causality") == "parameter"
    assert _model_variable(fmus["MixedInitial"], "k").get("causality") == "parameter"
    run = _simulate(fmus["MixedInitial"], "CoSimulation", start_values={"k": 0.5}, output=["x", "p"])
    # der(x) = 0 and x + p = 3 with p = k*x: x = 3/(1 + k) = 2, p = 1
    np.testing.assert_allclose([run["x"][0], run["p"][0]], [2.0, 1.0], rtol=1e-12)


def test_array_elements_have_fmi_structured_names(fmus):
    with zipfile.ZipFile(fmus["ArrayWhole"]) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    assert root.get("variableNamingConvention") == "structured"
    names = [v.get("name") for v in root.iter("ScalarVariable")]
    assert {"A[1,1]", "A[2,3]", "x[1]", "x[3]", "der(x[2])", "y[2]", "k[2]"} <= set(names)
    assert "A" not in names and "x" not in names
    assert _model_variable(fmus["ArrayWhole"], "A[2,3]").find("Real").get("start") == "6.0"
    assert _model_variable(fmus["ComponentChain"], "mass[3].v").get("causality") == "local"
    # j indexes x[j] and is read as a number: the structure holds its value, so it is not tunable
    assert _model_variable(fmus["ArrayWhole"], "j").get("causality") == "calculatedParameter"


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_an_array_parameter_element_is_tunable(fmus, fmi_type):
    # w = A[2,3] x[1] + k[2]: with A[2,3] = 1 and k[2] = 0.5, w = exp(-t) + 0.5 and x[2] = 0.5 exp(-0.5 t)
    run = _simulate(fmus["ArrayWhole"], fmi_type, start_values={"A[2,3]": 1.0, "k[2]": 0.5}, output=["w", "x[2]"])
    np.testing.assert_allclose(run["w"], np.exp(-run["time"]) + 0.5, atol=2e-6)
    np.testing.assert_allclose(run["x[2]"], 0.5 * np.exp(-0.5 * run["time"]), atol=2e-6)


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_array_inputs_reach_their_elements(fmus, fmi_type):
    signals = np.array([(0.0, 0.5, 2.0), (1.0, 0.5, 2.0)], dtype=[("time", float), ("u[1]", float), ("u[2]", float)])
    run = _simulate(fmus["ArrayInitialFor"], fmi_type, input=signals, output=["x[1]", "x[3]", "y[1]", "y[2]"])
    # x[i] = i + u[1] - 0.1 i exp(-t); y = u + {x[1], x[3]}
    x1, x3 = 1.5 - 0.1 * math.exp(-1), 3.5 - 0.3 * math.exp(-1)
    np.testing.assert_allclose([run[name][-1] for name in ("x[1]", "x[3]", "y[1]", "y[2]")],
                               [x1, x3, 0.5 + x1, 2.0 + x3], atol=2e-6)


def test_a_literal_nominal_reaches_the_model_description(fmus):
    assert _model_variable(fmus["Decay"], "x").find("Real").get("nominal") == "0.001"


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")  # FMPy's CVODE callback
@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("name, message, place", [
    ("Asserted", "x fell below the limit", "Asserted.mo:7"),
    # in a function: SquareRoot(x - 0.5) asserts that its argument is not negative
    ("FunctionAssert", "SquareRoot of a negative number", "Functions/SquareRoot.mo:9"),
])
def test_a_failed_assert_stops_the_simulation_with_its_message(fmus, fmi_type, capfd, name, message, place):
    # x = exp(-t) passes 0.5 at t = ln 2 = 0.69 s, inside the 1 s run
    with pytest.raises(Exception):
        _simulate(fmus[name], fmi_type, stop_time=1.0)
    messages = capfd.readouterr().out.splitlines()
    assert any(f"assertion failed: {message}" in m and place in m for m in messages), messages


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("name", FAILS_TO_INITIALIZE)
def test_a_failed_initialization_names_its_equations(fmus, name, fmi_type, capfd):
    with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
        _simulate(fmus[name], fmi_type)
    messages = capfd.readouterr().out.splitlines()
    for text in FAILS_TO_INITIALIZE[name]:
        assert any(text in m for m in messages), (text, messages)


def _bounce_times(g: float = 9.81, e: float = 0.8, h0: float = 1.0, until: float = 2.0) -> list[float]:
    """Analytic bounce times [s]: fall time sqrt(2 h0/g), then flights 2 e^k v1/g."""
    times = [math.sqrt(2 * h0 / g)]
    v1 = g * times[0]
    while times[-1] + 2 * e ** len(times) * v1 / g < until:
        times.append(times[-1] + 2 * e ** len(times) * v1 / g)
    return times


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_the_bouncing_ball_bounces_at_the_analytic_times(fmus, fmi_type):
    result = _simulate(fmus["BouncingBall"], fmi_type, output=["h", "v", "t_bounce", "n"])
    expected = _bounce_times()
    assert len(expected) == 3 and int(result["n"][-1]) == 3
    found = sorted({float(t) for t, n in zip(result["t_bounce"], result["n"]) if n > 0})
    # measured: ME 1.7e-8 s, CS 1.3e-8 s (the issue asks for 1e-6 s)
    np.testing.assert_allclose(found, expected, rtol=0, atol=2e-7)
    assert result["h"].min() > -1e-9   # never below the floor by more than the event band


def _at(result: np.ndarray, t: float, name: str) -> float:
    """The value recorded at the last output point at or before t."""
    return float(result[name][np.searchsorted(result["time"], t + 1e-9) - 1])


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_elsewhen_edge_change_and_initial_fire_as_modelica_says(fmus, fmi_type):
    names = ["x", "late", "t_late", "marker", "count", "changes"]
    result = _simulate(fmus["WhenOperators"], fmi_type, output=names)
    assert _at(result, 0.2, "marker") == 10 and _at(result, 0.3, "marker") == 20   # initial(), then elsewhen
    assert _at(result, 0.4, "late") == 0 and _at(result, 0.6, "late") == 1
    # edge(late) at x = 0.5; measured: 2.0e-10 s after it (the event band) in ME and CS
    assert _at(result, 0.4, "t_late") == -1 and abs(_at(result, 0.6, "t_late") - 0.5) < 2e-9
    assert (_at(result, 0.7, "count"), _at(result, 0.8, "count")) == (0, 1)
    # change(count) fires in the event iteration of the same instant
    assert (_at(result, 0.7, "changes"), _at(result, 0.8, "changes"), _at(result, 1.0, "changes")) == (0, 1, 1)


def test_terminal_fires_in_fmi2_terminate(fmus):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    fmu = fmus["WhenOperators"]
    description = read_model_description(str(fmu))
    references = {v.name: v.valueReference for v in description.modelVariables}
    slave = FMU2Slave(guid=description.guid, unzipDirectory=extract(str(fmu)),
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName="terminal")
    slave.instantiate()
    try:
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        for k in range(10):
            slave.doStep(currentCommunicationPoint=0.1 * k, communicationStepSize=0.1)
        assert slave.getReal([references["x_end"]]) == [0.0]
        slave.terminate()
        x_end, = slave.getReal([references["x_end"]])
    finally:
        slave.freeInstance()
    assert abs(x_end - 1.0) < 1e-9


def _slave(fmu: Path, name: str):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    description = read_model_description(str(fmu))
    slave = FMU2Slave(guid=description.guid, unzipDirectory=extract(str(fmu)),
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName=name)
    slave.instantiate()
    return slave, {v.name: v.valueReference for v in description.modelVariables}


def _initialized_slave(fmu: Path, name: str):
    """A Co-Simulation instance past fmi2ExitInitializationMode at t = 0, and its value references."""
    slave, references = _slave(fmu, name)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, references


def _steps(slave, t0: float, t1: float, h: float, reference: int) -> list[float]:
    values = []
    for k in range(int(round((t1 - t0) / h))):
        slave.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
        values.append(slave.getReal([reference])[0])
    return values


def test_an_fmu_state_restored_in_a_new_instance_continues_the_run(fmus):
    fmu = fmus["BouncingBall"]
    first, references = _slave(fmu, "first")
    try:
        first.setupExperiment(startTime=0.0)
        first.enterInitializationMode()
        first.exitInitializationMode()
        _steps(first, 0.0, 0.3, 0.01, references["h"])
        state = first.getFMUState()
        serialized = first.serializeFMUState(state)
        first.freeFMUState(state)
        original = _steps(first, 0.3, 1.5, 0.01, references["h"])   # through the first bounce
        bounces = first.getInteger([references["n"]])[0]
    finally:
        first.freeInstance()
    second, _ = _slave(fmu, "second")
    try:
        second.setupExperiment(startTime=0.0)
        second.enterInitializationMode()
        second.exitInitializationMode()
        restored = second.deserializeFMUState(serialized)
        second.setFMUState(restored)
        second.freeFMUState(restored)
        again = _steps(second, 0.3, 1.5, 0.01, references["h"])
        assert second.getInteger([references["n"]])[0] == bounces == 2
    finally:
        second.freeInstance()
    # CVODE restarts from the restored state (the original run continued its step history), so the
    # runs agree to the integration tolerance (relative 1e-6 by default): measured 2.5e-6 m
    assert np.max(np.abs(np.array(again) - np.array(original))) < 2.5e-5


def test_a_state_of_another_fmu_is_refused(fmus):
    from fmpy.fmi1 import FMICallException

    ball, _ = _slave(fmus["BouncingBall"], "ball")
    decay, _ = _slave(fmus["Decay"], "decay")
    try:
        for slave in (ball, decay):
            slave.setupExperiment(startTime=0.0)
            slave.enterInitializationMode()
            slave.exitInitializationMode()
        serialized = ball.serializeFMUState(ball.getFMUState())
        with pytest.raises(FMICallException):
            decay.deserializeFMUState(serialized)
        with pytest.raises(FMICallException):
            ball.deserializeFMUState(serialized[:-1])
    finally:
        ball.freeInstance()
        decay.freeInstance()


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_a_function_with_an_assert_computes_until_the_assert_fails(fmus, fmi_type):
    # before the failure the function computes sqrt(x - 0.5): measured ME 5.0e-8, CS 1.5e-8
    result = _simulate(fmus["FunctionAssert"], fmi_type, stop_time=0.5, output=["y"])
    assert np.max(np.abs(result["y"] - np.sqrt(np.exp(-result["time"]) - 0.5))) < 5e-7


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_terminate_in_a_function_ends_the_simulation_at_the_next_accepted_point(fmus, fmi_type, capfd):
    # x = exp(-t) falls below 0.5 at t = ln 2 = 0.693 s; terminate() is honoured at the next output
    # point (ME: fmi2CompletedIntegratorStep, CS: the end of fmi2DoStep), 0.70 s
    result = _simulate(fmus["FunctionTerminate"], fmi_type, output=["x"], debug_logging=True)   # the message is an info
    assert math.log(2) < result["time"][-1] <= math.log(2) + 0.01 and result["x"][-1] < 0.5 < result["x"][-2]
    messages = capfd.readouterr().out.splitlines()
    assert any("terminate: x fell below the limit" in m and "Functions/StopBelow.mo:9" in m for m in messages), \
        messages


def test_directional_derivatives_through_functions(fmus):
    """dy/du and dz/du of y^3 + y = 1 + t + u (Power: derivative formed from its for loop) and
    z^2 + z = 1 + t + u (Square: from its derivative annotation) at t = 0."""
    slave, references = _initialized_slave(fmus["FunctionLoop"], "directional")
    try:
        y, z = slave.getReal([references["y"], references["z"]])
        derivatives = slave.getDirectionalDerivative([references["y"], references["z"]], [references["u"]], [1.0])
    finally:
        slave.freeInstance()
    # measured: exact to rounding (4e-17)
    np.testing.assert_allclose(derivatives, [1 / (3 * y ** 2 + 1), 1 / (2 * z + 1)], rtol=1e-12)


def test_directional_derivatives_through_functions_with_arrays(fmus):
    """At x = 1.2 (t = 1.2 s): the derivatives of the rotation, the running sum, the table and the
    quadratic form with respect to the state x, through the tangents formed from the algorithms."""
    slave, references = _initialized_slave(fmus["FunctionArrays"], "arrays")
    names = ["r[1]", "r[2]", "c[3]", "y", "q"]
    try:
        _steps(slave, 0.0, 1.2, 0.01, references["x"])
        x, = slave.getReal([references["x"]])
        derivatives = slave.getDirectionalDerivative([references[n] for n in names], [references["x"]], [1.0])
    finally:
        slave.freeInstance()
    # measured: exact to rounding (4e-16)
    np.testing.assert_allclose(derivatives, [-x * np.sin(x), x * np.cos(x), 1 + 2 * x, 3.0, 4 * x + 2], rtol=1e-12)


def test_an_fmu_whose_functions_lack_derivatives_does_not_offer_directional_derivatives(fmus):
    """ExternalSplit has no derivative annotation (outside loops that is allowed)."""
    def provides(name: str) -> set[str]:
        with zipfile.ZipFile(fmus[name]) as archive:
            root = ET.fromstring(archive.read("modelDescription.xml"))
        return {e.get("providesDirectionalDerivative") for e in (root.find("ModelExchange"), root.find("CoSimulation"))}
    assert provides("ExternalFunctions") == {"false"} and provides("FunctionLoop") == {"true"}


def test_the_derivative_annotation_is_what_the_jacobian_calls():
    flat = load_flat_model(LIBRARY / "package.mo", "Conformance.FunctionLoop", LIBRARY.parent, LIBRARY_PATH)
    model_c, _, loops = generate_sources(flat, "FunctionLoop")
    jacobians = [part.split("}")[0] for part in model_c.split("_jacobian(ModelData *m, double *out)\n{")[1:]]
    assert loops == 2 and len(jacobians) == 2
    # Square's Jacobian entry calls SquareDerivative (annotation); Power's calls the tangent formed from Power
    assert any("f_Conformance_Functions_SquareDerivative__1(m, r[" in j for j in jacobians), jacobians
    assert any("f_Conformance_Functions_Power__d__1(m, r[" in j for j in jacobians), jacobians


# The four-corner vehicle: BrakeByWire's EMB and OneWheel as component arrays of four, connected in a
# for-loop; each corner is SingleCorner with its own voltage and mass.
CORNERS = {"V_apply": [2.0, 1.9, 1.6, 1.5], "M": [430.0, 420.0, 380.0, 370.0]}
CORNER_OUTPUTS = ["F_cl", "v", "omega", "slip"]


@pytest.fixture(scope="module")
def vehicle_fmus(tmp_path_factory) -> dict[str, Path]:
    targets = [Target("FourCornerVehicle", "Conformance.FourCornerVehicle"), Target("SingleCorner",
                                                                                  "Conformance.SingleCorner")]
    return build_fmus(targets, LIBRARY, tmp_path_factory.mktemp("vehicle"), platforms=(LINUX64,))


def _corner(i: int) -> dict[str, float]:
    return {name: values[i] for name, values in CORNERS.items()}


def _on_grid(result: np.ndarray, name: str, grid: np.ndarray) -> np.ndarray:
    """Values at the grid's times (the last row at or before each: event rows are skipped)."""
    return result[name][np.searchsorted(result["time"], grid + 1e-12, side="right") - 1]


def test_the_four_corner_vehicle_validates(vehicle_fmus):
    assert validate_fmu(str(vehicle_fmus["FourCornerVehicle"])) == []
    names = {v.get("name") for v in ET.fromstring(zipfile.ZipFile(vehicle_fmus["FourCornerVehicle"]).read(
        "modelDescription.xml")).iter("ScalarVariable")}
    assert {"F_cl[4]", "V_apply[2]", "emb[2].K_cal", "corner[3].M", "der(emb[4].E_usage)"} <= names


class _ModelExchange:
    """One Model Exchange instance whose right-hand side is evaluated at given times and states."""

    def __init__(self, fmu: Path, start_values: dict[str, float]) -> None:
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model

        description = read_model_description(str(fmu))
        self.references = {v.name: v.valueReference for v in description.modelVariables}
        self.states = [d.variable.derivative.name for d in description.derivatives]
        self.model = FMU2Model(guid=description.guid, unzipDirectory=extract(str(fmu)),
                               modelIdentifier=description.modelExchange.modelIdentifier, instanceName=fmu.stem)
        self.model.instantiate()
        self.model.setupExperiment(startTime=0.0)
        self.model.setReal([self.references[n] for n in start_values], list(start_values.values()))
        self.model.enterInitializationMode()
        self.model.exitInitializationMode()
        self.model.newDiscreteStates()
        self.model.enterContinuousTimeMode()

    def evaluate(self, t: float, states: list[float], outputs: list[str]) -> np.ndarray:
        """The state derivatives, then the outputs, at time t and the states (relations re-evaluated
        there through an event iteration)."""
        from ctypes import c_double

        self.model.setTime(t)
        self.model.setContinuousStates((c_double * len(states))(*states), len(states))
        self.model.enterEventMode()
        while self.model.newDiscreteStates()[0]:
            pass
        self.model.enterContinuousTimeMode()
        derivatives = (c_double * len(states))()
        self.model.getDerivatives(derivatives, len(states))
        return np.concatenate([np.array(derivatives), self.model.getReal([self.references[n] for n in outputs])])

    def close(self) -> None:
        self.model.terminate()
        self.model.freeInstance()


def _split_corner(name: str) -> tuple[int, str]:
    """'emb[2].caliper.x' -> (1, 'emb.caliper.x'), 'F_cl[3]' -> (2, 'F_cl'): the corner and the single-corner name."""
    index = re.search(r"\[(\d+)\]", name)
    return int(index.group(1)) - 1, name[:index.start()] + name[index.end():]


def test_each_corner_of_the_vehicle_is_the_single_corner_model(vehicle_fmus):
    """The four-corner model's state derivatives and outputs equal four single-corner models' at the
    states of the single corners' runs (this holds the component arrays and the for-loop of connects
    to the single corner's equations, independently of the integrator)."""
    singles = [_ModelExchange(vehicle_fmus["SingleCorner"], _corner(i)) for i in range(4)]
    four = _ModelExchange(vehicle_fmus["FourCornerVehicle"], {})
    names = singles[0].states
    outputs = [f"{name}[{i + 1}]" for name in CORNER_OUTPUTS for i in range(4)]
    grid = np.linspace(0.0, 1.0, 101)
    worst = 0.0
    try:
        runs = [_simulate(vehicle_fmus["SingleCorner"], "CoSimulation", start_values=_corner(i), stop_time=1.0,
                          output=names) for i in range(4)]
        for k, t in enumerate(grid):
            corner_states = [[float(_on_grid(run, name, grid)[k]) for name in names] for run in runs]
            expected = [single.evaluate(float(t), states, CORNER_OUTPUTS) for single, states in
                        zip(singles, corner_states)]
            states = [corner_states[i][names.index(name)] for i, name in map(_split_corner, four.states)]
            got = four.evaluate(float(t), states, outputs)
            for value, (i, name) in zip(got, map(_split_corner, four.states + outputs)):
                reference = expected[i][(names + CORNER_OUTPUTS).index(name)]
                worst = max(worst, abs(value - reference) / max(1.0, abs(reference)))
    finally:
        for instance in [*singles, four]:
            instance.close()
    # measured: 0 (the same C arithmetic per corner)
    assert worst <= 1e-9


def test_the_four_corner_run_matches_four_single_corner_runs(vehicle_fmus):
    """Co-Simulation of the vehicle against four single-corner runs: they differ only by CVODE's step
    choices (one step sequence for all four corners), so at relative tolerance 1e-10 they agree to
    about that: largest difference per output, relative to its peak."""
    grid = np.arange(0.0, 1.0 + 1e-9, 1e-3)
    four = _simulate(vehicle_fmus["FourCornerVehicle"], "CoSimulation", stop_time=1.0, relative_tolerance=1e-10,
                     output=[f"{name}[{i + 1}]" for name in CORNER_OUTPUTS for i in range(4)])
    worst = dict.fromkeys(CORNER_OUTPUTS, 0.0)
    for i in range(4):
        one = _simulate(vehicle_fmus["SingleCorner"], "CoSimulation", stop_time=1.0, relative_tolerance=1e-10,
                        start_values=_corner(i), output=CORNER_OUTPUTS)
        for name in CORNER_OUTPUTS:
            reference = _on_grid(one, name, grid)
            difference = np.max(np.abs(_on_grid(four, f"{name}[{i + 1}]", grid) - reference))
            worst[name] = max(worst[name], difference / np.max(np.abs(reference)))
    # measured: F_cl 1.5e-11, v 4.0e-11, omega 1.3e-9, slip 2.8e-8 (slip is a small difference of
    # speeds: v - omega R_eff over v)
    limits = {"F_cl": 1e-9, "v": 1e-9, "omega": 1.5e-8, "slip": 3e-7}
    assert all(worst[name] < limits[name] for name in CORNER_OUTPUTS), worst
