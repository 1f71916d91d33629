"""Compare two builds of the project: FMUs member by member, results tables byte by byte.

    python tools/compare_builds.py fmus BEFORE_DIR AFTER_DIR [--tool OLD NEW]
    python tools/compare_builds.py results BEFORE_DIR AFTER_DIR [--ignore-column NAME ...]

For FMUs, each pair of archives must hold the same members with the same bytes, except for the
generation time (generationDateAndTime, the documentation page's "generated ... by", a win64 DLL's
link time stamp). ``--tool OLD NEW`` also substitutes the generating tool's name and the GUID that
is derived from the description carrying it, in every member; a binary then still differs in its
linker's build id (ELF) or checksum (PE), which hash its bytes. Builds to be compared whole are
best made with SOURCE_DATE_EPOCH set and into the same output directory (the win64 linker derives a
DLL's image base from its path): the archives are then byte-identical, and ``cmp`` says so too.

For results, every ``*.csv`` of BEFORE_DIR (recursively) must exist in AFTER_DIR with the same
bytes; ``--ignore-column NAME`` compares the tables without that column, textually, cell for cell
(``wall_s``, say: a stop's wall time differs between any two runs). Exit status 0 when all agree,
1 otherwise, each difference printed.
"""
from __future__ import annotations

import argparse
import csv
import re
import sys
import zipfile
from pathlib import Path

TIME = re.compile(rb'generationDateAndTime="[^"]*"|generated\n\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ by')
GUID = re.compile(rb'guid="(\{[0-9a-f-]+\})"')


def _without_link_time(member: bytes) -> bytes:
    """A PE file (win64 DLL) with its COFF header's TimeDateStamp zeroed: the linker writes the time of
    the link there, the binary's own generation time."""
    if member[:2] != b"MZ":
        return member
    stamp = int.from_bytes(member[0x3C:0x40], "little") + 8
    return member[:stamp] + bytes(4) + member[stamp + 4:]


def _guid(archive: zipfile.ZipFile) -> bytes:
    return GUID.search(archive.read("modelDescription.xml")).group(1)


def compare_fmu(before: Path, after: Path, tool: tuple[str, str] | None) -> list[str]:
    """The differences of two FMU archives beyond the expected ones."""
    with zipfile.ZipFile(before) as old, zipfile.ZipFile(after) as new:
        problems = []
        old_names, new_names = set(old.namelist()), set(new.namelist())
        if old_names != new_names:
            problems.append(f"members differ: only before {sorted(old_names - new_names)}, "
                            f"only after {sorted(new_names - old_names)}")
        old_guid, new_guid = _guid(old), _guid(new)
        if old_guid != new_guid and tool is None:
            problems.append(f"GUID {old_guid.decode()} -> {new_guid.decode()}")
        for name in sorted(old_names & new_names):
            a, b = old.read(name), new.read(name)
            a, b = TIME.sub(b"TIME", _without_link_time(a)), TIME.sub(b"TIME", _without_link_time(b))
            if tool is not None:
                a = a.replace(old_guid, new_guid).replace(tool[0].encode(), tool[1].encode())
            if a != b:
                problems.append(f"{name}: {len(a)} bytes before, {len(b)} after, first difference at byte "
                                f"{next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))}")
        return problems


def _without_columns(path: Path, ignored: set[str]) -> list[list[str]]:
    with path.open(newline="") as handle:
        rows = list(csv.reader(handle))
    keep = [k for k, name in enumerate(rows[0] if rows else []) if name not in ignored]
    return [[row[k] for k in keep if k < len(row)] for row in rows]


def compare_table(before: Path, after: Path, ignored: set[str]) -> list[str]:
    """The differences of two CSV files: bytes, or cells without the ``ignored`` columns."""
    if not ignored:
        return [] if before.read_bytes() == after.read_bytes() else ["bytes differ"]
    return [] if _without_columns(before, ignored) == _without_columns(after, ignored) else [
        f"cells differ (without {', '.join(sorted(ignored))})"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("kind", choices=("fmus", "results"))
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--tool", nargs=2, metavar=("OLD", "NEW"),
                        help="the generating tool's old and new name (FMUs)")
    parser.add_argument("--ignore-column", action="append", default=[], metavar="NAME",
                        help="a results column left out of the comparison (repeatable)")
    args = parser.parse_args(argv)
    failures = 0
    pattern = "*.fmu" if args.kind == "fmus" else "**/*.csv"
    files = sorted(p.relative_to(args.before) for p in args.before.glob(pattern))
    if not files:
        print(f"{args.before} holds no {pattern}")
        return 1
    for relative in files:
        after = args.after / relative
        if not after.is_file():
            print(f"{relative}: missing in {args.after}")
            failures += 1
            continue
        if args.kind == "fmus":
            problems = compare_fmu(args.before / relative, after, tuple(args.tool) if args.tool else None)
        else:
            problems = compare_table(args.before / relative, after, set(args.ignore_column))
        print(f"{relative}: {'identical' if not problems else '; '.join(problems)}")
        failures += bool(problems)
    print(f"{len(files) - failures} of {len(files)} identical")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
