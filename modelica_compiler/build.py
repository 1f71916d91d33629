"""Build a set of FMUs, rebuilding only what changed.

Each FMU has a stamp in <fmu dir>/.build/<name>.json. A build is skipped when nothing it reads
changed (the Modelica sources, this back end's code, the class and the compiler). When some
Modelica file changed, the embedded back end regenerates the model's C and XML and rewrites the
FMU only if they differ, so editing one actuator leaves the other FMUs untouched.
"""
from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import dataclass
from pathlib import Path

from modelica_compiler.embedded import compile_and_pack, generate_sources
from modelica_compiler.errors import BuildError, own_fault
from modelica_compiler.frontend import load_flat_model
from modelica_compiler.omc import build_with_omc, find_omc
from modelica_compiler.platforms import DEFAULT_PLATFORMS, Platform, check_toolchains
from modelica_compiler.producer import DEFAULT_PRODUCER, Producer
from modelica_compiler.sources import LIBM_DIR, RUNTIME_DIR, SUNDIALS_DIR

BACKEND_DIR = Path(__file__).parent
COMPILERS = ("auto", "embedded", "omc")


@dataclass(frozen=True)
class Target:
    """FMU ``name`` (also its model identifier) built from Modelica class ``class_name``."""

    name: str
    class_name: str


@dataclass
class Outcome:
    """What happened to one target: 'built', 'unchanged', 'up to date' or 'failed'."""

    target: Target
    status: str
    seconds: float
    detail: str = ""


def choose_compiler(requested: str) -> str:
    """'embedded' or 'omc' for a requested 'auto', 'embedded' or 'omc'; BuildError if omc is missing."""
    if requested not in COMPILERS:
        raise BuildError("COMPILER", f"unknown compiler '{requested}'", f"use one of {', '.join(COMPILERS)}")
    if requested == "omc" and find_omc() is None:
        raise BuildError("COMPILER=omc", "OpenModelica's omc is not on PATH and OPENMODELICA_HOME is not set",
                         "install OpenModelica, or build with the embedded back end (COMPILER=embedded)")
    if requested == "auto":
        return "omc" if find_omc() is not None else "embedded"
    return requested


def _digest(paths: list[Path], extra: str) -> str:
    hasher = hashlib.sha256(extra.encode())
    for path in sorted(paths):
        hasher.update(str(path).encode())
        hasher.update(path.read_bytes())
    return hasher.hexdigest()


def _input_files(library: Path, library_path: tuple[Path, ...]) -> list[Path]:
    """Everything a build reads: the Modelica package (and those of ``library_path``, which it may
    build on) and the back end's sources."""
    libraries = {library.resolve(), *(d.resolve() for d in library_path)}
    modelica = sorted({p for d in libraries for p in d.rglob("*") if p.is_file() and p.suffix in (".mo", ".order")})
    backend = [p for p in BACKEND_DIR.rglob("*") if p.is_file() and p.suffix in (".py", ".c", ".h")]
    return modelica + backend


def _read_stamp(path: Path) -> dict[str, str]:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return {}


def _write_stamp(path: Path, stamp: dict[str, str]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".part")
    partial.write_text(json.dumps(stamp, indent=1))
    os.replace(partial, path)


def _binary_inputs(producer: Producer) -> list[Path]:
    """What goes into an FMU besides the generated sources: runtime, CVODE, packaging, documentation
    and the producer's files."""
    packaging = [BACKEND_DIR / name for name in ("package.py", "platforms.py", "sources.py", "documentation.py",
                                                 "metadata.py", "glibc_symbols.h")]
    return ([p for p in RUNTIME_DIR.iterdir() if p.suffix in (".c", ".h")]
            + [p for d in (SUNDIALS_DIR, LIBM_DIR) for p in d.rglob("*") if p.is_file()] + packaging
            + list(producer.inputs))


def build_target(target: Target, library: Path, output_dir: Path, compiler: str,
                 platforms: tuple[Platform, ...] = DEFAULT_PLATFORMS, *, producer: Producer = DEFAULT_PRODUCER,
                 library_path: tuple[Path, ...] = ()) -> Outcome:
    """Build one FMU if needed. ``library`` is the package directory (holding package.mo); ``platforms``
    are the binaries of the embedded back end (OpenModelica chooses its own); ``producer`` says who
    made it; ``library_path`` holds the directories of the packages it uses."""
    started = time.monotonic()
    destination = output_dir / f"{target.name}.fmu"
    stamp_path = output_dir / ".build" / f"{target.name}.json"
    stamp = _read_stamp(stamp_path)
    platform_names = ",".join(p.name for p in platforms)
    inputs = _digest(_input_files(library, library_path) + _binary_inputs(producer),
                     f"{target.class_name}|{compiler}|{platform_names if compiler == 'embedded' else ''}")
    damage = _damage(destination, stamp.get("guid"))
    if damage is None and stamp.get("inputs") == inputs:
        return Outcome(target, "up to date", time.monotonic() - started)
    package_file = library / "package.mo"
    if compiler == "omc":
        build_with_omc(find_omc(), package_file, target.class_name, destination)
        _write_stamp(stamp_path, {"inputs": inputs, "compiler": compiler, "guid": _guid(destination)})
        return Outcome(target, "built", time.monotonic() - started, _rebuilt("OpenModelica", damage))
    with own_fault(library.parent, target.class_name):
        flat = load_flat_model(package_file, target.class_name, library.parent, library_path)
        model_c, description, n_loops = generate_sources(flat, target.name, producer)
    generated = _digest(_binary_inputs(producer), model_c + description.decode() + platform_names)
    detail = (f"states {len(flat.states)}, event indicators {len(flat.relations.relations)}, "
              f"algebraic loops {n_loops}")
    guid = _guid(description)
    damage = _damage(destination, guid)
    if damage is None and stamp.get("generated") == generated:
        _write_stamp(stamp_path, {"inputs": inputs, "generated": generated, "compiler": compiler, "guid": guid})
        return Outcome(target, "unchanged", time.monotonic() - started, detail)
    with own_fault(library.parent, target.class_name):
        compile_and_pack(model_c, description, target.name, target.class_name, output_dir / ".build" / target.name,
                         destination, platforms, producer)
    _write_stamp(stamp_path, {"inputs": inputs, "generated": generated, "compiler": compiler, "guid": guid})
    # Damaged only if the sources did not change (else the old file is simply of the old model).
    return Outcome(target, "built", time.monotonic() - started,
                   _rebuilt(detail, damage if stamp.get("generated") == generated else None))


