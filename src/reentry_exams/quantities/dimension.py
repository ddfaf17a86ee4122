"""A physical dimension: the exponents of mass, length, time and temperature.

A re-entry solution needs four base dimensions and exact rational exponents (a square
root halves them), nothing else: SymPy's unit system, which costs 0.15 s to import, is not
needed to tell a density from a speed. Angles are dimensionless, as in the SI.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

__all__ = ("BASE", "DIMENSIONLESS", "Dimension")

BASE = ("mass", "length", "time", "temperature")


@dataclass(frozen=True, slots=True)
class Dimension:
    """Exponents of :data:`BASE`, in that order: a speed is ``(0, 1, -1, 0)``."""

    exponents: tuple[Fraction, ...] = (Fraction(0),) * len(BASE)

    @classmethod
    def of(cls, mass: int = 0, length: int = 0, time: int = 0, temperature: int = 0) -> Dimension:
        return cls(tuple(Fraction(e) for e in (mass, length, time, temperature)))

    def __mul__(self, other: Dimension) -> Dimension:
        return Dimension(tuple(a + b for a, b in zip(self.exponents, other.exponents, strict=True)))

    def __truediv__(self, other: Dimension) -> Dimension:
        return Dimension(tuple(a - b for a, b in zip(self.exponents, other.exponents, strict=True)))

    def __pow__(self, power: Any) -> Dimension:
        """A rational power: an int, a Fraction, or a SymPy rational (``p``/``q``)."""
        if hasattr(power, "p") and hasattr(power, "q"):
            power = Fraction(int(power.p), int(power.q))
        exponent = Fraction(power)
        return Dimension(tuple(e * exponent for e in self.exponents))

    @property
    def dimensionless(self) -> bool:
        return not any(self.exponents)

    def __str__(self) -> str:
        pairs = zip(BASE, self.exponents, strict=True)
        return "*".join(f"{n}^{e}" if e != 1 else n for n, e in pairs if e) or "1"


DIMENSIONLESS = Dimension()
