"""Units: one vocabulary for number directives, inputs and equations alike.

A unit is written as factors ``name[^int]`` joined by ``*`` or ``/`` (``kg/m^3``,
``m^2/s``), ``1`` for a pure number, in plain text or in TeX's spellings
(``\\text{m/s}``, ``\\mathrm{km}``, ``^\\circ``, ``^o``, ``^{2}``). The numeric core
works in SI: a unit is only its SI factor and its dimension.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from ..errors import UnitError
from .dimension import Dimension

__all__ = (
    "DIMENSIONLESS",
    "MAX_POWER",
    "UNITS",
    "Unit",
    "parse_unit",
    "same_dimension",
    "unit_after_number",
)

_LENGTH, _MASS, _TIME = Dimension.of(length=1), Dimension.of(mass=1), Dimension.of(time=1)
_FORCE = Dimension.of(mass=1, length=1, time=-2)
#: Every unit a document may write: its value in SI and its dimension.
UNITS: dict[str, tuple[sp.Expr, Dimension]] = {
    "m": (sp.Integer(1), _LENGTH),
    "km": (sp.Integer(1000), _LENGTH),
    "cm": (sp.Rational(1, 100), _LENGTH),
    "s": (sp.Integer(1), _TIME),
    "min": (sp.Integer(60), _TIME),
    "kg": (sp.Integer(1), _MASS),
    "g": (sp.Rational(1, 1000), _MASS),
    "N": (sp.Integer(1), _FORCE),
    "kN": (sp.Integer(1000), _FORCE),
    "Pa": (sp.Integer(1), Dimension.of(mass=1, length=-1, time=-2)),
    "kPa": (sp.Integer(1000), Dimension.of(mass=1, length=-1, time=-2)),
    "J": (sp.Integer(1), Dimension.of(mass=1, length=2, time=-2)),
    "W": (sp.Integer(1), Dimension.of(mass=1, length=2, time=-3)),
    "K": (sp.Integer(1), Dimension.of(temperature=1)),
    "rad": (sp.Integer(1), Dimension()),
    "deg": (sp.pi / 180, Dimension()),
}
_FACTOR = re.compile(r"^(?P<name>[A-Za-z]+)(?:\^(?P<power>-?\d+))?$")
_NAMES = "|".join(sorted(UNITS, key=len, reverse=True))
_POWER = r"(?:\^(?:\{-?\d+\}|-?\d))?"
#: A unit written after a number in an equation: TeX's spellings, or factors of the vocabulary
#: joined by ``/`` that no letter follows (``6157m/s``, ``0.262rad``, ``5000 N``).
_AFTER_NUMBER = re.compile(
    r"\s*(?:\\(?:text|mathrm)\{\s*(?P<text>[A-Za-z/^0-9*]+)\s*\}"
    r"|(?P<deg>\^\s*o(?![A-Za-z])|\^\s*\{\s*\\circ\s*\}|\^\s*\\circ(?![A-Za-z]))"
    rf"|(?P<plain>(?:{_NAMES}){_POWER}(?:/(?:{_NAMES}){_POWER})*)(?![A-Za-z\\]))"
)
#: TeX's spellings of a whole unit, as a number directive or an input may write them, after
#: the spacing an equation may put between number and unit (``\\ ``, ``\\,``, ``\\;``, ``~``).
_SPACING = re.compile(r"^(?:\s|\\[ ,;:!]|~)*")
_SPELLED = re.compile(r"^\s*\\(?:text|mathrm)\{\s*(?P<unit>[^{}]*?)\s*\}\s*$")
_POWER_OUTSIDE = re.compile(r"^\s*\\(?:text|mathrm)\{[^{}]*\}\s*\^")
_DEGREE = re.compile(r"^\s*\^\s*(?:o|\\circ|\{\s*\\circ\s*\})\s*$")


@dataclass(frozen=True, slots=True)
class Unit:
    """A unit of measurement, as the document wrote it."""

    text: str
    """The unit in the plain grammar, e.g. ``"m/s"``; ``""`` for a pure number."""
    factor: sp.Rational | sp.Expr
    """Multiply a value in this unit by ``factor`` to get SI (exact, e.g. pi/180 for deg)."""
    dimension: Dimension
    """Its physical dimension (angles are dimensionless)."""


def _plain(text: str) -> str:
    """A unit's TeX spellings in the plain grammar: ``^\\circ`` -> ``deg``, ``^{2}`` -> ``^2``."""
    text = _SPACING.sub("", text)
    if _DEGREE.match(text):
        return "deg"
    if _POWER_OUTSIDE.match(text):
        raise UnitError(_OUTSIDE.format(text.strip()))
    spelled = _SPELLED.match(text)
    inner = spelled["unit"] if spelled else text
    return re.sub(r"\^\{(-?\d+)\}", r"^\1", inner)


