"""With CI=true a skip fails the run, except OpenModelica's absence (tests/ci_skips.py)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

TESTS = Path(__file__).parent
SAMPLE = '''
import pytest

def test_wine_missing():
    pytest.skip("wine is not installed")

def test_omc_missing():
    pytest.skip("OpenModelica (omc) is not installed on this machine")

@pytest.fixture
def runner():
    pytest.skip("x86_64-w64-mingw32-gcc is missing")

def test_needs_runner(runner):
    pass

@pytest.mark.xfail(reason="known")
def test_expected_failure():
    assert False

def test_passes():
    pass
'''


def run_sample(tmp_path: Path, ci: str | None) -> tuple[int, str]:
    (tmp_path / "test_sample.py").write_text(SAMPLE)
    env = {k: v for k, v in os.environ.items() if k != "CI"} | {"PYTHONPATH": str(TESTS)}
    if ci is not None:
        env["CI"] = ci
    done = subprocess.run([sys.executable, "-m", "pytest", "-p", "ci_skips", "-p", "no:cacheprovider", "-p", "no:xdist",
                           "-p", "no:hypothesispytest", "-rA", "-q", str(tmp_path / "test_sample.py")], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=120)
    return done.returncode, done.stdout


def test_outside_ci_a_skip_is_a_skip(tmp_path):
    code, out = run_sample(tmp_path, "false")
    assert code == 0, out
    assert "1 passed, 3 skipped, 1 xfailed" in out


def test_in_ci_a_skip_fails_except_openmodelica(tmp_path):
    code, out = run_sample(tmp_path, "true")
    assert code == 1, out
    # the fixture's skip fails the test's set-up: an error, as any broken fixture
    assert "1 failed, 1 passed, 1 skipped, 1 xfailed, 1 error" in out
    assert "FAILED test_sample.py::test_wine_missing" in out and "ERROR test_sample.py::test_needs_runner" in out
    assert "skipped under CI=true: x86_64-w64-mingw32-gcc is missing" in out
    assert "SKIPPED [1] test_sample.py" in out and "OpenModelica (omc) is not installed" in out
