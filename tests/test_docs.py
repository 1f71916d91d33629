"""The documentation site builds without a warning (mkdocs --strict), and the code of each worked
example (docs/examples/*.md: its ```python blocks, in order, in one namespace) runs and holds what it
asserts."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import matplotlib
import pytest

REPOSITORY = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((REPOSITORY / "docs" / "examples").glob("*.md"))


def python_blocks(page: Path) -> list[str]:
    return re.findall(r"^```python\n(.*?)^```$", page.read_text(), re.S | re.M)


def test_the_site_builds_without_warnings(tmp_path):
    built = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                           cwd=REPOSITORY, capture_output=True, text=True)
    assert built.returncode == 0, built.stderr[-3000:]
    assert "WARNING" not in built.stderr, built.stderr[-3000:]
    pages = {p.relative_to(tmp_path / "site").as_posix() for p in (tmp_path / "site").rglob("index.html")}
    assert {"index.html", "api/index.html", "results/index.html", "examples/vehicle-stop/index.html"} <= pages
    api = (tmp_path / "site" / "api" / "index.html").read_text()
    for function in ("simulate.simulate", "optimize.optimize", "stop.vehicle_stop"):
        assert f'id="orchestrator.studies.{function}"' in api, f"the API reference lacks {function}"


@pytest.mark.parametrize("page", EXAMPLES, ids=lambda p: p.stem)
def test_a_worked_example_runs(page, tmp_path, monkeypatch):
    blocks = python_blocks(page)
    assert blocks, f"{page.name} has no python code"
    matplotlib.use("Agg")
    monkeypatch.chdir(tmp_path)
    namespace: dict = {"__name__": f"docs_example_{page.stem}"}
    for number, block in enumerate(blocks, start=1):
        exec(compile(block, f"{page.name} block {number}", "exec"), namespace)