_OUTSIDE = (
    "the power after {!r} would apply to the whole unit, or to the number: write it inside "
    "the unit, as \\text{{m/s^2}}"
)

MAX_POWER = 12
"""The largest power a unit may carry (``m^12``); physics needs a few, a hostile one more."""


@lru_cache(maxsize=1024)
def parse_unit(text: str) -> Unit:
    """Parse ``"kg/m^3"``, ``"m^2/s"``, ``"km"``, ``"^\\circ"``, ``"1"`` ... into a :class:`Unit`.

    Grammar: factors ``name[^int]`` joined by ``*`` or ``/`` (left to right),
    ``1`` or ``""`` for a pure number.
    """
    cleaned = _plain(text).strip()
    if cleaned in ("", "1", "-"):  # a pure number
        return Unit(cleaned if cleaned != "-" else "", sp.Integer(1), Dimension())
    dimension = Dimension()
    scale: sp.Expr = sp.Integer(1)
    pieces = re.split(r"([*/])", cleaned.replace(" ", "*"))
    for operator, part in zip(["*", *pieces[1::2]], pieces[0::2], strict=True):
        if part == "1":  # "1/m"
            continue
        match = _FACTOR.match(part)
        if match is None or match["name"] not in UNITS:
            known = ", ".join(sorted(UNITS))
            raise UnitError(f"unknown unit {part!r} in {text!r} (known: {known})")
        written = match["power"] or "1"
        power = int(written) if len(written) <= 4 else MAX_POWER + 1
        if abs(power) > MAX_POWER:
            shown = text if len(text) <= 40 else text[:40] + "..."
            raise UnitError(f"unit {shown!r}: a unit's power is at most {MAX_POWER}")
        si, of = UNITS[match["name"]]
        si, of = si**power, of**power
        scale, dimension = (
            (scale / si, dimension / of) if operator == "/" else (scale * si, dimension * of)
        )
    return Unit(cleaned, scale, dimension)


def unit_after_number(
    latex: str, offset: int, is_symbol: Callable[[str], bool], whole: Callable[[int], bool]
) -> tuple[str, int] | None:
    """The unit written at ``offset`` of an equation, right after a number, and where it ends.

    A lone factor that names a declared symbol (``2 g``, ``2W``) is the symbol, not the
    unit, unless the number and it are the whole side (``h_p = 35392m``): ``whole(end)``
    says whether nothing but the number comes before ``offset`` and nothing after ``end``.
    """
    match = _AFTER_NUMBER.match(latex, offset)
    if match is None:
        return None
    if match["deg"]:
        return "deg", match.end()
    if match["text"]:
        if latex[match.end() :].lstrip().startswith("^"):
            raise UnitError(_OUTSIDE.format(latex[offset:].strip()))
        return _plain(match["text"]), match.end()
    plain = match["plain"]
    if "/" not in plain and is_symbol(re.sub(r"\^.*", "", plain)) and not whole(match.end()):
        return None
    return _plain(plain), match.end()


def same_dimension(a: object, b: object) -> bool:
    """Whether two dimensions are the same in the SI (angle counts as dimensionless)."""
    return isinstance(a, Dimension) and a == b


DIMENSIONLESS = parse_unit("1")
