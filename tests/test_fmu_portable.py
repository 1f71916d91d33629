"""FMUs that run where users run them: the archive layout, the win64 DLL under wine, the glibc the
linux64 binary needs, builds from the FMU's own sources/, the metadata and documentation.

The FMUs of `make fmus` are built once per session into pytest's session directory (shared with
tests/test_fmu_runs.py and tests/test_fmu_loop.py). The wine test runs each plant's win64 DLL in a
mingw-compiled Co-Simulation master (tests/portable/cs_runner.c) and compares F_cl with the same
master, compiled with gcc, running the linux64 binary; it skips, saying why, where wine cannot
start a Windows program.
"""
from __future__ import annotations

import datetime
import os
import re
import shutil
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

from orchestrator.physics.examples import EXAMPLES
from orchestrator.fmi.build import ACTUATOR_LIBRARY, DEFAULT_TARGETS, build_fmus
from modelica_compiler.harness import cosimulate
from modelica_compiler.metadata import GENERATION_TIME_PLACEHOLDER
from modelica_compiler.platforms import LINUX64, WIN64
from modelica_compiler.sources import FMI_HEADERS_DIR
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set

REPOSITORY = Path(__file__).parents[1]
RUNNER_SOURCE = Path(__file__).parent / "portable" / "cs_runner.c"
PLANTS = ("EHB", "EMB", "EWB")
EXAMPLE_OF = {ex.actuator: ex for ex in EXAMPLES.values()}
STOP_TIME, STEP = 2.0, 1e-3
WINE_AGREEMENT = 1e-9
"""win64 under wine against linux64, |F_cl difference| / F_cl peak. Measured 0 (bit-equal) for all three
plants, because both binaries compute pow, exp, log, sin, cos and tan with the same code (libm/); with
the platforms' own libraries (glibc, mingw-w64/msvcrt) it was 1.5e-7 (EHB), 0 (EMB) and 6.2e-7 (EWB)."""
SOURCES_BUILD_AGREEMENT = 1e-12
"""Binary compiled from sources/ against the shipped one, every output, |difference| / peak. Measured 0
(bit-equal) with CMake and with FMPy for all three plants."""
OLDEST_GLIBC = (2, 17)
"""The linux64 binaries may need no symbol version newer than this (CentOS 7, manylinux2014); measured
GLIBC_2.14 (memcpy) at most."""


@pytest.fixture(scope="module")
def fmus(built_fmus) -> dict[str, Path]:
    return built_fmus


def _members(fmu: Path) -> list[str]:
    with zipfile.ZipFile(fmu) as archive:
        return archive.namelist()


def _description(fmu: Path) -> ET.Element:
    with zipfile.ZipFile(fmu) as archive:
        return ET.fromstring(archive.read("modelDescription.xml"))


# ------------------------------------------------------------------------------------------ contents

def test_every_fmu_holds_both_binaries_its_sources_and_documentation(fmus):
    for name, fmu in fmus.items():
        members = set(_members(fmu))
        expected = {"modelDescription.xml", f"binaries/linux64/{name}.so", f"binaries/win64/{name}.dll",
                    "sources/CMakeLists.txt", f"sources/{name}.c", "sources/fmi2_runtime.c",
                    "sources/cosim_cvode.c", "sources/cvode/cvode.h", "sources/sundials/LICENSE",
                    "sources/sundials/NOTICE", "sources/libm/pow.c", "sources/libm/COPYRIGHT",
                    "documentation/index.html", "documentation/licenses/SUNDIALS-LICENSE.txt",
                    "documentation/licenses/SUNDIALS-NOTICE.txt", "documentation/licenses/musl-COPYRIGHT.txt"}
        assert expected <= members, f"{name} lacks {sorted(expected - members)}"
        c_files = sorted(m.removeprefix("sources/") for m in members if m.startswith("sources/") and m.endswith(".c"))
        root = _description(fmu)
        for interface in ("ModelExchange", "CoSimulation"):
            listed = [f.get("name") for f in root.find(interface).iter("File")]
            assert listed[0] == f"{name}.c" and sorted(listed) == c_files, (name, interface)