def _damage(fmu: Path, guid: str | None) -> str | None:
    """Why the FMU file must be rebuilt although its sources did not change: missing, a member
    failing its CRC, or a GUID other than its build's (another model's FMU under this name)."""
    from modelica_compiler.archive import integrity_problem

    if not fmu.is_file():
        return "missing"
    if guid is None:
        return "no GUID recorded for it"
    return integrity_problem(fmu, guid)


def _guid(fmu_or_description: Path | bytes) -> str:
    """The GUID in an FMU file's modelDescription.xml, or in the text of one."""
    import xml.etree.ElementTree as ET
    import zipfile

    if isinstance(fmu_or_description, Path):
        with zipfile.ZipFile(fmu_or_description) as archive:
            fmu_or_description = archive.read("modelDescription.xml")
    return ET.fromstring(fmu_or_description).attrib["guid"]


def _rebuilt(detail: str, damage: str | None) -> str:
    return detail if damage in (None, "missing", "no GUID recorded for it") else f"{detail}; the file was damaged: {damage}"


def build_all(targets: list[Target], library: Path, output_dir: Path, requested_compiler: str,
              platforms: tuple[Platform, ...] = DEFAULT_PLATFORMS, *, producer: Producer = DEFAULT_PRODUCER,
              library_path: tuple[Path, ...] = ()) -> list[Outcome]:
    """Build every target; a failing one is reported and the others still built. BuildError before any
    work when the compiler or a platform's toolchain is missing."""
    compiler = choose_compiler(requested_compiler)
    if compiler == "embedded":
        check_toolchains(platforms)
    outcomes = []
    for target in targets:
        started = time.monotonic()
        try:
            outcomes.append(build_target(target, library, output_dir, compiler, platforms, producer=producer,
                                         library_path=library_path))
        except BuildError as error:
            outcomes.append(Outcome(target, "failed", time.monotonic() - started, str(error)))
    return outcomes


def build_fmus(targets: list[Target], library: Path, output_dir: Path, requested_compiler: str = "embedded",
               platforms: tuple[Platform, ...] = DEFAULT_PLATFORMS, *, producer: Producer = DEFAULT_PRODUCER,
               library_path: tuple[Path, ...] = ()) -> dict[str, Path]:
    """Build every target and return name -> FMU path; BuildError listing every failure."""
    outcomes = build_all(targets, library, output_dir, requested_compiler, platforms, producer=producer,
                         library_path=library_path)
    failed = [o.detail for o in outcomes if o.status == "failed"]
    if failed:
        raise BuildError(str(library), "some FMUs failed to build:\n" + "\n".join(failed))
    return {o.target.name: output_dir / f"{o.target.name}.fmu" for o in outcomes}


def compile_fmu(library: Path, class_name: str, output_dir: Path, *, name: str | None = None,
                compiler: str = "auto", platforms: tuple[Platform, ...] = DEFAULT_PLATFORMS,
                producer: Producer = DEFAULT_PRODUCER, library_path: tuple[Path, ...] = ()) -> Path:
    """Compile one class of a Modelica library to an FMI 2.0 FMU (Model Exchange and Co-Simulation).

    Parameters
    ----------
    library : Path
        The package directory (holding ``package.mo``).
    class_name : str
        The class to compile, e.g. ``"MyLibrary.Examples.Model"``.
    output_dir : Path
        Where ``<name>.fmu`` is written (its build stamp goes to ``output_dir/.build``).
    name : str, optional
        The FMU's file name and model identifier; the class's last name when not given.
    compiler, platforms, producer, library_path
        As for :func:`build_target`.

    Returns
    -------
    Path
        The FMU. Raises BuildError, naming the class and the equation or construct, when it
        cannot be compiled correctly.
    """
    target = Target(name or class_name.rsplit(".", 1)[-1], class_name)
    return build_fmus([target], Path(library), Path(output_dir), compiler, platforms, producer=producer,
                      library_path=library_path)[target.name]
