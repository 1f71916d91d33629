"""Modelica unit strings (Modelica Language Specification 3.6, section 19.1) as FMI base units.

``base_unit("N.s/m")`` gives the factor and the SI exponents that modelDescription.xml's
UnitDefinitions need: ``BaseUnit(factor=1.0, exponents={'kg': 1, 's': -1})``.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import NoReturn

from modelica_compiler.errors import BuildError

BASE_NAMES = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


@dataclass
class BaseUnit:
    """factor * product(base ** exponent); offset is always 0 for the units handled here."""

    factor: float = 1.0
    exponents: dict[str, int] = field(default_factory=dict)

    def times(self, other: BaseUnit, power: int = 1) -> BaseUnit:
        exponents = dict(self.exponents)
        for name, exponent in other.exponents.items():
            exponents[name] = exponents.get(name, 0) + power * exponent
        return BaseUnit(self.factor * other.factor ** power, {k: v for k, v in exponents.items() if v})


def _unit(factor: float = 1.0, **exponents: int) -> BaseUnit:
    return BaseUnit(factor, exponents)


SYMBOLS: dict[str, BaseUnit] = {
    "kg": _unit(kg=1), "m": _unit(m=1), "s": _unit(s=1), "A": _unit(A=1), "K": _unit(K=1),
    "mol": _unit(mol=1), "cd": _unit(cd=1), "rad": _unit(rad=1), "sr": _unit(rad=2),
    "g": _unit(1e-3, kg=1), "N": _unit(kg=1, m=1, s=-2), "Pa": _unit(kg=1, m=-1, s=-2),
    "J": _unit(kg=1, m=2, s=-2), "W": _unit(kg=1, m=2, s=-3), "V": _unit(kg=1, m=2, s=-3, A=-1),
    "Ohm": _unit(kg=1, m=2, s=-3, A=-2), "H": _unit(kg=1, m=2, s=-2, A=-2),
    "F": _unit(kg=-1, m=-2, s=4, A=2), "C": _unit(s=1, A=1), "Wb": _unit(kg=1, m=2, s=-2, A=-1),
    "T": _unit(kg=1, s=-2, A=-1), "Hz": _unit(s=-1), "S": _unit(kg=-1, m=-2, s=3, A=2),
    "l": _unit(1e-3, m=3), "L": _unit(1e-3, m=3), "min": _unit(60.0, s=1), "h": _unit(3600.0, s=1),
    "bar": _unit(1e5, kg=1, m=-1, s=-2), "deg": _unit(math.pi / 180.0, rad=1),
}

PREFIXES = {"Y": 1e24, "Z": 1e21, "E": 1e18, "P": 1e15, "T": 1e12, "G": 1e9, "M": 1e6, "k": 1e3,
            "h": 1e2, "da": 1e1, "d": 1e-1, "c": 1e-2, "m": 1e-3, "u": 1e-6, "n": 1e-9, "p": 1e-12,
            "f": 1e-15, "a": 1e-18}

_FACTOR = re.compile(r"([A-Za-z]+)([-+]?\d+)?")


def base_unit(text: str) -> BaseUnit:
    """Parse a Modelica unit string; BuildError for one that is not valid."""
    parser = _Parser(text.replace(" ", ""), text)
    unit = parser.expression()
    if parser.position != len(parser.text):
        parser.fail()
    return unit


@dataclass
class _Parser:
    text: str
    original: str
    position: int = 0

    def fail(self) -> NoReturn:
        raise BuildError(f"unit '{self.original}'", "not a valid Modelica unit string",
                         "write units as in the Modelica specification, e.g. N.m/s2, rad/s, Pa, 1")

    def peek(self) -> str:
        return self.text[self.position] if self.position < len(self.text) else ""

    def expression(self) -> BaseUnit:
        unit = self.operand(numerator=True)
        if self.peek() == "/":
            self.position += 1
            unit = unit.times(self.operand(numerator=False), -1)
        return unit

    def operand(self, numerator: bool) -> BaseUnit:
        if self.peek() == "(":
            self.position += 1
            unit = self.expression()
            if self.peek() != ")":
                self.fail()
            self.position += 1
            return unit
        if numerator and self.peek() == "1":
            self.position += 1
            return BaseUnit()
        unit = self.factor()
        while numerator and self.peek() == ".":
            self.position += 1
            unit = unit.times(self.factor())
        return unit

    def factor(self) -> BaseUnit:
        match = _FACTOR.match(self.text, self.position)
        if not match:
            self.fail()
        self.position = match.end()
        symbol, exponent = match.group(1), int(match.group(2) or 1)
        return BaseUnit().times(_symbol(symbol, self), exponent)


def _symbol(symbol: str, parser: _Parser) -> BaseUnit:
    if symbol in SYMBOLS:
        return SYMBOLS[symbol]
    for prefix, scale in sorted(PREFIXES.items(), key=lambda p: -len(p[0])):
        rest = symbol[len(prefix):]
        if symbol.startswith(prefix) and rest in SYMBOLS and rest != "kg":
            return BaseUnit(scale).times(SYMBOLS[rest])
    return parser.fail()
