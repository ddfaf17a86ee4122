"""Dimensions by name, for a student: "a density (kg/m³)", not ``mass*pressure/(force*length)``.

A dimension is reduced to its SI base exponents first, so every way of writing a
density is the same density.
"""

from __future__ import annotations

from sympy.physics.units import Dimension
from sympy.physics.units.systems.si import dimsys_SI

__all__ = ("dimension_name",)

_BASE = ("mass", "length", "time", "temperature", "amount_of_substance", "current")
_SYMBOL = {"mass": "kg", "length": "m", "time": "s", "temperature": "K"}
_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")

#: Names of the dimensions a re-entry solution meets, by their (M, L, T, Θ) exponents.
_NAMES: dict[tuple[int, ...], tuple[str, str]] = {
    (0, 1, 0, 0): ("a length", "m"),
    (0, 0, 1, 0): ("a time", "s"),
    (1, 0, 0, 0): ("a mass", "kg"),
    (0, 0, 0, 1): ("a temperature", "K"),
    (0, 2, 0, 0): ("an area", "m²"),
    (0, 3, 0, 0): ("a volume", "m³"),
    (0, 1, -1, 0): ("a speed", "m/s"),
    (0, 1, -2, 0): ("an acceleration", "m/s²"),
    (0, 0, -1, 0): ("a rate", "1/s"),
    (1, -3, 0, 0): ("a density", "kg/m³"),
    (1, 1, -2, 0): ("a force", "N"),
    (1, -1, -2, 0): ("a pressure", "Pa"),
    (1, 2, -2, 0): ("an energy", "J"),
    (1, 2, -3, 0): ("a power", "W"),
    (1, 0, -3, 0): ("a heat flux", "W/m²"),
    (1, -2, 0, 0): ("a mass per area", "kg/m²"),
    (0, 2, -2, 0): ("a specific energy", "m²/s²"),
    (0, 2, -2, -1): ("a specific gas constant", "J/(kg K)"),
    (0, 3, -2, 0): ("a gravitational parameter", "m³/s²"),
}


def _exponents(dimension: Dimension) -> tuple[int, ...]:
    found = dimsys_SI.get_dimensional_dependencies(dimension, mark_dimensionless=False)
    by_name = {str(d.name): int(p) for d, p in found.items()}
    return tuple(by_name.get(name, 0) for name in _BASE)


def _si(exponents: tuple[int, ...]) -> str:
    """kg m⁻³ for exponents with no name of their own."""
    parts = []
    for name, power in zip(_BASE, exponents, strict=False):
        if power:
            symbol = _SYMBOL.get(name, name)
            parts.append(symbol if power == 1 else f"{symbol}{str(power).translate(_SUPERSCRIPT)}")
    return " ".join(parts)


def dimension_name(dimension: Dimension | None) -> str:
    """``"dimensionless"``, ``"a density (kg/m³)"``, or ``"of dimension kg m⁻¹ s"``."""
    if dimension is None:
        return "a bare number"
    exponents = _exponents(dimension)
    if not any(exponents):
        return "dimensionless"
    named = _NAMES.get(exponents[:4]) if not any(exponents[4:]) else None
    if named is not None:
        return f"{named[0]} ({named[1]})"
    return f"of dimension {_si(exponents)}"
