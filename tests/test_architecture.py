"""The architecture holds: import-linter's contracts of pyproject.toml (the orchestrator's layers, the
compiler standing alone, no private name used across modules), and the private-name contract itself
catches what it is for."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from import_contracts import private_uses

REPOSITORY = Path(__file__).resolve().parents[1]


def test_every_import_contract_is_kept():
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPOSITORY / "tests"), str(REPOSITORY)])}
    result = subprocess.run([str(Path(sys.executable).with_name("lint-imports")), "--no-cache"], cwd=REPOSITORY,
                            capture_output=True, text=True, env=env)
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.count(" KEPT") == 3, result.stdout     # every contract was checked


def test_the_private_name_contract_sees_imports_and_attributes():
    project = {"pkg", "pkg.a", "pkg.b", "pkg.sub", "pkg.sub.c"}
    source = ("from pkg.b import _helper, public\n"
              "from pkg import b\n"
              "import pkg.sub.c as c\n"
              "from . import b as bee\n"
              "x = b._table + c._cache + bee._other + b.__name__ + _own\n"
              "def _own(): pass\n")
    uses = {(u.owner, u.name) for u in private_uses("pkg.a", source, False, project)}
    assert uses == {("pkg.b", "_helper"), ("pkg.b", "_table"), ("pkg.sub.c", "_cache"), ("pkg.b", "_other")}
    assert private_uses("pkg.b", "from pkg.b import _x\n", False, project) == []     # its own name
