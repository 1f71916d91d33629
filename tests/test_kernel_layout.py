"""kernel.py's ctypes structures against kernel.h's C structures: size, and every field's offset and size.

gcc compiles a small program that includes kernel.h (with the kernel build's flags) and prints
sizeof and offsetof of each field listed in the ctypes ``_fields_``, so a field added on one side
only, moved, or given another type shows up here rather than as a run reading the wrong bytes. The
constants kernel.py mirrors (array sizes, enum values) are checked the same way.
"""

from __future__ import annotations

import ctypes
import subprocess
from pathlib import Path

import pytest

from orchestrator.loop.fastloop import build, kernel

STRUCTURES = {"bbw_problem": kernel.Problem, "bbw_outcome": kernel.Outcome}
"""kernel.h's typedef name of each ctypes structure of kernel.py."""
CONSTANTS = {"BBW_MAX_OUTPUTS": kernel.MAX_OUTPUTS, "BBW_MESSAGE": kernel.MESSAGE,
             "BBW_VALVES": kernel.VALVES, "BBW_MOTOR": kernel.MOTOR,
             "BBW_START_RHS": kernel.START_RHS, "BBW_LAST_STEP": kernel.LAST_STEP,
             "BBW_OK": kernel.OK, "BBW_NONFINITE_MEASUREMENT": kernel.NONFINITE_MEASUREMENT,
             "BBW_FORCE_LIMIT": kernel.FORCE_LIMIT, "BBW_NONFINITE_CONTROL": kernel.NONFINITE_CONTROL,
             "BBW_INTEGRATION_FAILED": kernel.INTEGRATION_FAILED, "BBW_FMU_ERROR": kernel.FMU_ERROR,
             "BBW_BAD_PROBLEM": kernel.BAD_PROBLEM}
"""kernel.h's #defines and enum values that kernel.py repeats."""


def c_layout(structures: dict[str, type[ctypes.Structure]], directory: Path) -> dict[str, int]:
    """What gcc makes of kernel.h: ``"type"`` -> sizeof, ``"type.field"`` -> offset and
    ``"type.field:size"`` -> size of each field of ``structures``, and each of CONSTANTS."""
    lines = [f'    printf("{c} %ld\\n", (long)({c}));' for c in CONSTANTS]
    for c_name, structure in structures.items():
        lines.append(f'    printf("{c_name} %zu\\n", sizeof({c_name}));')
        for name, *_ in structure._fields_:
            lines.append(f'    printf("{c_name}.{name} %zu\\n", offsetof({c_name}, {name}));')
            lines.append(f'    printf("{c_name}.{name}:size %zu\\n", sizeof((({c_name} *)0)->{name}));')
    source = directory / "layout.c"
    source.write_text("#include <stddef.h>\n#include <stdio.h>\n\n#include \"kernel.h\"\n\nint main(void)\n{\n"
                      + "\n".join(lines) + "\n    return 0;\n}\n")
    program = directory / "layout"
    flags = [f for f in build.FLAGS if f not in ("-shared", "-fPIC")]
    compiled = subprocess.run(["gcc", *flags, f"-I{build.SOURCE_DIR}", *build.include_flags(), "-o", str(program),
                               str(source)], capture_output=True, text=True)
    assert compiled.returncode == 0, f"gcc refused the layout program:\n{compiled.stderr}"
    printed = subprocess.run([str(program)], capture_output=True, text=True, check=True).stdout
    return {key: int(value) for key, value in (line.split() for line in printed.splitlines())}


def python_layout(structures: dict[str, type[ctypes.Structure]]) -> dict[str, int]:
    """The same keys as ``c_layout``, from ctypes."""
    layout = dict(CONSTANTS)
    for c_name, structure in structures.items():
        layout[c_name] = ctypes.sizeof(structure)
        for name, *_ in structure._fields_:
            layout[f"{c_name}.{name}"] = getattr(structure, name).offset
            layout[f"{c_name}.{name}:size"] = getattr(structure, name).size
    return layout


def differences(structures: dict[str, type[ctypes.Structure]], directory: Path) -> dict[str, tuple[int, int]]:
    """Key -> (ctypes, C) where kernel.py and kernel.h disagree."""
    c, py = c_layout(structures, directory), python_layout(structures)
    return {key: (py[key], c[key]) for key in py if py[key] != c[key]}


@pytest.fixture(scope="module")
def gcc():
    if subprocess.run(["gcc", "--version"], capture_output=True).returncode != 0:
        pytest.fail("gcc is missing: the closed-loop kernel needs it anyway (Debian package gcc)")


def test_ctypes_structures_match_kernel_h(gcc, tmp_path):
    assert differences(STRUCTURES, tmp_path) == {}


def test_a_structure_with_two_fields_swapped_is_caught(gcc, tmp_path):
    """Two doubles swapped keep the structure's size and every field's size: only the offsets tell."""
    fields = list(kernel.Problem._fields_)
    names = [name for name, *_ in fields]
    i, j = names.index("target"), names.index("ramp_rate")
    fields[i], fields[j] = fields[j], fields[i]
    swapped = type("SwappedProblem", (ctypes.Structure,), {"_fields_": fields})
    found = differences({"bbw_problem": swapped}, tmp_path)
    assert set(found) == {"bbw_problem.target", "bbw_problem.ramp_rate"}, found
