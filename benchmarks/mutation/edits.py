"""Edits of a document's text at the lines its model names, and of the numbers written there.

Every edit replaces text within a line, never adds or removes one: a mutant's checks then
stand at the same lines as the original's, which is how the judge pairs them.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from decimal import Decimal

__all__ = ("Document", "another_digit", "one_more_digit", "scaled")

_OPTION = re.compile(r"^:(?P<key>[\w.-]+):")


class Document:
    """A document's lines, edited one at a time into mutants."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.lines = text.split("\n")

    def line(self, number: int) -> str:
        return self.lines[number - 1]

    def replaced(self, *edits: tuple[int, str, str]) -> str | None:
        """The text with each ``(line, old, new)`` applied (``old`` replaced once, on that
        line, an edit after another on the same line seeing the one before); None when a line
        does not hold its ``old``."""
        lines = list(self.lines)
        for number, old, new in edits:
            if old not in lines[number - 1]:
                return None
            lines[number - 1] = lines[number - 1].replace(old, new, 1)
        return "\n".join(lines)

    def options(self, directive: int) -> dict[str, int]:
        """The option lines of the directive opened at line ``directive``, by key."""
        found: dict[str, int] = {}
        number = directive + 1
        while number <= len(self.lines) and (match := _OPTION.match(self.line(number))):
            found[match["key"]] = number
            number += 1
        return found

    def body(self, directive: int) -> Iterator[int]:
        """The lines of the directive at ``directive`` after its options, to its fence."""
        number = directive + 1 + len(self.options(directive))
        while number <= len(self.lines) and not self.line(number).startswith("```"):
            yield number
            number += 1


def scaled(written: str, percent: float) -> str:
    """``written`` times ``1 + percent/100``, with as many decimals (one more if that
    would not change it)."""
    value = Decimal(written)
    places = -value.as_tuple().exponent  # type: ignore[operator]
    for extra in range(4):
        quantum = Decimal(1).scaleb(-(places + extra))
        shown = (value * Decimal(str(1 + percent / 100))).quantize(quantum)
        if shown != value:
            return str(shown)
    return str(value + 1)


def one_more_digit(written: str) -> str:
    """``6157`` -> ``6157.0``, ``1.922`` -> ``1.9220``: the same value, one digit finer."""
    return f"{written}0" if "." in written else f"{written}.0"


def another_digit(written: str) -> str:
    """``written`` with its last digit changed (``0.8`` -> ``0.9``, ``-15`` -> ``-16``,
    ``19`` -> ``10``)."""
    last = max(i for i, c in enumerate(written) if c.isdigit())
    digit = (int(written[last]) + 1) % 10
    return written[:last] + str(digit) + written[last + 1 :]
