"""The compiler as a build (``python -m modelica_compiler``, ``build_all``): clear errors, rebuilding only
what changed, atomic output, the omc path."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from modelica_compiler import Target, build_all
from modelica_compiler.build import choose_compiler
from modelica_compiler.errors import BuildError
from modelica_compiler.omc import build_script, build_with_omc, find_omc
from modelica_compiler.sources import RUNTIME_SOURCES

MODELS = Path(__file__).parents[1] / "models"
REPOSITORY = Path(__file__).parents[2]
BRAKEBYWIRE = REPOSITORY / "modelica" / "BrakeByWire"
"""A real library to compile (the compiler's tests use it as Modelica source only)."""


def _cli(*arguments: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "modelica_compiler", *arguments], cwd=REPOSITORY,
                          capture_output=True, text=True, env=env)


@pytest.mark.parametrize("package, expected", [
    ("bad_syntax/BadSyntax", ["BadSyntax.Broken", "bad_syntax/BadSyntax/package.mo:6:", "unexpected `end`"]),
    ("bad_reference/BadReference", ["BadReference.Broken", "unresolved component reference: 'q'",
                                    "BadReference/package.mo:5: der(x) = -q;"]),
    ("bad_unbalanced/BadUnbalanced", ["BadUnbalanced.Broken", "unbalanced model: 1 equations, 2 unknowns",
                                      "give every unknown exactly one equation"]),
    ("bad_singular_loop/BadSingularLoop", ["BadSingularLoop.Broken", "algebraic loop in", "singular Jacobian",
                                           "package.mo:7: y + z = u", "package.mo:8: 2*y + 2*z = 2*u"]),
    ("bad_structural/BadStructural", ["BadStructural.Broken", "structurally singular", "unknowns b",
                                      "package.mo:8: 2*a = 2*u"]),
    ("bad_initial/BadInitial", ["BadInitial.Broken", "over-determined initialization", "package.mo:6: der(x) = 0",
                                "x is fixed=true"]),
    ("bad_function/BadFunction", ["BadFunction.Broken,",
                                  "bad_function/BadFunction/package.mo:10: Integer n[2] = counts(p)",
                                  "BadFunction.counts, bad_function/BadFunction/package.mo:4: output Integer n[2];",
                                  "Integer and Boolean arrays are not supported", "use a Real array"]),
])
def test_a_bad_model_fails_with_a_message_naming_class_and_place(tmp_path, package, expected):
    result = _cli(str(MODELS / package), f"Broken={package.split('/')[1]}.Broken", "--compiler", "embedded",
                  "--output", str(tmp_path))
    assert result.returncode == 1
    for text in expected:
        assert text in result.stderr, f"{text!r} missing from:\n{result.stderr}"
    assert not list(tmp_path.glob("*.fmu")) and not list(tmp_path.glob("*.part"))


def test_unknown_library_is_a_usage_error(tmp_path):
    result = _cli(str(tmp_path), "Some.Model", "--output", str(tmp_path))
    assert result.returncode == 2 and "holds no package.mo" in result.stderr


def _copy_test_package(directory: Path) -> Path:
    library = directory / "FmuTests"
    shutil.copytree(MODELS / "fmu_tests" / "FmuTests", library)
    return library


def _statuses(library: Path, output: Path) -> dict[str, str]:
    targets = [Target("MassSpringDamper", "FmuTests.MassSpringDamper"), Target("Derived", "FmuTests.Derived")]
    return {o.target.name: o.status for o in build_all(targets, library, output, "embedded")}


def test_only_changed_models_are_rebuilt(tmp_path):
    library, output = _copy_test_package(tmp_path / "src"), tmp_path / "fmus"
    assert _statuses(library, output) == {"MassSpringDamper": "built", "Derived": "built"}
    written = {p.name: p.stat().st_mtime_ns for p in output.glob("*.fmu")}
    assert _statuses(library, output) == {"MassSpringDamper": "up to date", "Derived": "up to date"}
    source = library / "package.mo"
    source.write_text(source.read_text().replace("der(y) = rate*(gain*u - y);", "der(y) = rate*(gain*u - 2*y);"))
    assert _statuses(library, output) == {"MassSpringDamper": "unchanged", "Derived": "built"}
    assert (output / "MassSpringDamper.fmu").stat().st_mtime_ns == written["MassSpringDamper.fmu"]
    assert (output / "Derived.fmu").stat().st_mtime_ns != written["Derived.fmu"]


def test_a_failed_rebuild_leaves_the_previous_fmu_whole(tmp_path):
    library, output = _copy_test_package(tmp_path / "src"), tmp_path / "fmus"
    _statuses(library, output)
    before = (output / "Derived.fmu").read_bytes()
    source = library / "package.mo"
    source.write_text(source.read_text().replace("der(y) = rate*(gain*u - y);", "der(y) = rate*(gain*u - y)"))
    assert set(_statuses(library, output).values()) == {"failed"}
    assert (output / "Derived.fmu").read_bytes() == before
    assert zipfile.ZipFile(output / "Derived.fmu").testzip() is None
    assert not [p for p in output.iterdir() if p.name.endswith(".part")]


