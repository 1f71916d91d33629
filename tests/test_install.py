"""A non-editable install (`pip install .`) run from another directory finds the checkout's
modelica/ and fmus/ through the setting BRAKEBYWIRE_HOME (orchestrator.paths), and says what to do
without it."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

CHECKOUT = Path(__file__).resolve().parents[1]
PROBE = """
import json, orchestrator, orchestrator.paths as paths
from orchestrator.loop import fastloop
from orchestrator.library import frontend as modelica
from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.scenarios import Scenario
run = fastloop.run("EMB", parameter_set("EMB", "initial"), Scenario("short", duration=0.01))
print(json.dumps({"package": orchestrator.__file__, "modelica": str(paths.MODELICA_DIRECTORY),
                  "fmus": str(paths.FMU_DIRECTORY), "classes": len(modelica.list_classes()),
                  "rows": len(run.frame)}))
"""


def test_an_installed_copy_run_elsewhere_finds_modelica_and_fmus(tmp_path):
    # pip builds in the source tree (setuptools writes build/ and *.egg-info there), so it builds from a
    # copy of what a source distribution holds, leaving the checkout untouched. Without build isolation,
    # with the setuptools of the environment (pinned in the test extra): an isolated build would fetch
    # setuptools from the package registry, and make test needs no network beyond the set-up step.
    source = tmp_path / "source"
    shutil.copytree(CHECKOUT, source, ignore=shutil.ignore_patterns(".git", ".venv", "build", "fmus", "results",
                                                                     "*.egg-info", "__pycache__"))
    site = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-build-isolation",
                    "--target", str(site), str(source)], check=True, cwd=tmp_path, capture_output=True)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    environment = {**os.environ, "PYTHONPATH": str(site), "BRAKEBYWIRE_HOME": str(CHECKOUT),
                   "BRAKEBYWIRE_BUILD": str(tmp_path / "build")}
    found = subprocess.run([sys.executable, "-c", PROBE], cwd=elsewhere, env=environment, capture_output=True,
                           text=True)
    assert found.returncode == 0, found.stderr[-2000:]
    result = json.loads(found.stdout.splitlines()[-1])
    assert Path(result["package"]).is_relative_to(site), "the installed copy must be the one imported"
    assert Path(result["modelica"]) == CHECKOUT / "modelica" and Path(result["fmus"]) == CHECKOUT / "fmus"
    assert result["classes"] > 50 and result["rows"] == 201
    del environment["BRAKEBYWIRE_HOME"]
    missing = subprocess.run([sys.executable, "-c", PROBE], cwd=elsewhere, env=environment, capture_output=True,
                             text=True)
    assert missing.returncode != 0 and "BRAKEBYWIRE_HOME" in missing.stderr, missing.stderr[-2000:]
