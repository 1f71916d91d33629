"""Append-only evaluation log (JSON lines): every finished evaluation, written so a crash never corrupts it.

Each record is one line, flushed and fsync'ed before the evaluation counts as done. A run that is
interrupted mid-line leaves at most one torn last line, which reading skips. Because the search is
seeded and deterministic, the log is also the checkpoint: replaying a run answers every logged
point from the log and evaluates only what is new.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Iterator, Sequence

INFEASIBLE_COST = 1e9
"""Cost given to a failed evaluation (finite, so the search statistics stay defined)."""


def point_key(problem: str, u: Sequence[float]) -> str:
    """Stable key of a point of a problem: exact float bits, so a replay finds the same key."""
    text = json.dumps([problem, [float(v).hex() for v in u]])
    return hashlib.sha256(text.encode()).hexdigest()[:24]


@dataclass
class Evaluation:
    """One evaluated point: where, what it cost and why."""

    problem: str
    key: str
    u: list[float]
    params: dict[str, float]
    cost: float
    status: str
    """'ok' or 'failed'."""
    reason: str = ""
    terms: dict[str, float] = field(default_factory=dict)
    metrics: dict[str, float] = field(default_factory=dict)
    wall_s: float = 0.0
    attempts: int = 1
    warnings: list[str] = field(default_factory=list)
    """Distinct warnings raised while evaluating (numpy, scipy)."""

    @property
    def ok(self) -> bool:
        return self.status == "ok"


def _clean(value):
    """JSON has no NaN or infinity: store them as strings so the line stays valid JSON."""
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_clean(v) for v in value]
    return value


class EvaluationLog:
    """The evaluations of one run, in the order they finished, backed by a JSON-lines file."""

    def __init__(self, path: Path | str):
        self.path = Path(path)
        self._records: dict[str, Evaluation] = {}
        self.torn_lines = 0
        if self.path.exists():
            for line in self.path.read_text().splitlines():
                try:
                    record = Evaluation(**json.loads(line))
                except (json.JSONDecodeError, TypeError):
                    self.torn_lines += 1
                    continue
                self._records[record.key] = record
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self.torn_lines:
            self._rewrite()

    def _rewrite(self) -> None:
        tmp = self.path.with_suffix(self.path.suffix + ".tmp")
        with tmp.open("w") as f:
            for record in self._records.values():
                f.write(json.dumps(_clean(asdict(record))) + "\n")
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, self.path)

    def get(self, key: str) -> Evaluation | None:
        return self._records.get(key)

    def append(self, record: Evaluation) -> None:
        """Write one record durably, then remember it."""
        with self.path.open("a") as f:
            f.write(json.dumps(_clean(asdict(record))) + "\n")
            f.flush()
            os.fsync(f.fileno())
        self._records[record.key] = record

    def __len__(self) -> int:
        return len(self._records)

    def __iter__(self) -> Iterator[Evaluation]:
        return iter(self._records.values())

    def best(self, problem: str | None = None) -> Evaluation | None:
        candidates = [r for r in self if r.ok and (problem is None or r.problem == problem)]
        return min(candidates, key=lambda r: r.cost, default=None)
