"""Write results/reproduction.md and results/reproduction.json from one audit."""

from __future__ import annotations

import json
from pathlib import Path

from orchestrator.studies.reproduction.audit import audit
from orchestrator.studies.reproduction.report import render

MARKDOWN = "reproduction.md"
DATA = "reproduction.json"


def dump_data(data: dict) -> str:
    """The audit's data as JSON text (Python's json writes and reads inf and nan as Infinity, NaN)."""
    return json.dumps(data, indent=1, sort_keys=True) + "\n"


def load_data(path: Path | str) -> dict:
    """The audit's data from a reproduction.json."""
    return json.loads(Path(path).read_text())


def write_reproduction(directory: Path, progress=None) -> Path:
    """Run the audit and write ``directory``/reproduction.md and reproduction.json; returns the .md.

    The text is rendered from the data as read back from its JSON (tuples become lists, keys
    strings), so that rendering the committed JSON gives the committed text."""
    text = dump_data(audit(progress).as_data())
    (directory / DATA).write_text(text)
    path = directory / MARKDOWN
    path.write_text(render(json.loads(text)))
    return path
