"""Quoted numbers: the digits as written and the interval they stand for.

A quoted number stands for the closed interval of its last digit: ``6157`` is
[6156.5, 6157.5], ``0.262`` is [0.2615, 0.2625]. Every written digit counts, so
``6000`` is [5999.5, 6000.5]. A number in powers of ten (``1.988e6``, which a document
writes ``1.988 \\times 10^{6}``) stands for the interval of its mantissa's last digit:
[1.9875e6, 1.9885e6]. Bounds are built from the decimal string and rounded outward by
``mpmath.iv``, never through a binary float.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal, localcontext

import mpmath
import sympy as sp
from mpmath import iv

from ..errors import NumberError

__all__ = (
    "MAX_DIGITS",
    "MAX_POWER_OF_TEN",
    "MAX_WRITTEN",
    "POWER_OF_TEN",
    "Number",
    "meets",
    "scientific",
)

iv.prec = 113
_DECIMAL = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d{1,4})?$")
MAX_DIGITS = 40
"""The most digits a number may be written with: no measurement has more than a few tens."""
MAX_POWER_OF_TEN = 99
"""The largest power of ten a number may be written with (``1e99``): physics needs a few
tens, a hostile document more, which interval and decimal arithmetic cannot hold."""
MAX_WRITTEN = 1000
"""The most digits a value rounded as a quoted number may take (``1e999`` written as ``5``
is): past it, the value is no answer a document could quote."""
#: A power of ten after a number in TeX: `` \\times 10^{6}``, ``\\cdot 10^{-3}``, ``\\times10^6``.
POWER_OF_TEN = (
    r"\s*\\(?:times|cdot)\s*10\s*\^\s*(?:\{\s*(?P<power>[+-]?\d{1,4})\s*\}|(?P<digit>\d))"
)
_POWER_OF_TEN = re.compile(POWER_OF_TEN)


def scientific(mantissa: str, tail: str) -> tuple[str, int] | None:
    """``("1.988", " \\times 10^{6} W")`` -> ``("1.988e6", 14)``: the number in e-notation
    and how many characters of ``tail`` its power of ten took; None without one."""
    match = _POWER_OF_TEN.match(tail)
    if match is None:
        return None
    power = int(match["power"] or match["digit"])
    return f"{mantissa}e{power}", match.end()


@dataclass(frozen=True, slots=True)
class Number:
    """A number exactly as a document wrote it."""

    text: str
    """The digits as written, sign included, e.g. ``"-0.262"``."""

    def __post_init__(self) -> None:
        if not _DECIMAL.match(self.text):
            raise NumberError(f"{self.text!r} is not a decimal number")
        if len(self.value.as_tuple().digits) > MAX_DIGITS:
            raise NumberError(
                f"{self.text[:20]}...: a number is written with at most {MAX_DIGITS} digits "
                "(write a large one in powers of ten, 1.988e6)"
            )
        if abs(self.power) > MAX_POWER_OF_TEN:
            raise NumberError(
                f"{self.text!r}: a power of ten is at most {MAX_POWER_OF_TEN} in size "
                "(a physical quantity in SI units needs far less)"
            )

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

    @property
    def power(self) -> int:
        """The power of ten it was written with (``1.988e6``: 6), 0 for plain decimals."""
        _, _, power = self.text.lower().partition("e")
        return int(power) if power else 0

    def round_like(self, value: float | mpmath.mpf) -> str:
        """``value`` written as this number was: with as many decimals in plain decimals
        (never ``4.9E-7``), however large or small it is, or with as many decimals of the
        mantissa in the same power of ten (``1.988e6``). A value too small for the last
        written digit rounds to zero; one that is not finite, or would take more than
        :data:`MAX_WRITTEN` digits, raises NumberError."""
        if not mpmath.isfinite(value):
            raise NumberError(f"the value is {mpmath.nstr(value, 5)}, not a finite number")
        quantum = int(self.value.as_tuple().exponent)
        power = int(mpmath.floor(mpmath.log10(abs(value)))) if value else 0
        digits = power - quantum + 1
        """How many digits the rounded value has, down to the last one written."""
        if digits > MAX_WRITTEN:
            raise NumberError(
                f"the value, about {mpmath.nstr(value, 3)}, is too large to write out as "
                f"{self.text} is written (it would take over {MAX_WRITTEN} digits)"
            )
        # A value under a tenth of the last digit rounds to zero (its sign kept); its
        # exponent may be past what a Decimal holds.
        exact = (
            Decimal(mpmath.nstr(value, 30)) if digits >= 0 else Decimal(-0.0 if value < 0 else 0)
        )
        with localcontext() as context:
            context.prec = max(120, digits + 2)
            exponent = Decimal(1).scaleb(quantum)
            rounded = exact.quantize(exponent, rounding=ROUND_HALF_UP)
            if not self.power:
                return format(rounded, "f")
            mantissa = rounded.scaleb(-self.power)
            # The mantissa keeps as many digits before its point as the written one: the
            # power of ten moves instead (13.7e5 for 137.4e5 is 13.7e6, not 137.4e5).
            shift = _whole_digits(mantissa) - _whole_digits(self.value.scaleb(-self.power))
            if shift == 0 or rounded == 0:
                return f"{format(mantissa, 'f')}e{self.power}"
            moved = self.power + shift
            places = Decimal(1).scaleb(quantum - self.power)
            again = exact.scaleb(-moved).quantize(places, rounding=ROUND_HALF_UP)
            return f"{format(again, 'f')}e{moved}"


def _whole_digits(value: Decimal) -> int:
    """How many digits ``value`` has before its point (none for 0.2)."""
    whole = int(abs(value))
    return len(str(whole)) if whole else 0


def meets(a: iv.mpf, b: iv.mpf) -> bool:
    """Whether two closed intervals share at least one point."""
    return bool(a.a <= b.b and b.a <= a.b)
