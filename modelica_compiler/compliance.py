"""Run a compliance suite (the Modelica Association's ModelicaCompliance layout) through the back end.

Each test case is a class marked ``annotation(__ModelicaAssociation(TestCase(shouldPass=...)))``.
Each is built on its own (embedded back end, linux64), and a built FMU is run to its StopTime in
Model Exchange and in Co-Simulation (FMPy). A test that should pass passes when it builds and both
runs reach the stop time; a test that should fail is rejected when the build refuses it or its
initialization fails. A crash (anything but a refusal: a traceback, a C compiler error from
generated code, a worker that dies or hangs) is counted apart: it is always the back end's fault.

Cases run in worker processes (one per core by default), each reading case names on stdin and
writing one JSON line per verdict; a worker that dies or exceeds the time limit is replaced and the
case recorded as a crash. Verdicts are appended to a log as they come, each with the digest of the
compiler and of the case's suite file, so an interrupted run resumes and a changed compiler or test
is run again.
"""
from __future__ import annotations

import argparse
import csv
import hashlib
import json
import os
import re
import select
import subprocess
import sys
import tempfile
import time
import traceback
from dataclasses import asdict, dataclass, field
from pathlib import Path

_TEST_CASE = re.compile(r"TestCase\s*\(\s*shouldPass\s*=\s*(true|false)")
FIELDS = ("name", "section", "should_pass", "built", "ran", "refused", "front_end", "why", "assert_failed",
          "crash", "verdict", "seconds")


@dataclass(frozen=True)
class Case:
    """One test case: its class, file (relative to the suite's parent) and expectation."""

    name: str
    file: str
    should_pass: bool

    @property
    def section(self) -> str:
        """The suite's first-level package (``Algorithms``, ``Arrays``, ...)."""
        parts = self.name.split(".")
        return parts[1] if len(parts) > 2 else parts[0]


@dataclass
class Verdict:
    """What happened to one case. verdict: 'pass' (as the suite expects) or 'fail'."""

    name: str
    section: str
    should_pass: bool
    built: bool = False
    ran: bool = False
    refused: bool = False
    front_end: bool = False     # refused by the front end (rumoca), or by flatten_guard for it
    why: str = ""
    assert_failed: bool = False
    crash: bool = False
    verdict: str = "fail"
    seconds: float = 0.0
    key: str = field(default="", repr=False)

    def decide(self) -> Verdict:
        if self.crash:
            self.verdict = "fail"
        elif self.should_pass:
            self.verdict = "pass" if self.built and self.ran else "fail"
        else:
            self.verdict = "pass" if not self.ran else "fail"
        return self


def suite_package(path: Path) -> Path:
    """The suite's top package directory (holding package.mo): ``path`` itself or its only package."""
    path = Path(path)
    if (path / "package.mo").is_file():
        return path
    packages = [p for p in sorted(path.iterdir()) if (p / "package.mo").is_file()] if path.is_dir() else []
    if len(packages) != 1:
        raise SystemExit(f"compliance: {path} is not a Modelica package directory (no package.mo), nor a "
                         "directory holding exactly one; give SUITE=<the suite's package directory>")
    return packages[0]


def discover(package: Path) -> list[Case]:
    """The test cases of the suite, in file order: each file that carries the annotation holds one,
    named after the file (one class per file, MLS 13.4)."""
    cases = []
    package = package.resolve()
    for path in sorted(package.rglob("*.mo")):
        text = path.read_text()
        match = _TEST_CASE.search(text)
        if match is None:
            continue
        within = re.search(r"^\s*\ufeff?\s*within\s+([\w.]*)\s*;", text, re.M)
        name = ".".join(([within.group(1)] if within and within.group(1) else []) + [path.stem])
        cases.append(Case(name, str(path.relative_to(package.parent.parent)), match.group(1) == "true"))
    return cases


def compiler_digest() -> str:
    """Digest of the compiler's sources (Python, runtime C): a verdict logged under another is stale."""
    root = Path(__file__).parent
    hasher = hashlib.sha256()
    for path in sorted(list(root.glob("*.py")) + list((root / "runtime").glob("*"))):
        hasher.update(path.name.encode() + path.read_bytes())
    return hasher.hexdigest()[:16]


def _case_key(case: Case, package: Path, digest: str) -> str:
    text = (package.parent.parent / case.file).read_bytes()
    return f"{digest}:{hashlib.sha256(text).hexdigest()[:16]}"


# -- one case (in a worker) --

