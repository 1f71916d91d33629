"""The one error type of the FMU build: what went wrong, in which class, and what to do."""
from __future__ import annotations


class BuildError(Exception):
    """A model that cannot be turned into an FMU.

    where: the Modelica class (and equation or file position) concerned; problem: what is wrong;
    remedy: what the user can do about it.
    """

    def __init__(self, where: str, problem: str, remedy: str = "") -> None:
        self.where = where
        self.problem = problem
        self.remedy = remedy
        message = f"{where}: {problem}"
        if remedy:
            message += f"\n  what to do: {remedy}"
        super().__init__(message)
