"""Quoted numbers: the digits as written and the interval they stand for.

A quoted number stands for the closed interval of its last digit: ``6157`` is
[6156.5, 6157.5], ``0.262`` is [0.2615, 0.2625]. Every written digit counts, so
``6000`` is [5999.5, 6000.5]. Bounds are built from the decimal string and
rounded outward by ``mpmath.iv``, never through a binary float.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal, localcontext

import mpmath
import sympy as sp
from mpmath import iv

from ..errors import NumberError

__all__ = ("Number", "meets")

iv.prec = 113
_DECIMAL = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)$")


@dataclass(frozen=True, slots=True)
class Number:
    """A number exactly as a document wrote it."""

    text: str
    """The digits as written, sign included, e.g. ``"-0.262"``."""

    def __post_init__(self) -> None:
        if not _DECIMAL.match(self.text):
            raise NumberError(f"{self.text!r} is not a decimal number")

    @property
    def value(self) -> Decimal:
        return Decimal(self.text)

    @property
    def half_unit(self) -> Decimal:
        """Half a unit in the last written digit."""
        return Decimal(1).scaleb(self.value.as_tuple().exponent) / 2  # type: ignore[arg-type]

    @property
    def decimals(self) -> int:
        """How many digits were written after the point (``6157`` 0, ``0.262`` 3)."""
        return max(0, -int(self.value.as_tuple().exponent))

    @property
    def significant_digits(self) -> int:
        """How many digits were written, leading zeros aside (``0.0078`` has 2)."""
        return len(self.value.as_tuple().digits)

    def interval(self) -> iv.mpf:
        """The closed interval of the last digit, rounded outward."""
        low, high = self.value - self.half_unit, self.value + self.half_unit
        return iv.mpf([str(low), str(high)])

    def rational(self) -> sp.Rational:
        """The written value, exactly."""
        numerator, denominator = self.value.as_integer_ratio()
        return sp.Rational(numerator, denominator)

    def round_like(self, value: float | mpmath.mpf) -> str:
        """``value`` written with as many decimals as this number was, in plain decimals
        (never ``4.9E-7``), however large or small it is."""
        with localcontext() as context:
            context.prec = 120
            exponent = Decimal(1).scaleb(self.value.as_tuple().exponent)  # type: ignore[arg-type]
            rounded = Decimal(mpmath.nstr(value, 30)).quantize(exponent, rounding=ROUND_HALF_UP)
            return format(rounded, "f")


def meets(a: iv.mpf, b: iv.mpf) -> bool:
    """Whether two closed intervals share at least one point."""
    return bool(a.a <= b.b and b.a <= a.b)