def run_case(package: Path, case_name: str, should_pass: bool, work_dir: Path) -> Verdict:
    """Build ``case_name`` from the suite ``package`` and run it; never raises."""
    from modelica_compiler.build import build_target, Target
    from modelica_compiler.errors import OWN_FAULT, BuildError
    from modelica_compiler.platforms import LINUX64

    parts = case_name.split(".")
    verdict = Verdict(case_name, parts[1] if len(parts) > 2 else parts[0], should_pass)
    started = time.monotonic()
    fmu = None
    try:
        build_target(Target("Case", case_name), package, work_dir, "embedded", (LINUX64,))
        verdict.built = True
        fmu = work_dir / "Case.fmu"
    except BuildError as error:
        verdict.refused = True
        verdict.front_end = error.front_end
        verdict.why = _first_lines(str(error))
        verdict.crash = OWN_FAULT in str(error)
    except Exception as error:  # noqa: BLE001 (the point: every other exception is a crash to count)
        verdict.crash = True
        verdict.why = f"crash: {type(error).__name__}: {error} at {_innermost(error)}"
    if fmu is not None:
        verdict.ran, verdict.why, verdict.assert_failed = _simulate(fmu)
    verdict.seconds = round(time.monotonic() - started, 2)
    verdict.why = portable_why(verdict.why, package)
    return verdict.decide()


def portable_why(why: str, package: Path) -> str:
    """``why`` without this machine's paths: the suite's files relative to its parent directory, the
    build's temporary copy of the library as ``<copy>``, so that verdict tables can be committed."""
    why = why.replace(f"{package.resolve().parent}/", "").replace(f"{package.parent}/", "")
    return re.sub(r"(?:/[^\s/|']+)*/bbw-shield-[^/\s]+/", "<copy>/", why)


def _first_lines(message: str, most: int = 3) -> str:
    return " | ".join(line.strip() for line in message.splitlines()[:most])


def _innermost(error: BaseException) -> str:
    frame = traceback.extract_tb(error.__traceback__)[-1]
    return f"{Path(frame.filename).name}:{frame.lineno}"


def _simulate(fmu: Path) -> tuple[bool, str, bool]:
    """(ran to the stop time in ME and CS, why not, an assert failed)."""
    from fmpy import simulate_fmu

    for fmi_type in ("ModelExchange", "CoSimulation"):
        messages: list[str] = []

        def logger(_environment, _instance, _status, _category, message) -> None:
            messages.append(message.decode(errors="replace") if isinstance(message, bytes) else str(message))
        try:
            simulate_fmu(str(fmu), validate=False, fmi_type=fmi_type, logger=logger)
        except Exception as error:  # noqa: BLE001 (FMPy raises Exception for a failing FMI call)
            log = " ".join(messages)[-300:]
            return False, f"{fmi_type} run failed: {error} {log}".strip(), "assert" in log.lower()
    return True, "", False


def _worker(package: Path) -> None:
    """Read 'name<TAB>shouldPass' lines, answer with one JSON verdict line each."""
    with tempfile.TemporaryDirectory(prefix="bbw-compliance-") as scratch:
        for line in sys.stdin:
            name, should_pass = line.rstrip("\n").split("\t")
            work_dir = Path(scratch) / name
            verdict = run_case(package, name, should_pass == "1", work_dir)
            print(json.dumps(asdict(verdict)), flush=True)


# -- the run --

