"""A pytest plugin (loaded by conftest.py): with CI=true, a skipped test is a failure.

CI's set-up (`make test`, as root on a fresh machine, installs wine, mingw-w64 and CMake through
`make test-packages`) makes every test of this suite possible except those needing OpenModelica,
which CI does not install. A skip there therefore means the set-up broke, and would otherwise pass
unseen among the dots. A skip whose reason names one of :data:`ABSENT_IN_CI` stays a skip, and the
summary (`-ra`) says what is untested.
"""

from __future__ import annotations

import os

import pytest

ABSENT_IN_CI = ("OpenModelica",)
"""What CI does not install: a skip whose reason names it is expected there."""


def in_ci() -> bool:
    """True when the CI variable says so (CI=true, as the common CI services and .ci/run set it)."""
    return os.environ.get("CI", "").strip().lower() in ("true", "1", "yes")


def skip_reason(report: pytest.TestReport) -> str:
    """The reason pytest recorded for a skip (its longrepr is (path, line, 'Skipped: reason'))."""
    longrepr = report.longrepr
    if isinstance(longrepr, tuple) and len(longrepr) == 3:
        return str(longrepr[2]).removeprefix("Skipped: ")
    return str(longrepr)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if not (report.skipped and in_ci()) or hasattr(report, "wasxfail"):
        return
    reason = skip_reason(report)
    if any(name in reason for name in ABSENT_IN_CI):
        return
    report.outcome = "failed"
    report.longrepr = (f"skipped under CI=true: {reason}\nCI's set-up (`make test-packages`) should make this "
                       f"test possible here; a skip means that set-up broke. Fix it, or unset CI to allow the skip.")
