"""A physical dimension: the exponents of the seven SI base quantities.

Exact rational exponents (a square root halves them, the Sutton-Graves constant is in
kg^(1/2)/m). The vocabulary (:mod:`.vocabulary`) takes each unit's dimension from SymPy's
unit system once; the algebra a check does on them thousands of times is this small
value type's. Angles are dimensionless, as in the SI.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

__all__ = ("BASE", "DIMENSIONLESS", "Dimension")

BASE = ("mass", "length", "time", "temperature", "current", "amount", "luminous")


@dataclass(frozen=True, slots=True)
class Dimension:
    """Exponents of :data:`BASE`, in that order: a speed is ``(0, 1, -1, 0)``."""

    exponents: tuple[Fraction, ...] = (Fraction(0),) * len(BASE)

    @classmethod
    def of(cls, **exponents: Any) -> Dimension:
        """``Dimension.of(mass=1, length=-3)``: the exponents by base name (rationals too)."""
        unknown = set(exponents) - set(BASE)
        if unknown:
            raise TypeError(f"no base dimension {sorted(unknown)[0]!r}")
        return cls(tuple(_fraction(exponents.get(name, 0)) for name in BASE))

    def __mul__(self, other: Dimension) -> Dimension:
        return Dimension(tuple(a + b for a, b in zip(self.exponents, other.exponents, strict=True)))

    def __truediv__(self, other: Dimension) -> Dimension:
        return Dimension(tuple(a - b for a, b in zip(self.exponents, other.exponents, strict=True)))

    def __pow__(self, power: Any) -> Dimension:
        """A rational power: an int, a Fraction, or a SymPy rational (``p``/``q``)."""
        exponent = _fraction(power)
        return Dimension(tuple(e * exponent for e in self.exponents))

    @property
    def dimensionless(self) -> bool:
        return not any(self.exponents)

    def __str__(self) -> str:
        pairs = zip(BASE, self.exponents, strict=True)
        return "*".join(f"{n}^{e}" if e != 1 else n for n, e in pairs if e) or "1"


def _fraction(power: Any) -> Fraction:
    """An exponent as a Fraction: an int, a Fraction, or a SymPy rational (``p``/``q``)."""
    if hasattr(power, "p") and hasattr(power, "q"):
        return Fraction(int(power.p), int(power.q))
    return Fraction(power)


DIMENSIONLESS = Dimension()
