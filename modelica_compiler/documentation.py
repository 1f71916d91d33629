"""documentation/index.html of an FMU: its interface with units, the producer's own sections, the
integrator and its license, the platforms and sources, and what the producer checked it with.

Written from the FMU's own modelDescription.xml, so the page cannot disagree with the interface.
"""
from __future__ import annotations

import html
import xml.etree.ElementTree as ET

from modelica_compiler.producer import DEFAULT_PRODUCER, Producer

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


def index_html(model_description: bytes, platforms: list[str], producer: Producer = DEFAULT_PRODUCER) -> str:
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
    parameters = of("parameter")
    sections = "".join(f"\n<h2>{html.escape(heading)}</h2>{body}"
                       for heading, body in producer.sections(name, {v.get("name") for v in parameters}))
    items = "".join(f"<li>{check}</li>" for check in producer.checks)
    checks = f"<h2>What this FMU was checked with</h2>\n<ul>{items}</ul>\n" if items else ""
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
<h2>Parameters</h2>{_variable_table(parameters)}{sections}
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
{checks}<p>License: {html.escape(root.get("license", ""))}. {html.escape(root.get("copyright", ""))}.</p>
</body></html>
"""
