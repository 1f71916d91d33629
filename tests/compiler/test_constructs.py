"""Constructs the compliance suite asked for (issue 25), each against its analytic answer in ME and CS
(tests/models/constructs), and the flattenings rumoca 0.10.2 gets wrong, each refused with its file:line."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

from modelica_compiler import LINUX64, compile_fmu
from modelica_compiler.errors import BuildError

LIBRARY = Path(__file__).parents[1] / "models" / "constructs" / "Constructs"


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    out = tmp_path_factory.mktemp("constructs")
    return {name: compile_fmu(LIBRARY, f"Constructs.{name}", out, compiler="embedded", platforms=(LINUX64,))
            for name in ("Elementwise", "IntegerArrays")}


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_elementwise_operators_between_arrays_and_scalars(fmus, fmi_type):
    names = ["x[1]", "x[2]", "p[1]", "p[2]", "s[1]", "s[2]", "q[1]", "q[2]", "r[1]", "r[2]", "m[1]", "m[2]"]
    result = simulate_fmu(str(fmus["Elementwise"]), fmi_type=fmi_type, output=names, relative_tolerance=1e-9)
    t = result["time"]
    x = [np.exp(-t), 2 * np.exp(-t)]
    p = [4.0, 9.0]
    expected = {"x[1]": x[0], "x[2]": x[1], "p[1]": p[0], "p[2]": p[1], "s[1]": 2 + x[0], "s[2]": 2 + x[1],
                "q[1]": x[0] / 4, "q[2]": x[1] / 4, "r[1]": 1 / p[0], "r[2]": 1 / p[1],
                "m[1]": x[0] * p[0] - 1, "m[2]": x[1] * p[1] - 1}
    for name, value in expected.items():
        # relative tolerance 1e-9: measured largest error 9.6e-8 (m[2], ME), 2.6e-8 (m[2], CS)
        assert np.max(np.abs(result[name] - value)) < 1e-6, name


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_integer_and_boolean_unknowns_and_arrays(fmus, fmi_type):
    names = ["k[1]", "k[2]", "k[3]", "total", "c[1,1]", "c[1,2]", "c[1,3]", "late", "phase", "m[1]", "m[2]", "y"]
    result = simulate_fmu(str(fmus["IntegerArrays"]), fmi_type=fmi_type, output=names)
    t = result["time"]
    assert [result[f"k[{i}]"][-1] for i in (1, 2, 3)] == [1, 4, 9]
    assert result["total"][-1] == 14 and [result[f"c[1,{j}]"][-1] for j in (1, 2, 3)] == [1, 2, 3]
    settled = np.abs(t - 0.5) > 1e-6          # away from the event itself
    late = t[settled] > 0.5
    assert np.array_equal(result["late"][settled], late)
    assert np.array_equal(result["phase"][settled], np.where(late, 2, 1))
    assert np.array_equal(result["m[2]"][settled], 10 * np.where(late, 2, 1))
    assert np.array_equal(result["y"][settled], 14 + 10 * np.where(late, 2, 1) + 3)


@pytest.mark.parametrize("name, construct, line", [
    ("RefusedConstrainingModifier", "a modification on a constraining clause", 9),
    ("RefusedRedeclareBinding", "a component redeclaration with a modification or binding", 6),
    ("RefusedShortClassScope", "a short class definition whose modifier reads 'x'", 8),
])
def test_what_the_front_end_flattens_wrongly_is_refused(tmp_path, name, construct, line):
    with pytest.raises(BuildError) as refused:
        compile_fmu(LIBRARY, f"Constructs.{name}", tmp_path, compiler="embedded", platforms=(LINUX64,))
    message = str(refused.value)
    assert f"constructs/Constructs/{name}.mo:{line}:" in message and construct in message
    assert "rumoca 0.10.2, the front end, flattens this wrongly" in message and "what to do:" in message
    assert not list(tmp_path.glob("*.fmu"))
