"""The fingerprint of the code and FMUs that compute a result, the sources found through the import graph.

A log (the optimization's evaluations, the vehicle study's stops) is trusted only under the
fingerprint of what wrote it. Which sources count is not kept by hand: from the modules that
compute a result (``entries``), grimp walks every import of the project, at module level or inside
a function, transitively. Every module reached counts, with the ``__init__`` of each package above
it (run when it is imported), and so do the C sources each reached package compiles (those in its
folder or a sub-folder that is no package: ``orchestrator/loop/fastloop/c``) and, when a reached
module imports the compiler, the compiler's runtime C sources (the kernel is built with
``dense_lu.h``). Modules that only draw or write what was computed (tables, figures, reports) are
not reached and do not count. Artifacts (the FMUs) are hashed as given.
"""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path
from typing import Iterable

import grimp

from modelica_compiler import RUNTIME_DIR

PROJECT = "orchestrator"
"""The package whose import graph is walked."""
COMPILER = "modelica_compiler"
"""The compiler package: a module importing it is built with its runtime C sources."""
PROJECT_DIR = Path(__file__).resolve().parents[1]
"""orchestrator/."""
ROOT = PROJECT_DIR.parent
"""The repository: sources are named relative to it in the digest."""
C_SUFFIXES = (".c", ".h")


@functools.lru_cache(maxsize=1)
def import_graph() -> grimp.ImportGraph:
    """The project's import graph, the compiler as one external node (built once per process, no cache
    on disk)."""
    return grimp.build_graph(PROJECT, include_external_packages=True, cache_dir=None)


def scoring_modules(entries: Iterable[str]) -> frozenset[str]:
    """The project modules ``entries`` import, directly or not, with themselves and every package above
    each of them."""
    graph = import_graph()
    reached = set(entries)
    for entry in tuple(reached):
        reached |= graph.find_upstream_modules(entry)
    project = {m for m in reached if m == PROJECT or m.startswith(PROJECT + ".")}
    return frozenset(project | {".".join(m.split(".")[:i]) for m in project for i in range(1, m.count(".") + 1)})


def _source(module: str) -> Path:
    """The file of a project module: its ``.py``, or its package's ``__init__.py``."""
    path = ROOT.joinpath(*module.split("."))
    return path / "__init__.py" if path.is_dir() else path.with_suffix(".py")


def _package_c_sources(package_dir: Path) -> set[Path]:
    """C sources in ``package_dir`` or any of its sub-folders that is not a package of its own."""
    found = set()
    for path in package_dir.rglob("*"):
        if path.suffix in C_SUFFIXES and path.is_file() and not any(
                (folder / "__init__.py").is_file() for folder in path.parents if package_dir in folder.parents):
            found.add(path)
    return found


def _imports_compiler(modules: Iterable[str]) -> bool:
    graph = import_graph()
    return any(COMPILER in graph.find_modules_directly_imported_by(m) for m in modules)


def scoring_files(entries: Iterable[str]) -> list[Path]:
    """Every source file that computes what ``entries`` compute, sorted."""
    modules = scoring_modules(entries)
    files = {_source(m) for m in modules}
    for path in tuple(files):
        if path.name == "__init__.py":
            files |= _package_c_sources(path.parent)
    if _imports_compiler(modules):
        files |= {p for p in RUNTIME_DIR.iterdir() if p.suffix in C_SUFFIXES and p.is_file()}
    return sorted(files)


def fingerprint(entries: Iterable[str], artifacts: Iterable[Path] = ()) -> str:
    """SHA-256 (first 16 hex digits) of the sources of ``entries`` (``scoring_files``), each with its
    path, and of ``artifacts`` (an FMU; one missing is hashed as missing)."""
    hasher = hashlib.sha256()
    for path in scoring_files(entries):
        hasher.update(str(path.relative_to(ROOT)).encode() + b"\0" + path.read_bytes())
    for path in artifacts:
        path = Path(path)
        hasher.update(b"artifact\0" + path.name.encode() + b"\0" + (path.read_bytes() if path.is_file() else b"missing"))
    return hasher.hexdigest()[:16]