def test_model_description_carries_the_metadata(fmus):
    project = tomllib.loads((REPOSITORY / "pyproject.toml").read_text())["project"]
    for name, fmu in fmus.items():
        root = _description(fmu)
        assert root.get("version") == project["version"], name
        assert root.get("author") and root.get("copyright") and root.get("description"), name
        assert all(text in root.get("license") for text in (project["license"]["text"], "BSD-3-Clause", "musl")), name
        generated = root.get("generationDateAndTime")
        assert generated != GENERATION_TIME_PLACEHOLDER and re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", generated)
        assert datetime.datetime.fromisoformat(generated) <= datetime.datetime.now(datetime.timezone.utc)


@pytest.mark.parametrize("plant", PLANTS)
def test_plants_carry_the_default_experiment_of_their_annotation(fmus, plant):
    experiment = _description(fmus[plant]).find("DefaultExperiment")
    assert experiment is not None, plant
    # modelica/BrakeByWire/Actuators/<plant>.mo: experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=1e-3)
    assert {k: float(v) for k, v in experiment.attrib.items()} == {"startTime": 0.0, "stopTime": 2.0,
                                                                   "tolerance": 1e-6, "stepSize": 1e-3}


@pytest.mark.parametrize("plant", PLANTS)
def test_documentation_lists_the_interface_and_the_paper_sets(fmus, plant):
    with zipfile.ZipFile(fmus[plant]) as archive:
        page = archive.read("documentation/index.html").decode()
    description = read_model_description(str(fmus[plant]))
    for variable in description.modelVariables:
        if variable.causality in ("input", "output", "parameter"):
            assert f"<td>{variable.name}</td>" in page, variable.name
            if variable.unit:
                assert f"<td>{variable.name}</td><td>{variable.unit}</td>" in page, variable.name
    for set_name in PARAMETER_SETS:
        for value in parameter_set(plant, set_name).values():
            assert f"<td>{value:.6g}</td>" in page, (set_name, value)
    assert "BSD 3-Clause" in page and "licenses/SUNDIALS-LICENSE.txt" in page


# ------------------------------------------------------------------------------------------ binaries

def _extract(fmu: Path, directory: Path) -> Path:
    with zipfile.ZipFile(fmu) as archive:
        archive.extractall(directory)
    return directory


def _glibc_versions(library: Path) -> tuple[set[tuple[int, ...]], set[str]]:
    """The GLIBC_x.y versions ``library`` requires and the libraries it needs (readelf)."""
    versions = subprocess.run(["readelf", "-V", "-W", str(library)], capture_output=True, text=True, check=True).stdout
    dynamic = subprocess.run(["readelf", "-d", "-W", str(library)], capture_output=True, text=True, check=True).stdout
    required = {tuple(int(x) for x in v.split(".")) for v in re.findall(r"Name: GLIBC_([\d.]+)", versions)}
    return required, set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dynamic))


def test_linux64_binaries_load_on_old_glibc(fmus, tmp_path):
    for name, fmu in fmus.items():
        library = _extract(fmu, tmp_path / name) / "binaries" / "linux64" / f"{name}.so"
        required, needed = _glibc_versions(library)
        assert required and max(required) <= OLDEST_GLIBC, (name, sorted(required))
        assert needed <= {"libc.so.6", "libm.so.6"}, (name, needed)


def test_win64_dlls_need_only_windows_and_export_only_fmi2(fmus, tmp_path):
    objdump = shutil.which("x86_64-w64-mingw32-objdump")
    if objdump is None:
        pytest.skip("x86_64-w64-mingw32-objdump is missing (Debian's binutils-mingw-w64-x86-64)")
    for name, fmu in fmus.items():
        dll = _extract(fmu, tmp_path / name) / "binaries" / "win64" / f"{name}.dll"
        headers = subprocess.run([objdump, "-p", str(dll)], capture_output=True, text=True, check=True).stdout
        assert set(re.findall(r"DLL Name: (\S+)", headers)) == {"KERNEL32.dll", "msvcrt.dll"}, name
        exports = headers[headers.index("[Ordinal/Name Pointer] Table") + 30:].split("\n\n")[0]
        names = re.findall(r"\]\s+(\w+)$", exports, flags=re.M)
        assert names and all(n.startswith("fmi2") for n in names), (name, names)


# ------------------------------------------------------------------------------------------ wine

