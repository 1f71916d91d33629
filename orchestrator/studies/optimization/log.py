"""Append-only evaluation log (JSON lines): every finished evaluation, written so a crash never corrupts it.

Each record is one line, flushed and fsync'ed before the evaluation counts as done. A run that is
interrupted mid-line leaves at most one torn last line, which reading skips. Because the search is
seeded and deterministic, the log is also the checkpoint: replaying a run answers every logged
point from the log and evaluates only what is new.

A log is trusted only as far as it proves itself. Its first line is a header saying what it holds
(problem, seed and budget, parameter space and bounds, start point, objective and weights, and a
fingerprint of the code and FMUs that score a point): a resumed run whose header differs is
refused (``LogMismatch``, saying how to start afresh). Each record carries a checksum and its
physical parameter values; a record whose checksum, problem, key or values (recomputed from its
unit-cube point through the header's space) do not hold is named in a warning, dropped and
evaluated again. Records of machinery failures (status 'error': a worker lost, an FMU instance in
a bad state) are no score and are evaluated again on resume. ``folder_lock`` keeps a second run
out of a folder a run is using.
"""

from __future__ import annotations

import errno
import fcntl
import hashlib
import json
import math
import os
import warnings
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Iterator, Mapping, Sequence

from orchestrator.studies.optimization.space import ParameterSpace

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
    """'ok', 'failed' (the design failed: a design error, a divergence) or 'error' (the machinery
    failed: no score, evaluated again on resume)."""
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


class LogMismatch(ValueError):
    """A log written by a different run than the one resuming it."""


class LogRecordWarning(UserWarning):
    """A log record that does not prove itself (edited, damaged, foreign) and is evaluated again."""


def checksum(record: Mapping) -> str:
    """SHA-256 (first 16 hex digits) of a record's fields other than 'checksum', in canonical JSON."""
    body = {k: v for k, v in record.items() if k != "checksum"}
    return hashlib.sha256(json.dumps(_clean(body), sort_keys=True).encode()).hexdigest()[:16]


def _line(record: Mapping) -> str:
    body = _clean(dict(record))
    return json.dumps({**body, "checksum": checksum(body)})


def _physical(space: Mapping, u: Sequence[float]) -> dict[str, float]:
    return ParameterSpace(tuple(space["names"]), tuple(space["lower"]), tuple(space["upper"])).to_physical(u)


def _clean(value):
    """JSON has no NaN or infinity: store them as strings so the line stays valid JSON."""
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_clean(v) for v in value]
    return value


NON_FINITE = {repr(v): v for v in (math.nan, math.inf, -math.inf)}
"""The strings ``_clean`` writes for the non-finite floats, and the floats they stand for."""


def restore_non_finite(value):
    """``_clean``'s inverse: the non-finite floats a line holds as strings, as floats again."""
    if isinstance(value, str):
        return NON_FINITE.get(value, value)
    if isinstance(value, dict):
        return {k: restore_non_finite(v) for k, v in value.items()}
    if isinstance(value, list):
        return [restore_non_finite(v) for v in value]
    return value


class RecordLog:
    """Records keyed by a string ``key``, in the order they finished, backed by a JSON-lines file:
    one record a line, its fields and a checksum of them.

    ``header`` (JSON-serializable) is what the run is; a new file starts with it, an existing one
    must start with an equal one (LogMismatch otherwise). Without ``header`` the file's own header,
    if any, is used to check its records (reading a finished run's log). A record whose checksum
    does not hold (or that a subclass's ``_distrust`` rejects) is named in a warning and dropped; a
    torn line is dropped; either rewrites the file without them.

    Subclasses say what a record is: ``_load`` (fields -> record), ``_dump`` (record -> fields, with
    a 'key'), ``_distrust`` (why a record read does not prove itself) and ``_answers`` (whether ``get``
    returns it, or it is kept for the record only)."""

    def __init__(self, path: Path | str, header: Mapping | None = None):
        self.path = Path(path)
        self._records: dict[str, object] = {}
        self.torn_lines = 0
        self.rejected: list[str] = []
        """Why each record not trusted was dropped (line number and reason)."""
        self.header: dict | None = json.loads(json.dumps(header)) if header is not None else None
        lines = self.path.read_text().splitlines() if self.path.exists() else []
        stored = _header(lines[0]) if lines else None
        if header is not None and lines:
            if stored is None:
                raise LogMismatch(f"{self.path} has no header (written by an older version or damaged), so what "
                                  f"it holds cannot be checked; {_afresh(self.path)}")
            if stored != self.header:
                raise LogMismatch(f"{self.path} was written by a different run ({_differences(stored, self.header)}); "
                                  f"{_afresh(self.path)}")
        self.header = self.header if self.header is not None else stored
        for number, line in enumerate(lines[1 if stored is not None else 0:], start=2 if stored is not None else 1):
            try:
                fields = json.loads(line)
                record = self._load({k: v for k, v in fields.items() if k != "checksum"})
            except (json.JSONDecodeError, TypeError):
                self.torn_lines += 1
                continue
            problem = self._distrust(fields, record)
            if problem is not None:
                self.rejected.append(f"line {number} ({problem})")
                continue
            if self._answers(record):
                self._records[fields["key"]] = record
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self.rejected:
            warnings.warn(f"{self.path}: {len(self.rejected)} record(s) not trusted, evaluated again: "
                          f"{'; '.join(self.rejected[:5])}", LogRecordWarning, stacklevel=2)
        if self.torn_lines or self.rejected or (self.header is not None and stored is None):
            self._rewrite()

    def _load(self, fields: dict):
        """The record of a line's ``fields`` (without its checksum); TypeError if they are none."""
        if not isinstance(fields.get("key"), str):
            raise TypeError("a record needs a string 'key'")
        return fields

    def _dump(self, record) -> dict:
        """The fields written of ``record``, 'key' among them."""
        return dict(record)

    def _distrust(self, fields: Mapping, record) -> str | None:
        """Why ``record`` (read as ``fields``) cannot be trusted, None when it proves itself."""
        if fields.get("checksum") != checksum(fields):
            return "checksum does not match its contents: edited or damaged"
        return None

    def _answers(self, record) -> bool:
        """Whether ``get`` returns ``record`` (else it is written for the record only)."""
        return True

    def _rewrite(self) -> None:
        tmp = self.path.with_suffix(self.path.suffix + ".tmp")
        with tmp.open("w") as f:
            if self.header is not None:
                f.write(json.dumps({"header": self.header}) + "\n")
            for record in self._records.values():
                f.write(_line(self._dump(record)) + "\n")
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, self.path)

    def get(self, key: str):
        return self._records.get(key)

    def append(self, record) -> None:
        """Write one record durably, then remember it (a record ``_answers`` refuses is written, for
        the record, but ``get`` does not return it)."""
        fields = self._dump(record)
        with self.path.open("a") as f:
            if f.tell() == 0 and self.header is not None:
                f.write(json.dumps({"header": self.header}) + "\n")
            f.write(_line(fields) + "\n")
            f.flush()
            os.fsync(f.fileno())
        if self._answers(record):
            self._records[fields["key"]] = record

    def __len__(self) -> int:
        return len(self._records)

    def __iter__(self) -> Iterator:
        return iter(self._records.values())


