"""The documentation site builds without a warning (mkdocs --strict). Building it runs the worked
examples (docs/examples/*.md, executable pages: tools/docs_site.py), so their code runs and holds what
it asserts, and each page shows what it printed."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((REPOSITORY / "docs" / "examples").glob("*.md"))


def test_the_site_builds_without_warnings_and_runs_the_examples(tmp_path):
    site = tmp_path / "site"
    built = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(site)],
                           cwd=REPOSITORY, capture_output=True, text=True)
    assert built.returncode == 0, built.stderr[-3000:]
    assert "WARNING" not in built.stderr, built.stderr[-3000:]
    api = (site / "api" / "index.html").read_text()
    for function in ("simulate.simulate", "optimize.optimize", "stop.vehicle_stop"):
        assert f'id="orchestrator.studies.{function}"' in api, f"the API reference lacks {function}"
    assert EXAMPLES
    for page in EXAMPLES:
        html = (site / "examples" / page.stem / "index.html").read_text()
        blocks = len(re.findall(r"^```python$", page.read_text(), re.M))
        assert blocks and html.count('<code class="language-text">') >= 1, f"{page.name} shows no output"
