"""A number the variant writes in the unit a thousand times larger, and how its text reads.

A variant writes a number no finer than its own rounded values decide. Where that digit is
ten or more of the quoted unit, fewer digits in that unit would still claim the unit's
digit (every written digit counts), so the number is written in the unit a thousand times
larger: 35396 m, decided to 10 m, is 35.40 km. In the text, the unit after the old digits
takes the prefix (``35392m`` is ``35.40km``, ``3554\\,\\mathrm{m/s}`` is
``3.55\\,\\mathrm{km/s}``); a bare occurrence (``5094 \\cdot 0.970``) is written with its
new unit after it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..quantities.numbers import Number

__all__ = ("Rescaled", "placed", "written_text")

#: What may stand between a number and its unit, and a unit's opening (``\\,\\mathrm{``).
_UNIT_START = re.compile(r"(?:\s|\\[,;! ]|~)*(?:\\(?:text|mathrm)\{)?")


@dataclass(frozen=True, slots=True)
class Rescaled(Number):
    """A number written in ``unit``, the quoted unit with a prefix before it (``km/s``)."""

    unit: str = ""


def written_text(number: Number) -> str:
    """How a renumbering maps to ``number``: its digits, and a rescaled one's unit after a
    space (which :func:`placed` writes where the text has the old unit)."""
    return f"{number.text} {number.unit}" if isinstance(number, Rescaled) else number.text


def placed(new: str, after: str) -> tuple[str, int]:
    """What to write for the renumbering ``new`` (:func:`written_text`) in place of the old
    digits, and how many characters of the text ``after`` them it replaces too: the old
    unit, when it follows, takes the new one; else the new unit is written after the digits."""
    digits, _, unit = new.partition(" ")
    if not unit:
        return digits, 0
    old = unit[1:]
    gap = _UNIT_START.match(after)
    at = gap.end() if gap else 0
    rest = after[at + len(old) :]
    if old and after[at:].startswith(old) and not (rest[:1].isalpha() or rest[:1] == "^"):
        return digits + after[:at] + unit, at + len(old)
    return f"{digits} {unit}", 0
