"""The compiler's public API and command line, on their own: ``compile_fmu``, ``Producer``,
``python -m modelica_compiler``, and that compiling loads nothing of the orchestrator."""
from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from fmpy.validation import validate_fmu

from modelica_compiler import LINUX64, Producer, compile_fmu

REPOSITORY = Path(__file__).parents[2]
LIBRARY = Path(__file__).parents[1] / "models" / "fmu_tests" / "FmuTests"


def _description(fmu: Path) -> ET.Element:
    return ET.fromstring(zipfile.ZipFile(fmu).read("modelDescription.xml"))


def _page(fmu: Path) -> str:
    return zipfile.ZipFile(fmu).read("documentation/index.html").decode()


def test_compile_fmu_writes_a_valid_fmu_with_the_producers_attributes_and_sections(tmp_path):
    producer = Producer(name="acme", author="ACME brakes", version="2.1.0", copyright="Copyright (c) ACME",
                        license="Apache-2.0", checks=("Run against the bench rig.",),
                        sections=lambda model, parameters: [("Calibration", f"<p>{model}: {sorted(parameters)}</p>")])
    fmu = compile_fmu(LIBRARY, "FmuTests.Saturation", tmp_path, name="Limiter", compiler="embedded",
                      platforms=(LINUX64,), producer=producer)
    assert fmu == tmp_path / "Limiter.fmu" and validate_fmu(str(fmu)) == []
    root = _description(fmu)
    assert (root.get("author"), root.get("version")) == ("ACME brakes", "2.1.0")
    assert root.get("license").startswith("Apache-2.0 (model and FMI runtime)")
    assert root.get("copyright").startswith("Copyright (c) ACME; CVODE")
    assert root.get("generationTool").startswith("modelica_compiler (rumoca ")
    assert root.find("CoSimulation").get("modelIdentifier") == "Limiter"
    page = _page(fmu)
    assert "<h2>Calibration</h2><p>FmuTests.Saturation: [" in page
    assert "<li>Run against the bench rig.</li>" in page


def test_without_a_producer_the_page_has_only_the_compilers_sections(tmp_path):
    fmu = compile_fmu(LIBRARY, "FmuTests.Saturation", tmp_path, compiler="embedded", platforms=(LINUX64,))
    assert fmu.name == "Saturation.fmu"
    root = _description(fmu)
    assert root.get("author") == Producer.author and root.get("license").startswith(Producer.license)
    page = _page(fmu)
    assert "<h2>Co-Simulation integrator</h2>" in page and "What this FMU was checked with" not in page
    # The GUID namespace is the producer's: the same model under another producer is another FMU.
    other = compile_fmu(LIBRARY, "FmuTests.Saturation", tmp_path / "other", compiler="embedded",
                        platforms=(LINUX64,), producer=Producer(name="acme"))
    assert _description(other).get("guid") != root.get("guid")


def test_the_command_line_compiles_and_loads_nothing_of_the_orchestrator(tmp_path):
    script = ("import json, sys\nfrom modelica_compiler.cli import main\n"
              f"status = main([{str(LIBRARY)!r}, 'FmuTests.NonlinearLoop', '--compiler', 'embedded', "
              f"'--platforms', 'linux64', '--output', {str(tmp_path)!r}, '--author', 'Someone'])\n"
              "print(json.dumps({'status': status, 'orchestrator': sorted(m for m in sys.modules "
              "if m.split('.')[0] == 'orchestrator')}))\n")
    result = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, capture_output=True, text=True,
                            env={"PATH": "/usr/bin:/bin", "PYTHONPATH": str(REPOSITORY)})
    assert result.returncode == 0, result.stderr
    outcome = json.loads(result.stdout.splitlines()[-1])
    assert outcome == {"status": 0, "orchestrator": []}
    assert "NonlinearLoop: built" in result.stdout
    assert _description(tmp_path / "NonlinearLoop.fmu").get("author") == "Someone"


def test_the_command_line_refuses_bad_usage_before_any_work(tmp_path):
    def cli(*arguments):
        return subprocess.run([sys.executable, "-m", "modelica_compiler", *arguments], cwd=REPOSITORY,
                              capture_output=True, text=True)
    not_a_class = cli(str(LIBRARY), "FmuTests..Bad", "--output", str(tmp_path))
    assert not_a_class.returncode == 2 and "is not a Modelica class name" in not_a_class.stderr
    no_library = cli(str(tmp_path), "FmuTests.Saturation", "--output", str(tmp_path))
    assert no_library.returncode == 2 and "holds no package.mo" in no_library.stderr
    bad_platform = cli(str(LIBRARY), "FmuTests.Saturation", "--platforms", "amiga", "--output", str(tmp_path))
    assert bad_platform.returncode == 2 and "amiga" in bad_platform.stderr
    assert not list(tmp_path.glob("*.fmu"))


HANGS_AFTER_RUMOCA = '''
import pathlib, sys
import rumoca
from modelica_compiler import frontend
lib = pathlib.Path(sys.argv[1]) / "Lib"
lib.mkdir()
(lib / "package.mo").write_text("package Lib\\nend Lib;\\n")
(lib / "package.order").write_text("M\\n")
(lib / "M.mo").write_text("within Lib;\\nmodel M\\n  Real x(start=1, fixed=true);\\nequation\\n  der(x) = -x;\\nend M;\\n")
rumoca.Session(roots=[str(lib)]).load(str(lib / "M.mo"), model="Lib.M")
print(type(frontend.load_flat_model(lib / "package.mo", "Lib.M", lib.parent)).__name__)
'''


def test_a_build_in_a_process_that_used_rumoca_itself_finishes(tmp_path):
    """The front end's child must not be a fork: after the process's own rumoca call, a forked child
    waited forever in rumoca's native thread pool (measured: the suite hung there; this script timed
    out with the fork). A script with no ``__main__`` guard, as a user writes one, must work too."""
    done = subprocess.run([sys.executable, "-c", HANGS_AFTER_RUMOCA, str(tmp_path)], capture_output=True, text=True,
                          timeout=60, cwd=REPOSITORY)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "FlatModel"
