"""documentation/index.html of an FMU: its interface with units, the paper's parameter sets, the
integrator and its license, and what the project checks FMUs of this back end with.

Written from the FMU's own modelDescription.xml, so the page cannot disagree with the interface.
"""
from __future__ import annotations

import html
import xml.etree.ElementTree as ET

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
STYLE = ("body{font-family:sans-serif;max-width:60em;margin:2em auto;line-height:1.4}"
         "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #bbb;padding:2px 8px;"
         "text-align:left}th{background:#eee}code{background:#f4f4f4}")


def _cell(value: str | None) -> str:
    return f"<td>{html.escape(value) if value else ''}</td>"


def _variable_table(variables: list[ET.Element]) -> str:
    rows = ["<tr><th>name</th><th>unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>"]
    for variable in variables:
        typed = next(iter(variable))
        rows.append("<tr>" + _cell(variable.get("name")) + _cell(typed.get("unit")) + _cell(typed.get("start"))
                    + _cell(typed.get("min")) + _cell(typed.get("max")) + _cell(variable.get("description"))
                    + "</tr>")
    return "<table>" + "".join(rows) + "</table>"


def _parameter_sets_section(class_name: str, parameter_names: set[str]) -> str:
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


def index_html(model_description: bytes, platforms: list[str]) -> str:
    """The page for the FMU with this modelDescription.xml and binaries for ``platforms``."""
    root = ET.fromstring(model_description)
    variables = list(root.iter("ScalarVariable"))

    def of(causality: str) -> list[ET.Element]:
        return [v for v in variables if v.get("causality") == causality]

    name = root.get("modelName", "")
    experiment = root.find("DefaultExperiment")
    identifier = root.find("CoSimulation").get("modelIdentifier")
    default = ("<p>Default experiment: " + ", ".join(f"{html.escape(k)} = {html.escape(v)}"
                                                     for k, v in experiment.attrib.items()) + ".</p>"
               if experiment is not None else "")
    items = "".join(f"<li>{check}</li>" for check in CHECKS)
    binaries = ", ".join(f"<code>binaries/{p}</code>" for p in platforms)
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(name)}</title><style>{STYLE}</style></head>
<body>
<h1>{html.escape(name)}</h1>
<p>{html.escape(root.get("description", ""))}</p>
<p>FMI 2.0 Model Exchange and Co-Simulation, version {html.escape(root.get("version", ""))}, generated
{html.escape(root.get("generationDateAndTime", ""))} by {html.escape(root.get("generationTool", ""))}.
Model identifier <code>{html.escape(identifier)}</code>, GUID <code>{html.escape(root.get("guid", ""))}</code>.</p>
{default}
<h2>Inputs</h2>{_variable_table(of("input"))}
<h2>Outputs</h2>{_variable_table(of("output"))}
<h2>Parameters</h2>{_variable_table(of("parameter"))}
<h2>Parameter sets of the paper</h2>{_parameter_sets_section(name, {v.get("name") for v in of("parameter")})}
<h2>Co-Simulation integrator</h2>
<p>Co-Simulation integrates with CVODE of SUNDIALS 7.1.1 (BDF, Newton iteration, dense direct linear solver),
root finding on the event indicators, relative tolerance from <code>fmi2SetupExperiment</code> (1e-6 when none
is given). CVODE is compiled into the binaries and its sources are in <code>sources/sundials</code>; it is
distributed under the BSD 3-Clause license of Lawrence Livermore National Security and Southern Methodist
University: <a href="licenses/SUNDIALS-LICENSE.txt">LICENSE</a>, <a href="licenses/SUNDIALS-NOTICE.txt">NOTICE</a>.</p>
<p>pow, exp, log, sin, cos and tan are musl's (1.2.3, MIT: <a href="licenses/musl-COPYRIGHT.txt">COPYRIGHT</a>),
compiled into the binaries from <code>sources/libm</code>, so that every platform computes them alike and the
binaries give the same results bit for bit.</p>
<h2>Platforms and sources</h2>
<p>Binaries: {binaries}. <code>sources/</code> holds everything needed to compile the FMU elsewhere
(the model, the FMI runtime, CVODE and a <code>CMakeLists.txt</code>; the files of <code>&lt;SourceFiles&gt;</code>
with <code>sources/</code> as the include directory):</p>
<pre>cmake -S sources -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build --config Release
cmake --install build --config Release</pre>
<h2>What this FMU was checked with</h2>
<ul>{items}</ul>
<p>License: {html.escape(root.get("license", ""))}. {html.escape(root.get("copyright", ""))}.</p>
</body></html>
"""
