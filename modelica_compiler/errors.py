"""The one error type of the FMU build: what went wrong, in which class, and what to do."""
from __future__ import annotations

import contextlib
import traceback
from collections.abc import Iterator
from pathlib import Path


class BuildError(Exception):
    """A model that cannot be turned into an FMU.

    where: the Modelica class (and equation or file position) concerned; problem: what is wrong;
    remedy: what the user can do about it.
    """

    front_end = False
    """True where the front end (rumoca) refused the model, or flatten_guard a construct it flattens wrongly."""

    def __init__(self, where: str, problem: str, remedy: str = "") -> None:
        self.where = where
        self.problem = problem
        self.remedy = remedy
        message = f"{where}: {problem}"
        if remedy:
            message += f"\n  what to do: {remedy}"
        super().__init__(message)


OWN_FAULT = "the back end's own fault, not an error in the model"
REPORT = "report it with the model; build with COMPILER=omc where OpenModelica is installed"


@contextlib.contextmanager
def own_fault(library_root: Path, class_name: str) -> Iterator[None]:
    """Turn any exception other than a BuildError into a BuildError that says the back end failed,
    naming the class and its file:line: the user never gets a traceback for their Modelica."""
    try:
        yield
    except BuildError as error:
        if error.problem.startswith(OWN_FAULT) and error.where == class_name:
            raise BuildError(f"{class_name}, {class_position(library_root, class_name)}", error.problem,
                             error.remedy) from None
        raise
    except Exception as error:  # noqa: BLE001 (the point: whatever broke, the user gets a statement)
        frame = traceback.extract_tb(error.__traceback__)[-1]
        raise BuildError(f"{class_name}, {class_position(library_root, class_name)}",
                         f"{OWN_FAULT}: {type(error).__name__}: {error} (in {Path(frame.filename).name}:"
                         f"{frame.lineno})", REPORT) from error


def class_position(library_root: Path, class_name: str) -> str:
    """'file:line' of the class's declaration, or the library root when it cannot be found."""
    from modelica_compiler.shield import Library

    try:
        cls = Library(root=Path(library_root).resolve()).load(class_name)
    except BuildError:
        cls = None
    if cls is None:
        return str(library_root)
    return f"{cls.path}:{cls.text.count(chr(10), 0, cls.start) + 1}"
