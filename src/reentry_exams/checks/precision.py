"""Digits the inputs cannot decide: a quoted number may not claim a digit far finer than
what its rounded inputs determine.

The interval rule (:mod:`.numbers`) asks whether the interval of the last written digit
meets the range of the recomputation over the intervals of the rounded inputs. A number
that meets it can still claim too much: ``6157.0`` meets ``[6153.0, 6159.2]`` as well as
``6157`` does, but its last digit says a tenth where the inputs leave six units open.

The rule: a quoted number claims a digit the inputs cannot decide when the recomputed
range spans more than :data:`SPAN` units of its last written digit. The inputs decide the
number to the smallest power of ten ``u`` with the range spanning at most ``SPAN u``; the
suggestion writes the number to that digit (in the unit a thousand times larger when
``u`` is ten or more of the quoted unit, since every written digit of ``35390`` counts).
So ``6157`` (range 6.2 units wide) is decided, ``6157.0`` (62 tenths) is not, and
``35392 m`` with a range 90 m wide is decided only to 10 m: ``35.39 km``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal

from ..document.model import NumberBlock
from ..errors import UnitError
from ..quantities.units import parse_unit

__all__ = ("SPAN", "Undecided", "undecided")

SPAN = 10
"""How many units of its last digit a number's recomputed range may span."""


@dataclass(frozen=True)
class Undecided:
    """A number that claims digits its inputs cannot decide."""

    span: float
    """The recomputed range's width, in units of the quoted last digit."""
    decided: Decimal
    """The finest digit the inputs decide, in the quoted unit (a power of ten)."""
    number: str
    """The number written to that digit."""
    unit: str | None = None
    """Its unit, when it is not the quoted one (a thousand times larger)."""

    @property
    def suggestion(self) -> str:
        return self.number if self.unit is None else f"{self.number} {self.unit}"


def undecided(block: NumberBlock, low: float, high: float) -> Undecided | None:
    """Whether ``block``'s number, whose recomputation spans ``[low, high]`` in its own
    unit, claims a digit its inputs cannot decide; None when its digits are decided."""
    unit = block.number.half_unit * 2
    span = (high - low) / float(unit)
    if not span > SPAN:
        return None
    places = math.ceil(math.log10((high - low) / SPAN))
    decided = Decimal(1).scaleb(places)
    return Undecided(span, decided, *_written(block, decided))


def _written(block: NumberBlock, decided: Decimal) -> tuple[str, str | None]:
    """The number to the digit ``decided``: in its unit while that digit is below ten of
    it, else in the first unit a power of a thousand larger (k, M, G) in which the digit
    is a decimal; the rounded number in its own unit when no such unit exists (its last
    digits then say nothing: the verdict says to which digit the inputs decide it)."""
    value = block.number.value
    same = format(value.quantize(decided, rounding=ROUND_HALF_UP), "f")
    if decided < 10 or not block.unit.text:
        return same, None
    for power, prefix in enumerate(("k", "M", "G"), 1):
        scale = Decimal(1000) ** power
        if decided / scale >= 10:
            continue
        larger = f"{prefix}{block.unit.text}"
        try:
            ratio = parse_unit(larger).factor / block.unit.factor
        except UnitError:
            return same, None
        if ratio != 1000**power:
            return same, None
        scaled = (value / scale).quantize(min(decided / scale, Decimal(1)), rounding=ROUND_HALF_UP)
        return format(scaled, "f"), larger
    return same, None