class _Worker:
    def __init__(self, package: Path) -> None:
        self.process = subprocess.Popen(
            [sys.executable, "-m", "modelica_compiler.compliance", "--worker", str(package)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1,
            cwd=Path(__file__).parents[1], stderr=subprocess.DEVNULL)
        self.case: Case | None = None
        self.started = 0.0

    def send(self, case: Case) -> None:
        self.case, self.started = case, time.monotonic()
        self.process.stdin.write(f"{case.name}\t{int(case.should_pass)}\n")
        self.process.stdin.flush()

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()


def run_suite(package: Path, log: Path, *, workers: int | None = None, timeout: float = 300.0,
              only: list[str] | None = None, progress=print) -> list[Verdict]:
    """Every case of the suite (or those named in ``only``), resuming from ``log``; returns the verdicts."""
    package = package.resolve()
    cases = [c for c in discover(package) if only is None or c.name in only]
    digest = compiler_digest()
    keys = {c.name: _case_key(c, package, digest) for c in cases}
    done: dict[str, Verdict] = {}
    if log.is_file():
        for line in log.read_text().splitlines():
            try:
                record = json.loads(line)
            except json.JSONDecodeError:
                continue          # a line cut by an interruption proves nothing
            if record.get("name") in keys and record.get("key") == keys[record["name"]]:
                done[record["name"]] = Verdict(**record)
    pending = [c for c in cases if c.name not in done]
    progress(f"compliance: {len(cases)} cases, {len(done)} from {log}, {len(pending)} to run")
    log.parent.mkdir(parents=True, exist_ok=True)
    pool = [_Worker(package) for _ in range(min(workers or os.cpu_count() or 1, max(len(pending), 1)))]
    count = len(done)
    with log.open("a") as out:
        def record(verdict: Verdict, case: Case) -> None:
            nonlocal count
            verdict.key = keys[case.name]
            done[case.name] = verdict
            out.write(json.dumps(asdict(verdict)) + "\n")
            out.flush()
            count += 1
            progress(f"[{count}/{len(cases)}] {verdict.verdict:4} {case.name} ({verdict.seconds:.1f} s)"
                     + (f": {verdict.why[:160]}" if verdict.verdict == "fail" else ""))
        try:
            for worker in pool:
                if pending:
                    worker.send(pending.pop(0))
            while any(w.case is not None for w in pool):
                busy = {w.process.stdout: w for w in pool if w.case is not None}
                ready, _, _ = select.select(list(busy), [], [], 1.0)
                for stream in ready:
                    worker = busy[stream]
                    line = stream.readline()
                    case = worker.case
                    if line:
                        record(Verdict(**json.loads(line)), case)
                    else:
                        worker.stop()
                        record(_crash(case, f"crash: the worker died (exit {worker.process.returncode})",
                                      time.monotonic() - worker.started), case)
                        pool[pool.index(worker)] = worker = _Worker(package)
                    worker.case = None
                    if pending:
                        worker.send(pending.pop(0))
                for worker in list(pool):
                    if worker.case is not None and time.monotonic() - worker.started > timeout:
                        case = worker.case
                        worker.stop()
                        record(_crash(case, f"crash: no verdict within {timeout:.0f} s", timeout), case)
                        replacement = pool[pool.index(worker)] = _Worker(package)
                        if pending:
                            replacement.send(pending.pop(0))
        finally:
            for worker in pool:
                worker.stop()
    return [done[c.name] for c in cases]


def _crash(case: Case, why: str, seconds: float) -> Verdict:
    return Verdict(case.name, case.section, case.should_pass, crash=True, why=why, seconds=round(seconds, 2)).decide()


# -- reports --

def write_csv(verdicts: list[Verdict], path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(FIELDS)
        for v in verdicts:
            writer.writerow([getattr(v, f) if not isinstance(getattr(v, f), bool) else str(getattr(v, f)).lower()
                             for f in FIELDS])


def summary(verdicts: list[Verdict]) -> list[dict]:
    """Per section and in total: shouldPass tests passing, shouldPass=false tests rejected,
    tests built that failed their own asserts, crashes."""
    sections = sorted({v.section for v in verdicts})
    rows = []
    for section in sections + ["total"]:
        group = [v for v in verdicts if section in ("total", v.section)]
        positive = [v for v in group if v.should_pass]
        negative = [v for v in group if not v.should_pass]
        rows.append({"section": section,
                     "should_pass": len(positive), "passed": sum(v.verdict == "pass" for v in positive),
                     "should_fail": len(negative), "rejected": sum(v.verdict == "pass" for v in negative),
                     "front_end": sum(v.verdict == "fail" and v.front_end for v in positive),
                     "assert_failed": sum(v.assert_failed for v in positive),
                     "crashes": sum(v.crash for v in group)})
    return rows


def summary_markdown(rows: list[dict]) -> str:
    lines = ["| section | shouldPass | pass | % | of the rest, refused by the front end | shouldFail | rejected | % "
             "| asserts failed | crashes |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in rows:
        pp = f"{100 * r['passed'] / r['should_pass']:.0f}" if r["should_pass"] else "-"
        rp = f"{100 * r['rejected'] / r['should_fail']:.0f}" if r["should_fail"] else "-"
        lines.append(f"| {r['section']} | {r['should_pass']} | {r['passed']} | {pp} | {r['front_end']} | "
                     f"{r['should_fail']} | "
                     f"{r['rejected']} | {rp} | {r['assert_failed']} | {r['crashes']} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m modelica_compiler.compliance",
                                     description="Run a Modelica compliance suite through the embedded back end.")
    parser.add_argument("suite", type=Path, help="the suite's package directory (holding package.mo)")
    parser.add_argument("--output", type=Path, default=Path("results"),
                        help="where compliance.csv, compliance.md and the log compliance.jsonl go")
    parser.add_argument("--workers", type=int, default=None, help="worker processes (default: the local cores)")
    parser.add_argument("--timeout", type=float, default=300.0, help="seconds per case before it counts as a hang")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        _worker(args.suite)
        return 0
    package = suite_package(args.suite)
    verdicts = run_suite(package, args.output / "compliance.jsonl", workers=args.workers, timeout=args.timeout)
    write_csv(verdicts, args.output / "compliance.csv")
    table = summary_markdown(summary(verdicts))
    (args.output / "compliance.md").write_text(f"Suite: {package.name}, compiler {compiler_digest()}\n\n{table}")
    print(table)
    crashes = [v.name for v in verdicts if v.crash]
    if crashes:
        print(f"compliance: {len(crashes)} crashes (the back end's fault): {', '.join(crashes[:10])}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