def _runner_inputs(fmu: Path, plant: str) -> list[str]:
    """VR:TIME:VALUE entries of the plant's example inputs: the values at 0 and after each jump."""
    references = {v.name: v.valueReference for v in read_model_description(str(fmu)).modelVariables}
    inputs = EXAMPLE_OF[plant].inputs
    entries = []
    for t in [0.0, *inputs.breakpoints]:
        entries += [f"{references[name]}:{t!r}:{value!r}" for name, value in inputs(t).items()]
    return sorted(entries, key=lambda e: float(e.split(":")[1]))


def _wine() -> tuple[list[str], dict[str, str]]:
    """The wine64 command and its environment (a prefix of its own in the user's cache, no dialogs, no debug).

    The prefix lives outside the repository: its dosdevices/z: links to /, and setuptools' package
    discovery follows links, so a prefix under build/ made the next `pip install -e .` walk the whole
    file system.
    """
    executable = shutil.which("wine64") or shutil.which("wine") or \
        ("/usr/lib/wine/wine64" if os.access("/usr/lib/wine/wine64", os.X_OK) else None)
    if executable is None:
        pytest.skip("wine is not installed (Debian's wine64; `make test` installs it when run as root)")
    prefix = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "brakebywire" / "wine"
    prefix.mkdir(parents=True, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    env.update(WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    return [executable], env


def _windows_path(path: Path) -> str:
    return "Z:" + str(path).replace("/", "\\")


@pytest.fixture(scope="module")
def runners(tmp_path_factory) -> dict[str, Path]:
    """cs_runner compiled for linux64 (gcc) and win64 (mingw-w64, static)."""
    directory = tmp_path_factory.mktemp("runners")
    linux = directory / "cs_runner"
    subprocess.run(["gcc", "-O2", "-std=c99", "-Wall", "-Wextra", "-Werror", f"-I{FMI_HEADERS_DIR}", "-o", str(linux),
                    str(RUNNER_SOURCE), "-ldl"], check=True)
    if shutil.which(WIN64.compiler) is None:
        pytest.skip(f"{WIN64.compiler} is missing (Debian's {WIN64.debian_package})")
    windows = directory / "cs_runner.exe"
    subprocess.run([WIN64.compiler, "-O2", "-std=c99", "-Wall", "-Wextra", "-Werror", f"-I{FMI_HEADERS_DIR}", "-static",
                    "-o", str(windows), str(RUNNER_SOURCE)], check=True)
    return {"linux64": linux, "win64": windows}


@pytest.fixture(scope="module")
def wine(runners) -> tuple[list[str], dict[str, str]]:
    """wine, once it has shown it can start a Windows program here (the runner's usage message)."""
    command, env = _wine()
    try:
        started = subprocess.run([*command, str(runners["win64"])], capture_output=True, text=True, env=env,
                                 timeout=300)
    except subprocess.TimeoutExpired:
        pytest.skip("wine did not start a Windows program within 300 s here")
    if "usage:" not in started.stderr:
        pytest.skip(f"wine cannot run Windows programs here (exit {started.returncode}): {started.stderr.strip()[-500:]}")
    return command, env


def _run(command: list[str], env: dict[str, str] | None) -> np.ndarray:
    result = subprocess.run(command, capture_output=True, text=True, env=env, timeout=600)
    assert result.returncode == 0, result.stderr[-2000:]
    return np.loadtxt(result.stdout.splitlines())


@pytest.mark.parametrize("plant", PLANTS)
def test_win64_binary_under_wine_gives_the_clamp_force_of_linux64(fmus, runners, wine, plant, tmp_path):
    fmu = fmus[plant]
    unpacked = _extract(fmu, tmp_path / plant)
    description = read_model_description(str(fmu))
    f_cl = str(next(v.valueReference for v in description.modelVariables if v.name == "F_cl"))
    arguments = [description.guid, repr(STOP_TIME), repr(STEP), f_cl, *_runner_inputs(fmu, plant)]
    linux = _run([str(runners["linux64"]), str(unpacked / "binaries" / "linux64" / f"{plant}.so"), *arguments], None)
    command, env = wine
    windows = _run([*command, str(runners["win64"]), _windows_path(unpacked / "binaries" / "win64" / f"{plant}.dll"),
                    *arguments], env)
    # The runner is the master FMPy is in modelica_compiler.harness: same inputs, same points.
    fmpy_run = cosimulate(fmu, EXAMPLE_OF[plant].inputs, STOP_TIME, STEP, outputs=["F_cl"])
    assert np.array_equal(linux[:, 0], fmpy_run["time"].to_numpy())
    assert np.max(np.abs(linux[:, 1] - fmpy_run["F_cl"].to_numpy())) == 0.0
    peak = np.max(np.abs(linux[:, 1]))
    assert peak > 1e3, "the inputs must drive the actuator into contact"
    assert windows.shape == linux.shape and np.array_equal(windows[:, 0], linux[:, 0])
    assert np.max(np.abs(windows[:, 1] - linux[:, 1])) <= WINE_AGREEMENT * peak


# ------------------------------------------------------------------------------------------ sources/

def _cmake_build(unpacked: Path) -> None:
    build = unpacked / "cmake-build"
    for step in (["cmake", "-S", str(unpacked / "sources"), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"],
                 ["cmake", "--build", str(build), "--parallel", "2"], ["cmake", "--install", str(build)]):
        result = subprocess.run(step, capture_output=True, text=True)
        assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    shutil.rmtree(build)


def _fmpy_build(unpacked: Path) -> None:
    from fmpy.build import build_platform_binary   # FMPy's successor of fmpy.util.compile_platform_binary
    build_dir = unpacked.parent / f"{unpacked.name}-fmpy-build"
    build_dir.mkdir()
    build_platform_binary(unpacked, build_dir=build_dir)


def _rezip(directory: Path, fmu: Path) -> Path:
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as archive:
        for path in sorted(p for p in directory.rglob("*") if p.is_file()):
            archive.write(path, path.relative_to(directory).as_posix())
    return fmu


@pytest.mark.parametrize("builder", [_cmake_build, _fmpy_build], ids=["cmake", "fmpy"])
@pytest.mark.parametrize("plant", PLANTS)
def test_a_build_from_sources_gives_the_shipped_results(fmus, plant, builder, tmp_path):
    unpacked = _extract(fmus[plant], tmp_path / plant)
    shutil.rmtree(unpacked / "binaries")
    builder(unpacked)
    assert (unpacked / "binaries" / "linux64" / f"{plant}.so").is_file()
    inputs = EXAMPLE_OF[plant].inputs
    expected = cosimulate(fmus[plant], inputs, STOP_TIME, STEP)
    actual = cosimulate(_rezip(unpacked, tmp_path / f"{plant}.fmu"), inputs, STOP_TIME, STEP)
    for signal in expected.columns.drop("time"):
        peak = np.max(np.abs(expected[signal].to_numpy()))
        difference = np.max(np.abs(actual[signal].to_numpy() - expected[signal].to_numpy()))
        assert difference <= SOURCES_BUILD_AGREEMENT * max(peak, 1e-300), (signal, difference, peak)


# ------------------------------------------------------------------------------------------ choices

def _cli(*arguments: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "orchestrator.fmi.build", *arguments], cwd=REPOSITORY,
                          capture_output=True, text=True, env=env)


def test_an_unknown_platform_is_a_usage_error_naming_the_known_ones(tmp_path):
    result = _cli("--platforms", "linux64,darwin64", "--output", str(tmp_path))
    assert result.returncode == 2
    assert "unknown platform 'darwin64'" in result.stderr and "linux64, win64" in result.stderr
    assert not list(tmp_path.iterdir())


def test_a_missing_cross_compiler_says_what_to_install_before_any_work(tmp_path):
    empty_path = tmp_path / "bin"
    empty_path.mkdir()
    result = _cli("--compiler", "embedded", "--platforms", "win64", "--output", str(tmp_path / "out"),
                  env={**os.environ, "PATH": str(empty_path)})
    assert result.returncode == 1
    assert "x86_64-w64-mingw32-gcc is not installed" in result.stderr
    assert "gcc-mingw-w64-x86-64-win32" in result.stderr
    assert not (tmp_path / "out").exists()


def test_make_passes_platforms_to_the_build():
    result = subprocess.run(["make", "-n", "fmus", "PLATFORMS=linux64"], cwd=REPOSITORY, capture_output=True,
                            text=True)
    assert result.returncode == 0 and "--platforms linux64" in result.stdout


def test_a_single_platform_build_holds_only_that_binary(tmp_path):
    target = DEFAULT_TARGETS[0]
    fmu = build_fmus([target], ACTUATOR_LIBRARY, tmp_path, platforms=(LINUX64,))[target.name]
    assert [m for m in _members(fmu) if m.startswith("binaries/")] == [f"binaries/linux64/{target.name}.so"]
