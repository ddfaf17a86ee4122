"""Units as written in a document ("m/s", "kg/m^3", "deg"): parsed by a fixed grammar.

The numeric core works in SI; a unit is only its SI factor and its dimension.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp
from sympy.physics import units as u
from sympy.physics.units.systems.si import dimsys_SI

__all__ = ("DIMENSIONLESS", "Unit", "UnitError", "parse_unit", "same_dimension")


class UnitError(ValueError):
    """A unit string is not in the grammar or names an unknown unit."""


#: The units a document may write, each with its SymPy quantity.
_NAMED: dict[str, sp.Expr] = {
    "m": u.meter,
    "km": u.kilometer,
    "cm": u.centimeter,
    "s": u.second,
    "min": u.minute,
    "kg": u.kilogram,
    "g": u.gram,
    "N": u.newton,
    "Pa": u.pascal,
    "J": u.joule,
    "W": u.watt,
    "K": u.kelvin,
    "rad": u.radian,
    "deg": u.degree,
}
_SI_BASE = [u.meter, u.kilogram, u.second, u.kelvin, u.radian]
_FACTOR = re.compile(r"^(?P<name>[A-Za-z]+)(?:\^(?P<power>-?\d+))?$")


@dataclass(frozen=True, slots=True)
class Unit:
    """A unit of measurement, as the document wrote it."""

    text: str
    """The unit as written, e.g. ``"m/s"``; ``""`` for a pure number."""
    factor: sp.Rational | sp.Expr
    """Multiply a value in this unit by ``factor`` to get SI (exact, e.g. pi/180 for deg)."""
    dimension: u.Dimension
    """Its physical dimension (angles are dimensionless)."""

    @property
    def is_dimensionless(self) -> bool:
        return same_dimension(self.dimension, DIMENSIONLESS.dimension)


def _dimension_of(expr: sp.Expr) -> u.Dimension:
    return u.Dimension(u.si.SI.get_dimensional_expr(expr))


def parse_unit(text: str) -> Unit:
    """Parse ``"kg/m^3"``, ``"m^2/s"``, ``"km"``, ``"1"`` ... into a :class:`Unit`.

    Grammar: factors ``name[^int]`` joined by ``*`` or ``/`` (left to right),
    ``1`` or ``""`` for a pure number.
    """
    cleaned = text.strip()
    if cleaned in ("", "1", "-"):  # a pure number
        return Unit(cleaned if cleaned != "-" else "", sp.Integer(1), u.Dimension(1))
    expr: sp.Expr = sp.Integer(1)
    pieces = re.split(r"([*/])", cleaned.replace(" ", "*"))
    for operator, part in zip(["*", *pieces[1::2]], pieces[0::2], strict=True):
        if part == "1":  # "1/m"
            continue
        match = _FACTOR.match(part)
        if match is None or match["name"] not in _NAMED:
            known = ", ".join(sorted(_NAMED))
            raise UnitError(f"unknown unit {part!r} in {text!r} (known: {known})")
        factor = _NAMED[match["name"]] ** int(match["power"] or 1)
        expr = expr / factor if operator == "/" else expr * factor
    factor = u.convert_to(expr, _SI_BASE).subs({q: 1 for q in _SI_BASE})
    return Unit(cleaned, factor, _dimension_of(expr))


def same_dimension(a: u.Dimension, b: u.Dimension) -> bool:
    """Whether two dimensions are the same in the SI (angle counts as dimensionless)."""
    return bool(dimsys_SI.equivalent_dims(a, b))


DIMENSIONLESS = parse_unit("1")
