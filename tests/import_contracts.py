"""An import-linter contract type of the project's: no module uses a private name of another.

A name that starts with one underscore (not a dunder) is its module's own. The contract is broken by
``from a.b import _name`` and by ``module._name`` where ``module`` was imported from the project, in
any module of the checked packages; a module may use its own private names. Configured in
pyproject.toml (``[tool.importlinter]``), run by ``make imports`` and tests/test_architecture.py.
"""
from __future__ import annotations

import ast
import importlib.util
from dataclasses import dataclass

from grimp import ImportGraph
from importlinter.application import output
from importlinter.domain import fields
from importlinter.domain.contract import Contract, ContractCheck


@dataclass(frozen=True)
class PrivateUse:
    """Module ``importer`` uses the private ``name`` of module ``owner`` at ``line``."""

    importer: str
    owner: str
    name: str
    line: int


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _absolute(importer: str, is_package: bool, level: int, module: str | None) -> str:
    if not level:
        return module or ""
    parts = importer.split(".")
    if not is_package:
        parts = parts[:-1]
    parts = parts[: len(parts) - (level - 1)]
    return ".".join(parts + ([module] if module else []))


def private_uses(importer: str, source: str, is_package: bool, project: set[str]) -> list[PrivateUse]:
    """Every use in ``source`` (module ``importer``) of another project module's private name."""
    tree = ast.parse(source)
    modules: dict[str, str] = {}        # local name -> project module bound to it
    uses = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in project:
                    modules[alias.asname or alias.name.split(".")[0]] = alias.name if alias.asname else alias.name.split(".")[0]
        elif isinstance(node, ast.ImportFrom):
            owner = _absolute(importer, is_package, node.level, node.module)
            if owner not in project:
                continue
            for alias in node.names:
                if f"{owner}.{alias.name}" in project:
                    modules[alias.asname or alias.name] = f"{owner}.{alias.name}"
                elif _private(alias.name) and owner != importer:
                    uses.append(PrivateUse(importer, owner, alias.name, node.lineno))
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr):
            chain = []
            value = node.value
            while isinstance(value, ast.Attribute):
                chain.insert(0, value.attr)
                value = value.value
            if isinstance(value, ast.Name) and value.id in modules:
                owner = ".".join([modules[value.id], *chain])
                if owner in project and owner != importer:
                    uses.append(PrivateUse(importer, owner, node.attr, node.lineno))
    return uses


class PrivateNamesContract(Contract):
    """No module of ``packages`` uses a private name of another project module."""

    packages = fields.ListField(subfield=fields.StringField())

    def check(self, graph: ImportGraph, verbose: bool) -> ContractCheck:
        project = set(graph.modules)
        uses = []
        for module in sorted(project):
            if not any(module == p or module.startswith(p + ".") for p in self.packages):
                continue
            spec = importlib.util.find_spec(module)
            if spec is None or not spec.origin or not spec.origin.endswith(".py"):
                continue
            with open(spec.origin, encoding="utf-8") as handle:
                source = handle.read()
            uses += private_uses(module, source, spec.submodule_search_locations is not None, project)
        return ContractCheck(kept=not uses, metadata={"uses": uses})

    def render_broken_contract(self, check: ContractCheck) -> None:
        for use in check.metadata["uses"]:
            output.print_error(f"{use.importer} (line {use.line}) uses {use.owner}.{use.name}, a private name; "
                               f"make it public (with a docstring) or keep its use inside {use.owner}")
            output.new_line()