class EvaluationLog(RecordLog):
    """The evaluations of one run (``Evaluation``), keyed by their point. Besides its checksum, a
    record must be of this log's problem, its key that of its point and its parameter values those
    of its point in the header's space; machinery failures (status 'error') are no answer."""

    def _load(self, fields: dict) -> Evaluation:
        return Evaluation(**fields)

    def _dump(self, record: Evaluation) -> dict:
        return asdict(record)

    def _distrust(self, fields: Mapping, record: Evaluation) -> str | None:
        problem = super()._distrust(fields, record)
        if problem is not None or self.header is None:
            return problem
        if record.problem != self.header.get("problem"):
            return f"problem {record.problem!r} is not this log's {self.header.get('problem')!r}"
        if record.key != point_key(record.problem, record.u):
            return "key does not match its point"
        space = self.header.get("space")
        if space is not None and record.params != _physical(space, record.u):
            return "parameter values are not those of its point in this log's space"
        return None

    def _answers(self, record: Evaluation) -> bool:
        return record.status != "error"

    def get(self, key: str) -> Evaluation | None:
        return self._records.get(key)

    def __iter__(self) -> Iterator[Evaluation]:
        return iter(self._records.values())

    def best(self, problem: str | None = None) -> Evaluation | None:
        candidates = [r for r in self if r.ok and (problem is None or r.problem == problem)]
        return min(candidates, key=lambda r: r.cost, default=None)


def _header(line: str) -> dict | None:
    try:
        fields = json.loads(line)
    except json.JSONDecodeError:
        return None
    return fields.get("header") if isinstance(fields, dict) and set(fields) == {"header"} else None


def _afresh(path: Path) -> str:
    return (f"to start afresh, move or delete {path} (or write to another --output); "
            f"to resume it, run again with the settings, code and FMUs that wrote it")


def _differences(stored: Mapping, wanted: Mapping) -> str:
    keys = [k for k in dict.fromkeys([*stored, *wanted]) if stored.get(k) != wanted.get(k)]
    return "; ".join(f"{k}: log {_short(stored.get(k))}, this run {_short(wanted.get(k))}" for k in keys)


def _short(value) -> str:
    text = json.dumps(value)
    return text if len(text) <= 160 else text[:157] + "..."


class FolderInUse(RuntimeError):
    """Another process is running in the folder (it holds the lock)."""


@contextmanager
def folder_lock(directory: Path | str, name: str = ".lock"):
    """Hold an exclusive lock on ``directory`` (the file ``directory/name``, holding this process's
    id) for the ``with`` block; FolderInUse at once, naming the holder's process id, if another
    process holds it. The operating system releases it when the holder dies, however it dies."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / name
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as err:
            if err.errno not in (errno.EWOULDBLOCK, errno.EAGAIN):
                raise
            holder = os.pread(fd, 64, 0).decode(errors="replace").strip() or "unknown"
            raise FolderInUse(f"{directory} is in use by another run (process id {holder}): wait for it to end "
                              f"or stop it, or use another --output; two runs in one folder would evaluate "
                              f"every point twice") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield path
    finally:
        os.close(fd)
