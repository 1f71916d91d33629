"""Building one class reads and checks only the classes it uses (closure.py): a construct the back end
cannot compile elsewhere in the library never stops it, and its own refusals name the file:line."""
from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest
from fmpy import simulate_fmu

from modelica_compiler import LINUX64, compile_fmu
from modelica_compiler.closure import used_classes
from modelica_compiler.shield import Library

LIBRARY = Path(__file__).parents[1] / "models" / "closure" / "ClosureLib"
REPOSITORY = Path(__file__).parents[2]


def test_the_closure_holds_what_the_class_uses_and_nothing_of_the_rest():
    library = Library(root=LIBRARY.parent.resolve())
    names = [c.name for c in used_classes(library, "ClosureLib.Used.Model")]
    assert names[0] == "ClosureLib.Used.Model"
    assert set(names) == {"ClosureLib.Used.Model", "ClosureLib.Used", "ClosureLib", "ClosureLib.Used.halve"}
    assert not any("Broken" in str(path) for path in library.scanned)


def test_a_class_builds_beside_classes_the_back_end_cannot_read(tmp_path):
    fmu = compile_fmu(LIBRARY, "ClosureLib.Used.Model", tmp_path, compiler="embedded", platforms=(LINUX64,))
    result = simulate_fmu(str(fmu), fmi_type="CoSimulation", output=["x", "y"])
    # the exact answer: x = exp(-2 t), y = x / 2; measured error 1.3e-7 (CVODE at 1e-6 relative)
    assert abs(result["y"][-1] - math.exp(-2) / 2) < 2e-6
    assert abs(result["x"][-1] - math.exp(-2)) < 2e-6


@pytest.mark.parametrize("name, expected", [
    ("ElementAssign", ["ClosureLib.Broken.ElementAssign", "Broken/ElementAssign.mo:5: x[1] := time;",
                       "assignments to array elements", "what to do:"]),
    ("Unparsable", ["ClosureLib.Broken.Unparsable", "Broken/Unparsable.mo:"]),
])
def test_the_refusals_of_the_other_classes_name_their_own_file_and_line(tmp_path, name, expected):
    result = subprocess.run([sys.executable, "-m", "modelica_compiler", str(LIBRARY), f"M=ClosureLib.Broken.{name}",
                             "--compiler", "embedded", "--platforms", "linux64", "--output", str(tmp_path)],
                            cwd=REPOSITORY, capture_output=True, text=True)
    assert result.returncode == 1 and "Traceback" not in result.stderr
    for text in expected:
        assert text in result.stderr, f"{text!r} missing from:\n{result.stderr}"
