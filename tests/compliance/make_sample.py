"""Copy the fixed sample of the ModelicaCompliance suite that `make test` runs (tests/compiler/test_compliance_sample.py).

    PYTHONPATH=. python tests/compliance/make_sample.py SUITE_PACKAGE_DIR [--every 9]

Every ``--every``-th test case of the suite, in the order of its files, with the files the case
uses (closure.py: its own file, the packages around it, Icons, Util, ...), goes to
tests/compliance/ModelicaCompliance; the suite's LICENSE (Modelica License 2) goes with them.
The verdicts the sample must hold are written by running it:

    python -m modelica_compiler.compliance tests/compliance/ModelicaCompliance --output build/compliance-sample
    cp build/compliance-sample/compliance.csv tests/compliance/expected.csv; cp build/compliance-sample/compliance.md tests/compliance/expected.md
"""
from __future__ import annotations

import argparse
import shutil
from pathlib import Path

from modelica_compiler.closure import used_classes
from modelica_compiler.compliance import discover, suite_package
from modelica_compiler.shield import Library

HERE = Path(__file__).parent


def copy_sample(package: Path, every: int, into: Path) -> list[str]:
    """Copy every ``every``-th case of the suite ``package`` with the files it uses; return their names."""
    cases = discover(package)[::every]
    library = Library(root=package.parent.resolve())
    files = set()
    for case in cases:
        files |= {cls.path for cls in used_classes(library, case.name)}
    if into.exists():
        shutil.rmtree(into)
    for shown in sorted(files):
        relative = Path(shown).relative_to(f"{package.parent.name}/{package.name}")
        (into / relative).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(package.parent.parent / shown, into / relative)
    shutil.copyfile(package.parent / "LICENSE", into / "LICENSE")
    return [c.name for c in cases]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("suite", type=Path)
    parser.add_argument("--every", type=int, default=9)
    args = parser.parse_args()
    names = copy_sample(suite_package(args.suite), args.every, HERE / "ModelicaCompliance")
    print(f"{len(names)} cases copied into {HERE / 'ModelicaCompliance'}")


if __name__ == "__main__":
    main()