def test_generated_c_compiles_without_warnings_under_strict_flags(tmp_path):
    library, output = _copy_test_package(tmp_path / "src"), tmp_path / "fmus"
    targets = [Target("NonlinearLoop", "FmuTests.NonlinearLoop"),
               Target("MassSpringDamper", "FmuTests.MassSpringDamper")]
    assert {o.status for o in build_all(targets, library, output, "embedded")} == {"built"}
    for target in targets:
        sources = output / ".build" / target.name / "sources"   # the FMU's sources/, as packed
        command = ["gcc", "-fsyntax-only", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Wconversion",
                   "-I.", f"{target.name}.c", *RUNTIME_SOURCES]
        result = subprocess.run(command, capture_output=True, text=True, cwd=sources)
        assert result.returncode == 0 and result.stderr == "", result.stderr


def test_builds_are_reproducible_across_processes(tmp_path):
    # Python randomizes string hashes per process; nothing generated may depend on set order.
    generated = []
    for seed in ("1", "2"):
        output = tmp_path / seed
        result = _cli(str(BRAKEBYWIRE), "EHB=BrakeByWire.Actuators.EHB", "--compiler", "embedded", "--output", str(output),
                      env={**os.environ, "PYTHONHASHSEED": seed, "SOURCE_DATE_EPOCH": "1700000000"})
        assert result.returncode == 0, result.stderr
        generated.append(((output / ".build" / "EHB" / "sources" / "EHB.c").read_text(),
                          zipfile.ZipFile(output / "EHB.fmu").read("modelDescription.xml")))
    assert generated[0] == generated[1]


# ------------------------------------------------------------------------------------------ OpenModelica

def test_omc_script_asks_for_fmi2_me_cs_with_cvode():
    script = build_script(Path("modelica/BrakeByWire/package.mo"), "BrakeByWire.Actuators.EHB", "EHB")
    assert 'setCommandLineOptions("--fmiFlags=s:cvode")' in script
    assert ('buildModelFMU(BrakeByWire.Actuators.EHB, version="2.0", fmuType="me_cs", fileNamePrefix="EHB", '
            'platforms={"static"})') in script
    assert script.index("loadFile(") < script.index("setCommandLineOptions(") < script.index("buildModelFMU(")


def test_forcing_omc_without_openmodelica_fails_clearly(tmp_path):
    if find_omc() is not None:
        pytest.skip("OpenModelica is installed here; the missing-omc message cannot be provoked")
    env = {k: v for k, v in os.environ.items() if k != "OPENMODELICA_HOME"}
    result = _cli(str(BRAKEBYWIRE), "BrakeByWire.Actuators.EHB", "--compiler", "omc", "--output", str(tmp_path), env=env)
    assert result.returncode == 1
    assert "omc is not on PATH and OPENMODELICA_HOME is not set" in result.stderr


def test_openmodelica_builds_a_valid_fmu(tmp_path):
    omc = find_omc()
    if omc is None:
        pytest.skip("OpenModelica (omc) is not installed on this machine: the OpenModelica back end is untested here")
    from fmpy.validation import validate_fmu
    destination = tmp_path / "EMB.fmu"
    build_with_omc(omc, REPOSITORY / "modelica" / "BrakeByWire" / "package.mo", "BrakeByWire.Actuators.EMB",
                   destination)
    assert validate_fmu(str(destination)) == []


def _fake_omc(directory: Path, body: str) -> Path:
    """A stand-in for omc that runs ``body`` (sh) with the .mos script as $1: it tests our driver, not OpenModelica."""
    directory.mkdir(parents=True, exist_ok=True)
    omc = directory / "omc"
    omc.write_text("#!/bin/sh\n" + body + "\n")
    omc.chmod(0o755)
    return omc


def test_omc_driver_runs_the_script_and_moves_the_fmu_into_place(tmp_path, monkeypatch):
    # The stand-in "builds" by zipping the script it was given under the requested file name.
    omc = _fake_omc(tmp_path / "bin", 'grep -q "buildModelFMU(BrakeByWire.Actuators.EMB" "$1" || exit 3\n'
                                      f'"{sys.executable}" -c "import zipfile,sys; '
                                      "zipfile.ZipFile('EMB.fmu','w').write(sys.argv[1])\" \"$1\"")
    monkeypatch.setenv("PATH", f"{omc.parent}{os.pathsep}{os.environ['PATH']}")
    monkeypatch.delenv("OPENMODELICA_HOME", raising=False)
    assert find_omc() == omc and choose_compiler("auto") == "omc"
    destination = tmp_path / "fmus" / "EMB.fmu"
    build_with_omc(omc, REPOSITORY / "modelica" / "BrakeByWire" / "package.mo", "BrakeByWire.Actuators.EMB",
                   destination)
    assert zipfile.ZipFile(destination).namelist() == ["build_EMB.mos"]
    assert not [p for p in destination.parent.iterdir() if p.name.endswith(".part")]


def test_omc_driver_reports_what_omc_said_when_no_fmu_appears(tmp_path):
    # omc exits 0 even when buildModelFMU fails; the missing FMU is what tells.
    omc = _fake_omc(tmp_path / "bin", 'echo "Error: Class BrakeByWire.Actuators.EMB not found in scope"')
    with pytest.raises(BuildError, match="not found in scope") as failure:
        build_with_omc(omc, REPOSITORY / "modelica" / "BrakeByWire" / "package.mo", "BrakeByWire.Actuators.EMB",
                       tmp_path / "EMB.fmu")
    assert "BrakeByWire.Actuators.EMB" in str(failure.value) and not (tmp_path / "EMB.fmu").exists()
