"""Dimensions by name, for a student: "a density (kg/m³)", not ``mass*pressure/(force*length)``.

A dimension is reduced to its SI base exponents first, so every way of writing a
density is the same density.
"""

from __future__ import annotations

from .dimension import BASE, Dimension

__all__ = ("dimension_name",)

_SYMBOL = {
    "mass": "kg",
    "length": "m",
    "time": "s",
    "temperature": "K",
    "current": "A",
    "amount": "mol",
    "luminous": "cd",
}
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


def _si(dimension: Dimension) -> str:
    """kg m⁻³ for exponents with no name of their own (m^(1/2) for a fractional one)."""
    parts = []
    for name, power in zip(BASE, dimension.exponents, strict=True):
        if power:
            symbol = _SYMBOL[name]
            if power.denominator != 1:
                parts.append(f"{symbol}^({power})")
            else:
                shown = str(power).translate(_SUPERSCRIPT)
                parts.append(symbol if power == 1 else f"{symbol}{shown}")
    return " ".join(parts)


def dimension_name(dimension: object) -> str:
    """``"dimensionless"``, ``"a density (kg/m³)"``, or ``"of dimension kg m⁻¹ s"``."""
    if not isinstance(dimension, Dimension):
        return "a bare number"
    if dimension.dimensionless:
        return "dimensionless"
    exponents = dimension.exponents
    whole = all(e.denominator == 1 for e in exponents)
    mechanical = not any(exponents[4:])
    named = _NAMES.get(tuple(int(e) for e in exponents[:4])) if whole and mechanical else None
    if named is not None:
        return f"{named[0]} ({named[1]})"
    return f"of dimension {_si(dimension)}"
