"""What BrakeByWire's FMUs say of themselves beyond the compiler's page: Table 1's parameter sets and
what the project checks its FMUs with (``PRODUCER.sections`` and ``PRODUCER.checks`` of
:mod:`orchestrator.fmi.build`; the page itself is :mod:`modelica_compiler.documentation`'s).
"""
from __future__ import annotations

import html

from orchestrator import ACTUATORS
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set, parameters

SET_TITLES = {"initial": "initial (Table 1)", "paper_tf": "TF-based optimized (Table 1)",
              "paper_nl": "nonlinear optimized (Table 1)"}
CHECKS = (
    "Every FMU of <code>make fmus</code> passes FMPy's <code>validate_fmu</code> "
    "(tests/test_fmu_runs.py, tests/test_fmu_discrete.py).",
    "The plants EHB, EMB and EWB, Model Exchange and Co-Simulation, match the project's Python reference "
    "model (scipy Radau) within 0.5 % of each output's peak over 2 s of step inputs "
    "(tests/test_fmu_runs.py); they also run in libcosim.",
    "The win64 binary of each plant, loaded by a mingw-compiled master under wine 8.0 (not on Windows "
    "itself), gives the clamp force F_cl of the linux64 binary to 1e-9 of its peak over 2 s of "
    "Co-Simulation (measured: bit-equal; tests/test_fmu_portable.py, skipped where wine cannot run).",
    "Building sources/ with CMake and with FMPy's build_platform_binary gives the same results as the "
    "shipped linux64 binary to 1e-12 (tests/test_fmu_portable.py).",
    "The linux64 binary needs no glibc symbol newer than GLIBC_2.17 (measured GLIBC_2.14) and only libc "
    "and libm; the win64 DLL imports only KERNEL32.dll and msvcrt.dll (tests/test_fmu_portable.py).",
    "The FMU Compliance Checker (FMI Library 2.0.3) reported 0 warnings and 0 errors for ME and CS "
    "(a developer's check, not part of the test suite).",
)
"""What the project checks its FMUs with: the items of each page's last list."""


def _cell(value: str | None) -> str:
    return f"<td>{html.escape(value) if value else ''}</td>"


def parameter_sets_section(class_name: str, parameter_names: set[str]) -> str:
    """Table 1's sets of the actuator FMU ``class_name`` for the parameters it has, or a note that it has none."""
    actuator = class_name.rsplit(".", 1)[-1]
    if not class_name.startswith("BrakeByWire.Actuators.") or actuator not in ACTUATORS:
        return ("<p>This FMU has no parameter sets of its own in the paper; its parameters are set by the "
                "master (see the BrakeByWire README).</p>")
    table = parameters(actuator)
    sets = {name: parameter_set(actuator, name) for name in PARAMETER_SETS}
    header = "".join(f"<th>{html.escape(SET_TITLES[n])}</th>" for n in PARAMETER_SETS)
    rows = [f"<tr><th>parameter</th><th>unit</th>{header}<th>origin</th></tr>"]
    for name, parameter in table.items():
        if name not in parameter_names:
            continue
        values = "".join(_cell(f"{sets[s][name]:.6g}") for s in PARAMETER_SETS)
        rows.append("<tr>" + _cell(name) + _cell(parameter.unit) + values + _cell(parameter.origin) + "</tr>")
    return ("<p>Arasteh and Assadian, <i>A Comparative Analysis of Brake-by-Wire Smart Actuators Using "
            "Optimization Strategies</i>, Energies 15 (2022) 634, Table 1; parameters Table 1 does not "
            "optimize keep their defaults in every set. Set them before initialization.</p>"
            "<table>" + "".join(rows) + "</table>")


def sections(class_name: str, parameter_names: set[str]) -> list[tuple[str, str]]:
    """The project's sections of an FMU's index.html (``Producer.sections``)."""
    return [("Parameter sets of the paper", parameter_sets_section(class_name, parameter_names))]
